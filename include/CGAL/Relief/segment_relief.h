// Copyright (c) 2026 CGAL Relief contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_RELIEF_SEGMENT_RELIEF_H
#define CGAL_RELIEF_SEGMENT_RELIEF_H

#include <CGAL/Relief/Stage_result.h>
#include <CGAL/Relief/internal/extraction_core.h>
#include <CGAL/Relief/internal/graph_glue.h>

#include <cmath>
#include <limits>

namespace CGAL {
namespace Relief {

/// \ingroup PkgReliefRef
/// Which side of the base the relief lies on, relative to the face orientation.
enum class Relief_orientation
{
  automatic = 0, ///< decided from the heights (the side carrying more height mass)
  raised = 1,    ///< relief on the side the face normals point to
  lowered = -1   ///< engraved: relief on the other side
};

/// \ingroup PkgReliefRef
/// The two-component Gaussian mixture fitted to the heights, measured along the
/// relief's direction (so the relief component has the larger mean).
struct Height_mixture
{
  double background_weight = 1., background_mean = 0., background_sigma = 0.;
  double relief_weight = 0., relief_mean = 0., relief_sigma = 0.;
};

/// \ingroup PkgReliefRef
/// Result of `segment_relief()`.
struct Segmentation_result : Stage_result
{
  /// Signed height separating relief from background: a vertex is relief when
  /// its height is above it (raised) or below it (lowered). Infinite when no relief was found.
  double threshold = 0.;
  /// `raised` or `lowered`, never `automatic`.
  Relief_orientation orientation = Relief_orientation::raised;
  /// `true` when the threshold came from the `height_threshold` parameter.
  bool threshold_from_user = false;
  /// The mixture the threshold was taken from.
  Height_mixture mixture;
  /// Number of vertices labelled relief.
  std::size_t number_of_relief_vertices = 0;
};

namespace internal {

inline Height_mixture to_height_mixture(const Mixture_fit& f)
{
  Height_mixture m;
  m.background_weight = f.weight[0];
  m.background_mean = f.mean[0];
  m.background_sigma = f.sigma[0];
  m.relief_weight = f.weight[1];
  m.relief_mean = f.mean[1];
  m.relief_sigma = f.sigma[1];
  return m;
}

inline void fill_segmentation_result(const Segmentation_output& s, Segmentation_result& r)
{
  r.threshold = s.threshold;
  r.orientation = s.orientation < 0 ? Relief_orientation::lowered : Relief_orientation::raised;
  r.threshold_from_user = s.user_threshold;
  r.mixture = to_height_mixture(s.mixture);
  r.number_of_relief_vertices = s.number_of_relief;
  if(s.number_of_relief == 0)
    r.message = "no relief found";
}

template <typename NamedParameters>
int orientation_parameter(const NamedParameters& np)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  return int(choose_parameter(get_parameter(np, Relief::internal_np::relief_orientation), Relief_orientation::automatic));
}

template <typename NamedParameters>
double threshold_parameter(const NamedParameters& np)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  return double(choose_parameter(get_parameter(np, Relief::internal_np::height_threshold),
                                 std::numeric_limits<double>::quiet_NaN()));
}

} // namespace internal

/// \ingroup PkgReliefRef
/// @brief labels relief and background vertices by thresholding their heights
/// (Chen et al. 2011, Section 3.3).
///
/// A two-component Gaussian mixture is fitted to the heights (oriented along
/// the relief) by expectation-maximisation; the threshold is where the two
/// weighted densities cross between their means. Both deviations are kept
/// above 1/1000 of the height range, so that an exactly flat background still
/// gives a threshold. Background holes inside a relief stay background.
///
/// @tparam TriangleMesh a model of `FaceListGraph`
/// @tparam HeightMap a model of `ReadablePropertyMap`, vertex descriptors to a floating-point type
/// @tparam IsReliefMap a model of `WritablePropertyMap`, vertex descriptors to `bool`
///
/// @param tmesh the mesh
/// @param heights signed heights, e.g. from `compute_relief_heights()`
/// @param is_relief receives `true` for relief vertices
/// @param np optional named parameters among:
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{height_threshold}
///     \cgalParamDescription{overrides the mixture: a vertex is relief when its height along the relief's direction exceeds this value}
///     \cgalParamType{double, positive, in the input's unit}
///     \cgalParamDefault{the intersection of the mixture}
///   \cgalParamNEnd
///   \cgalParamNBegin{relief_orientation}
///     \cgalParamType{`CGAL::Relief::Relief_orientation`}
///     \cgalParamDefault{`Relief_orientation::automatic`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// @return the threshold, the orientation, the fitted mixture and the number of relief vertices;
///         a non-finite height makes it fail
template <typename TriangleMesh, typename HeightMap, typename IsReliefMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
Segmentation_result segment_relief(const TriangleMesh& tmesh, HeightMap heights, IsReliefMap is_relief,
                                   const NamedParameters& np = CGAL::parameters::default_values())
{
  Segmentation_result result;
  internal::Vertex_numbering<TriangleMesh> number(tmesh);
  std::vector<double> h(number.size());
  std::vector<char> active(number.size(), 1);
  for(std::size_t i = 0; i < number.size(); ++i)
  {
    h[i] = CGAL::to_double(get(heights, number[i]));
    if(!std::isfinite(h[i]))
    {
      result.success = false;
      result.message = "the height of vertex " + std::to_string(i) + " is not finite";
      return result;
    }
    if(halfedge(number[i], tmesh) == boost::graph_traits<TriangleMesh>::null_halfedge())
      active[i] = 0;
  }
  const internal::Segmentation_output s =
    internal::segment_core(h, active, internal::orientation_parameter(np), internal::threshold_parameter(np));
  internal::fill_segmentation_result(s, result);
  internal::write_map(number, is_relief, s.relief, [](char c) { return c != 0; });
  return result;
}

} // namespace Relief
} // namespace CGAL

#endif // CGAL_RELIEF_SEGMENT_RELIEF_H
