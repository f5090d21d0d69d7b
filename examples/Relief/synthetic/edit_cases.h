// Copyright (c) 2026 CGAL Relief contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Edits of the synthetic cases for the tests and the evaluation: a segmentation
// from extract_relief(), moves that fit in the surface, and the exact answer on
// the bases where one exists (plane and cylinder, which unroll onto a plane).

#ifndef CGAL_RELIEF_SYNTHETIC_EDIT_CASES_H
#define CGAL_RELIEF_SYNTHETIC_EDIT_CASES_H

#include "synthetic/synthetic_relief.h"

#include <CGAL/Relief/extract_relief.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace Relief_synthetic {

/// `rotate_keeping_lengths` is the turn with `keep_edge_lengths(true)`.
enum class Edit_operation { translate, rotate, rotate_keeping_lengths, scale };

inline bool is_turn(Edit_operation op)
{
  return op == Edit_operation::rotate || op == Edit_operation::rotate_keeping_lengths;
}

inline std::string name(Edit_operation op)
{
  switch(op)
  {
  case Edit_operation::translate: return "translate";
  case Edit_operation::rotate: return "rotate";
  case Edit_operation::rotate_keeping_lengths: return "rotate, lengths kept";
  default: return "scale";
  }
}

/// A relief mesh ready to edit: extracted labels and base, a handle (the relief
/// vertex nearest the relief's centroid, also the centre of rotation and scaling),
/// and moves that keep the relief a few edges inside the boundary.
struct Edit_case
{
  Case c;
  Mesh mesh;
  std::vector<bool> is_relief;
  std::vector<Point> base;
  std::vector<Point> true_base;
  Mesh::Vertex_index handle;
  Vector translation;       // added to the handle's base point to make the target
  double angle = M_PI / 6.; // 30 degrees
  double factor = 1.2;
};

inline Edit_case make_edit_case(const Case& c)
{
  Edit_case e;
  e.c = c;
  const Ground_truth g = generate(c);
  e.mesh = g.mesh;
  for(auto v : g.base.vertices())
    e.true_base.push_back(g.base.point(v));
  const auto r = CGAL::Relief::extract_relief(e.mesh);
  if(!r.success)
    throw std::runtime_error("extraction failed on " + c.label() + ": " + r.message);
  e.is_relief = r.is_relief;
  e.base = r.base_points;
  Vector sum(0., 0., 0.);
  std::size_t count = 0;
  double lo[2] = {1e9, 1e9}, hi[2] = {-1e9, -1e9}, edge[2] = {1e9, -1e9};
  for(auto v : e.mesh.vertices())
  {
    const Point& p = e.mesh.point(v);
    edge[0] = std::min(edge[0], p.x());
    edge[1] = std::max(edge[1], p.x());
    if(!e.is_relief[v.idx()])
      continue;
    sum = sum + (p - CGAL::ORIGIN);
    ++count;
    lo[0] = std::min(lo[0], p.x());
    lo[1] = std::min(lo[1], p.y());
    hi[0] = std::max(hi[0], p.x());
    hi[1] = std::max(hi[1], p.y());
  }
  if(count == 0)
    throw std::runtime_error("no relief found on " + c.label());
  const Point centroid = CGAL::ORIGIN + sum / double(count);
  double best = 1e300;
  for(auto v : e.mesh.vertices())
    if(e.is_relief[v.idx()] && CGAL::squared_distance(e.mesh.point(v), centroid) < best)
    {
      best = CGAL::squared_distance(e.mesh.point(v), centroid);
      e.handle = v;
    }
  // translation: toward the side with the most room, keeping 0.15 (7 edges at
  // resolution 100) between the relief's outline and the boundary
  const double side = std::min(-edge[0], edge[1]);
  const double room[4] = {lo[0] + side, side - hi[0], lo[1] + 1., 1. - hi[1]};
  const int k = int(std::max_element(room, room + 4) - room);
  const double amount = std::max(0.05, std::min(0.25, room[k] - 0.15));
  const Vector dirs[4] = {Vector(-1, 0, 0), Vector(1, 0, 0), Vector(0, -1, 0), Vector(0, 1, 0)};
  e.translation = amount * dirs[k];
  // scaling: grow by 1.2 when the relief then stays inside, shrink by 0.8 otherwise
  const Point& h = e.mesh.point(e.handle);
  bool fits = true;
  for(auto v : e.mesh.vertices())
    if(e.is_relief[v.idx()])
    {
      const Point& p = e.mesh.point(v);
      fits = fits && std::abs(h.x() + 1.2 * (p.x() - h.x())) < side - 0.15 &&
             std::abs(h.y() + 1.2 * (p.y() - h.y())) < 1. - 0.15;
    }
  e.factor = fits ? 1.2 : 0.8;
  // rotation: 30 degrees, or less when the relief's corners would leave the surface
  for(double degrees : {30., 20., 10.})
  {
    e.angle = degrees * M_PI / 180.;
    bool inside = true;
    for(auto v : e.mesh.vertices())
      if(e.is_relief[v.idx()])
      {
        const Point& p = e.mesh.point(v);
        const double x = p.x() - h.x(), y = p.y() - h.y();
        const double xr = h.x() + std::cos(e.angle) * x - std::sin(e.angle) * y;
        const double yr = h.y() + std::sin(e.angle) * x + std::cos(e.angle) * y;
        inside = inside && std::abs(xr) < side - 0.15 && std::abs(yr) < 1. - 0.15;
      }
    if(inside)
      break;
  }
  return e;
}

/// Unrolled coordinates (u, v, height) of a point over a plane or cylinder base
/// of the generator; `false` for the other bases.
inline bool unrolled(Base b, const Point& p, double& u, double& v, double& h)
{
  if(b == Base::plane)
  {
    u = p.x();
    v = p.y();
    h = p.z();
    return true;
  }
  if(b == Base::cylinder)
  {
    const double R = 1.5;
    u = R * std::atan2(p.x(), p.z() + R);
    v = p.y();
    h = std::hypot(p.x(), p.z() + R) - R;
    return true;
  }
  return false;
}

inline Point rolled(Base b, double u, double v, double h)
{
  if(b == Base::plane)
    return Point(u, v, h);
  const double R = 1.5;
  return Point((R + h) * std::sin(u / R), v, (R + h) * std::cos(u / R) - R);
}

/// Where an input relief vertex must go under the exact edit, on a base that unrolls:
/// moved by (du, dv) in the unrolled plane, or turned by `angle` and scaled by
/// `factor` (heights too) about the unrolled point (uc, vc).
inline Point exact_image(Base b, const Point& p, double du, double dv, double uc, double vc, double angle,
                         double factor)
{
  double u, v, h;
  unrolled(b, p, u, v, h);
  const double x = u - uc, y = v - vc;
  const double xr = factor * (std::cos(angle) * x - std::sin(angle) * y);
  const double yr = factor * (std::sin(angle) * x + std::cos(angle) * y);
  return rolled(b, uc + xr + du, vc + yr + dv, factor * h);
}

} // namespace Relief_synthetic

#endif // CGAL_RELIEF_SYNTHETIC_EDIT_CASES_H
