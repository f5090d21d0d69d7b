// Copyright (c) 2026 CGAL Relief contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_RELIEF_COMPUTE_RELIEF_HEIGHTS_H
#define CGAL_RELIEF_COMPUTE_RELIEF_HEIGHTS_H

#include <CGAL/Relief/Stage_result.h>
#include <CGAL/Relief/internal/extraction_core.h>
#include <CGAL/Relief/internal/graph_glue.h>

namespace CGAL {
namespace Relief {

/// \ingroup PkgReliefRef
/// @brief computes the signed height of every vertex over the base surface
/// (Chen et al. 2011, Section 3.3).
///
/// The height is the distance from the vertex to the closest point of the base
/// surface (the triangles of `tmesh` at the base positions, searched with an
/// `AABB_tree`), positive on the side the base normal points to. The base normal
/// is interpolated from the area-weighted vertex normals of the base, so the sign
/// follows the orientation of the faces of `tmesh`.
///
/// @tparam TriangleMesh a model of `FaceListGraph`, with triangle faces
/// @tparam BasePointMap a model of `ReadablePropertyMap`, vertex descriptors to `Point_3`
/// @tparam HeightMap a model of `WritablePropertyMap`, vertex descriptors to a floating-point type
///
/// @param tmesh the input mesh
/// @param base_points the base surface, e.g. from `reconstruct_base_surface()`
/// @param heights receives the signed heights, in the unit of the input
/// @param np optional named parameters among:
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDefault{`get_const_property_map(CGAL::vertex_point, tmesh)`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// @return success, or the reason of failure (a coordinate that is not finite, a face that is not a triangle)
template <typename TriangleMesh, typename BasePointMap, typename HeightMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
Stage_result compute_relief_heights(const TriangleMesh& tmesh, BasePointMap base_points, HeightMap heights,
                                    const NamedParameters& np = CGAL::parameters::default_values())
{
  using FT = typename boost::property_traits<HeightMap>::value_type;
  internal::Mesh_context<TriangleMesh> ctx(tmesh, internal::vertex_point_map(tmesh, np));
  if(!ctx.ok())
    return Stage_result{false, ctx.error};
  const std::size_t n = ctx.number.size();
  std::vector<internal::Vec3> base(n);
  for(std::size_t i = 0; i < n; ++i)
  {
    const auto& p = get(base_points, ctx.number[i]);
    base[i] = internal::to_vec3(p);
    if(!base[i].allFinite())
      return Stage_result{false, "the base position of vertex " + std::to_string(i) + " is not finite"};
    base[i] -= ctx.origin;
  }
  const std::vector<double> h = internal::heights_core(ctx.arrays, base);
  internal::write_map(ctx.number, heights, h, [](double x) { return FT(x); });
  return Stage_result{};
}

} // namespace Relief
} // namespace CGAL

#endif // CGAL_RELIEF_COMPUTE_RELIEF_HEIGHTS_H
