// Copyright (c) 2026 CGAL Relief contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_RELIEF_RECONSTRUCT_BASE_SURFACE_H
#define CGAL_RELIEF_RECONSTRUCT_BASE_SURFACE_H

#include <CGAL/Relief/Stage_result.h>
#include <CGAL/Relief/internal/extraction_core.h>
#include <CGAL/Relief/internal/graph_glue.h>

namespace CGAL {
namespace Relief {

/// \ingroup PkgReliefRef
/// @brief reconstructs the base surface from a smoothed normal field by
/// gradient-domain (Poisson) integration (Chen et al. 2011, Section 3.2).
///
/// Every triangle is rotated so that its normal matches the mean smoothed normal
/// of its corners; the rotated edge vectors are the guidance field of a Poisson
/// system whose fixed vertices keep their input positions.
///
/// @tparam TriangleMesh a model of `FaceListGraph`, with triangle faces
/// @tparam VertexNormalMap a model of `ReadablePropertyMap`, vertex descriptors to `Vector_3`
/// @tparam BasePointMap a model of `WritablePropertyMap`, vertex descriptors to `Point_3`
///
/// @param tmesh the input mesh
/// @param normals the smoothed normals, e.g. from `smooth_normals()`
/// @param base_points receives the base surface position of every vertex (the
///        base surface has the connectivity of `tmesh`)
/// @param np optional named parameters among:
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDefault{`get_const_property_map(CGAL::vertex_point, tmesh)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{fixed_vertex_map}
///     \cgalParamDescription{`true` for the vertices that keep their position (the boundary conditions)}
///     \cgalParamType{a readable vertex property map with `bool` values}
///     \cgalParamDefault{the border vertices: the relief is assumed not to reach the boundary}
///   \cgalParamNEnd
///   \cgalParamNBegin{sparse_linear_solver}
///     \cgalParamDefault{CHOLMOD (`Eigen::CholmodDecomposition`) when `CGAL_RELIEF_USE_CHOLMOD` is defined (the CMake target defines it when CHOLMOD is found), else `CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<...>>`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// @return success, or the reason of failure, e.g. a connected component with
///         no fixed vertex (a closed mesh without a region of interest)
/// @see `smooth_normals()`, `fill_base_surface()`
template <typename TriangleMesh, typename VertexNormalMap, typename BasePointMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
Stage_result reconstruct_base_surface(const TriangleMesh& tmesh, VertexNormalMap normals, BasePointMap base_points,
                                      const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::get_parameter;
  using CGAL::parameters::is_default_parameter;
  using Point = typename boost::property_traits<BasePointMap>::value_type;

  Stage_result result;
  internal::Mesh_context<TriangleMesh> ctx(tmesh, internal::vertex_point_map(tmesh, np));
  if(!ctx.ok())
    return Stage_result{false, ctx.error};
  const std::size_t n = ctx.number.size();
  std::vector<internal::Vec3> smoothed(n);
  for(std::size_t i = 0; i < n; ++i)
  {
    const auto& v = get(normals, ctx.number[i]);
    smoothed[i] = internal::to_vec3(v);
  }
  std::vector<char> fixed = ctx.arrays.on_border;
  if constexpr(!is_default_parameter<NamedParameters, internal_np::fixed_vertex_map_t>::value)
  {
    auto fixed_map = get_parameter(np, internal_np::fixed_vertex_map);
    for(std::size_t i = 0; i < n; ++i)
      fixed[i] = get(fixed_map, ctx.number[i]) ? 1 : 0;
  }
  auto solver = internal::get_solver(np);
  std::vector<internal::Vec3> base;
  internal::Solve_status s = internal::reconstruct_base_core(ctx.arrays, smoothed, fixed, base, solver);
  if(!s.success)
    return Stage_result{false, s.reason};
  internal::write_map(ctx.number, base_points, base,
                      [&ctx](const internal::Vec3& p) { return ctx.template in_mesh_frame<Point>(p); });
  return result;
}

} // namespace Relief
} // namespace CGAL

#endif // CGAL_RELIEF_RECONSTRUCT_BASE_SURFACE_H
