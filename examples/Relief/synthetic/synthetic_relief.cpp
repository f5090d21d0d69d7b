// Copyright (c) 2026 CGAL Relief contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The generator of synthetic_relief.h.

#include "synthetic/synthetic_relief.h"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/convex_hull_3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <random>

namespace Relief_synthetic {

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
inline void profile(Shape s, double u, double v, double& r, double& local_top, int& component)
{
  local_top = 1.;
  component = 1;
  switch(s)
  {
    case Shape::none:
      r = 0.;
      return;
    case Shape::edge:
      // a disc whose centre is 0.15 inside the boundary u = 1: the boundary cuts it
      r = smoothstep((0.4 - std::hypot(u - 0.85, v - 0.1)) / 0.1);
      return;
    case Shape::several:
    {
      // four separate reliefs at least 0.2 apart: a disc, a dome, a bar and a ring
      const double disc = smoothstep((0.25 - std::hypot(u + 0.5, v + 0.45)) / 0.08);
      const double q = std::hypot(u - 0.45, v - 0.45) / 0.3;
      const double dome = q < 1. ? 0.7 * std::pow(1. - q * q, 1.5) : 0.;
      const double bar = smoothstep((0.1 - segment_distance(u, v, -0.7, 0.45, -0.05, 0.45)) / 0.06);
      const double d = std::hypot(u - 0.45, v + 0.4);
      const double ring = std::min(smoothstep((0.35 - d) / 0.07), smoothstep((d - 0.15) / 0.07));
      const double values[4] = {disc, dome, bar, ring};
      r = 0.;
      for(int k = 0; k < 4; ++k)
        if(values[k] > r)
        {
          r = values[k];
          component = k + 1;
        }
      local_top = component == 2 ? 0.7 : 1.;
      return;
    }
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

inline int number_of_components(Shape s)
{
  return s == Shape::none ? 0 : (s == Shape::several ? 4 : 1);
}

/// A texture in [-1, 1] of wavelength `wavelength` at a base point: a product of
/// cosines, or smooth value noise from a hashed lattice of half that spacing.
inline double texture(const Point& p, double wavelength, bool random, unsigned seed)
{
  if(!random)
  {
    const double k = 2. * M_PI / wavelength;
    return std::cos(k * p.x()) * std::cos(k * p.y()) * std::cos(k * p.z());
  }
  const double cell = 0.5 * wavelength;
  const double x[3] = {p.x() / cell, p.y() / cell, p.z() / cell};
  long base[3];
  double w[3];
  for(int a = 0; a < 3; ++a)
  {
    base[a] = long(std::floor(x[a]));
    w[a] = smoothstep(x[a] - double(base[a]));
  }
  auto lattice = [&](long i, long j, long k) {
    unsigned long h = (unsigned long)(i) * 73856093ul ^ (unsigned long)(j) * 19349663ul ^ (unsigned long)(k) * 83492791ul ^
                      (unsigned long)(seed) * 2654435761ul;
    h ^= h >> 13;
    h *= 0x5bd1e995ul;
    h ^= h >> 15;
    return 2. * double(h % 100000ul) / 99999. - 1.;
  };
  double value = 0.;
  for(int c = 0; c < 8; ++c)
  {
    const int di = c & 1, dj = (c >> 1) & 1, dk = (c >> 2) & 1;
    const double weight = (di ? w[0] : 1. - w[0]) * (dj ? w[1] : 1. - w[1]) * (dk ? w[2] : 1. - w[2]);
    value += weight * lattice(base[0] + di, base[1] + dj, base[2] + dk);
  }
  return value;
}

// Reliefs on the closed unit sphere: (direction, angular radius, relative height).
// Six separate discs and domes, at least 0.4 rad apart.
inline void sphere_profile(const Vector& d, double& r, double& local_top, int& component)
{
  static const double feature[][5] = {{0., 0., 1., 0.45, 1.},  {1., 0., 0., 0.35, 0.8},   {-1., 0., 0., 0.4, 1.},
                                      {0., 1., 0., 0.3, 0.6}, {0., -1., 0.2, 0.35, 1.}, {0., 0., -1., 0.5, 0.7}};
  r = 0.;
  local_top = 1.;
  component = 0;
  for(int k = 0; k < 6; ++k)
  {
    const Vector a(feature[k][0], feature[k][1], feature[k][2]);
    const double angle = std::acos(std::max(-1., std::min(1., d * a / std::sqrt(a.squared_length()))));
    double val;
    if(k % 2 == 0) // a disc with a smooth slope
      val = feature[k][4] * smoothstep((feature[k][3] - angle) / 0.1);
    else // a dome
    {
      const double q = angle / feature[k][3];
      val = q < 1. ? feature[k][4] * std::pow(1. - q * q, 1.5) : 0.;
    }
    if(val > r)
    {
      r = val;
      local_top = feature[k][4];
      component = k + 1;
    }
  }
}

// Adds a vertex of the relief mesh and of the true base, with its truth, the
// texture along the base normal and the scan noise on the position.
class Vertex_maker
{
public:
  Vertex_maker(const Case& c, double step, Ground_truth& g)
    : m_case(c), m_wavelength(c.texture_wavelength * step), m_truth(g), m_rng(c.seed + 7919u),
      m_noise(0., 1.)
  {}

  std::pair<Mesh::Vertex_index, Mesh::Vertex_index> operator()(const Point& p, const Vector& n, double r, double top,
                                                               int component)
  {
    const double sign = m_case.lowered ? -1. : 1.;
    const double h = sign * m_case.relief_height * r;
    Point q = p + h * n;
    if(m_case.texture > 0.)
      q = q + m_case.texture * m_case.relief_height * texture(p, m_wavelength, m_case.random_texture, m_case.seed) * n;
    if(m_case.noise > 0.)
    {
      const double s = m_case.noise * m_case.relief_height;
      q = q + Vector(s * m_noise(m_rng), s * m_noise(m_rng), s * m_noise(m_rng));
    }
    m_truth.height.push_back(h);
    m_truth.label.push_back(r <= 0. ? 0 : (r >= 0.3 * top ? 1 : -1));
    m_truth.component.push_back(r <= 0. ? 0 : component);
    m_truth.relief_height = std::max(m_truth.relief_height, std::abs(h));
    return {m_truth.mesh.add_vertex(q), m_truth.base.add_vertex(p)};
  }

private:
  const Case& m_case;
  double m_wavelength;
  Ground_truth& m_truth;
  std::mt19937 m_rng;
  std::normal_distribution<double> m_noise;
};

// A whole unit sphere: resolution^2 points of a Fibonacci lattice (jittered
// when irregular), triangulated by their convex hull, with six reliefs.
inline Ground_truth generate_closed_sphere(const Case& c)
{
  const std::size_t count = std::size_t(c.resolution) * std::size_t(c.resolution);
  std::mt19937 rng(c.seed);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  const double golden = M_PI * (3. - std::sqrt(5.));
  std::vector<Point> points;
  points.reserve(count);
  for(std::size_t k = 0; k < count; ++k)
  {
    const double t = (double(k) + 0.5 + (c.irregular ? jitter(rng) : 0.)) / double(count);
    const double z = 1. - 2. * std::min(1., std::max(0., t));
    const double rho = std::sqrt(std::max(0., 1. - z * z));
    const double phi = golden * double(k) + (c.irregular ? 0.5 * jitter(rng) : 0.);
    points.emplace_back(rho * std::cos(phi), rho * std::sin(phi), z);
  }
  Mesh hull;
  CGAL::convex_hull_3(points.begin(), points.end(), hull);
  Ground_truth g;
  const double step = std::sqrt(4. * M_PI / double(count));
  Vertex_maker make(c, step, g);
  std::vector<Mesh::Vertex_index> vm(hull.number_of_vertices()), vb(hull.number_of_vertices());
  // The hull numbers its vertices in an order that depends on CGAL's global
  // random generator; the lattice order (z decreases with the index) makes the
  // noise, drawn vertex after vertex, the same in every program and run.
  std::vector<Mesh::Vertex_index> lattice_order(hull.vertices().begin(), hull.vertices().end());
  std::sort(lattice_order.begin(), lattice_order.end(),
            [&](Mesh::Vertex_index a, Mesh::Vertex_index b) { return hull.point(a).z() > hull.point(b).z(); });
  for(auto v : lattice_order)
  {
    const Point& p = hull.point(v);
    const Vector d = (p - CGAL::ORIGIN) / std::sqrt((p - CGAL::ORIGIN).squared_length());
    const Point on_sphere = CGAL::ORIGIN + d;
    double r = 0., top = 1.;
    int component = 0;
    if(c.shape != Shape::none)
      sphere_profile(d, r, top, component);
    const auto pair = make(on_sphere, d, r, top, component);
    vm[std::size_t(v)] = pair.first;
    vb[std::size_t(v)] = pair.second;
  }
  for(auto f : hull.faces())
  {
    std::vector<std::size_t> t;
    for(auto v : vertices_around_face(hull.halfedge(f), hull))
      t.push_back(std::size_t(v));
    g.mesh.add_face(vm[t[0]], vm[t[1]], vm[t[2]]);
    g.base.add_face(vb[t[0]], vb[t[1]], vb[t[2]]);
  }
  g.number_of_components = c.shape == Shape::none ? 0 : 6;
  return g;
}

} // namespace detail

/// Builds the case. Throws std::invalid_argument for a resolution below 8.
Ground_truth generate(const Case& c)
{
  if(c.resolution < 8)
    throw std::invalid_argument("resolution must be at least 8");
  if(c.base == Base::closed_sphere)
    return detail::generate_closed_sphere(c);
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
  detail::Vertex_maker make(c, step, g);
  std::vector<Mesh::Vertex_index> vm, vb;
  for(const auto& q : uv)
  {
    Point p;
    Vector n;
    detail::embed(c.base, q[0], q[1], p, n);
    double r, top;
    int component;
    detail::profile(c.shape, q[0], q[1], r, top, component);
    const auto pair = make(p, n, r, top, component);
    vm.push_back(pair.first);
    vb.push_back(pair.second);
  }
  for(const auto& t : tris)
  {
    g.mesh.add_face(vm[t[0]], vm[t[1]], vm[t[2]]);
    g.base.add_face(vb[t[0]], vb[t[1]], vb[t[2]]);
  }
  g.number_of_components = detail::number_of_components(c.shape);
  return g;
}

Mesh height_map_mesh(const std::string& path, std::size_t columns, std::size_t rows, double spacing,
                     std::size_t stride)
{
  if(stride == 0 || columns < 2 * stride || rows < 2 * stride)
    throw std::runtime_error("a height map of " + std::to_string(columns) + " x " + std::to_string(rows) +
                             " samples has no cell at stride " + std::to_string(stride));
  std::ifstream in(path, std::ios::binary);
  if(!in)
    throw std::runtime_error("cannot open " + path);
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if(bytes.size() != 4 * columns * rows)
    throw std::runtime_error(path + " holds " + std::to_string(bytes.size()) + " bytes, not the " +
                             std::to_string(4 * columns * rows) + " of " + std::to_string(columns) + " x " +
                             std::to_string(rows) + " 32-bit samples");
  // assembled byte by byte: the file is little-endian whatever the machine
  const auto sample = [&](std::size_t r, std::size_t c) {
    const unsigned char* b = &bytes[4 * (r * columns + c)];
    const std::uint32_t bits = std::uint32_t(b[0]) | (std::uint32_t(b[1]) << 8) | (std::uint32_t(b[2]) << 16) |
                               (std::uint32_t(b[3]) << 24);
    float value;
    std::memcpy(&value, &bits, sizeof value);
    if(!std::isfinite(value))
      throw std::runtime_error(path + ": sample (" + std::to_string(r) + ", " + std::to_string(c) + ") is not finite");
    return double(value);
  };
  const std::size_t nc = (columns - 1) / stride + 1, nr = (rows - 1) / stride + 1;
  Mesh mesh;
  std::vector<Mesh::Vertex_index> grid;
  grid.reserve(nc * nr);
  for(std::size_t r = 0; r < nr; ++r)
    for(std::size_t c = 0; c < nc; ++c)
      grid.push_back(mesh.add_vertex(
        Point(double(c * stride) * spacing, double(r * stride) * spacing, sample(r * stride, c * stride))));
  for(std::size_t r = 0; r + 1 < nr; ++r)
    for(std::size_t c = 0; c + 1 < nc; ++c)
    {
      const auto a = grid[r * nc + c], b = grid[r * nc + c + 1], d = grid[(r + 1) * nc + c + 1],
                 e = grid[(r + 1) * nc + c];
      mesh.add_face(a, b, d);
      mesh.add_face(a, d, e);
    }
  return mesh;
}

} // namespace Relief_synthetic
