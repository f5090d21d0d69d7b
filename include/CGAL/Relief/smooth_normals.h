// Copyright (c) 2026 CGAL Relief contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_RELIEF_SMOOTH_NORMALS_H
#define CGAL_RELIEF_SMOOTH_NORMALS_H

#include <CGAL/Relief/Stage_result.h>
#include <CGAL/Relief/internal/extraction_core.h>
#include <CGAL/Relief/internal/graph_glue.h>

#include <cmath>

namespace CGAL {
namespace Relief {

/// \ingroup PkgReliefRef
/// Result of `smooth_normals()`.
struct Normal_smoothing_result : Stage_result
{
  /// Number of vertices whose normal constrained the smoothing.
  std::size_t number_of_reliable_vertices = 0;
  /// The smoothing scale used, in the mesh's length unit.
  double smoothing_scale = 0.;
};

/// \ingroup PkgReliefRef
/// @brief estimates the normal field of the smooth base surface under a relief
/// (Chen et al. 2011, Section 3.1).
///
/// The positions are smoothed with the outer boundary kept (eq. (1)); vertices
/// whose normal the smoothing leaves unchanged (eq. (2) weights) are reliable;
/// the other normals are the smoothest field that agrees with the reliable ones
/// (eq. (3)). The weights are derived from the mesh resolution so that the
/// result does not depend on the number of vertices or on the length unit:
/// shapes narrower than `smoothing_scale` count as relief. On a mesh finer than
/// 300 mean edge lengths along the bounding-box diagonal (one and a half edge
/// lengths per two hundredth of the diagonal, or per hundredth of
/// `smoothing_scale` if that is smaller), eq. (1) is solved on a coarser
/// sampling of the mesh whose seeds stay within two such spacings, as the
/// vertices of the meshes the defaults were set on do, and the smoothed normals
/// are interpolated back: its factor of a million vertices took 1.6 GB. Eq. (3)
/// is then solved on the same sampling, the unreliable vertices taking the
/// normals fitted to their seeds' (the reliable ones keep theirs).
///
/// @tparam TriangleMesh a model of `FaceListGraph`, with triangle faces
/// @tparam VertexNormalMap a model of `WritablePropertyMap` with vertex descriptors as keys and `Vector_3` as values
/// @tparam NamedParameters a sequence of named parameters
///
/// @param tmesh the input mesh
/// @param normals receives the smoothed unit normal of every vertex
/// @param np optional named parameters among:
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the positions of the vertices}
///     \cgalParamDefault{`get_const_property_map(CGAL::vertex_point, tmesh)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{smoothing_scale}
///     \cgalParamDescription{lateral size below which a shape is detail to smooth away (eq. (1) cut-off wavelength)}
///     \cgalParamType{double}
///     \cgalParamDefault{half the bounding-box diagonal, since the relief does not reach the boundary;
///       a given scale must lie between two mean edge lengths and pi 8192 of them (what the mesh and
///       double precision can filter), else the call fails with a message}
///   \cgalParamNEnd
///   \cgalParamNBegin{reliable_normal_cosine}
///     \cgalParamDescription{a vertex is reliable when the cosine between its normal before and after smoothing is at least this}
///     \cgalParamType{double}
///     \cgalParamDefault{0.99, the paper's value}
///   \cgalParamNEnd
///   \cgalParamNBegin{reliable_erosion_rings}
///     \cgalParamDescription{rings removed from the reliable set, so that the slopes of a relief, where the smoothed and original normals can coincide by chance, do not pin tilted normals}
///     \cgalParamType{int}
///     \cgalParamDefault{2 rings, or on a mesh finer than 200 mean edge lengths along the bounding-box
///       diagonal the rings that span 1% of it: the bands of chance agreement have a width on the surface,
///       not a number of rings}
///   \cgalParamNEnd
///   \cgalParamNBegin{reliable_vertex_map}
///     \cgalParamDescription{receives `true` for the reliable vertices}
///     \cgalParamType{a writable vertex property map with `bool` values}
///   \cgalParamNEnd
///   \cgalParamNBegin{sparse_linear_solver}
///     \cgalParamDescription{solver for the symmetric positive definite systems}
///     \cgalParamDefault{CHOLMOD (`Eigen::CholmodDecomposition`) when `CGAL_RELIEF_USE_CHOLMOD` is defined (the CMake target defines it when CHOLMOD is found), else `CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<...>>`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// @return success, or the reason of failure (a smoothing scale out of range, no reliable normal anchors part of the mesh, a failed factorization)
/// @see `reconstruct_base_surface()`
template <typename TriangleMesh, typename VertexNormalMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
Normal_smoothing_result smooth_normals(const TriangleMesh& tmesh, VertexNormalMap normals,
                                       const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using CGAL::parameters::is_default_parameter;
  using Vector = typename boost::property_traits<VertexNormalMap>::value_type;

  Normal_smoothing_result result;
  internal::Mesh_context<TriangleMesh> ctx(tmesh, internal::vertex_point_map(tmesh, np));
  if(!ctx.ok())
  {
    result.success = false;
    result.message = ctx.error;
    return result;
  }
  auto solver = internal::get_solver(np);
  const double given_scale = choose_parameter(get_parameter(np, internal_np::smoothing_scale), 0.);
  if(given_scale > 0.)
    result.message = internal::scale_out_of_range(ctx.arrays, given_scale, "smoothing scale");
  if(!result.message.empty())
  {
    result.success = false;
    return result;
  }
  result.smoothing_scale = internal::effective_smoothing_scale(ctx.arrays, given_scale);
  internal::Normal_smoothing_output out = internal::smooth_normals_core(
    ctx.arrays, result.smoothing_scale, choose_parameter(get_parameter(np, internal_np::reliable_normal_cosine), 0.99),
    internal::rings_spanning_width(ctx.arrays, choose_parameter(get_parameter(np, internal_np::reliable_erosion_rings), -1)),
    nullptr, solver);
  result.success = out.status.success;
  result.message = out.status.reason;
  result.number_of_reliable_vertices = out.number_of_reliable;
  if(!result.success)
    return result;
  internal::write_map(ctx.number, normals, out.normals,
                      [](const internal::Vec3& v) { return Vector(v.x(), v.y(), v.z()); });
  if constexpr(!is_default_parameter<NamedParameters, internal_np::reliable_vertex_map_t>::value)
    internal::write_map(ctx.number, get_parameter(np, internal_np::reliable_vertex_map), out.reliable,
                        [](char c) { return c != 0; });
  return result;
}

} // namespace Relief
} // namespace CGAL

#endif // CGAL_RELIEF_SMOOTH_NORMALS_H
