// Copyright (c) 2026 CGAL Relief contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_RELIEF_FILL_BASE_SURFACE_H
#define CGAL_RELIEF_FILL_BASE_SURFACE_H

#include <CGAL/Relief/Stage_result.h>
#include <CGAL/Relief/internal/extraction_core.h>
#include <CGAL/Relief/internal/graph_glue.h>

namespace CGAL {
namespace Relief {

/// \ingroup PkgReliefRef
/// @brief replaces the base surface inside a region by the smoothest surface
/// that continues the base around it.
///
/// The normals inside `region` are filled by a bi-Laplacian system (C1, like
/// `CGAL::Polygon_mesh_processing::fair()` with continuity 1, but on the
/// normals, which are nearly linear on spheres and cylinders where positions
/// are not), every edge is projected onto the tangent plane of the filled
/// normals, and the projected edges are integrated by a Poisson system pinned
/// outside the region. A second fill then takes out of every edge the offset
/// that its heights over the first fill add to it, and fills the normals again
/// with the cotangent bi-Laplacian of the footprint's triangles, exact on
/// linear functions whatever the sampling (see the user manual). Once the
/// relief is known this restores the base under it: within 0.35% of the relief
/// height under the reliefs of the irregularly sampled unit sphere of the
/// tests. Border vertices never move. Every position is read from
/// `base_points`: outside `region` it is the base, inside it (the relief,
/// typically) its edges are the ones projected and integrated.
///
/// @tparam TriangleMesh a model of `FaceListGraph`, with triangle faces
/// @tparam RegionMap a model of `ReadablePropertyMap`, vertex descriptors to `bool`
/// @tparam BasePointMap a model of `ReadWritePropertyMap`, vertex descriptors to `Point_3`
///
/// @param tmesh the mesh whose connectivity the base surface shares
/// @param region `true` for the vertices whose base position is recomputed
/// @param base_points the positions: read everywhere, written inside `region`
/// @param np optional named parameters among:
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{sparse_linear_solver}
///     \cgalParamDefault{CHOLMOD (`Eigen::CholmodDecomposition`) when `CGAL_RELIEF_USE_CHOLMOD` is defined (the CMake target defines it when CHOLMOD is found), else `CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<...>>`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// @return success, or the reason of failure (a region covering a whole
///         connected component, so nothing anchors the fill)
/// @see `reconstruct_base_surface()`, `extract_relief()`
template <typename TriangleMesh, typename RegionMap, typename BasePointMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
Stage_result fill_base_surface(const TriangleMesh& tmesh, RegionMap region, BasePointMap base_points,
                               const NamedParameters& np = CGAL::parameters::default_values())
{
  using Point = typename boost::property_traits<BasePointMap>::value_type;
  internal::Mesh_context<TriangleMesh> ctx(tmesh, base_points);
  if(!ctx.ok())
    return Stage_result{false, ctx.error};
  const std::size_t n = ctx.number.size();
  std::vector<char> inside(n);
  for(std::size_t i = 0; i < n; ++i)
    inside[i] = get(region, ctx.number[i]) ? 1 : 0;
  auto solver = internal::get_solver(np);
  std::vector<internal::Vec3> base = ctx.arrays.points;
  internal::Solve_status s = internal::fill_base_core(ctx.arrays, inside, base, solver);
  if(!s.success)
    return Stage_result{false, s.reason};
  for(std::size_t i = 0; i < n; ++i)
    if(inside[i])
      put(base_points, ctx.number[i], ctx.template in_mesh_frame<Point>(base[i]));
  return Stage_result{};
}

} // namespace Relief
} // namespace CGAL

#endif // CGAL_RELIEF_FILL_BASE_SURFACE_H
