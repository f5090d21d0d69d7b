// Copyright (c) 2026 CGAL Relief contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_RELIEF_EDIT_RELIEF_H
#define CGAL_RELIEF_EDIT_RELIEF_H

#include <CGAL/Relief/Relief_editor.h>

namespace CGAL {
namespace Relief {

namespace internal {

template <typename TriangleMesh, typename IsReliefMap, typename NamedParameters, typename Edit>
Edit_result edit_in_place(TriangleMesh& tmesh, IsReliefMap is_relief, const NamedParameters& np, Edit edit)
{
  Relief_editor<TriangleMesh> editor(tmesh, is_relief, np);
  if(!editor.is_valid())
  {
    Edit_result r;
    r.success = false;
    r.message = editor.error();
    return r;
  }
  const Edit_result moved = edit(editor);
  if(!moved.success)
    return moved;
  Edit_result r = editor.compose(tmesh);
  r.steps = moved.steps;
  r.move_seconds = moved.move_seconds;
  return r;
}

} // namespace internal

/// \ingroup PkgReliefRef
/// @brief moves the relief over its base so that `handle` lands on the projection of `target`
/// (Chen et al. 2011, Section 4.1.1, Algorithm 1), and stitches it back into the background.
///
/// The relief keeps its shape and its height over the base; where it was, the
/// surface becomes the base surface; where it arrives, the background under it is
/// replaced. `tmesh` is rebuilt: its vertex descriptors and property maps are then
/// those of the new mesh, whose vertices are described by `Edit_result::source` and
/// `Edit_result::is_relief`. On failure `tmesh` is not modified.
///
/// @tparam TriangleMesh a model of `FaceListGraph` and `MutableFaceGraph`, with triangle faces
/// @tparam IsReliefMap a readable vertex property map to `bool`, for example from `extract_relief()`
/// @param tmesh the mesh, edited in place
/// @param is_relief the relief vertices
/// @param handle a relief vertex
/// @param target a point on or near the surface
/// @param np optional named parameters: those of `Relief_editor` (`base_point_map`,
///        `step_length`, `constraint_iterations`, `transition_rings`, `vertex_point_map`)
/// @return `success`, or `false` with a reason: handle not on the relief, target off the
///         surface, a move across the mesh boundary, a relief without background around it
template <typename TriangleMesh, typename IsReliefMap, typename NamedParameters = CGAL::parameters::Default_named_parameters>
Edit_result translate_relief(TriangleMesh& tmesh, IsReliefMap is_relief,
                             typename boost::graph_traits<TriangleMesh>::vertex_descriptor handle,
                             const typename GetGeomTraits<TriangleMesh>::type::Point_3& target,
                             const NamedParameters& np = CGAL::parameters::default_values())
{
  return internal::edit_in_place(tmesh, is_relief, np, [&](Relief_editor<TriangleMesh>& e) {
    return e.translate(handle, target);
  });
}

/// \ingroup PkgReliefRef
/// @brief turns the relief by `angle` radians about the base normal under `center`
/// (Section 4.1.2), counterclockwise seen from above the base, and stitches it back.
///
/// Same in-place behaviour and named parameters as `translate_relief()`, and
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{keep_edge_lengths}
///     \cgalParamDescription{turn the footprint by the elliptic turn that keeps the relief's
///       edge lengths over a base curved unequally in different directions (a cylinder, a
///       saddle), instead of the exact rigid turn, which stretches them there (see
///       `Relief_editor::rotate()`)}
///     \cgalParamType{bool}
///     \cgalParamDefault{`false`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// @param center a relief vertex, best near the middle of the relief
template <typename TriangleMesh, typename IsReliefMap, typename NamedParameters = CGAL::parameters::Default_named_parameters>
Edit_result rotate_relief(TriangleMesh& tmesh, IsReliefMap is_relief,
                          typename boost::graph_traits<TriangleMesh>::vertex_descriptor center, double angle,
                          const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const bool keep_edge_lengths = choose_parameter(get_parameter(np, internal_np::keep_edge_lengths), false);
  return internal::edit_in_place(tmesh, is_relief, np, [&](Relief_editor<TriangleMesh>& e) {
    return e.rotate(center, angle, keep_edge_lengths);
  });
}

/// \ingroup PkgReliefRef
/// @brief scales the relief by `factor` from the base point under `center`, in the base's
/// tangent plane there (Section 4.1.3), and stitches it back.
///
/// Same in-place behaviour and named parameters as `translate_relief()`, and
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{keep_height}
///     \cgalParamDescription{scale the footprint only and keep the heights over the base}
///     \cgalParamType{bool}
///     \cgalParamDefault{`false` (isotropic: heights scale too)}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <typename TriangleMesh, typename IsReliefMap, typename NamedParameters = CGAL::parameters::Default_named_parameters>
Edit_result scale_relief(TriangleMesh& tmesh, IsReliefMap is_relief,
                         typename boost::graph_traits<TriangleMesh>::vertex_descriptor center, double factor,
                         const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const bool keep_height = choose_parameter(get_parameter(np, internal_np::keep_height), false);
  return internal::edit_in_place(tmesh, is_relief, np, [&](Relief_editor<TriangleMesh>& e) {
    return e.scale(center, factor, keep_height);
  });
}

} // namespace Relief
} // namespace CGAL

#endif // CGAL_RELIEF_EDIT_RELIEF_H
