// Copyright (c) 2026 CGAL Relief contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Quality measures against ground truth, shared by the tests and the evaluation.

#ifndef CGAL_RELIEF_RELIEF_METRICS_H
#define CGAL_RELIEF_RELIEF_METRICS_H

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace Relief_synthetic {

/// Intersection over union of the relief labels; vertices with truth -1 are left out.
inline double label_iou(const std::vector<bool>& predicted, const std::vector<int>& truth)
{
  std::size_t inter = 0, uni = 0;
  for(std::size_t i = 0; i < truth.size(); ++i)
  {
    if(truth[i] < 0)
      continue;
    const bool p = predicted[i], t = truth[i] == 1;
    inter += (p && t);
    uni += (p || t);
  }
  return uni == 0 ? 1. : double(inter) / double(uni);
}

/// RMS distance from the computed base points of the vertices with truth != 0
/// (the relief, slopes included) to the true base surface.
template <typename Mesh, typename Point>
double base_rms_error(const Mesh& true_base, const std::vector<Point>& base_points, const std::vector<int>& truth)
{
  using Primitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<typename CGAL::Kernel_traits<Point>::Kernel, Primitive> >;
  Tree tree(faces(true_base).first, faces(true_base).second, true_base);
  tree.accelerate_distance_queries();
  double s = 0.;
  std::size_t count = 0;
  for(std::size_t i = 0; i < truth.size(); ++i)
    if(truth[i] != 0)
    {
      s += CGAL::to_double(tree.squared_distance(base_points[i]));
      ++count;
    }
  return count == 0 ? 0. : std::sqrt(s / double(count));
}

struct Component_match
{
  int found = 0;    // true reliefs with at least half of their vertices above 30% labelled relief
  int missed = 0;
  int spurious = 0; // labelled components that touch no true relief (texture or noise taken for relief)
};

/// Compares the labelled components with the true ones (`truth_component`: the
/// 1-based id of the relief each vertex belongs to, 0 background).
inline Component_match match_components(const std::vector<int>& predicted, const std::vector<int>& truth_component,
                                        const std::vector<int>& truth_label, int number_of_true_components)
{
  Component_match r;
  int predicted_count = 0;
  for(int c : predicted)
    predicted_count = std::max(predicted_count, c);
  std::vector<std::size_t> hit(std::size_t(number_of_true_components) + 1, 0), core(hit.size(), 0);
  std::vector<char> real(std::size_t(predicted_count) + 1, 0);
  for(std::size_t i = 0; i < predicted.size(); ++i)
  {
    const std::size_t t = std::size_t(truth_component[i]);
    if(truth_label[i] == 1)
    {
      ++core[t];
      hit[t] += predicted[i] > 0;
    }
    if(predicted[i] > 0 && t > 0)
      real[std::size_t(predicted[i])] = 1;
  }
  for(int k = 1; k <= number_of_true_components; ++k)
    (2 * hit[std::size_t(k)] >= core[std::size_t(k)] && core[std::size_t(k)] > 0 ? r.found : r.missed) += 1;
  for(int c = 1; c <= predicted_count; ++c)
    r.spurious += !real[std::size_t(c)];
  return r;
}

template <typename Mesh>
double mean_edge_length(const Mesh& m)
{
  double total = 0.;
  std::size_t count = 0;
  for(auto e : edges(m))
  {
    total += std::sqrt(CGAL::to_double(CGAL::squared_distance(m.point(source(e, m)), m.point(target(e, m)))));
    ++count;
  }
  return count == 0 ? 0. : total / double(count);
}

/// The truth of a height field over the plane z = 0 (the real height fields,
/// whose background is exactly 0): relief above 0.5% of the largest height, the
/// base that plane, with the mesh's connectivity. `Mesh`: a `CGAL::Surface_mesh`.
template <typename Mesh>
struct Flat_base_truth
{
  explicit Flat_base_truth(const Mesh& mesh) : plane(mesh)
  {
    using Point = typename Mesh::Point;
    for(auto v : mesh.vertices())
      zmax = std::max(zmax, mesh.point(v).z());
    for(auto v : mesh.vertices())
    {
      truth.push_back(mesh.point(v).z() > 0.005 * zmax ? 1 : 0);
      plane.point(v) = Point(mesh.point(v).x(), mesh.point(v).y(), 0.);
    }
  }
  double zmax = 0.;
  std::vector<int> truth;
  Mesh plane;
};

} // namespace Relief_synthetic

#endif // CGAL_RELIEF_RELIEF_METRICS_H
