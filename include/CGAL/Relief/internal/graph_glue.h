// Copyright (c) 2026 CGAL Relief contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What every public function does first: number the vertices, copy the mesh
// into arrays through the vertex point map, and pick the solver.

#ifndef CGAL_RELIEF_INTERNAL_GRAPH_GLUE_H
#define CGAL_RELIEF_INTERNAL_GRAPH_GLUE_H

#include <CGAL/Relief/parameters.h>
#include <CGAL/Relief/internal/linear_systems.h>
#include <CGAL/Relief/internal/mesh_arrays.h>

#include <CGAL/boost/graph/named_params_helper.h>

#include <memory>
#include <stdexcept>
#include <string>

namespace CGAL {
namespace Relief {
namespace internal {

/// `p`, a position of arrays moved by minus `origin` (see move_near_origin()),
/// in the mesh's frame.
template <typename Point>
Point in_frame(const Vec3& p, const Vec3& origin)
{
  return Point(p.x() + origin.x(), p.y() + origin.y(), p.z() + origin.z());
}

template <typename TriangleMesh>
struct Mesh_context
{
  Vertex_numbering<TriangleMesh> number;
  Mesh_arrays arrays;
  std::string error; // empty when the mesh could be read
  // what was subtracted from the positions (see move_near_origin()): the
  // positions a function returns get it back, those it is given lose it
  Vec3 origin = Vec3::Zero();

  /// The arrays, moved near the origin when the mesh is far from it (see
  /// move_near_origin()).
  template <typename VertexPointMap>
  Mesh_context(const TriangleMesh& tm, VertexPointMap vpm) : number(tm)
  {
    if(read(tm, vpm))
      origin = move_near_origin(arrays);
  }
  /// The arrays moved by minus `given`: another mesh's frame, so that a vertex
  /// the two share keeps its bits.
  template <typename VertexPointMap>
  Mesh_context(const TriangleMesh& tm, VertexPointMap vpm, const Vec3& given) : number(tm), origin(given)
  {
    if(read(tm, vpm))
      for(Vec3& p : arrays.points)
        p -= origin;
  }
  bool ok() const { return error.empty(); }
  /// a position of the arrays in the mesh's frame
  template <typename Point>
  Point in_mesh_frame(const Vec3& p) const
  {
    return in_frame<Point>(p, origin);
  }

private:
  template <typename VertexPointMap>
  bool read(const TriangleMesh& tm, VertexPointMap vpm)
  {
    try
    {
      arrays = make_mesh_arrays(tm, vpm, number);
      return true;
    }
    catch(const std::invalid_argument& e)
    {
      error = e.what();
      return false;
    }
  }
};

template <typename NamedParameters>
using Solver_type =
  typename CGAL::internal_np::Lookup_named_param_def<CGAL::internal_np::sparse_linear_solver_t, NamedParameters,
                                                     Default_solver>::type;

template <typename NamedParameters>
Solver_type<NamedParameters> get_solver(const NamedParameters& np)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  return choose_parameter<Solver_type<NamedParameters> >(get_parameter(np, CGAL::internal_np::sparse_linear_solver));
}

template <typename TriangleMesh, typename NamedParameters>
auto vertex_point_map(const TriangleMesh& tm, const NamedParameters& np)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  return choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                          get_const_property_map(CGAL::vertex_point, tm));
}

/// Writes a per-vertex array into a property map, if one was given.
template <typename TriangleMesh, typename Map, typename Values, typename Convert>
void write_map(const Vertex_numbering<TriangleMesh>& number, Map map, const Values& values, Convert convert)
{
  for(std::size_t i = 0; i < number.size(); ++i)
    put(map, number[i], convert(values[i]));
}

} // namespace internal
} // namespace Relief
} // namespace CGAL

#endif // CGAL_RELIEF_INTERNAL_GRAPH_GLUE_H
