// Copyright (c) 2026 CGAL Relief contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Synthetic reliefs with known ground truth: a smooth base surface (plane,
// cylinder patch, sphere cap, saddle, waves) carrying a relief (disc, ring,
// strokes, overlapping domes), raised or lowered, on a regular or irregular
// triangulation. Used by the tests, the evaluation program and `relief_generate`.

#ifndef CGAL_RELIEF_SYNTHETIC_RELIEF_H
#define CGAL_RELIEF_SYNTHETIC_RELIEF_H

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace Relief_synthetic {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;
using Mesh = CGAL::Surface_mesh<Point>;

enum class Base { plane, cylinder, sphere, saddle, waves };
enum class Shape { disc, ring, strokes, domes };

inline const std::vector<Base>& all_bases()
{
  static const std::vector<Base> b = {Base::plane, Base::cylinder, Base::sphere, Base::saddle, Base::waves};
  return b;
}
inline const std::vector<Shape>& all_shapes()
{
  static const std::vector<Shape> s = {Shape::disc, Shape::ring, Shape::strokes, Shape::domes};
  return s;
}
inline std::string name(Base b)
{
  switch(b)
  {
    case Base::plane: return "plane";
    case Base::cylinder: return "cylinder";
    case Base::sphere: return "sphere";
    case Base::saddle: return "saddle";
    default: return "waves";
  }
}
inline std::string name(Shape s)
{
  switch(s)
  {
    case Shape::disc: return "disc";
    case Shape::ring: return "ring";
    case Shape::strokes: return "strokes";
    default: return "domes";
  }
}

struct Case
{
  Base base = Base::plane;
  Shape shape = Shape::disc;
  bool lowered = false;
  bool irregular = true;
  int resolution = 150;        // samples along each side of the parameter square
  double relief_height = 0.08; // the parameter square is [-1, 1]^2
  unsigned seed = 1;

  std::string label() const
  {
    return name(base) + "/" + name(shape) + (lowered ? "/lowered" : "/raised") + (irregular ? "/irregular" : "/regular");
  }
};

struct Ground_truth
{
  Mesh mesh;                       // the relief mesh
  Mesh base;                       // the true base, same connectivity
  std::vector<double> height;      // signed true height of each vertex over the base
  std::vector<int> label;          // 1 relief, 0 background, -1 low slope (left out of IoU)
  double relief_height = 0.;       // largest |height|
};

namespace detail {

inline double smoothstep(double t)
{
  t = std::min(1., std::max(0., t));
  return t * t * (3. - 2. * t);
}

inline double segment_distance(double u, double v, double ax, double ay, double bx, double by)
{
  const double dx = bx - ax, dy = by - ay;
  const double t = std::min(1., std::max(0., ((u - ax) * dx + (v - ay) * dy) / (dx * dx + dy * dy)));
  return std::hypot(u - ax - t * dx, v - ay - t * dy);
}

// Relief profile in [0, 1] and the height of the feature that dominates there
// (for the slope exclusion of the IoU: "below 30% of the relief's height").
inline void profile(Shape s, double u, double v, double& r, double& local_top)
{
  local_top = 1.;
  switch(s)
  {
    case Shape::disc:
      r = smoothstep((0.45 - std::hypot(u - 0.1, v + 0.05)) / 0.12);
      return;
    case Shape::ring:
    {
      const double d = std::hypot(u + 0.05, v - 0.05);
      r = std::min(smoothstep((0.6 - d) / 0.09), smoothstep((d - 0.25) / 0.09));
      return;
    }
    case Shape::strokes:
    {
      // a letter-like "Z", a bar and a hook, strokes 0.12 wide with 0.06 slopes
      static const double seg[][4] = {{-0.7, 0.45, -0.25, 0.45}, {-0.25, 0.45, -0.7, -0.4}, {-0.7, -0.4, -0.25, -0.4},
                                      {0.05, 0.5, 0.05, -0.45}, {0.35, 0.5, 0.6, 0.5}, {0.6, 0.5, 0.6, -0.2},
                                      {0.6, -0.2, 0.35, -0.45}};
      double d = 1e9;
      for(const auto& sg : seg)
        d = std::min(d, segment_distance(u, v, sg[0], sg[1], sg[2], sg[3]));
      r = smoothstep((0.06 + 0.06 - d) / 0.06);
      return;
    }
    default:
    {
      // overlapping domes of different heights
      static const double dome[][4] = {{-0.25, -0.1, 0.38, 1.0}, {0.2, 0.15, 0.32, 0.7}, {0.05, -0.4, 0.25, 0.45},
                                       {0.45, -0.25, 0.2, 0.6}};
      r = 0.;
      for(const auto& d : dome)
      {
        const double q = std::hypot(u - d[0], v - d[1]) / d[2];
        const double val = q < 1. ? d[3] * std::pow(1. - q * q, 1.5) : 0.;
        if(val > r)
        {
          r = val;
          local_top = d[3];
        }
      }
      return;
    }
  }
}

inline void embed(Base b, double u, double v, Kernel::Point_3& p, Kernel::Vector_3& n)
{
  switch(b)
  {
    case Base::plane:
      p = Point(u, v, 0.);
      n = Vector(0., 0., 1.);
      return;
    case Base::cylinder:
    {
      const double R = 1.5, t = u / R;
      p = Point(R * std::sin(t), v, R * std::cos(t) - R);
      n = Vector(std::sin(t), 0., std::cos(t));
      return;
    }
    case Base::sphere:
    {
      const double R = 2.;
      Vector d(u, v, R);
      d = d / std::sqrt(d.squared_length());
      p = Point(R * d.x(), R * d.y(), R * d.z() - R);
      n = d;
      return;
    }
    case Base::saddle:
    {
      const double c = 0.25;
      p = Point(u, v, c * (u * u - v * v));
      Vector g(-2. * c * u, 2. * c * v, 1.);
      n = g / std::sqrt(g.squared_length());
      return;
    }
    default:
    {
      const double a = 0.15, ku = 0.45 * M_PI, kv = 0.35 * M_PI;
      p = Point(u, v, a * std::sin(ku * u) * std::cos(kv * v));
      Vector g(-a * ku * std::cos(ku * u) * std::cos(kv * v), a * kv * std::sin(ku * u) * std::sin(kv * v), 1.);
      n = g / std::sqrt(g.squared_length());
      return;
    }
  }
}

} // namespace detail

/// Builds the case. Throws std::invalid_argument for a resolution below 8.
inline Ground_truth generate(const Case& c)
{
  if(c.resolution < 8)
    throw std::invalid_argument("resolution must be at least 8");
  const int N = c.resolution;
  const double step = 2. / double(N - 1);
  std::mt19937 rng(c.seed);
  std::uniform_real_distribution<double> jitter(-0.4 * step, 0.4 * step);

  std::vector<std::array<double, 2> > uv;
  uv.reserve(std::size_t(N) * std::size_t(N));
  for(int j = 0; j < N; ++j)
    for(int i = 0; i < N; ++i)
    {
      double u = -1. + i * step, v = -1. + j * step;
      if(c.irregular)
      {
        const bool bu = (i == 0 || i == N - 1), bv = (j == 0 || j == N - 1);
        if(!bu && !(bv && (i == 1 || i == N - 2)))
          u += jitter(rng);
        if(!bv && !(bu && (j == 1 || j == N - 2)))
          v += jitter(rng);
      }
      uv.push_back({u, v});
    }

  std::vector<std::array<std::size_t, 3> > tris;
  if(c.irregular)
  {
    using K2 = CGAL::Exact_predicates_inexact_constructions_kernel;
    using Vb = CGAL::Triangulation_vertex_base_with_info_2<std::size_t, K2>;
    using Tds = CGAL::Triangulation_data_structure_2<Vb>;
    using DT = CGAL::Delaunay_triangulation_2<K2, Tds>;
    std::vector<std::pair<K2::Point_2, std::size_t> > pts;
    for(std::size_t k = 0; k < uv.size(); ++k)
      pts.emplace_back(K2::Point_2(uv[k][0], uv[k][1]), k);
    DT dt(pts.begin(), pts.end());
    for(auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f)
    {
      std::array<std::size_t, 3> t = {f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()};
      // skip the flat slivers the hull can create along the square's sides
      const auto& a = uv[t[0]];
      const auto& b = uv[t[1]];
      const auto& d = uv[t[2]];
      const double area = 0.5 * ((b[0] - a[0]) * (d[1] - a[1]) - (b[1] - a[1]) * (d[0] - a[0]));
      if(std::abs(area) > 1e-3 * step * step)
        tris.push_back(t);
    }
  }
  else
  {
    for(int j = 0; j + 1 < N; ++j)
      for(int i = 0; i + 1 < N; ++i)
      {
        const std::size_t a = std::size_t(j * N + i), b = a + 1, d = a + std::size_t(N), e = d + 1;
        if((i + j) % 2 == 0)
        {
          tris.push_back({a, b, e});
          tris.push_back({a, e, d});
        }
        else
        {
          tris.push_back({a, b, d});
          tris.push_back({b, e, d});
        }
      }
  }

  Ground_truth g;
  const double sign = c.lowered ? -1. : 1.;
  std::vector<Mesh::Vertex_index> vm, vb;
  for(const auto& q : uv)
  {
    Point p;
    Vector n;
    detail::embed(c.base, q[0], q[1], p, n);
    double r, top;
    detail::profile(c.shape, q[0], q[1], r, top);
    const double h = sign * c.relief_height * r;
    vm.push_back(g.mesh.add_vertex(p + h * n));
    vb.push_back(g.base.add_vertex(p));
    g.height.push_back(h);
    g.label.push_back(r <= 0. ? 0 : (r >= 0.3 * top ? 1 : -1));
    g.relief_height = std::max(g.relief_height, std::abs(h));
  }
  for(const auto& t : tris)
  {
    g.mesh.add_face(vm[t[0]], vm[t[1]], vm[t[2]]);
    g.base.add_face(vb[t[0]], vb[t[1]], vb[t[2]]);
  }
  return g;
}

} // namespace Relief_synthetic

#endif // CGAL_RELIEF_SYNTHETIC_RELIEF_H
