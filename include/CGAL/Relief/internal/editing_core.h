// Copyright (c) 2026 CGAL Relief contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Relief editing of Section 4.1 of Chen et al. 2011 on Mesh_arrays: a locator
// on the base surface, the relief patch that moves, the incremental moves of
// Algorithm 1 (UpdatePosition, EdgeLengthPreservation, UpdateHeight), and the
// composition of the moved patch with the background.

#ifndef CGAL_RELIEF_INTERNAL_EDITING_CORE_H
#define CGAL_RELIEF_INTERNAL_EDITING_CORE_H

#include <CGAL/Relief/internal/extraction_core.h>
#include <CGAL/Relief/internal/linear_systems.h>
#include <CGAL/Relief/internal/mesh_arrays.h>

#include <CGAL/AABB_traits.h>
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <limits>
#include <map>
#include <queue>
#include <utility>
#include <memory>
#include <string>
#include <vector>

namespace CGAL {
namespace Relief {
namespace internal {

/// A point of the base surface: its face, barycentric coordinates, position,
/// interpolated unit normal, and the nearest base vertex (the hint of the next walk).
struct Surface_location
{
  std::size_t face = 0;
  std::size_t vertex = 0;
  Vec3 barycentric = Vec3(1., 0., 0.);
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();
};

/// Closest point of triangle (a, b, c) to p, as barycentric coordinates.
inline Vec3 closest_barycentric(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c)
{
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if(d1 <= 0. && d2 <= 0.)
    return Vec3(1., 0., 0.);
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if(d3 >= 0. && d4 <= d3)
    return Vec3(0., 1., 0.);
  const double vc = d1 * d4 - d3 * d2;
  if(vc <= 0. && d1 >= 0. && d3 <= 0.)
  {
    const double v = d1 / (d1 - d3);
    return Vec3(1. - v, v, 0.);
  }
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if(d6 >= 0. && d5 <= d6)
    return Vec3(0., 0., 1.);
  const double vb = d5 * d2 - d1 * d6;
  if(vb <= 0. && d2 >= 0. && d6 <= 0.)
  {
    const double w = d2 / (d2 - d6);
    return Vec3(1. - w, 0., w);
  }
  const double va = d3 * d6 - d5 * d4;
  if(va <= 0. && (d4 - d3) >= 0. && (d5 - d6) >= 0.)
  {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return Vec3(0., 1. - w, w);
  }
  const double denom = va + vb + vc;
  if(!(denom > 0.))
    return Vec3(1., 0., 0.);
  const double v = vb / denom, w = vc / denom;
  return Vec3(1. - v - w, v, w);
}

/// The base surface (the input's connectivity with the base positions) and
/// projection onto it. Moves of half an edge length stay in the star of the
/// nearest vertex, so a walk from the previous location costs a few distance
/// tests instead of a tree query.
class Base_locator
{
public:
  Base_locator(const Mesh_arrays& m, const std::vector<Vec3>& base) : m_mesh(&m), m_base(base)
  {
    m_normals = vertex_normals(m, base);
    // feet are sought to a millionth of an edge: far below what a drag of
    // thousands of steps could accumulate into a visible drift
    const double tolerance = 1e-6 * (m.mean_edge_length > 0. ? m.mean_edge_length : 1.);
    m_tolerance2 = tolerance * tolerance;
    const std::size_t n = m.number_of_vertices();
    Groups stars = group_by_key(n, [&](const auto& emit) {
      for(std::size_t f = 0; f < m.faces.size(); ++f)
        for(std::size_t v : m.faces[f])
          emit(v, f);
    });
    m_star_begin.swap(stars.begin);
    m_star.swap(stars.items);
    m_nb.assign(m.faces.size(), {{-1, -1, -1}});
    for(std::size_t f = 0; f < m.faces.size(); ++f)
      for(std::size_t k = 0; k < 3; ++k)
      {
        const std::size_t a = m.faces[f][k], b = m.faces[f][(k + 1) % 3];
        for(std::size_t s = m_star_begin[b]; s < m_star_begin[b + 1]; ++s)
        {
          const auto& t = m.faces[m_star[s]];
          for(std::size_t j = 0; j < 3; ++j)
            if(m_star[s] != f && t[j] == b && t[(j + 1) % 3] == a)
              m_nb[f][k] = long(m_star[s]);
        }
      }
  }

  const std::vector<Vec3>& points() const { return m_base; }
  const std::vector<Vec3>& normals() const { return m_normals; }
  const Mesh_arrays& mesh() const { return *m_mesh; }
  std::size_t star_begin(std::size_t v) const { return m_star_begin[v]; }
  std::size_t star_end(std::size_t v) const { return m_star_begin[v + 1]; }
  std::size_t star_face(std::size_t k) const { return m_star[k]; }

  /// Edge-adjacent face across each face edge (edge k joins corners k and k + 1), or -1 on the border.
  const std::vector<std::array<long, 3> >& neighbours() const { return m_nb; }

  /// Projection of q, walking across faces from the location `from`: to the
  /// neighbour behind the edge (or around the vertex) where the closest point
  /// lies, while that brings it closer.
  Surface_location locate(const Vec3& q, const Surface_location& from) const
  {
    // first a walk on the projections onto the face planes, across the edge the
    // projection lies behind: enough on a smooth patch of the base
    std::size_t f = from.face;
    for(int hop = 0; hop < 16; ++hop)
    {
      const auto& t = m_mesh->faces[f];
      const Vec3 &a = m_base[t[0]], e0 = m_base[t[1]] - a, e1 = m_base[t[2]] - a, d = q - a;
      const double d00 = e0.dot(e0), d01 = e0.dot(e1), d11 = e1.dot(e1), d20 = d.dot(e0), d21 = d.dot(e1);
      const double det = d00 * d11 - d01 * d01;
      if(!(det > 0.))
        break;
      const Vec3 lambda(0., (d11 * d20 - d01 * d21) / det, (d00 * d21 - d01 * d20) / det);
      const Vec3 bary(1. - lambda[1] - lambda[2], lambda[1], lambda[2]);
      int k = 0;
      for(int j = 1; j < 3; ++j)
        if(bary[j] < bary[k])
          k = j;
      if(bary[k] >= 0.)
        return location(f, bary);
      const long g = m_nb[f][std::size_t((k + 1) % 3)];
      if(g < 0)
        break;
      f = std::size_t(g);
    }
    // then the closest point, walking while it gets closer
    Vec3 b;
    double d = closest_in_face(q, f, b);
    for(std::size_t guard = 0; guard < m_mesh->faces.size(); ++guard)
    {
      int zeros = 0, corner = 0;
      for(int k = 0; k < 3; ++k)
        if(b[k] <= 0.)
          ++zeros;
        else
          corner = k;
      std::size_t best_face = f;
      Vec3 best_b = b;
      double best = d;
      auto consider = [&](std::size_t g) {
        Vec3 bg;
        const double dg = closest_in_face(q, g, bg);
        if(dg < best)
        {
          best = dg;
          best_face = g;
          best_b = bg;
        }
      };
      if(zeros == 1)
      {
        for(int k = 0; k < 3; ++k)
          if(b[k] <= 0. && m_nb[f][std::size_t((k + 1) % 3)] >= 0)
            consider(std::size_t(m_nb[f][std::size_t((k + 1) % 3)]));
      }
      else if(zeros == 2)
      {
        const std::size_t v = m_mesh->faces[f][std::size_t(corner)];
        for(std::size_t k = m_star_begin[v]; k < m_star_begin[v + 1]; ++k)
          consider(m_star[k]);
      }
      if(best_face == f)
        break;
      f = best_face;
      b = best_b;
      d = best;
    }
    return location(f, b);
  }

  /// The base point p whose interpolated normal passes through q (q = p + h n(p)),
  /// by fixed-point iteration from the closest point. Unlike the closest point on
  /// the facets, it is consistent with placing a vertex at p + h n(p), so a
  /// relief vertex does not drift along the base each time its foot is sought again.
  Surface_location locate_along_normal(const Vec3& q, const Surface_location& from) const
  {
    Surface_location l = from;
    for(int it = 0; it < 8; ++it)
    {
      const Vec3 offset = q - l.point;
      const double h = offset.dot(l.normal);
      if(it > 0 && (offset - h * l.normal).squaredNorm() <= m_tolerance2)
        break; // q is on the normal line of l
      l = locate(q - h * l.normal, l);
    }
    return l;
  }

  /// Builds the search tree of `locate(q)` now rather than at its first use.
  void prepare_global_search() const
  {
    if(!m_tree)
      build_tree();
  }

  /// Projection of q found from scratch (for points given by the user).
  Surface_location locate(const Vec3& q) const
  {
    if(!m_tree)
      build_tree();
    const auto hit = m_tree->closest_point_and_primitive(P(q));
    Surface_location start;
    start.face = std::size_t(hit.second - m_triangles.cbegin());
    return locate(q, start);
  }

  Surface_location at_vertex(std::size_t v) const
  {
    Surface_location l;
    l.vertex = v;
    l.face = m_star[m_star_begin[v]];
    const auto& t = m_mesh->faces[l.face];
    l.barycentric = Vec3(t[0] == v, t[1] == v, t[2] == v);
    l.point = m_base[v];
    l.normal = m_normals[v];
    return l;
  }

private:
  using K = CGAL::Simple_cartesian<double>;
  using Triangle = K::Triangle_3;
  using Primitive = CGAL::AABB_triangle_primitive<K, std::vector<Triangle>::const_iterator>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive> >;
  static K::Point_3 P(const Vec3& v) { return K::Point_3(v.x(), v.y(), v.z()); }

  void build_tree() const
  {
    m_triangles.clear();
    m_triangles.reserve(m_mesh->faces.size());
    for(const auto& f : m_mesh->faces)
      m_triangles.emplace_back(P(m_base[f[0]]), P(m_base[f[1]]), P(m_base[f[2]]));
    m_tree = std::make_unique<Tree>(m_triangles.begin(), m_triangles.end());
    m_tree->accelerate_distance_queries();
  }

  double closest_in_face(const Vec3& q, std::size_t f, Vec3& b) const
  {
    const auto& t = m_mesh->faces[f];
    b = closest_barycentric(q, m_base[t[0]], m_base[t[1]], m_base[t[2]]);
    return (b[0] * m_base[t[0]] + b[1] * m_base[t[1]] + b[2] * m_base[t[2]] - q).squaredNorm();
  }

  Surface_location location(std::size_t f, const Vec3& b) const
  {
    Surface_location l;
    const auto& t = m_mesh->faces[f];
    l.face = f;
    l.barycentric = b;
    l.point = b[0] * m_base[t[0]] + b[1] * m_base[t[1]] + b[2] * m_base[t[2]];
    int k = 0;
    for(int j = 1; j < 3; ++j)
      if(b[j] > b[k])
        k = j;
    l.vertex = t[std::size_t(k)];
    const Vec3 n = b[0] * m_normals[t[0]] + b[1] * m_normals[t[1]] + b[2] * m_normals[t[2]];
    const double len = n.norm();
    l.normal = len > 0. ? Vec3(n / len) : m_normals[l.vertex];
    return l;
  }

  const Mesh_arrays* m_mesh;
  std::vector<Vec3> m_base;
  std::vector<Vec3> m_normals;
  std::vector<std::size_t> m_star_begin, m_star;
  std::vector<std::array<long, 3> > m_nb;
  double m_tolerance2 = 0.;
  mutable std::vector<Triangle> m_triangles;
  mutable std::unique_ptr<Tree> m_tree;
};

/// Components of the faces in `set` across shared edges (`-1` outside the set).
inline std::vector<int> face_components(const std::vector<std::array<long, 3> >& nb, const std::vector<char>& set,
                                        int& count)
{
  std::vector<int> id(nb.size(), -1);
  std::vector<std::size_t> stack;
  count = 0;
  for(std::size_t s = 0; s < nb.size(); ++s)
  {
    if(!set[s] || id[s] >= 0)
      continue;
    id[s] = count;
    stack.assign(1, s);
    while(!stack.empty())
    {
      const std::size_t f = stack.back();
      stack.pop_back();
      for(long g : nb[f])
        if(g >= 0 && set[std::size_t(g)] && id[std::size_t(g)] < 0)
        {
          id[std::size_t(g)] = count;
          stack.push_back(std::size_t(g));
        }
    }
    ++count;
  }
  return id;
}

/// Adds to `set` every component of its complement that is neither on the mesh
/// border nor (on a closed mesh) the largest: the holes that `set` encloses.
inline void fill_enclosed(const std::vector<std::array<long, 3> >& nb, std::vector<char>& set)
{
  std::vector<char> rest(set.size());
  for(std::size_t f = 0; f < set.size(); ++f)
    rest[f] = !set[f];
  int count = 0;
  const std::vector<int> id = face_components(nb, rest, count);
  if(count <= 1)
    return;
  std::vector<std::size_t> size(std::size_t(count), 0);
  std::vector<char> outside(std::size_t(count), 0);
  for(std::size_t f = 0; f < set.size(); ++f)
    if(id[f] >= 0)
    {
      ++size[std::size_t(id[f])];
      for(long g : nb[f])
        if(g < 0)
          outside[std::size_t(id[f])] = 1;
    }
  if(std::find(outside.begin(), outside.end(), 1) == outside.end())
    outside[std::size_t(std::max_element(size.begin(), size.end()) - size.begin())] = 1;
  for(std::size_t f = 0; f < set.size(); ++f)
    if(id[f] >= 0 && !outside[std::size_t(id[f])])
      set[f] = 1;
}

/// The boundary loops of a face set, each as the vertex sequence of its
/// halfedges in the set's faces (the set on their left). `false` when the set is
/// not a union of discs with simple boundaries (a vertex where two loops pinch)
/// or when it reaches the mesh border.
inline bool boundary_loops(const Mesh_arrays& m, const std::vector<std::array<long, 3> >& nb,
                           const std::vector<char>& set, std::vector<std::vector<std::size_t> >& loops,
                           bool& reaches_border)
{
  loops.clear();
  reaches_border = false;
  const std::size_t n = m.number_of_vertices();
  std::vector<long> next(n, -1);
  std::vector<std::size_t> starts;
  for(std::size_t f = 0; f < m.faces.size(); ++f)
  {
    if(!set[f])
      continue;
    for(int k = 0; k < 3; ++k)
    {
      const long g = nb[f][std::size_t(k)];
      if(g >= 0 && set[std::size_t(g)])
        continue;
      if(g < 0)
        reaches_border = true;
      const std::size_t a = m.faces[f][std::size_t(k)], b = m.faces[f][std::size_t((k + 1) % 3)];
      if(next[a] >= 0)
        return false; // two boundary edges leave a: the loops pinch there
      next[a] = long(b);
      starts.push_back(a);
    }
  }
  std::vector<char> used(n, 0);
  for(std::size_t s : starts)
  {
    if(used[s])
      continue;
    std::vector<std::size_t> loop;
    std::size_t v = s;
    while(!used[v])
    {
      used[v] = 1;
      loop.push_back(v);
      if(next[v] < 0)
        return false;
      v = std::size_t(next[v]);
    }
    if(v != s)
      return false;
    loops.push_back(std::move(loop));
  }
  return !reaches_border;
}

/// The base surface under a given segmentation: the input, with the relief
/// grown by its foot (the rings of the extraction's default dilation) filled
/// from around it.
template <typename Solver>
Solve_status base_under_relief(const Mesh_arrays& m, const std::vector<char>& relief, std::vector<Vec3>& base,
                               Solver& solver)
{
  base = m.points;
  return fill_base_core(m, dilate(m, relief, rings_spanning_width(m, -1)), base, solver);
}

/// The vertices that move with the relief and the data of Algorithm 1.
struct Moving_patch
{
  std::vector<char> face_in_patch;            // per input face
  std::vector<std::size_t> faces;             // the patch faces
  std::vector<std::size_t> vertices;          // input index of each patch vertex
  std::vector<long> local;                    // per input vertex: patch index or -1
  std::vector<int> component;                 // per patch vertex: 0, 1, ... (one disc each)
  std::vector<std::vector<std::size_t> > loops; // per component: its boundary loop (input indices)
  std::vector<std::array<std::size_t, 2> > edges; // patch edges, local indices
  std::vector<double> edge_tangent, edge_rise;  // rest length split along and across the base
  std::vector<double> height;                   // rest height of each patch vertex over the base
  std::vector<Surface_location> foot;           // current projection on the base
  std::vector<Vec3> position;                   // current position
  double footprint_scale = 1.;
  double height_scale = 1.;
};

/// The vertices that move: the relief grown by `rings` rings, and, where two relief
/// parts are so close that the places they go to would touch, the background
/// between them (a morphological closing: grown further, then shrunk back, so
/// that the outline elsewhere stays `rings` away from the relief).
inline std::vector<char> patch_vertices(const Mesh_arrays& m, const std::vector<char>& relief, int rings, int margin)
{
  std::vector<char> set = dilate(m, relief, rings);
  for(int extra = margin + 2; extra <= 4 * (margin + 2); extra += margin + 2)
  {
    int apart = 0, close = 0;
    connected_components(m, set, &apart);
    connected_components(m, dilate(m, set, margin + 2), &close);
    if(apart == close)
      break;
    set = dilate(m, dilate(m, relief, rings + extra), extra, false);
  }
  return set;
}

/// Builds the patch: the faces whose three vertices are in `moving`, and the
/// background holes they enclose, so that each component is a disc.
inline bool make_patch(const Mesh_arrays& m, const Base_locator& base, const std::vector<char>& moving,
                       Moving_patch& patch, std::string& reason)
{
  const std::vector<std::array<long, 3> >& nb = base.neighbours();
  const std::size_t n = m.number_of_vertices();
  const std::vector<char>& grown = moving;
  patch = Moving_patch();
  patch.face_in_patch.assign(m.faces.size(), 0);
  for(std::size_t f = 0; f < m.faces.size(); ++f)
    patch.face_in_patch[f] = grown[m.faces[f][0]] && grown[m.faces[f][1]] && grown[m.faces[f][2]];
  fill_enclosed(nb, patch.face_in_patch);
  bool border = false;
  if(!boundary_loops(m, nb, patch.face_in_patch, patch.loops, border))
  {
    reason = border ? "the relief reaches the mesh boundary: it has no background all around to move over"
                    : "the relief's outline pinches";
    return false;
  }
  int count = 0;
  const std::vector<int> fc = face_components(nb, patch.face_in_patch, count);
  if(count == 0)
  {
    reason = "there is no relief to move";
    return false;
  }
  if(std::size_t(count) != patch.loops.size())
  {
    reason = "a part of the relief is not a disc (it wraps around a hole of the mesh)";
    return false;
  }
  patch.local.assign(n, -1);
  std::vector<int> vertex_component;
  for(std::size_t f = 0; f < m.faces.size(); ++f)
    if(patch.face_in_patch[f])
    {
      patch.faces.push_back(f);
      for(std::size_t v : m.faces[f])
        if(patch.local[v] < 0)
        {
          patch.local[v] = long(patch.vertices.size());
          patch.vertices.push_back(v);
          vertex_component.push_back(fc[f]);
        }
    }
  patch.component = vertex_component;
  // loops follow the order of the components
  std::vector<std::vector<std::size_t> > ordered(patch.loops.size());
  for(auto& loop : patch.loops)
    ordered[std::size_t(patch.component[std::size_t(patch.local[loop.front()])])] = std::move(loop);
  patch.loops.swap(ordered);

  const std::size_t p = patch.vertices.size();
  patch.height.resize(p);
  patch.foot.resize(p);
  patch.position.resize(p);
  for(std::size_t i = 0; i < p; ++i)
  {
    const std::size_t v = patch.vertices[i];
    patch.foot[i] = base.locate_along_normal(m.points[v], base.at_vertex(v));
    patch.height[i] = (m.points[v] - patch.foot[i].point).dot(patch.foot[i].normal);
    patch.position[i] = patch.foot[i].point + patch.height[i] * patch.foot[i].normal;
  }
  for(std::size_t i = 0; i < p; ++i)
  {
    const std::size_t v = patch.vertices[i];
    for(std::size_t k = m.ring_begin[v]; k < m.ring_begin[v + 1]; ++k)
    {
      const long j = patch.local[m.ring[k]];
      if(j > long(i))
      {
        patch.edges.push_back({i, std::size_t(j)});
        const double length = (patch.position[std::size_t(j)] - patch.position[i]).norm();
        const double rise = patch.height[std::size_t(j)] - patch.height[i];
        patch.edge_rise.push_back(rise);
        patch.edge_tangent.push_back(std::sqrt(std::max(0., length * length - rise * rise)));
      }
    }
  }
  return true;
}

/// Turns a displacement given in the tangent plane of `reference_normal` into
/// the tangent plane of `normal`, keeping its length (the paper's alignment of
/// the two normals, with the orientation reversed past 90 degrees).
inline Vec3 transported(const Vec3& displacement, const Vec3& reference_normal, Vec3 normal)
{
  if(reference_normal.dot(normal) < 0.)
    normal = -normal;
  // the rotation taking the first normal to the second about their common
  // perpendicular (Rodrigues' formula; the normals are never opposite here)
  const Vec3 axis = reference_normal.cross(normal);
  const double c = reference_normal.dot(normal);
  Vec3 d = c * displacement + axis.cross(displacement) + (axis.dot(displacement) / (1. + c)) * axis;
  d -= d.dot(normal) * normal;
  const double len = d.norm(), target = displacement.norm();
  return len > 0. ? Vec3(d * (target / len)) : Vec3::Zero();
}

struct Move_status
{
  bool success = true;
  std::string reason;
};

/// One incremental step of Algorithm 1 with a displacement per patch vertex,
/// each given in the tangent plane of its `reference_normal` (or of the only one).
inline Move_status move_step(Moving_patch& patch, const Base_locator& base, const std::vector<Vec3>& displacement,
                             const std::vector<Vec3>& reference_normal, int iterations, double step_length)
{
  Move_status status;
  const std::size_t p = patch.vertices.size();
  // UpdatePosition; each vertex on its own, so the loop may run in parallel
  std::atomic<bool> blocked(false);
  for_each_index(p, [&](std::size_t i) {
    Surface_location& l = patch.foot[i];
    const Vec3 target =
      l.point + transported(displacement[i], reference_normal[reference_normal.size() == 1 ? 0 : i], l.normal);
    l = base.locate(target, l);
    // a foot that cannot follow its displacement has met the mesh boundary
    if((l.point - target).norm() > 0.25 * step_length + 1e-3 * displacement[i].norm())
      blocked = true;
    patch.position[i] = l.point + patch.height_scale * patch.height[i] * l.normal;
  });
  if(blocked)
  {
    status.success = false;
    status.reason = "the move would push the relief across the mesh boundary";
    return status;
  }
  // EdgeLengthPreservation, eq. (4)-(6), Gauss-Seidel over the edges, until no
  // edge is off by more than a millionth of its length
  for(int it = 0; it < iterations; ++it)
  {
    double worst = 0.;
    for(std::size_t e = 0; e < patch.edges.size(); ++e)
    {
      const double t = patch.footprint_scale * patch.edge_tangent[e], r = patch.height_scale * patch.edge_rise[e];
      const double rest = std::sqrt(t * t + r * r);
      Vec3& a = patch.position[patch.edges[e][0]];
      Vec3& b = patch.position[patch.edges[e][1]];
      const Vec3 d = a - b;
      const double len = d.norm();
      if(!(len > 0.))
        continue;
      worst = std::max(worst, std::abs(len - rest) / rest);
      const Vec3 correction = (0.5 * (len - rest) / len) * d;
      a -= correction;
      b += correction;
    }
    if(worst < 1e-6)
      break;
  }
  // UpdateHeight
  for_each_index(p, [&](std::size_t i) {
    Surface_location& l = patch.foot[i];
    l = base.locate_along_normal(patch.position[i], l);
    patch.position[i] = l.point + patch.height_scale * patch.height[i] * l.normal;
  });
  for(const Vec3& x : patch.position)
    if(!x.allFinite())
    {
      status.success = false;
      status.reason = "a relief vertex got a position that is not finite";
      return status;
    }
  return status;
}

/// Unit tangent frame (e1, e2) at a unit normal.
inline void tangent_frame(const Vec3& n, Vec3& e1, Vec3& e2)
{
  const Vec3 a = std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  e1 = (a - a.dot(n) * n).normalized();
  e2 = n.cross(e1);
}

/// Translation (Section 4.1.1): the handle's foot follows the segment to the
/// target, projected on the base and cut into steps of `step_length`.
inline Move_status translate_patch(Moving_patch& patch, const Base_locator& base, std::size_t handle,
                                   const Surface_location& target, double step_length, int iterations,
                                   std::size_t* steps_done = nullptr)
{
  Move_status status;
  const Vec3 start = patch.foot[handle].point;
  const double distance = (target.point - start).norm();
  const std::size_t steps = std::size_t(std::ceil(distance / step_length));
  std::vector<Vec3> d(patch.vertices.size());
  Surface_location waypoint = patch.foot[handle];
  for(std::size_t s = 1; s <= steps; ++s)
  {
    waypoint = s == steps ? target : base.locate(start + (double(s) / double(steps)) * (target.point - start), waypoint);
    const Surface_location& h = patch.foot[handle];
    Vec3 delta = waypoint.point - h.point;
    const double len = delta.norm();
    delta -= delta.dot(h.normal) * h.normal;
    if(delta.norm() > 0.)
      delta *= len / delta.norm();
    std::fill(d.begin(), d.end(), delta);
    status = move_step(patch, base, d, std::vector<Vec3>(1, h.normal), iterations, step_length);
    if(!status.success)
      return status;
  }
  if(steps_done != nullptr)
    *steps_done = steps;
  return status;
}

/// Coordinates of every patch vertex's foot in the tangent plane at the foot of
/// `center`, by a discrete exponential map: the tangent frame is carried from the
/// centre along the shortest paths of the patch edges by minimal rotations, and the
/// edge vectors are laid down in it with their lengths. On a developable base (a
/// cylinder) these are the unrolled coordinates; projecting onto the centre's
/// tangent plane instead would shrink and bend them away from the centre.
/// `frame1`, `frame2` receive each foot's carried frame.
inline std::vector<Eigen::Vector2d> exponential_map(const Moving_patch& patch, std::size_t center,
                                                    std::vector<Vec3>& frame1, std::vector<Vec3>& frame2)
{
  const std::size_t p = patch.vertices.size();
  std::vector<std::vector<std::size_t> > adjacent(p);
  for(const auto& e : patch.edges)
  {
    adjacent[e[0]].push_back(e[1]);
    adjacent[e[1]].push_back(e[0]);
  }
  std::vector<double> distance(p, std::numeric_limits<double>::infinity());
  std::vector<Eigen::Vector2d> u(p, Eigen::Vector2d::Zero());
  std::vector<long> parent(p, -1);
  frame1.assign(p, Vec3::Zero());
  frame2.assign(p, Vec3::Zero());
  std::vector<char> done(p, 0);
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item> > queue;
  distance[center] = 0.;
  queue.push({0., center});
  // the edge from settled i to j laid down in i's frame
  auto step_from = [&](std::size_t i, std::size_t j) {
    const Vec3& ni = patch.foot[i].normal;
    const Vec3 d = patch.foot[j].point - patch.foot[i].point;
    Vec3 t = d - d.dot(ni) * ni;
    if(t.norm() > 0.)
      t *= d.norm() / t.norm();
    return Eigen::Vector2d(u[i] + Eigen::Vector2d(t.dot(frame1[i]), t.dot(frame2[i])));
  };
  while(!queue.empty())
  {
    const std::size_t j = queue.top().second;
    queue.pop();
    if(done[j])
      continue;
    done[j] = 1;
    if(parent[j] < 0)
      tangent_frame(patch.foot[j].normal, frame1[j], frame2[j]);
    else
    {
      // upwind average over the settled neighbours (Schmidt et al. 2006), weighted by
      // closeness: single-path estimates drift by a fraction of an edge per ring
      Eigen::Vector2d sum = Eigen::Vector2d::Zero();
      double weight = 0.;
      for(std::size_t i : adjacent[j])
        if(done[i] && i != j)
        {
          const double w = 1. / std::max((patch.foot[j].point - patch.foot[i].point).norm(), 1e-300);
          sum += w * step_from(i, j);
          weight += w;
        }
      u[j] = sum / weight;
      const std::size_t i = std::size_t(parent[j]);
      Vec3 nj = patch.foot[j].normal;
      if(nj.dot(patch.foot[i].normal) < 0.)
        nj = -nj;
      const Eigen::Quaterniond q = Eigen::Quaterniond::FromTwoVectors(patch.foot[i].normal, nj);
      frame1[j] = q * frame1[i];
      frame2[j] = q * frame2[i];
    }
    for(std::size_t k : adjacent[j])
    {
      const double length = (patch.foot[k].point - patch.foot[j].point).norm();
      if(!done[k] && distance[j] + length < distance[k])
      {
        distance[k] = distance[j] + length;
        parent[k] = long(j);
        queue.push({distance[k], k});
      }
    }
  }
  return u;
}

/// Shape operator of the base at the foot of `center` in the centre's frame (e1,
/// e2): the least-squares gradient of the feet's normals over their
/// exponential-map coordinates, symmetrized. Zero when the feet do not span a
/// plane (the turn is then rigid).
inline Eigen::Matrix2d fitted_shape_operator(const Moving_patch& patch, const std::vector<Eigen::Vector2d>& u,
                                             const Vec3& e1, const Vec3& e2)
{
  Eigen::Matrix3d normal_matrix = Eigen::Matrix3d::Zero();
  Eigen::Matrix<double, 3, 2> right = Eigen::Matrix<double, 3, 2>::Zero();
  for(std::size_t i = 0; i < u.size(); ++i)
  {
    const Eigen::Vector3d row(u[i].x(), u[i].y(), 1.);
    const Vec3& n = patch.foot[i].normal;
    normal_matrix += row * row.transpose();
    right += row * Eigen::RowVector2d(n.dot(e1), n.dot(e2));
  }
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(normal_matrix);
  const Eigen::Vector3d d = ldlt.vectorD();
  if(ldlt.info() != Eigen::Success || !(d.minCoeff() > 1e-12 * d.maxCoeff()))
    return Eigen::Matrix2d::Zero();
  const Eigen::Matrix2d gradient = ldlt.solve(right).topRows<2>().transpose();
  return 0.5 * (gradient + gradient.transpose());
}

/// Tangent coordinates that follow given vectors along the patch edges best: the
/// least-squares solution of sum over edges |x_i - x_j - v_e|^2 with x fixed on
/// `center`. The system depends on the patch alone, so it is factorized once.
class Edge_vector_fit
{
public:
  Edge_vector_fit(const Moving_patch& patch, std::size_t center) : m_patch(&patch), m_center(center)
  {
    using Index = Eigen::Index;
    const std::size_t p = patch.vertices.size();
    std::vector<Eigen::Triplet<double> > entries;
    entries.reserve(p + 3 * patch.edges.size());
    for(std::size_t i = 0; i < p; ++i)
      entries.emplace_back(Index(i), Index(i), i == center ? 1. : pull);
    for(const auto& e : patch.edges)
      for(int k = 0; k < 2; ++k)
      {
        const std::size_t a = e[k], b = e[1 - k];
        if(a == center)
          continue;
        entries.emplace_back(Index(a), Index(a), 1.);
        if(b != center)
          entries.emplace_back(Index(a), Index(b), -1.);
      }
    Eigen::SparseMatrix<double> system(static_cast<Index>(p), static_cast<Index>(p));
    system.setFromTriplets(entries.begin(), entries.end());
    m_ldlt.compute(system);
  }

  bool is_valid() const { return m_ldlt.info() == Eigen::Success; }

  /// `along[e]` is the wanted x_i - x_j of edge e = (i, j); the centre keeps
  /// `fallback[center]`, and the parts of the patch that no edge path joins to the
  /// centre follow `fallback` by a faint pull that moves the others by nothing
  /// measurable. False when the solve fails.
  bool solve(const std::vector<Eigen::Vector2d>& along, const std::vector<Eigen::Vector2d>& fallback,
             std::vector<Eigen::Vector2d>& x) const
  {
    using Index = Eigen::Index;
    const std::size_t p = fallback.size();
    Eigen::MatrixXd right(Index(p), 2);
    for(std::size_t i = 0; i < p; ++i)
      right.row(Index(i)) = (i == m_center ? 1. : pull) * fallback[i].transpose();
    for(std::size_t e = 0; e < m_patch->edges.size(); ++e)
      for(int k = 0; k < 2; ++k)
      {
        const std::size_t a = m_patch->edges[e][k], b = m_patch->edges[e][1 - k];
        if(a == m_center)
          continue;
        right.row(Index(a)) += (k == 0 ? along[e] : Eigen::Vector2d(-along[e])).transpose();
        if(b == m_center)
          right.row(Index(a)) += fallback[m_center].transpose();
      }
    const Eigen::MatrixXd solution = m_ldlt.solve(right);
    if(m_ldlt.info() != Eigen::Success || !solution.allFinite())
      return false;
    x.resize(p);
    for(std::size_t i = 0; i < p; ++i)
      x[i] = solution.row(Index(i)).transpose();
    return true;
  }

private:
  static constexpr double pull = 1e-9;
  const Moving_patch* m_patch;
  std::size_t m_center;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double> > m_ldlt;
};

/// The elliptic quarter turn of every patch edge, S^-1 J S (u_i - u_j) with
/// S = I + h A at the edge's mean height h over the base of shape operator A.
///
/// A point at height h moves by (I + h A) dx when its foot moves by dx, so the turn
/// that keeps the lengths at height h is S^-1 R S, and S^-1 R(a) S = cos(a) I +
/// sin(a) S^-1 J S: fitted to these quarter turns, w gives the turn by any angle,
/// cos(a) u + sin(a) w. Where A is a multiple of I (a plane, a sphere) w = J u.
inline std::vector<Eigen::Vector2d> length_keeping_quarter_turns(const Moving_patch& patch,
                                                                 const std::vector<Eigen::Vector2d>& u,
                                                                 const Eigen::Matrix2d& shape)
{
  Eigen::Matrix2d J;
  J << 0., -1., 1., 0.;
  std::vector<Eigen::Vector2d> turned(patch.edges.size());
  for(std::size_t e = 0; e < patch.edges.size(); ++e)
  {
    const std::size_t i = patch.edges[e][0], j = patch.edges[e][1];
    const double h = 0.5 * patch.height_scale * (patch.height[i] + patch.height[j]);
    const Eigen::Matrix2d S = Eigen::Matrix2d::Identity() + h * shape;
    turned[e] = S.inverse() * J * S * (u[i] - u[j]);
  }
  return turned;
}

/// The edge vectors of `y` scaled so that each edge, with its current rise across
/// the base, gets back its rest length: the low-frequency part of the length error
/// that the local Gauss-Seidel sweeps leave (the stretch that the base's curvature
/// changes from place to place), for one more fit.
inline std::vector<Eigen::Vector2d> length_restoring_edge_vectors(const Moving_patch& patch,
                                                                  const std::vector<Eigen::Vector2d>& y)
{
  std::vector<Eigen::Vector2d> along(patch.edges.size());
  for(std::size_t e = 0; e < patch.edges.size(); ++e)
  {
    const std::size_t i = patch.edges[e][0], j = patch.edges[e][1];
    const double rest = patch.footprint_scale * patch.edge_tangent[e], rise = patch.height_scale * patch.edge_rise[e];
    const double now = (patch.position[i] - patch.position[j]).norm();
    // the part of the current length along the base; an edge that is nearly all
    // rise says little about the footprint and is changed by at most 10%
    const double now_along = std::sqrt(std::max(now * now - rise * rise, 0.25 * rest * rest));
    along[e] = std::clamp(rest / now_along, 0.9, 1.1) * (y[i] - y[j]);
  }
  return along;
}

/// Rotation (4.1.2) and scaling (4.1.3) about the foot of patch vertex `center`:
/// each vertex follows its own trace, its exponential-map coordinates turned or
/// scaled; the displacement of a step is given in the centre's tangent plane and
/// turned to the vertex's normal by the minimal rotation, which on a cylinder and
/// on a sphere is the transport along the geodesic from the centre (a frame
/// carried along the vertex's own circle would turn by the curvature it encloses).
/// Steps are cut so that no vertex moves more than `step_length`. With
/// `keep_edge_lengths` a turn follows `length_keeping_quarter_turns()` instead of
/// the rigid turn of the exponential-map coordinates.
inline Move_status turn_or_scale_patch(Moving_patch& patch, const Base_locator& base, std::size_t center,
                                       double angle, double factor, bool keep_height, double step_length,
                                       int iterations, std::size_t* steps_done = nullptr,
                                       bool keep_edge_lengths = false)
{
  Move_status status;
  const std::size_t p = patch.vertices.size();
  std::vector<Vec3> frame1, frame2;
  const std::vector<Eigen::Vector2d> u = exponential_map(patch, center, frame1, frame2);
  const Vec3 e1 = frame1[center], e2 = frame2[center];
  std::vector<Eigen::Vector2d> w(p);
  for(std::size_t i = 0; i < p; ++i)
    w[i] = Eigen::Vector2d(-u[i].y(), u[i].x());
  keep_edge_lengths = keep_edge_lengths && angle != 0.;
  std::unique_ptr<Edge_vector_fit> fit;
  auto numerical_failure = [&]() {
    status.success = false;
    status.reason = "the least-squares system of the length-keeping turn could not be solved";
    return status;
  };
  if(keep_edge_lengths)
  {
    fit = std::make_unique<Edge_vector_fit>(patch, center);
    if(!fit->is_valid() ||
       !fit->solve(length_keeping_quarter_turns(patch, u, fitted_shape_operator(patch, u, e1, e2)),
                   std::vector<Eigen::Vector2d>(w), w))
      return numerical_failure();
  }
  const std::vector<Vec3> reference(1, e1.cross(e2));
  double reach = 0.;
  for(std::size_t i = 0; i < p; ++i)
    reach = std::max(reach, u[i].norm());
  // the farthest vertex's path: an arc of the angle, and the change of its distance
  const double travel = reach * (std::abs(angle) * std::max(1., factor) + std::abs(factor - 1.));
  const std::size_t steps = std::max<std::size_t>(1, std::size_t(std::ceil(travel / step_length)));
  const double s0 = patch.footprint_scale, h0 = patch.height_scale;
  std::vector<Vec3> d(p);
  auto placed = [&](double t, std::size_t i) {
    const double a = t * angle, s = std::pow(factor, t);
    return Eigen::Vector2d(s * (std::cos(a) * u[i] + std::sin(a) * w[i]));
  };
  for(std::size_t s = 1; s <= steps; ++s)
  {
    const double t0 = double(s - 1) / double(steps), t1 = double(s) / double(steps);
    for(std::size_t i = 0; i < p; ++i)
    {
      const Eigen::Vector2d du = placed(t1, i) - placed(t0, i);
      d[i] = du.x() * e1 + du.y() * e2;
    }
    patch.footprint_scale = s0 * std::pow(factor, t1);
    patch.height_scale = keep_height ? h0 : h0 * std::pow(factor, t1);
    status = move_step(patch, base, d, reference, iterations, step_length);
    if(!status.success)
      return status;
  }
  if(keep_edge_lengths)
  {
    // one correction: a second gains a fifth as much (0.0097 to 0.0095 on the
    // evaluation's worst case, a ring on a saddle)
    std::vector<Eigen::Vector2d> y(p), corrected;
    for(std::size_t i = 0; i < p; ++i)
      y[i] = placed(1., i);
    if(!fit->solve(length_restoring_edge_vectors(patch, y), y, corrected))
      return numerical_failure();
    for(std::size_t i = 0; i < p; ++i)
    {
      const Eigen::Vector2d du = corrected[i] - y[i];
      d[i] = du.x() * e1 + du.y() * e2;
    }
    status = move_step(patch, base, d, reference, iterations, step_length);
    if(!status.success)
      return status;
  }
  if(steps_done != nullptr)
    *steps_done = steps;
  return status;
}

/// The edited surface as an indexed triangle set: per output vertex its
/// position, its input vertex (-1 when created by the edit) and its label.
struct Composed_mesh
{
  std::vector<Vec3> points;
  std::vector<std::array<std::size_t, 3> > faces;
  std::vector<long> source;
  std::vector<char> relief;
};

/// Faces of `set` grown by the faces that share a vertex with it.
inline void grow_faces(const Mesh_arrays& m, const Base_locator& star, std::vector<char>& set, int rings)
{
  for(int r = 0; r < rings; ++r)
  {
    std::vector<char> touched(m.number_of_vertices(), 0);
    for(std::size_t f = 0; f < set.size(); ++f)
      if(set[f])
        for(std::size_t v : m.faces[f])
          touched[v] = 1;
    for(std::size_t v = 0; v < touched.size(); ++v)
      if(touched[v])
        for(std::size_t k = star.star_begin(v); k < star.star_end(v); ++k)
          set[star.star_face(k)] = 1;
  }
}

/// Triangles between the moved patch loop `inner` and the hole loop `outer`,
/// without new vertices: a constrained Delaunay triangulation of the annulus in the
/// tangent plane of the base there (the band is narrow and lies on the base, so the
/// projection is one to one). `false` when the two loops cross in that plane.
inline bool stitch_loops(const std::vector<std::size_t>& inner, const std::vector<std::size_t>& outer,
                         const std::vector<Vec3>& points, const Vec3& normal,
                         std::vector<std::array<std::size_t, 3> >& faces)
{
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Vb = CGAL::Triangulation_vertex_base_with_info_2<std::size_t, K>;
  using Fb = CGAL::Constrained_triangulation_face_base_2<K>;
  using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
  using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::No_constraint_intersection_tag>;
  Vec3 e1, e2;
  tangent_frame(normal, e1, e2);
  Vec3 origin = Vec3::Zero();
  for(std::size_t v : outer)
    origin += points[v];
  origin /= double(outer.size());
  CDT cdt;
  auto insert_loop = [&](const std::vector<std::size_t>& loop) {
    std::vector<CDT::Vertex_handle> handles;
    for(std::size_t v : loop)
    {
      const Vec3 d = points[v] - origin;
      const std::size_t before = cdt.number_of_vertices();
      CDT::Vertex_handle h = cdt.insert(K::Point_2(d.dot(e1), d.dot(e2)));
      if(cdt.number_of_vertices() == before)
        return false; // two loop vertices fall on one point of the plane
      h->info() = v;
      handles.push_back(h);
    }
    for(std::size_t k = 0; k < handles.size(); ++k)
      cdt.insert_constraint(handles[k], handles[(k + 1) % handles.size()]);
    return true;
  };
  try
  {
    if(!insert_loop(outer) || !insert_loop(inner))
      return false;
  }
  catch(const std::exception&)
  {
    return false; // the loops cross
  }
  if(cdt.number_of_vertices() != inner.size() + outer.size())
    return false;
  // the annulus: the faces one constrained edge in from the outside, flooded level by level
  std::map<CDT::Face_handle, int> depth;
  std::vector<CDT::Face_handle> level(1, cdt.infinite_face()), across;
  for(int d = 0; !level.empty() && d < 3; ++d)
  {
    across.clear();
    while(!level.empty())
    {
      const CDT::Face_handle f = level.back();
      level.pop_back();
      if(depth.count(f))
        continue;
      depth[f] = d;
      for(int k = 0; k < 3; ++k)
      {
        const CDT::Face_handle g = f->neighbor(k);
        if(depth.count(g))
          continue;
        (cdt.is_constrained(CDT::Edge(f, k)) ? across : level).push_back(g);
      }
    }
    level.swap(across);
  }
  for(auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
    if(depth.count(f) && depth[f] == 1)
      faces.push_back({f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()});
  return true;
}

/// PoissonComposition: the moved patch is stitched into the background that
/// stays, where the faces under its new footprint (and `margin` rings more) are
/// removed and the place it left is the base surface. The seam (the background
/// rings that moved with the relief) is solved with the graph Laplacian of the
/// stitched mesh: the moved patch's Laplacian coordinates as target inside, a
/// membrane on the outline, the relief and the background as boundary conditions.
inline Move_status compose(const Mesh_arrays& m, const Base_locator& base, const Moving_patch& patch,
                           const std::vector<char>& relief, int margin, Composed_mesh& out)
{
  const std::vector<std::array<long, 3> >& nb = base.neighbours();
  Move_status status;
  const std::size_t n = m.number_of_vertices();
  const std::size_t ncomp = patch.loops.size();
  // the background surface G: every face keeps its place; the patch's vertices are
  // replaced there by copies on the base (the place the relief leaves)
  std::vector<long> copy(n, -1);
  std::vector<Vec3> gpoints = m.points;
  for(std::size_t v : patch.vertices)
  {
    copy[v] = long(gpoints.size());
    gpoints.push_back(base.points()[v]);
  }
  auto g_vertex = [&](std::size_t v) { return copy[v] >= 0 ? std::size_t(copy[v]) : v; };

  // the faces under each component's new footprint, with what they enclose and a margin
  std::vector<std::vector<char> > hole(ncomp, std::vector<char>(m.faces.size(), 0));
  for(std::size_t i = 0; i < patch.vertices.size(); ++i)
    hole[std::size_t(patch.component[i])][patch.foot[i].face] = 1;
  std::vector<char> any_hole(m.faces.size(), 0);
  std::vector<int> owner(gpoints.size(), -1);
  std::vector<std::vector<std::size_t> > hole_loops(ncomp);
  for(std::size_t c = 0; c < ncomp; ++c)
  {
    grow_faces(m, base, hole[c], 1);
    fill_enclosed(nb, hole[c]);
    std::vector<std::vector<std::size_t> > loops;
    bool border = false, disc = false;
    // growing by whole vertex stars can leave a pinch or a notch: one more ring smooths it
    for(int extra = 0; extra < 3 && !disc && !border; ++extra)
    {
      grow_faces(m, base, hole[c], extra == 0 ? margin : 1);
      fill_enclosed(nb, hole[c]);
      disc = boundary_loops(m, nb, hole[c], loops, border) && loops.size() == 1;
    }
    if(!disc)
    {
      status.success = false;
      status.reason = border ? "the move would push the relief across the mesh boundary"
                             : "the surface under the moved relief is not a disc (it covers a hole of the mesh)";
      return status;
    }
    for(std::size_t f = 0; f < m.faces.size(); ++f)
      if(hole[c][f])
      {
        for(std::size_t v : m.faces[f])
        {
          const std::size_t g = g_vertex(v);
          if(owner[g] >= 0 && owner[g] != int(c))
          {
            status.success = false;
            status.reason = "two parts of the moved relief would overlap or touch";
            return status;
          }
          owner[g] = int(c);
        }
        any_hole[f] = 1;
      }
    for(std::size_t& v : loops.front())
      v = g_vertex(v);
    hole_loops[c] = std::move(loops.front());
  }

  // output: moved patch vertices and kept background under their input index,
  // then the copies that are still used
  out = Composed_mesh();
  const std::size_t total = gpoints.size();
  std::vector<char> used(total, 0);
  for(std::size_t f = 0; f < m.faces.size(); ++f)
  {
    if(!any_hole[f])
      for(std::size_t v : m.faces[f])
        used[g_vertex(v)] = 1;
  }
  // ids: input vertices 0..n-1 (patch vertices moved), copies n..
  std::vector<Vec3> points = gpoints;
  for(std::size_t i = 0; i < patch.vertices.size(); ++i)
  {
    points[patch.vertices[i]] = patch.position[i];
    used[patch.vertices[i]] = 1;
  }
  for(std::size_t v = 0; v < n; ++v)
    if(m.valence(v) == 0)
      used[v] = 1; // isolated input vertices stay as they are
  std::vector<std::array<std::size_t, 3> > faces;
  faces.reserve(m.faces.size() + 4 * patch.vertices.size());
  for(std::size_t f = 0; f < m.faces.size(); ++f)
    if(!any_hole[f])
      faces.push_back({g_vertex(m.faces[f][0]), g_vertex(m.faces[f][1]), g_vertex(m.faces[f][2])});
  for(std::size_t f : patch.faces)
    faces.push_back(m.faces[f]);
  const std::size_t band_begin = faces.size();
  for(std::size_t c = 0; c < ncomp; ++c)
  {
    Vec3 normal = Vec3::Zero();
    for(std::size_t i = 0; i < patch.vertices.size(); ++i)
      if(patch.component[i] == int(c))
        normal += patch.foot[i].normal;
    if(!stitch_loops(patch.loops[c], hole_loops[c], points, normal.normalized(), faces))
    {
      status.success = false;
      status.reason = "the moved relief could not be stitched to the background (its outline crosses the seam)";
      return status;
    }
  }
  for(std::size_t f = band_begin; f < faces.size(); ++f)
    for(std::size_t v : faces[f])
      used[v] = 1;

  // the stitched mesh's adjacency, for the seam solve below
  std::vector<std::vector<std::size_t> > adjacency(total);
  for(const auto& f : faces)
    for(int k = 0; k < 3; ++k)
    {
      const std::size_t a = f[std::size_t(k)], b = f[std::size_t((k + 1) % 3)];
      adjacency[a].push_back(b);
      adjacency[b].push_back(a);
    }
  for(auto& list : adjacency)
  {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  // the seam: the background part of the patch (its transition rings) between the
  // relief, kept as moved, and the background, kept as it is: 0 on the loop, 1 inside
  std::vector<int> seam(total, -1);
  for(std::size_t v : patch.vertices)
    if(!relief[v])
      seam[v] = 1;
  for(const auto& loop : patch.loops)
    for(std::size_t v : loop)
      seam[v] = 0;
  std::vector<char> pinned(total, 1);
  std::size_t free_count = 0;
  for(std::size_t v = 0; v < total; ++v)
    if(seam[v] >= 0)
    {
      pinned[v] = 0;
      ++free_count;
    }
  if(free_count > 0)
  {
    // target: the moved patch's own Laplacian coordinates inside, a membrane on the loop
    std::vector<Eigen::Triplet<double> > t;
    Eigen::MatrixXd B = Eigen::MatrixXd::Zero(Eigen::Index(total), 3);
    for(std::size_t v = 0; v < total; ++v)
    {
      if(adjacency[v].empty())
      {
        t.emplace_back(int(v), int(v), 1.);
        continue;
      }
      t.emplace_back(int(v), int(v), double(adjacency[v].size()));
      for(std::size_t w : adjacency[v])
        t.emplace_back(int(v), int(w), -1.);
      if(seam[v] > 0)
      {
        Vec3 delta = double(adjacency[v].size()) * points[v];
        for(std::size_t w : adjacency[v])
          delta -= points[w];
        B.row(Eigen::Index(v)) = delta.transpose();
      }
    }
    Sparse L(static_cast<int>(total), static_cast<int>(total));
    L.setFromTriplets(t.begin(), t.end());
    Eigen::MatrixXd X = to_matrix(points);
    Default_solver solver;
    const Solve_status s = solve_pinned(L, B, pinned, X, solver);
    if(!s.success)
    {
      status.success = false;
      status.reason = "composition: " + s.reason;
      return status;
    }
    points = to_points(X);
  }

  // compact: input order first, then the copies
  std::vector<long> new_index(total, -1);
  for(std::size_t v = 0; v < total; ++v)
    if(used[v])
    {
      new_index[v] = long(out.points.size());
      out.points.push_back(points[v]);
      out.source.push_back(v < n ? long(v) : -1);
      out.relief.push_back(v < n ? relief[v] : 0);
    }
  out.faces.reserve(faces.size());
  for(const auto& f : faces)
    out.faces.push_back({std::size_t(new_index[f[0]]), std::size_t(new_index[f[1]]), std::size_t(new_index[f[2]])});
  return status;
}

} // namespace internal
} // namespace Relief
} // namespace CGAL

#endif // CGAL_RELIEF_INTERNAL_EDITING_CORE_H
