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

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace CGAL {
namespace Relief {

/// \ingroup PkgReliefRef
/// Seconds spent in each stage of `extract_relief()`.
struct Extraction_times
{
  double remove_detail = 0.;    ///< choice of the detail scale and low-pass of the positions
  double smooth_normals = 0.;   ///< Section 3.1
  double reconstruct_base = 0.; ///< Section 3.2
  double compute_heights = 0.;  ///< Section 3.3, first heights
  double segment = 0.;          ///< Section 3.3, first segmentation
  double refine = 0.;           ///< base refill under the relief, heights and segmentation again
  double total() const { return remove_detail + smooth_normals + reconstruct_base + compute_heights + segment + refine; }
};

/// \ingroup PkgReliefRef
/// One connected relief region of `extract_relief()`.
template <typename Point>
struct Relief_component
{
  int id = 0;                        ///< 1, 2, ... by decreasing vertex count
  std::size_t number_of_vertices = 0;
  double area = 0.;                  ///< a third of the area of the faces around each of its vertices
  double max_height = 0.;            ///< largest |height| over the base
  Point bbox_min, bbox_max;          ///< axis-aligned bounding box of its input vertices
  bool touches_boundary = false;     ///< it reaches the mesh (or region of interest) boundary
};

/// \ingroup PkgReliefRef
/// How much the extraction can be trusted.
enum class Extraction_confidence
{
  high, ///< a background surrounds the relief and stands clearly apart from it
  low   ///< see `Extraction_result::warnings`: the base is partly guessed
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
  /// Id of the relief component of every vertex (see `components`), 0 for the background.
  std::vector<int> component_ids;
  /// The connected relief regions, largest first.
  std::vector<Relief_component<Point> > components;
  /// Wavelength of the fine detail (texture, noise) removed before the base was
  /// sought, in input units; 0 when none was.
  double detail_scale = 0.;
  /// Cut-off wavelength of the normal smoothing (eq. (1)) that gave this result, in input
  /// units: `smoothing_scale` when given; otherwise half the bounding box's diagonal, or
  /// lower on a surface without boundary where no relief stood out at that scale (see the user manual).
  double smoothing_scale = 0.;
  /// `true` when a closed part was anchored on its largest patch of reliable normals.
  bool anchored_on_background_patch = false;
  /// `low` when some warning below says the base is partly guessed.
  Extraction_confidence confidence = Extraction_confidence::high;
  /// One line per thing the user should know: a relief reaching the boundary, a relief
  /// covering most of the surface, a relief barely above the background, no relief
  /// found on a surface that has almost no background to compare with.
  std::vector<std::string> warnings;
  /// Rounds of base refill that were run, the refills that follow a relief's
  /// hidden foot over a textured or noisy background included.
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
/// paper's chain alone cannot guarantee (see the user manual). Once fine detail was
/// removed (`detail_scale`), the refill smooths the background instead of pinning it, and
/// fills the offset from a sphere or quadratic height function fitted to the background
/// around each part of the region (cubic in the last round only: while the region grows,
/// the band may still hold the relief's foot), so that a curved base does not sink under it.
/// On a mesh finer than 300 mean edge lengths along its bounding-box diagonal, the
/// first base, which only has to set the relief apart, is reconstructed on the coarse
/// sampling that `smooth_normals()` uses there (0.27 s instead of 11.6 s at a million
/// vertices), and its heights are read from its tangent planes instead of searched
/// (0.035 s instead of 1.7 s); the refill works on the mesh itself and searches the
/// heights it returns.
///
/// On a surface without boundary anchored on its background patch, where no relief stands out at the
/// default `smoothing_scale`, the extraction is run again at lower scales (half an octave
/// each) until one does; `Extraction_result::smoothing_scale` says which scale was used.
///
/// @tparam TriangleMesh a model of `FaceListGraph`, with triangle faces
/// @param tmesh the input mesh; it is not modified
/// @param np optional named parameters: all those of the stages, and
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{refinement_iterations}
///     \cgalParamDescription{the largest number of refill rounds while the region grows, and of the refills
///       that follow a relief's foot hidden by texture or noise; 0 gives the paper's method alone}
///     \cgalParamType{int}
///     \cgalParamDefault{12}
///   \cgalParamNEnd
///   \cgalParamNBegin{region_dilation_rings}
///     \cgalParamDescription{rings added around the relief before the base is refilled, to cover its foot;
///       also the rings the region grows by in a round}
///     \cgalParamType{int}
///     \cgalParamDefault{2 rings, or on a mesh finer than 200 mean edge lengths along the bounding-box
///       diagonal the rings that span 1% of it, so that a finer mesh of the same surface covers the same foot}
///   \cgalParamNEnd
///   \cgalParamNBegin{detail_scale}
///     \cgalParamDescription{wavelength, in input units, below which shapes are texture or noise:
///       removed before the base is sought (the heights are still measured on the input);
///       0 removes nothing; otherwise it must be at least two mean edge lengths (a finer low-pass removes
///       nothing) and smaller than the smoothing scale (the extraction fails otherwise,
///       since the low-pass would remove the relief with the detail)}
///     \cgalParamType{double}
///     \cgalParamDefault{automatic: the smallest of 0, 2, 4, 6, 8, 12 and 16 mean edge lengths (on a mesh
///       finer than 200 mean edge lengths along the bounding-box diagonal, 1/200 of the diagonal stands for
///       the edge length; at most a quarter of the smoothing scale) that keeps 90% of the largest eroded set of reliable normals;
///       0 when that set is below a tenth of the surface and below ten times the set of the surface as it is;
///       when a relief is found there, the next finer candidate is tried too and the run whose relief stands
///       out more clearly from the background is kept}
///   \cgalParamNEnd
///   \cgalParamNBegin{region_of_interest_map}
///     \cgalParamDescription{a vertex property map to `bool`: only the faces whose three vertices are
///       `true` are processed, and the region's boundary anchors the base. Outside it, the base is the
///       input, heights are 0 and nothing is relief. Needed on a closed mesh when the automatic
///       anchoring (the largest patch of reliable normals) is not the background.}
///     \cgalParamDefault{the whole mesh}
///   \cgalParamNEnd
///   \cgalParamNBegin{base_point_map, height_map, is_relief_map, component_map}
///     \cgalParamDescription{optional vertex property maps that also receive the results
///       (`component_map` gets the `int` component id, 0 for background)}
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
  opt.detail_scale = choose_parameter(get_parameter(np, internal_np::detail_scale), -1.);
  opt.smoothing_scale = choose_parameter(get_parameter(np, internal_np::smoothing_scale), 0.);
  opt.reliable_normal_cosine = choose_parameter(get_parameter(np, internal_np::reliable_normal_cosine), 0.99);
  opt.reliable_erosion_rings = choose_parameter(get_parameter(np, internal_np::reliable_erosion_rings), -1);
  opt.region_dilation_rings = choose_parameter(get_parameter(np, internal_np::region_dilation_rings), -1);
  opt.refinement_iterations = choose_parameter(get_parameter(np, internal_np::refinement_iterations), 12);
  opt.orientation = internal::orientation_parameter(np);
  opt.height_threshold = internal::threshold_parameter(np);
  const internal::Progress progress =
    choose_parameter(get_parameter(np, internal_np::progress_callback), internal::Progress());

  const internal::Mesh_arrays* arrays = &ctx.arrays;
  internal::Mesh_arrays region_arrays;
  if constexpr(!is_default_parameter<NamedParameters, internal_np::region_of_interest_map_t>::value)
  {
    const auto roi_map = get_parameter(np, internal_np::region_of_interest_map);
    std::vector<char> roi(ctx.number.size(), 0);
    for(std::size_t i = 0; i < roi.size(); ++i)
      roi[i] = get(roi_map, ctx.number[i]) ? 1 : 0;
    region_arrays = internal::restrict_to_region(ctx.arrays, roi);
    if(region_arrays.faces.empty())
    {
      result.success = false;
      result.message = "the region of interest contains no face (a face needs its three vertices in the region)";
      return result;
    }
    arrays = &region_arrays;
  }

  auto solver = internal::get_solver(np);
  const internal::Extraction_output out = internal::extract_core(*arrays, opt, solver, progress);
  result.times.remove_detail = out.times.remove_detail;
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
  const auto finite = [](const internal::Vec3& p) { return p.allFinite(); };
  if(!std::all_of(out.heights.begin(), out.heights.end(), [](double h) { return std::isfinite(h); }) ||
     !std::all_of(out.base.begin(), out.base.end(), finite))
  {
    result.success = false;
    result.message = "numerical trouble: some heights or base points are not finite (the mesh's extent and "
                     "edge lengths are too far apart for double precision?)";
    return result;
  }
  internal::fill_segmentation_result(out.segmentation, result);
  result.refinement_rounds = out.refinement_rounds;
  result.vertices = ctx.number.descriptors();
  result.heights = out.heights;
  result.is_relief.assign(out.segmentation.relief.begin(), out.segmentation.relief.end());
  result.base_points.reserve(out.base.size());
  for(const internal::Vec3& p : out.base)
    result.base_points.push_back(ctx.template in_mesh_frame<Point>(p));
  result.detail_scale = out.detail_scale;
  result.smoothing_scale = out.smoothing_scale;
  result.anchored_on_background_patch = out.anchored_on_reliable;
  result.component_ids = out.components;
  for(const internal::Component_summary& c : out.component_summaries)
  {
    Relief_component<Point> rc;
    rc.id = c.id;
    rc.number_of_vertices = c.vertices;
    rc.area = c.area;
    rc.max_height = c.max_height;
    rc.bbox_min = ctx.template in_mesh_frame<Point>(c.lo);
    rc.bbox_max = ctx.template in_mesh_frame<Point>(c.hi);
    rc.touches_boundary = c.touches_boundary;
    result.components.push_back(rc);
  }
  result.warnings = out.warnings;
  result.confidence = out.warnings.empty() ? Extraction_confidence::high : Extraction_confidence::low;

  if constexpr(!is_default_parameter<NamedParameters, internal_np::base_point_map_t>::value)
    internal::write_map(ctx.number, get_parameter(np, internal_np::base_point_map), result.base_points,
                        [](const Point& p) { return p; });
  if constexpr(!is_default_parameter<NamedParameters, internal_np::height_map_t>::value)
    internal::write_map(ctx.number, get_parameter(np, internal_np::height_map), result.heights,
                        [](double x) { return x; });
  if constexpr(!is_default_parameter<NamedParameters, internal_np::component_map_t>::value)
    internal::write_map(ctx.number, get_parameter(np, internal_np::component_map), result.component_ids,
                        [](int c) { return c; });
  if constexpr(!is_default_parameter<NamedParameters, internal_np::is_relief_map_t>::value)
    internal::write_map(ctx.number, get_parameter(np, internal_np::is_relief_map), out.segmentation.relief,
                        [](char c) { return c != 0; });
  return result;
}

} // namespace Relief
} // namespace CGAL

#endif // CGAL_RELIEF_EXTRACT_RELIEF_H
