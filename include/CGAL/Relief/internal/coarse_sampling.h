// Copyright (c) 2026 CGAL Relief contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A coarser sampling of a mesh for the low-pass of eq. (1) when the mesh is
// much finer than the filter needs: seeds whose balls of a few rings are
// disjoint, each fine vertex in the aggregate of the ball nearest to it (in
// rings), the seeds joined where their aggregates touch. A field that varies
// only on the scale of the cut-off is carried by the seeds and interpolated back.

#ifndef CGAL_RELIEF_INTERNAL_COARSE_SAMPLING_H
#define CGAL_RELIEF_INTERNAL_COARSE_SAMPLING_H

#include <CGAL/Relief/internal/mesh_arrays.h>

#include <Eigen/Cholesky>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Relief {
namespace internal {

struct Coarse_sampling
{
  static constexpr std::size_t none = std::numeric_limits<std::size_t>::max();
  /// the seeds as a mesh: their input positions, the faces of the fine mesh
  /// whose three corners belong to three aggregates (for normals), 1-rings
  /// joining seeds whose aggregates share an edge, the seeds on the fine border
  /// as border
  Mesh_arrays mesh;
  std::vector<std::size_t> seed;      // coarse vertex -> its fine vertex
  std::vector<std::size_t> aggregate; // fine vertex -> its coarse vertex (`none` when isolated)
  bool low_pass_of_means = false;     // eq. (1) filters the aggregates' mean points, not the seeds'
};

/// Aggregates of whole balls: a vertex whose `radius`-ring ball is still free
/// seeds an aggregate of that ball, then every other vertex joins the aggregate
/// it is nearest to in rings. Seeds are thus 2 `radius` + 1 to about 3 `radius`
/// rings apart and no aggregate is a sliver (a lone seed between balls gives a
/// coarse vertex with a folded face and a wrong normal). The border is seeded
/// first, so that the coarse border samples the fine one.
inline Coarse_sampling coarse_sampling(const Mesh_arrays& m, int radius)
{
  const std::size_t n = m.number_of_vertices(), none = Coarse_sampling::none;
  Coarse_sampling c;
  c.aggregate.assign(n, none);
  std::vector<int> depth(n, -1);
  std::vector<std::size_t> ball;
  // the ball of s when none of it is taken (then `ball` lists it), else false
  auto free_ball = [&](std::size_t s) {
    ball.assign(1, s);
    depth[s] = 0;
    bool free = true;
    for(std::size_t q = 0; q < ball.size() && free; ++q)
    {
      const std::size_t v = ball[q];
      if(depth[v] == radius)
        continue;
      for(std::size_t k = m.ring_begin[v]; k < m.ring_begin[v + 1]; ++k)
      {
        const std::size_t w = m.ring[k];
        if(depth[w] >= 0)
          continue;
        if(c.aggregate[w] != none)
        {
          free = false;
          break;
        }
        depth[w] = depth[v] + 1;
        ball.push_back(w);
      }
    }
    for(std::size_t v : ball)
      depth[v] = -1;
    return free;
  };
  for(int pass = 0; pass < 2; ++pass)
    for(std::size_t v = 0; v < n; ++v)
      if(m.valence(v) > 0 && c.aggregate[v] == none && (m.on_border[v] != 0) == (pass == 0) && free_ball(v))
      {
        for(std::size_t w : ball)
          c.aggregate[w] = c.seed.size();
        c.seed.push_back(v);
      }

  // every vertex left is within `radius` rings of a ball: it joins the nearest
  std::vector<std::size_t> queue;
  for(std::size_t v = 0; v < n; ++v)
    if(c.aggregate[v] != none)
      queue.push_back(v);
  for(std::size_t q = 0; q < queue.size(); ++q)
  {
    const std::size_t v = queue[q];
    for(std::size_t k = m.ring_begin[v]; k < m.ring_begin[v + 1]; ++k)
      if(c.aggregate[m.ring[k]] == none)
      {
        c.aggregate[m.ring[k]] = c.aggregate[v];
        queue.push_back(m.ring[k]);
      }
  }

  Mesh_arrays& coarse = c.mesh;
  const std::size_t nc = c.seed.size();
  coarse.points.resize(nc);
  coarse.on_border.resize(nc);
  for(std::size_t s = 0; s < nc; ++s)
  {
    coarse.points[s] = m.points[c.seed[s]];
    coarse.on_border[s] = m.on_border[c.seed[s]];
  }
  // The seeds' rings, each sorted: the fine vertices listed by aggregate, then
  // the aggregates across their edges, each once (a stamp), not a sort of every
  // fine edge's pair (two thirds of the sampling's time at 60K vertices).
  const Groups members = group_by_key(nc, [&](const auto& emit) {
    for(std::size_t v = 0; v < n; ++v)
      if(c.aggregate[v] != none)
        emit(c.aggregate[v], v);
  });
  std::vector<std::size_t> stamp(nc, none);
  coarse.ring_begin.assign(nc + 1, 0);
  for(std::size_t a = 0; a < nc; ++a)
  {
    const std::size_t first = coarse.ring.size();
    for(std::size_t q = members.begin[a]; q < members.begin[a + 1]; ++q)
    {
      const std::size_t v = members.items[q];
      for(std::size_t k = m.ring_begin[v]; k < m.ring_begin[v + 1]; ++k)
      {
        const std::size_t b = c.aggregate[m.ring[k]];
        if(b != a && stamp[b] != a)
        {
          stamp[b] = a;
          coarse.ring.push_back(b);
        }
      }
    }
    std::sort(coarse.ring.begin() + std::ptrdiff_t(first), coarse.ring.end());
    coarse.ring_begin[a + 1] = coarse.ring.size();
  }
  coarse.mean_edge_length = mean_ring_edge_length(coarse);

  // a fine face across three aggregates gives one coarse face, oriented as it is
  std::vector<std::pair<std::array<std::size_t, 3>, std::array<std::size_t, 3> > > faces;
  for(const auto& f : m.faces)
  {
    const std::array<std::size_t, 3> t = {c.aggregate[f[0]], c.aggregate[f[1]], c.aggregate[f[2]]};
    if(t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
      continue;
    std::array<std::size_t, 3> key = t;
    std::sort(key.begin(), key.end());
    faces.emplace_back(key, t);
  }
  std::sort(faces.begin(), faces.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  for(std::size_t i = 0; i < faces.size(); ++i)
    if(i == 0 || faces[i].first != faces[i - 1].first)
      coarse.faces.push_back(faces[i].second);
  return c;
}

/// The seeds on a coarse face (1), the others (0): a seed on none has no edge
/// of the sampling, so the systems on it pin such a seed.
inline std::vector<char> seeds_on_faces(const Coarse_sampling& c)
{
  std::vector<char> on_face(c.mesh.number_of_vertices(), 0);
  for(const auto& f : c.mesh.faces)
    for(std::size_t s : f)
      on_face[s] = 1;
  return on_face;
}

/// Values at the fine vertices from values at the seeds: at each vertex, a
/// least-squares linear fit in the plane orthogonal to `up(v)` to the values of
/// its seed and of the seeds around it (weights exp(-d^2 / h^2), h the coarse
/// edge length), which is exact for a field linear in position and so errs with
/// the square of the seed spacing over the field's own scale. Seeds without
/// `has_value` take no part; where the others do not span the plane, their
/// weighted mean; where none is left, `assign` is not called.
template <typename Up, typename Assign>
void fit_in_tangent_planes(const Mesh_arrays& m, const Coarse_sampling& c, const std::vector<Vec3>& coarse_values,
                           const std::vector<char>& has_value, const Up& up, const Assign& assign)
{
  const Mesh_arrays& coarse = c.mesh;
  const double h2 = std::max(coarse.mean_edge_length * coarse.mean_edge_length, 1e-300);
  for_each_index(m.number_of_vertices(), [&](std::size_t v) {
    const std::size_t a = c.aggregate[v];
    if(a == Coarse_sampling::none)
      return;
    const Vec3 normal = up(v);
    if(!(normal.squaredNorm() > 0.))
      return;
    const Vec3 t1 = normal.unitOrthogonal(), t2 = normal.cross(t1);
    Eigen::Matrix3d normal_matrix = Eigen::Matrix3d::Zero();
    Eigen::Matrix3d right = Eigen::Matrix3d::Zero(); // one column per coordinate of the value
    Vec3 mean = Vec3::Zero();
    auto add = [&](std::size_t s) {
      if(!has_value[s])
        return;
      const Vec3 d = coarse.points[s] - m.points[v];
      const double w = std::exp(-d.squaredNorm() / h2);
      const Vec3 basis(1., d.dot(t1), d.dot(t2));
      // the outer products written out (Eigen's product was a call per seed)
      for(int i = 0; i < 3; ++i)
      {
        const double weighted = w * basis[i];
        for(int j = 0; j < 3; ++j)
        {
          normal_matrix(i, j) += weighted * basis[j];
          right(i, j) += weighted * coarse_values[s][j];
        }
      }
      mean += w * coarse_values[s];
    };
    add(a);
    for(std::size_t k = coarse.ring_begin[a]; k < coarse.ring_begin[a + 1]; ++k)
      add(coarse.ring[k]);
    if(!(normal_matrix(0, 0) > 0.))
      return;
    Vec3 fitted = mean / normal_matrix(0, 0);
    // spanning the plane: the tangential moments are not degenerate against the weight
    const Eigen::LDLT<Eigen::Matrix3d> ldlt(normal_matrix);
    const double det = normal_matrix.determinant();
    const double tangential = normal_matrix(1, 1) * normal_matrix(2, 2);
    if(ldlt.info() == Eigen::Success && ldlt.isPositive() && det > 1e-6 * normal_matrix(0, 0) * tangential)
    {
      // only the fit's constant term is read: the first row of the inverse, one
      // vector solve (a 3x3 right-hand side takes Eigen's blocked path)
      const Vec3 first_row = ldlt.solve(Vec3::UnitX());
      fitted = right.transpose() * first_row;
    }
    assign(v, fitted);
  });
}

/// Unit normals at the fine vertices from unit normals at the seeds (see
/// fit_in_tangent_planes(), in the plane of the seed's normal); where no seed
/// has a normal, `fallback`. The vertices set in `keep`, when given, take
/// `fallback` without a fit (eq. (3) fits its unreliable vertices only).
inline std::vector<Vec3> interpolated_normals(const Mesh_arrays& m, const Coarse_sampling& c,
                                              const std::vector<Vec3>& coarse_normals,
                                              const std::vector<Vec3>& fallback,
                                              const std::vector<char>* keep = nullptr)
{
  std::vector<char> has_normal(coarse_normals.size());
  for(std::size_t s = 0; s < coarse_normals.size(); ++s)
    has_normal[s] = coarse_normals[s].squaredNorm() > 0.;
  std::vector<Vec3> out = fallback;
  fit_in_tangent_planes(
    m, c, coarse_normals, has_normal,
    [&](std::size_t v) {
      if(keep != nullptr && (*keep)[v])
        return Vec3(Vec3::Zero()); // no plane: no fit
      const std::size_t a = c.aggregate[v];
      return has_normal[a] ? coarse_normals[a] : fallback[v];
    },
    [&](std::size_t v, const Vec3& fitted) {
      if(fitted.squaredNorm() > 0.)
        out[v] = fitted.normalized();
    });
  return out;
}

} // namespace internal
} // namespace Relief
} // namespace CGAL

#endif // CGAL_RELIEF_INTERNAL_COARSE_SAMPLING_H
