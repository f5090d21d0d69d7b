// Copyright (c) 2026 CGAL Relief contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_RELIEF_EXTRACT_RELIEF_H
#define CGAL_RELIEF_EXTRACT_RELIEF_H

#include <CGAL/Relief/compute_relief_heights.h>
#include <CGAL/Relief/fill_base_surface.h>
#include <CGAL/Relief/reconstruct_base_surface.h>
#include <CGAL/Relief/segment_relief.h>
#include <CGAL/Relief/smooth_normals.h>
#include <CGAL/Relief/internal/extraction_pipeline.h>

#include <functional>
#include <string>
#include <vector>

namespace CGAL {
namespace Relief {

/// \ingroup PkgReliefRef
/// Seconds spent in each stage of `extract_relief()`.
struct Extraction_times
{
  double smooth_normals = 0.;   ///< Section 3.1
  double reconstruct_base = 0.; ///< Section 3.2
  double compute_heights = 0.;  ///< Section 3.3, first heights
  double segment = 0.;          ///< Section 3.3, first segmentation
  double refine = 0.;           ///< base refill under the relief, heights and segmentation again
  double total() const { return smooth_normals + reconstruct_base + compute_heights + segment + refine; }
};

/// \ingroup PkgReliefRef
/// Result of `extract_relief()`. Per-vertex vectors follow the order of `vertices(tmesh)`
/// (for `CGAL::Surface_mesh`, the vertex index).
template <typename TriangleMesh, typename Point = typename GetGeomTraits<TriangleMesh>::type::Point_3>
struct Extraction_result : Segmentation_result
{
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;

  /// The vertices, in the order of the vectors below.
  std::vector<vertex_descriptor> vertices;
  /// Base surface position of every vertex (the base has the connectivity of the input).
  std::vector<Point> base_points;
  /// Signed height of every vertex over the base, in the input's unit.
  std::vector<double> heights;
  /// `true` for relief vertices.
  std::vector<bool> is_relief;
  /// Rounds of base refill that were run.
  int refinement_rounds = 0;
  /// Time of each stage.
  Extraction_times times;
};

/// \ingroup PkgReliefRef
/// @brief separates a relief from its background: base surface, heights and labels in one call.
///
/// Runs `smooth_normals()`, `reconstruct_base_surface()`, `compute_relief_heights()` and
/// `segment_relief()` (Chen et al. 2011, Section 3), then refines: the base under the
/// detected relief, grown by `region_dilation_rings`, is replaced by `fill_base_surface()`
/// of the background around it, heights and labels are recomputed, and the region grows
/// where its rim still stands above the background's spread, until it stops changing.
/// This makes the base follow the background instead of the smoothed relief, which the
/// paper's chain alone cannot guarantee (see the user manual).
///
/// @tparam TriangleMesh a model of `FaceListGraph`, with triangle faces
/// @param tmesh the input mesh; it is not modified
/// @param np optional named parameters: all those of the stages, and
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{refinement_iterations}
///     \cgalParamDescription{the largest number of refill rounds; 0 gives the paper's method alone}
///     \cgalParamType{int}
///     \cgalParamDefault{12}
///   \cgalParamNEnd
///   \cgalParamNBegin{region_dilation_rings}
///     \cgalParamDescription{rings added around the relief before the base is refilled, to cover its foot}
///     \cgalParamType{int}
///     \cgalParamDefault{2}
///   \cgalParamNEnd
///   \cgalParamNBegin{base_point_map, height_map, is_relief_map}
///     \cgalParamDescription{optional vertex property maps that also receive the results}
///   \cgalParamNEnd
///   \cgalParamNBegin{progress_callback}
///     \cgalParamDescription{called with the name of each stage as it starts}
///     \cgalParamType{`std::function<void(const std::string&)>`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// @return the result; `success == false` with a reason when a stage could not run
///         (no boundary or reliable normal to anchor the base, a singular system, bad geometry)
template <typename TriangleMesh, typename NamedParameters = CGAL::parameters::Default_named_parameters>
Extraction_result<TriangleMesh> extract_relief(const TriangleMesh& tmesh,
                                               const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using CGAL::parameters::is_default_parameter;
  using Result = Extraction_result<TriangleMesh>;
  using Point = typename GetGeomTraits<TriangleMesh>::type::Point_3;

  Result result;
  internal::Mesh_context<TriangleMesh> ctx(tmesh, internal::vertex_point_map(tmesh, np));
  if(!ctx.ok())
  {
    result.success = false;
    result.message = ctx.error;
    return result;
  }
  internal::Extraction_options opt;
  opt.smoothing_scale = choose_parameter(get_parameter(np, internal_np::smoothing_scale), 0.);
  opt.reliable_normal_cosine = choose_parameter(get_parameter(np, internal_np::reliable_normal_cosine), 0.99);
  opt.reliable_erosion_rings = choose_parameter(get_parameter(np, internal_np::reliable_erosion_rings), 2);
  opt.region_dilation_rings = choose_parameter(get_parameter(np, internal_np::region_dilation_rings), 2);
  opt.refinement_iterations = choose_parameter(get_parameter(np, internal_np::refinement_iterations), 12);
  opt.orientation = internal::orientation_parameter(np);
  opt.height_threshold = internal::threshold_parameter(np);
  const internal::Progress progress =
    choose_parameter(get_parameter(np, internal_np::progress_callback), internal::Progress());

  auto solver = internal::get_solver(np);
  const internal::Extraction_output out = internal::extract_core(ctx.arrays, opt, solver, progress);
  result.times.smooth_normals = out.times.smooth_normals;
  result.times.reconstruct_base = out.times.reconstruct_base;
  result.times.compute_heights = out.times.compute_heights;
  result.times.segment = out.times.segment;
  result.times.refine = out.times.refine;
  if(!out.status.success)
  {
    result.success = false;
    result.message = out.status.reason;
    return result;
  }
  internal::fill_segmentation_result(out.segmentation, result);
  result.refinement_rounds = out.refinement_rounds;
  result.vertices = ctx.number.descriptors();
  result.heights = out.heights;
  result.is_relief.assign(out.segmentation.relief.begin(), out.segmentation.relief.end());
  result.base_points.reserve(out.base.size());
  for(const internal::Vec3& p : out.base)
    result.base_points.emplace_back(p.x(), p.y(), p.z());

  if constexpr(!is_default_parameter<NamedParameters, internal_np::base_point_map_t>::value)
    internal::write_map(ctx.number, get_parameter(np, internal_np::base_point_map), result.base_points,
                        [](const Point& p) { return p; });
  if constexpr(!is_default_parameter<NamedParameters, internal_np::height_map_t>::value)
    internal::write_map(ctx.number, get_parameter(np, internal_np::height_map), result.heights,
                        [](double x) { return x; });
  if constexpr(!is_default_parameter<NamedParameters, internal_np::is_relief_map_t>::value)
    internal::write_map(ctx.number, get_parameter(np, internal_np::is_relief_map), out.segmentation.relief,
                        [](char c) { return c != 0; });
  return result;
}

} // namespace Relief
} // namespace CGAL

#endif // CGAL_RELIEF_EXTRACT_RELIEF_H
