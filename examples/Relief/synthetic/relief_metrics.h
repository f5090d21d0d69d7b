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

} // namespace Relief_synthetic

#endif // CGAL_RELIEF_RELIEF_METRICS_H
