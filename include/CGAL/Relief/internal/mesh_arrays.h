// Copyright (c) 2026 CGAL Relief contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Every stage works on a compact indexed copy of the face graph (positions,
// triangles, 1-rings): one conversion per call instead of property-map lookups
// in inner loops, and the numerical code stays independent of the graph model.

#ifndef CGAL_RELIEF_INTERNAL_MESH_ARRAYS_H
#define CGAL_RELIEF_INTERNAL_MESH_ARRAYS_H

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/Dynamic_property_map.h>
#include <CGAL/number_utils.h>

#include <Eigen/Core>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>
#endif

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Relief {
namespace internal {

using Vec3 = Eigen::Vector3d;

/// Runs f(0) ... f(n - 1), in parallel when CGAL is linked with TBB (the calls
/// must be independent), at least `grain` calls per task.
template <typename F>
void for_each_index(std::size_t n, const F& f, std::size_t grain = 1024)
{
#ifdef CGAL_LINKED_WITH_TBB
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, grain), [&](const tbb::blocked_range<std::size_t>& r) {
    for(std::size_t i = r.begin(); i != r.end(); ++i)
      f(i);
  });
#else
  for(std::size_t i = 0; i < n; ++i)
    f(i);
#endif
}

/// A `Scratch` for each thread that asks for one (`local()`), made by `make`
/// the first time and kept for the thread's later calls.
template <typename Scratch>
class Thread_scratch
{
public:
  template <typename Make>
  explicit Thread_scratch(const Make& make)
#ifdef CGAL_LINKED_WITH_TBB
    : m_scratch(make)
#else
    : m_scratch(make())
#endif
  {}
  Scratch& local()
  {
#ifdef CGAL_LINKED_WITH_TBB
    return m_scratch.local();
#else
    return m_scratch;
#endif
  }

private:
#ifdef CGAL_LINKED_WITH_TBB
  tbb::enumerable_thread_specific<Scratch> m_scratch;
#else
  Scratch m_scratch;
#endif
};

/// Runs `f` and `g`, on two threads when TBB is there.
template <typename F, typename G>
void run_side_by_side(const F& f, const G& g)
{
#ifdef CGAL_LINKED_WITH_TBB
  tbb::parallel_invoke(f, g);
#else
  f();
  g();
#endif
}

/// Items grouped by key, each group in the order the pairs came (a counting
/// sort): the items of key k are items[begin[k] .. begin[k + 1]).
struct Groups
{
  std::vector<std::size_t> begin, items;
};

/// The groups of the (key, item) pairs that `for_each_pair(emit)` passes to
/// `emit(key, item)`, keys below `keys`; it is called twice, with the same pairs.
template <typename ForEachPair>
Groups group_by_key(std::size_t keys, const ForEachPair& for_each_pair)
{
  Groups g;
  g.begin.assign(keys + 1, 0);
  for_each_pair([&](std::size_t key, std::size_t) { ++g.begin[key + 1]; });
  for(std::size_t k = 0; k < keys; ++k)
    g.begin[k + 1] += g.begin[k];
  g.items.resize(g.begin[keys]);
  std::vector<std::size_t> next(g.begin.begin(), g.begin.end() - 1);
  for_each_pair([&](std::size_t key, std::size_t item) { g.items[next[key]++] = item; });
  return g;
}

struct Mesh_arrays
{
  std::vector<Vec3> points;
  std::vector<std::array<std::size_t, 3> > faces;
  // 1-ring of vertex i: ring[ring_begin[i] .. ring_begin[i+1])
  std::vector<std::size_t> ring_begin;
  std::vector<std::size_t> ring;
  std::vector<char> on_border;
  double mean_edge_length = 0.;

  std::size_t number_of_vertices() const { return points.size(); }
  std::size_t valence(std::size_t i) const { return ring_begin[i + 1] - ring_begin[i]; }
  bool has_border() const { return std::find(on_border.begin(), on_border.end(), 1) != on_border.end(); }
  /// the vertices that belong to a face: isolated ones (and those outside a
  /// region of interest) take part in no system and no statistic
  std::size_t number_of_used_vertices() const
  {
    std::size_t used = 0;
    for(std::size_t i = 0; i < number_of_vertices(); ++i)
      used += valence(i) > 0;
    return used;
  }
};

/// Maps the vertices of a face graph to 0..n-1 in the order of `vertices(g)`.
template <typename Graph>
class Vertex_numbering
{
public:
  using vertex_descriptor = typename boost::graph_traits<Graph>::vertex_descriptor;
  using Index_map = typename boost::property_map<Graph, CGAL::dynamic_vertex_property_t<std::size_t> >::const_type;

  explicit Vertex_numbering(const Graph& g)
    : m_index(get(CGAL::dynamic_vertex_property_t<std::size_t>(), g))
  {
    m_vertices.reserve(num_vertices(g));
    for(vertex_descriptor v : vertices(g))
    {
      put(m_index, v, m_vertices.size());
      m_vertices.push_back(v);
    }
  }

  std::size_t size() const { return m_vertices.size(); }
  std::size_t operator()(vertex_descriptor v) const { return get(m_index, v); }
  vertex_descriptor operator[](std::size_t i) const { return m_vertices[i]; }
  const std::vector<vertex_descriptor>& descriptors() const { return m_vertices; }

private:
  Index_map m_index;
  std::vector<vertex_descriptor> m_vertices;
};

/// The mean length of the edges that the 1-rings give, each counted once.
inline double mean_ring_edge_length(const Mesh_arrays& m)
{
  double total = 0.;
  std::size_t count = 0;
  for(std::size_t i = 0; i < m.number_of_vertices(); ++i)
    for(std::size_t k = m.ring_begin[i]; k < m.ring_begin[i + 1]; ++k)
      if(m.ring[k] > i)
      {
        total += (m.points[m.ring[k]] - m.points[i]).norm();
        ++count;
      }
  return count > 0 ? total / double(count) : 0.;
}

inline void build_rings(Mesh_arrays& m)
{
  const std::size_t n = m.points.size();
  // Every corner lists its two neighbours in one flat array, a slice per
  // vertex, each slice then sorted and made unique in place: a vector per
  // vertex cost a million allocations (1.2 s at a million vertices, 0.5 s now).
  std::vector<std::size_t> begin(n + 1, 0);
  for(const auto& f : m.faces)
    for(std::size_t v : f)
      begin[v + 1] += 2;
  for(std::size_t i = 0; i < n; ++i)
    begin[i + 1] += begin[i];
  std::vector<std::size_t> listed(begin[n]);
  {
    std::vector<std::size_t> next(begin.begin(), begin.end() - 1);
    for(const auto& f : m.faces)
      for(int k = 0; k < 3; ++k)
      {
        listed[next[f[k]]++] = f[(k + 1) % 3];
        listed[next[f[k]]++] = f[(k + 2) % 3];
      }
  }
  std::vector<std::size_t> distinct(n, 0);
  for_each_index(n, [&](std::size_t i) {
    const auto first = listed.begin() + std::ptrdiff_t(begin[i]), last = listed.begin() + std::ptrdiff_t(begin[i + 1]);
    std::sort(first, last);
    distinct[i] = std::size_t(std::unique(first, last) - first);
  });
  m.ring_begin.assign(n + 1, 0);
  for(std::size_t i = 0; i < n; ++i)
    m.ring_begin[i + 1] = m.ring_begin[i] + distinct[i];
  m.ring.resize(m.ring_begin[n]);
  for_each_index(n, [&](std::size_t i) {
    std::copy_n(listed.begin() + std::ptrdiff_t(begin[i]), distinct[i],
                m.ring.begin() + std::ptrdiff_t(m.ring_begin[i]));
  });
  m.mean_edge_length = mean_ring_edge_length(m);
}

/// A CGAL point or vector in double coordinates (a point before any move of
/// the arrays, see move_near_origin()).
template <typename PointOrVector>
Vec3 to_vec3(const PointOrVector& p)
{
  return Vec3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
}

/// Copies a triangle face graph into arrays. Throws std::invalid_argument on a
/// face that is not a triangle or a coordinate that is not finite.
template <typename Graph, typename VertexPointMap>
Mesh_arrays make_mesh_arrays(const Graph& g, VertexPointMap vpm, const Vertex_numbering<Graph>& number)
{
  using halfedge_descriptor = typename boost::graph_traits<Graph>::halfedge_descriptor;
  using face_descriptor = typename boost::graph_traits<Graph>::face_descriptor;

  Mesh_arrays m;
  m.points.reserve(number.size());
  m.on_border.assign(number.size(), 0);
  for(std::size_t i = 0; i < number.size(); ++i)
  {
    const auto& p = get(vpm, number[i]);
    const Vec3 q = to_vec3(p);
    if(!std::isfinite(q.x()) || !std::isfinite(q.y()) || !std::isfinite(q.z()))
      throw std::invalid_argument("vertex " + std::to_string(i) + " has a coordinate that is not finite");
    m.points.push_back(q);
  }
  m.faces.reserve(num_faces(g));
  for(face_descriptor f : faces(g))
  {
    halfedge_descriptor h = halfedge(f, g);
    if(next(next(next(h, g), g), g) != h)
      throw std::invalid_argument("the mesh has a face that is not a triangle");
    m.faces.push_back({number(source(h, g)), number(target(h, g)), number(target(next(h, g), g))});
  }
  for(halfedge_descriptor h : halfedges(g))
    if(is_border(h, g))
    {
      m.on_border[number(source(h, g))] = 1;
      m.on_border[number(target(h, g))] = 1;
    }
  build_rings(m);
  if(!m.faces.empty() && !(m.mean_edge_length > 0.))
  {
    const bool distinct = std::any_of(m.faces.begin(), m.faces.end(), [&](const std::array<std::size_t, 3>& t) {
      return m.points[t[0]] != m.points[t[1]] || m.points[t[0]] != m.points[t[2]];
    });
    throw std::invalid_argument(distinct ? "the coordinates are too small for double precision: every squared "
                                           "edge length vanishes (scale the mesh up)"
                                         : "all vertices of the faces coincide");
  }
  // Normals and areas are squared again (the fourth power of the size): at
  // coordinates of about 1e77 that overflows, below about 1e-75 it vanishes,
  // and every normal would be lost.
  bool has_area = false, has_cross_product = false;
  for(const auto& t : m.faces)
  {
    const Vec3 cross = (m.points[t[1]] - m.points[t[0]]).cross(m.points[t[2]] - m.points[t[0]]);
    const double squared = cross.squaredNorm();
    if(!std::isfinite(squared))
      throw std::invalid_argument("the coordinates are too large for double precision: a face's squared area "
                                  "overflows (scale the mesh down)");
    has_area = has_area || squared > 0.;
    has_cross_product = has_cross_product || cross != Vec3::Zero();
  }
  if(!m.faces.empty() && !has_area)
    throw std::invalid_argument(has_cross_product ? "the coordinates are too small for double precision: every "
                                                    "face's squared area vanishes (scale the mesh up)"
                                                  : "every face has zero area");
  // The extent enters squared again too (squared heights and distances summed
  // and squared): one vertex 1e123 away from faces of unit size turned every
  // height into NaN although each face's squared area was finite.
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max()), hi = -lo;
  for(const auto& t : m.faces)
    for(std::size_t v : t)
    {
      lo = lo.cwiseMin(m.points[v]);
      hi = hi.cwiseMax(m.points[v]);
    }
  const double squared_extent = (hi - lo).squaredNorm();
  if(!m.faces.empty() && !std::isfinite(squared_extent * squared_extent))
    throw std::invalid_argument("the coordinates are too large for double precision: the bounding box's squared "
                                "diagonal squared overflows (scale the mesh down)");
  return m;
}

/// Moves the arrays by minus the centre of the bounding box of the vertices on
/// faces, and returns that centre, when the mesh lies farther from the origin
/// than its own size; else returns zero and moves nothing, so that the results
/// of a mesh near the origin keep their bits. The systems solve for positions,
/// whose rounding grows with their magnitude, while the geometry only depends
/// on differences: a dome of 900 vertices 3e8 of its diagonals from the origin
/// lost 3 of its 276 relief vertices, and its heights were off by 0.14% of the
/// relief height at 1e8. Near the centre, the difference of two coordinates of
/// the same sign within a factor of two of each other is exact.
inline Vec3 move_near_origin(Mesh_arrays& m)
{
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max()), hi = -lo;
  for(std::size_t i = 0; i < m.number_of_vertices(); ++i)
    if(m.valence(i) > 0)
    {
      lo = lo.cwiseMin(m.points[i]);
      hi = hi.cwiseMax(m.points[i]);
    }
  if(!(lo.x() <= hi.x()))
    return Vec3::Zero();
  const Vec3 centre = 0.5 * lo + 0.5 * hi;
  if(!(centre.norm() > (hi - lo).norm()))
    return Vec3::Zero();
  for(Vec3& p : m.points)
    p -= centre;
  return centre;
}

/// Grows (or, with `grow == false`, shrinks) a vertex set by `rings` 1-rings.
/// Ring by ring from the front only: the extraction grows sets by a dozen rings
/// on meshes of a million vertices, where a pass over every vertex per ring
/// cost more than the front itself.
inline std::vector<char> dilate(const Mesh_arrays& m, std::vector<char> set, int rings, bool grow = true)
{
  const char inside = grow ? 1 : 0;
  std::vector<std::size_t> front, next;
  for(std::size_t i = 0; i < set.size() && rings > 0; ++i)
    if(set[i] == inside)
      for(std::size_t k = m.ring_begin[i]; k < m.ring_begin[i + 1]; ++k)
        if(set[m.ring[k]] != inside)
        {
          front.push_back(i);
          break;
        }
  for(int r = 0; r < rings && !front.empty(); ++r)
  {
    next.clear();
    for(std::size_t i : front)
      for(std::size_t k = m.ring_begin[i]; k < m.ring_begin[i + 1]; ++k)
      {
        const std::size_t j = m.ring[k];
        if(set[j] != inside)
        {
          set[j] = inside;
          next.push_back(j);
        }
      }
    front.swap(next);
  }
  return set;
}

inline Vec3 face_normal(const Mesh_arrays& m, const std::vector<Vec3>& pts, std::size_t f)
{
  const auto& t = m.faces[f];
  return (pts[t[1]] - pts[t[0]]).cross(pts[t[2]] - pts[t[0]]);
}

/// Scales every nonzero vector to unit length.
inline void normalize_each(std::vector<Vec3>& vectors)
{
  for(Vec3& v : vectors)
  {
    const double l = v.norm();
    if(l > 0.)
      v /= l;
  }
}

/// Area-weighted vertex normals of the surface with positions `pts`.
inline std::vector<Vec3> vertex_normals(const Mesh_arrays& m, const std::vector<Vec3>& pts)
{
  std::vector<Vec3> nrm(pts.size(), Vec3::Zero());
  for(std::size_t f = 0; f < m.faces.size(); ++f)
  {
    const Vec3 fn = face_normal(m, pts, f);
    for(std::size_t v : m.faces[f])
      nrm[v] += fn;
  }
  normalize_each(nrm);
  return nrm;
}

/// Vertex normals with the weights of N. Max ("Weights for computing vertex
/// normals from facet normals", 1999): each corner's cross product over the
/// squared lengths of its two edges. They are exact at the vertices of a sphere
/// whatever the sampling, where area weights err to first order on irregular
/// meshes (0.9 degrees on average on the jittered unit sphere of the evaluation).
inline std::vector<Vec3> max_weighted_vertex_normals(const Mesh_arrays& m, const std::vector<Vec3>& pts)
{
  std::vector<Vec3> nrm(pts.size(), Vec3::Zero());
  for(const auto& f : m.faces)
    for(std::size_t k = 0; k < 3; ++k)
    {
      const std::size_t a = f[k];
      const Vec3 e1 = pts[f[(k + 1) % 3]] - pts[a], e2 = pts[f[(k + 2) % 3]] - pts[a];
      const double d = e1.squaredNorm() * e2.squaredNorm();
      if(d > 0.)
        nrm[a] += e1.cross(e2) / d;
    }
  normalize_each(nrm);
  return nrm;
}

/// Diagonal of the axis-aligned bounding box: the length unit of scale-free defaults.
inline double bounding_box_diagonal(const std::vector<Vec3>& pts)
{
  if(pts.empty())
    return 0.;
  Vec3 lo = pts.front(), hi = pts.front();
  for(const Vec3& p : pts)
  {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return (hi - lo).norm();
}

/// The arrays of the part of `m` made of the faces whose three vertices are in
/// `region`; the other vertices stay, isolated (valence 0), so that indices do
/// not change. An edge of a single kept face is on the border.
inline Mesh_arrays restrict_to_region(const Mesh_arrays& m, const std::vector<char>& region)
{
  Mesh_arrays r;
  r.points = m.points;
  for(const auto& f : m.faces)
    if(region[f[0]] && region[f[1]] && region[f[2]])
      r.faces.push_back(f);
  std::vector<std::pair<std::size_t, std::size_t> > edges;
  edges.reserve(3 * r.faces.size());
  for(const auto& f : r.faces)
    for(int k = 0; k < 3; ++k)
      edges.emplace_back(std::min(f[k], f[(k + 1) % 3]), std::max(f[k], f[(k + 1) % 3]));
  std::sort(edges.begin(), edges.end());
  r.on_border.assign(m.points.size(), 0);
  for(std::size_t k = 0; k < edges.size();)
  {
    std::size_t e = k;
    while(e < edges.size() && edges[e] == edges[k])
      ++e;
    if(e - k == 1)
      r.on_border[edges[k].first] = r.on_border[edges[k].second] = 1;
    k = e;
  }
  build_rings(r);
  return r;
}

/// The vertices of `m` within `rings` rings of `set` and the faces among them,
/// numbered in the order of `m` (vertices and faces), so that the rings are
/// sorted as in `m` and every sum over them runs in the same order. The
/// vertices inside `rings - 1` rings keep their whole rings and fans; the
/// border and the mean edge length are those of `m`.
struct Submesh
{
  Mesh_arrays arrays;
  std::vector<std::size_t> vertex; // the index in `m` of each vertex

  Submesh(const Mesh_arrays& m, const std::vector<char>& set, int rings)
  {
    const std::vector<char> kept = dilate(m, set, rings);
    std::vector<std::size_t> local(m.number_of_vertices(), std::numeric_limits<std::size_t>::max());
    for(std::size_t i = 0; i < kept.size(); ++i)
      if(kept[i])
      {
        local[i] = vertex.size();
        vertex.push_back(i);
        arrays.points.push_back(m.points[i]);
        arrays.on_border.push_back(m.on_border[i]);
      }
    for(const auto& f : m.faces)
      if(kept[f[0]] && kept[f[1]] && kept[f[2]])
        arrays.faces.push_back({local[f[0]], local[f[1]], local[f[2]]});
    build_rings(arrays);
    arrays.mean_edge_length = m.mean_edge_length;
  }

  /// the values of `full` (one per vertex of `m`) on the submesh
  template <typename T>
  std::vector<T> gather(const std::vector<T>& full) const
  {
    std::vector<T> part(vertex.size());
    for(std::size_t k = 0; k < vertex.size(); ++k)
      part[k] = full[vertex[k]];
    return part;
  }
  /// writes `part` (one value per vertex of the submesh) into `full`
  template <typename T>
  void scatter(const std::vector<T>& part, std::vector<T>& full) const
  {
    for(std::size_t k = 0; k < vertex.size(); ++k)
      full[vertex[k]] = part[k];
  }
};

/// Connected components of the vertices in `set` along mesh edges: 0 outside
/// the set, then 1, 2, ... by decreasing vertex count (ties by first vertex).
inline std::vector<int> connected_components(const Mesh_arrays& m, const std::vector<char>& set, int* count = nullptr)
{
  const std::size_t n = m.number_of_vertices();
  std::vector<int> id(n, 0);
  std::vector<std::size_t> sizes, stack;
  for(std::size_t s = 0; s < n; ++s)
  {
    if(!set[s] || id[s] != 0)
      continue;
    const int c = int(sizes.size()) + 1;
    std::size_t size = 0;
    stack.assign(1, s);
    id[s] = c;
    while(!stack.empty())
    {
      const std::size_t i = stack.back();
      stack.pop_back();
      ++size;
      for(std::size_t k = m.ring_begin[i]; k < m.ring_begin[i + 1]; ++k)
        if(set[m.ring[k]] && id[m.ring[k]] == 0)
        {
          id[m.ring[k]] = c;
          stack.push_back(m.ring[k]);
        }
    }
    sizes.push_back(size);
  }
  std::vector<int> order(sizes.size());
  for(std::size_t k = 0; k < order.size(); ++k)
    order[k] = int(k);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return sizes[std::size_t(a)] > sizes[std::size_t(b)]; });
  std::vector<int> rank(sizes.size());
  for(std::size_t k = 0; k < order.size(); ++k)
    rank[std::size_t(order[k])] = int(k) + 1;
  for(int& c : id)
    if(c != 0)
      c = rank[std::size_t(c - 1)];
  if(count != nullptr)
    *count = int(sizes.size());
  return id;
}

} // namespace internal
} // namespace Relief
} // namespace CGAL

#endif // CGAL_RELIEF_INTERNAL_MESH_ARRAYS_H
