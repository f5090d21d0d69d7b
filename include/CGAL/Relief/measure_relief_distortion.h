// Copyright (c) 2026 CGAL Relief contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_RELIEF_MEASURE_RELIEF_DISTORTION_H
#define CGAL_RELIEF_MEASURE_RELIEF_DISTORTION_H

#include <CGAL/Relief/Stage_result.h>
#include <CGAL/Relief/internal/editing_core.h>
#include <CGAL/Relief/internal/graph_glue.h>

#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/boost/graph/helpers.h>

#include <cmath>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Relief {

/// \ingroup PkgReliefRef
/// How much an edit changed the relief and its surroundings (see `measure_relief_distortion()`).
/// Heights and lengths are relative to `relief_height` where said.
struct Relief_distortion : Stage_result
{
  double relief_height = 0.;           ///< largest |height| of a relief vertex over the base, before
  double scale_factor = 1.;            ///< mean ratio after / before of the relief edge lengths
  double edge_length_ratio_sd = 0.;    ///< standard deviation of those ratios divided by `scale_factor` (Table 1 of the paper)
  double rms_angle_error_degrees = 0.; ///< RMS change of the interior angles of the relief triangles
  double height_error = 0.;            ///< RMS of (height after - expected height), over `relief_height`
  double vacated_height = 0.;          ///< RMS height over the base of the vertices the edit created, over `relief_height`
  std::size_t relief_vertices = 0, relief_edges = 0, relief_triangles = 0, created_vertices = 0;
  bool every_relief_vertex_once = false; ///< each input relief vertex has exactly one output vertex
  bool manifold = false;                 ///< a valid, manifold triangle mesh
  bool self_intersects = true;           ///< `CGAL::Polygon_mesh_processing::does_self_intersect()`
  bool boundary_unchanged = false;       ///< the same boundary edges, between the same input vertices
  std::size_t far_background_moved = 0;  ///< output vertices far from both footprints that are not the input's
                                         ///< (footprint: the relief, two rings of foot and what they enclose)
  /// All the validity conditions hold.
  bool valid() const
  {
    return success && every_relief_vertex_once && manifold && !self_intersects && boundary_unchanged &&
           far_background_moved == 0;
  }
};

/// \ingroup PkgReliefRef
/// @brief measures an edit made by `translate_relief()`, `rotate_relief()`, `scale_relief()`
/// or `Relief_editor::compose()`: the distortion of the relief, its height over the base,
/// the place it left and the validity of the new mesh.
///
/// Heights before and after are signed distances to the base surface of `before`
/// (the relief slides over that base, which the edit does not change).
///
/// @tparam TriangleMesh a model of `FaceListGraph`
/// @param before the mesh before the edit
/// @param after the edited mesh
/// @param source per vertex of `after`, in the order of `vertices(after)`: the index of its
///        `before` vertex (in the order of `vertices(before)`), or -1 (`Edit_result::source`)
/// @param is_relief a vertex property map of `before` to `bool`
/// @param np optional named parameters
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{base_point_map}
///     \cgalParamDescription{base position of the vertices of `before`}
///     \cgalParamDefault{`fill_base_surface()` under the relief grown by two rings}
///   \cgalParamNEnd
///   \cgalParamNBegin{keep_height}
///     \cgalParamDescription{`true` when heights were meant to stay (a footprint-only scaling);
///       otherwise the expected height is the old one times `scale_factor`}
///     \cgalParamDefault{`false`}
///   \cgalParamNEnd
///   \cgalParamNBegin{transition_rings}
///     \cgalParamDescription{output vertices farther than this many rings from every relief or
///       created vertex must be unchanged input vertices}
///     \cgalParamDefault{8}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <typename TriangleMesh, typename IsReliefMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
Relief_distortion measure_relief_distortion(const TriangleMesh& before, const TriangleMesh& after,
                                            const std::vector<long>& source, IsReliefMap is_relief,
                                            const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using CGAL::parameters::is_default_parameter;
  using internal::Vec3;
  Relief_distortion r;
  internal::Mesh_context<TriangleMesh> b(before, get_const_property_map(CGAL::vertex_point, before));
  // in the frame of the mesh before: a vertex that did not move keeps its bits
  internal::Mesh_context<TriangleMesh> a(after, get_const_property_map(CGAL::vertex_point, after), b.origin);
  if(!b.ok() || !a.ok())
  {
    r.success = false;
    r.message = !b.ok() ? "before: " + b.error : "after: " + a.error;
    return r;
  }
  const std::size_t nb = b.number.size(), na = a.number.size();
  if(source.size() != na)
  {
    r.success = false;
    r.message = "the correspondence has " + std::to_string(source.size()) + " entries for " + std::to_string(na) +
                " vertices";
    return r;
  }
  for(long s : source)
    if(s < -1 || s >= long(nb))
    {
      r.success = false;
      r.message = "the correspondence names vertex " + std::to_string(s) + ", which the mesh before does not have";
      return r;
    }
  std::vector<char> relief(nb);
  for(std::size_t i = 0; i < nb; ++i)
    relief[i] = get(is_relief, b.number[i]) ? 1 : 0;
  std::vector<Vec3> base;
  if constexpr(!is_default_parameter<NamedParameters, internal_np::base_point_map_t>::value)
  {
    const auto map = get_parameter(np, internal_np::base_point_map);
    for(std::size_t i = 0; i < nb; ++i)
    {
      const auto p = get(map, b.number[i]);
      base.push_back(internal::to_vec3(p) - b.origin);
    }
  }
  else
  {
    internal::Default_solver solver;
    const internal::Solve_status s = internal::base_under_relief(b.arrays, relief, base, solver);
    if(!s.success)
    {
      r.success = false;
      r.message = "the base surface under the relief could not be computed: " + s.reason;
      return r;
    }
  }
  const bool keep_height = choose_parameter(get_parameter(np, internal_np::keep_height), false);
  const int far_rings = choose_parameter(get_parameter(np, internal_np::transition_rings), 8);

  // output vertex of every input vertex
  std::vector<long> image(nb, -1);
  std::vector<int> copies(nb, 0);
  for(std::size_t j = 0; j < na; ++j)
    if(source[j] >= 0)
    {
      ++copies[std::size_t(source[j])];
      image[std::size_t(source[j])] = long(j);
    }
  r.every_relief_vertex_once = true;
  for(std::size_t i = 0; i < nb; ++i)
    if(relief[i])
    {
      ++r.relief_vertices;
      if(copies[i] != 1)
        r.every_relief_vertex_once = false;
    }

  const internal::Base_locator locator(b.arrays, base);
  auto height = [&](const Vec3& p) {
    const internal::Surface_location l = locator.locate(p);
    const double d = (p - l.point).norm();
    return (p - l.point).dot(l.normal) >= 0. ? d : -d;
  };
  std::vector<double> h_before(nb, 0.);
  for(std::size_t i = 0; i < nb; ++i)
    if(relief[i])
    {
      h_before[i] = height(b.arrays.points[i]);
      r.relief_height = std::max(r.relief_height, std::abs(h_before[i]));
    }
  if(!(r.relief_height > 0.))
  {
    r.success = false;
    r.message = "the relief has no height over the base";
    return r;
  }

  // edge lengths and angles of the relief triangles
  std::vector<double> ratios;
  std::set<std::pair<std::size_t, std::size_t> > seen;
  double angle_sq = 0.;
  for(const auto& f : b.arrays.faces)
  {
    if(!(relief[f[0]] && relief[f[1]] && relief[f[2]] && image[f[0]] >= 0 && image[f[1]] >= 0 && image[f[2]] >= 0))
      continue;
    ++r.relief_triangles;
    for(int k = 0; k < 3; ++k)
    {
      const std::size_t u = f[std::size_t(k)], v = f[std::size_t((k + 1) % 3)], w = f[std::size_t((k + 2) % 3)];
      if(seen.insert({std::min(u, v), std::max(u, v)}).second)
      {
        const double l0 = (b.arrays.points[u] - b.arrays.points[v]).norm();
        const double l1 = (a.arrays.points[std::size_t(image[u])] - a.arrays.points[std::size_t(image[v])]).norm();
        if(l0 > 0.)
          ratios.push_back(l1 / l0);
      }
      auto angle = [](const Vec3& p, const Vec3& q, const Vec3& s) {
        return std::atan2((q - p).cross(s - p).norm(), (q - p).dot(s - p));
      };
      const double before_angle = angle(b.arrays.points[u], b.arrays.points[v], b.arrays.points[w]);
      const double after_angle = angle(a.arrays.points[std::size_t(image[u])], a.arrays.points[std::size_t(image[v])],
                                       a.arrays.points[std::size_t(image[w])]);
      angle_sq += (after_angle - before_angle) * (after_angle - before_angle);
    }
  }
  r.relief_edges = ratios.size();
  if(!ratios.empty())
  {
    double mean = 0.;
    for(double x : ratios)
      mean += x;
    mean /= double(ratios.size());
    double var = 0.;
    for(double x : ratios)
      var += (x / mean - 1.) * (x / mean - 1.);
    r.scale_factor = mean;
    r.edge_length_ratio_sd = std::sqrt(var / double(ratios.size()));
  }
  if(r.relief_triangles > 0)
    r.rms_angle_error_degrees = std::sqrt(angle_sq / double(3 * r.relief_triangles)) * 180. / M_PI;

  // heights after, against what the edit should give
  const double expected_scale = keep_height ? 1. : r.scale_factor;
  double hsq = 0.;
  std::size_t hn = 0;
  for(std::size_t i = 0; i < nb; ++i)
    if(relief[i] && image[i] >= 0)
    {
      const double e = height(a.arrays.points[std::size_t(image[i])]) - expected_scale * h_before[i];
      hsq += e * e;
      ++hn;
    }
  r.height_error = hn ? std::sqrt(hsq / double(hn)) / (expected_scale * r.relief_height) : 0.;
  double vsq = 0.;
  for(std::size_t j = 0; j < na; ++j)
    if(source[j] < 0)
    {
      const double e = height(a.arrays.points[j]);
      vsq += e * e;
      ++r.created_vertices;
    }
  r.vacated_height = r.created_vertices ? std::sqrt(vsq / double(r.created_vertices)) / r.relief_height : 0.;

  // validity
  r.manifold = CGAL::is_valid_polygon_mesh(after) && CGAL::is_triangle_mesh(after);
  for(auto v : vertices(after))
    if(r.manifold && CGAL::Polygon_mesh_processing::is_non_manifold_vertex(v, after))
      r.manifold = false;
  r.self_intersects = r.manifold ? CGAL::Polygon_mesh_processing::does_self_intersect(after) : true;
  auto boundary_edges = [](const internal::Mesh_arrays& m, const std::vector<long>* map) {
    std::multiset<std::pair<long, long> > edges;
    std::vector<std::pair<long, long> > all;
    for(const auto& f : m.faces)
      for(int k = 0; k < 3; ++k)
      {
        long u = long(f[std::size_t(k)]), v = long(f[std::size_t((k + 1) % 3)]);
        if(map != nullptr)
        {
          u = (*map)[std::size_t(u)];
          v = (*map)[std::size_t(v)];
        }
        all.emplace_back(std::min(u, v), std::max(u, v));
      }
    std::sort(all.begin(), all.end());
    for(std::size_t k = 0; k < all.size();)
    {
      std::size_t e = k;
      while(e < all.size() && all[e] == all[k])
        ++e;
      if(e - k == 1)
        edges.insert(all[k]);
      k = e;
    }
    return edges;
  };
  r.boundary_unchanged = boundary_edges(b.arrays, nullptr) == boundary_edges(a.arrays, &source);
  // far from every relief or created vertex, the output is the input
  // the old footprint: the relief, its foot (two rings, as the editor moves) and the
  // background they enclose (a ring's centre, the inside of a letter)
  const std::vector<char> foot = internal::dilate(b.arrays, relief, 2);
  std::vector<char> footprint_face(b.arrays.faces.size(), 0);
  for(std::size_t f = 0; f < footprint_face.size(); ++f)
  {
    const auto& t = b.arrays.faces[f];
    footprint_face[f] = (foot[t[0]] && foot[t[1]] && foot[t[2]]) || relief[t[0]] || relief[t[1]] || relief[t[2]];
  }
  internal::fill_enclosed(locator.neighbours(), footprint_face);
  std::vector<char> footprint(nb, 0);
  for(std::size_t f = 0; f < footprint_face.size(); ++f)
    if(footprint_face[f])
      for(std::size_t v : b.arrays.faces[f])
        footprint[v] = 1;
  std::vector<char> seed(na, 0);
  for(std::size_t j = 0; j < na; ++j)
    seed[j] = source[j] < 0 || footprint[std::size_t(source[j])];
  const std::vector<char> near = internal::dilate(a.arrays, seed, far_rings);
  for(std::size_t j = 0; j < na; ++j)
    if(!near[j] && (source[j] < 0 || a.arrays.points[j] != b.arrays.points[std::size_t(source[j])]))
      ++r.far_background_moved;
  return r;
}

} // namespace Relief
} // namespace CGAL

#endif // CGAL_RELIEF_MEASURE_RELIEF_DISTORTION_H
