// Copyright (c) 2026 CGAL Relief contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_RELIEF_RELIEF_EDITOR_H
#define CGAL_RELIEF_RELIEF_EDITOR_H

#include <CGAL/Relief/extract_relief.h>
#include <CGAL/Relief/internal/editing_core.h>

#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <chrono>
#include <cmath>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Relief {

namespace internal {
template <typename T>
struct Is_named_parameters : std::false_type
{
};
template <typename T, typename Tag, typename Base>
struct Is_named_parameters<CGAL::Named_function_parameters<T, Tag, Base> > : std::true_type
{
};
} // namespace internal

/// \ingroup PkgReliefRef
/// Outcome of an edit: `success`, or `false` with a one-line `message`; for a
/// composition, where every vertex of the new mesh comes from.
struct Edit_result
{
  bool success = true;
  std::string message;
  /// Per vertex of the edited mesh (in the order of `vertices()`): the index of the
  /// input vertex it comes from (in the order of the input's `vertices()`), or -1
  /// for a vertex the edit created. Every relief vertex of the input appears once.
  std::vector<long> source;
  /// Per vertex of the edited mesh: `true` for a relief vertex.
  std::vector<bool> is_relief;
  /// Incremental steps of Algorithm 1 run by the edit.
  std::size_t steps = 0;
  double move_seconds = 0.;    ///< the incremental steps
  double compose_seconds = 0.; ///< the Poisson composition and the new mesh
  explicit operator bool() const { return success; }
};

/// \ingroup PkgReliefRef
/// @brief moves, turns and resizes a relief over its base surface (Chen et al. 2011, Section 4.1).
///
/// The editor takes the relief labels and base surface once (or extracts them),
/// then accepts any sequence of `translate()`, `rotate()` and `scale()` calls, each
/// run as the incremental steps of Algorithm 1: the relief's vertices slide along
/// the base, their edge lengths are restored by Gauss-Seidel constraint projection
/// (eq. 4-6) and their heights over the base are restored. Between calls,
/// `current_position()` gives the moved relief for display; `compose()` stitches it
/// into the background (the place it left becomes the base surface, the background
/// under its new place is replaced) and writes one triangle mesh.
///
/// The background vertices within `transition_rings` rings of the relief move with
/// it, so that the seam lies on the background. What the editor keeps between
/// calls: the base surface and its projection structure, the patch that moves, its
/// rest lengths and heights; the composition's small seam system is factorized
/// for each composition, since it depends on where the relief lands.
///
/// @tparam TriangleMesh a model of `FaceListGraph` (and `MutableFaceGraph` for `compose()`)
template <typename TriangleMesh>
class Relief_editor
{
public:
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  using Point = typename GetGeomTraits<TriangleMesh>::type::Point_3;

  /// Uses a segmentation the caller has (for example a label file saved by
  /// `relief extract`). The base surface comes from `base_point_map` when given,
  /// otherwise from `fill_base_surface()` over the relief grown by two rings.
  ///
  /// @param tmesh the mesh; it is read, not kept
  /// @param is_relief a readable vertex property map to `bool`
  /// @param np optional named parameters
  /// \cgalNamedParamsBegin
  ///   \cgalParamNBegin{base_point_map}
  ///     \cgalParamDescription{the base surface position of every vertex (from `extract_relief()`)}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{step_length}
  ///     \cgalParamDescription{length of the incremental steps, in input units}
  ///     \cgalParamDefault{half the mean edge length, as in the paper}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{constraint_iterations}
  ///     \cgalParamDescription{Gauss-Seidel sweeps over the relief edges per step}
  ///     \cgalParamDefault{2 (see the user manual for the measured trade-off)}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{transition_rings}
  ///     \cgalParamDescription{rings of background that move with the relief (its foot)}
  ///     \cgalParamDefault{2}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{vertex_point_map}
  ///     \cgalParamDefault{`get(CGAL::vertex_point, tmesh)`}
  ///   \cgalParamNEnd
  /// \cgalNamedParamsEnd
  template <typename IsReliefMap, typename NamedParameters = CGAL::parameters::Default_named_parameters,
            typename = std::enable_if_t<!internal::Is_named_parameters<IsReliefMap>::value> >
  Relief_editor(const TriangleMesh& tmesh, IsReliefMap is_relief,
                const NamedParameters& np = CGAL::parameters::default_values())
    : m_number(tmesh)
  {
    using CGAL::parameters::get_parameter;
    using CGAL::parameters::is_default_parameter;
    if(!read_mesh(tmesh, np))
      return;
    std::vector<char> relief(m_number.size());
    for(std::size_t i = 0; i < relief.size(); ++i)
      relief[i] = get(is_relief, m_number[i]) ? 1 : 0;
    std::vector<internal::Vec3> base(m_arrays.points);
    if constexpr(!is_default_parameter<NamedParameters, internal_np::base_point_map_t>::value)
    {
      const auto map = get_parameter(np, internal_np::base_point_map);
      for(std::size_t i = 0; i < base.size(); ++i)
      {
        const auto p = get(map, m_number[i]);
        base[i] = internal::to_vec3(p) - m_origin;
      }
    }
    else
    {
      auto solver = internal::get_solver(np);
      const internal::Solve_status s = internal::base_under_relief(m_arrays, relief, base, solver);
      if(!s.success)
      {
        m_error = "the base surface under the relief could not be computed: " + s.reason;
        return;
      }
    }
    setup(relief, base, np);
  }

  /// Runs `extract_relief()` with `np` first and edits the relief it finds.
  template <typename NamedParameters = CGAL::parameters::Default_named_parameters,
            typename = std::enable_if_t<internal::Is_named_parameters<NamedParameters>::value> >
  explicit Relief_editor(const TriangleMesh& tmesh, const NamedParameters& np = CGAL::parameters::default_values())
    : m_number(tmesh)
  {
    if(!read_mesh(tmesh, np))
      return;
    const Extraction_result<TriangleMesh> r = extract_relief(tmesh, np);
    if(!r.success)
    {
      m_error = "extraction failed: " + r.message;
      return;
    }
    std::vector<char> relief(r.is_relief.begin(), r.is_relief.end());
    std::vector<internal::Vec3> base;
    for(const auto& p : r.base_points)
      base.push_back(internal::to_vec3(p) - m_origin);
    setup(relief, base, np);
  }

  // the projection structure points into the editor's own arrays
  Relief_editor(const Relief_editor&) = delete;
  Relief_editor& operator=(const Relief_editor&) = delete;

  /// `false` when the editor could not start; `error()` says why.
  bool is_valid() const { return m_error.empty(); }
  const std::string& error() const { return m_error; }

  /// Drags the relief so that `handle` (a relief vertex) lands on the projection of
  /// `target` on the base surface. Successive calls continue from where the handle is.
  Edit_result translate(vertex_descriptor handle, const Point& target)
  {
    Edit_result r = check_vertex(handle, "handle");
    if(!r.success)
      return r;
    const internal::Vec3 q = internal::to_vec3(target) - m_origin;
    if(!q.allFinite())
      return failure("the target is not a finite point");
    const internal::Surface_location to = m_base->locate(q);
    if((to.point - q).norm() > m_target_tolerance)
      return failure("the target is off the surface (farther than " + std::to_string(m_target_tolerance) +
                     " from the base)");
    const std::size_t h = std::size_t(m_patch.local[m_number(handle)]);
    return run([&](std::size_t& steps) {
      return internal::translate_patch(m_patch, *m_base, h, to, m_step, m_iterations, &steps);
    });
  }

  /// Turns the relief by `angle` radians (counterclockwise seen from above the base)
  /// about the base normal under `center` (a relief vertex).
  ///
  /// By default the footprint turns rigidly in the base's exponential map, which on
  /// a plane, a cylinder and a sphere is the exact turn, and every height is kept. On
  /// a base curved differently in different directions (a cylinder, a saddle) that
  /// exact turn itself changes the lengths of edges above the base, by up to height
  /// times the difference of the principal curvatures. With `keep_edge_lengths` the
  /// footprint turns instead by the elliptic turn that keeps the lengths at each
  /// edge's height, at the price of a footprint that is no longer the rigid turn
  /// (the user manual gives the measured trade-off).
  Edit_result rotate(vertex_descriptor center, double angle, bool keep_edge_lengths = false)
  {
    Edit_result r = check_vertex(center, "centre");
    if(!r.success)
      return r;
    if(!std::isfinite(angle))
      return failure("the angle is not finite");
    const std::size_t c = std::size_t(m_patch.local[m_number(center)]);
    return run([&](std::size_t& steps) {
      return internal::turn_or_scale_patch(m_patch, *m_base, c, angle, 1., false, m_step, m_iterations, &steps,
                                           keep_edge_lengths);
    });
  }

  /// Scales the relief by `factor` from the base point under `center` (a relief
  /// vertex), in the base's tangent plane there; heights scale too unless `keep_height`.
  Edit_result scale(vertex_descriptor center, double factor, bool keep_height = false)
  {
    Edit_result r = check_vertex(center, "centre");
    if(!r.success)
      return r;
    if(!(factor > 0.) || !std::isfinite(factor))
      return failure("the scale factor must be a finite number > 0");
    const std::size_t c = std::size_t(m_patch.local[m_number(center)]);
    return run([&](std::size_t& steps) {
      return internal::turn_or_scale_patch(m_patch, *m_base, c, 0., factor, keep_height, m_step, m_iterations,
                                           &steps);
    });
  }

  /// Current position of an input vertex: moved for the relief and its foot, as in the input otherwise.
  Point current_position(vertex_descriptor v) const
  {
    const std::size_t i = m_number(v);
    const internal::Vec3& p = m_patch.local[i] >= 0 ? m_patch.position[std::size_t(m_patch.local[i])] : m_arrays.points[i];
    return internal::in_frame<Point>(p, m_origin);
  }

  /// Puts the relief back where it was.
  void reset() { restore(m_rest); }

  /// Writes the edited surface into `out` (its content is replaced; it may be the
  /// input mesh). On failure `out` is not touched.
  template <typename OutputMesh>
  Edit_result compose(OutputMesh& out) const
  {
    if(!is_valid())
      return failure(m_error);
    const auto start = std::chrono::steady_clock::now();
    internal::Composed_mesh c;
    const internal::Move_status s =
      internal::compose(m_arrays, *m_base, m_patch, m_relief, 1, c);
    if(!s.success)
      return failure(s.reason);
    using Out_point = typename boost::property_traits<
      typename boost::property_map<OutputMesh, CGAL::vertex_point_t>::type>::value_type;
    std::vector<Out_point> points;
    points.reserve(c.points.size());
    for(const internal::Vec3& p : c.points)
      points.push_back(internal::in_frame<Out_point>(p, m_origin));
    std::vector<std::vector<std::size_t> > polygons;
    polygons.reserve(c.faces.size());
    for(const auto& f : c.faces)
      polygons.push_back({f[0], f[1], f[2]});
    if(!CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(polygons))
      return failure("the composed surface is not a manifold mesh (the seam could not be stitched)");
    CGAL::clear(out);
    CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, out);
    Edit_result r;
    r.source = c.source;
    r.is_relief.assign(c.relief.begin(), c.relief.end());
    r.compose_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
  }

  /// Step length in use, in input units.
  double step_length() const { return m_step; }
  /// Number of vertices that move (the relief and its transition rings).
  std::size_t number_of_moving_vertices() const { return m_patch.vertices.size(); }

private:
  template <typename NamedParameters>
  bool read_mesh(const TriangleMesh& tmesh, const NamedParameters& np)
  {
    try
    {
      m_arrays = internal::make_mesh_arrays(tmesh, internal::vertex_point_map(tmesh, np), m_number);
      m_origin = internal::move_near_origin(m_arrays);
    }
    catch(const std::invalid_argument& e)
    {
      m_error = e.what();
      return false;
    }
    return true;
  }

  template <typename NamedParameters>
  void setup(const std::vector<char>& relief, const std::vector<internal::Vec3>& base, const NamedParameters& np)
  {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    m_relief = relief;
    if(std::find(relief.begin(), relief.end(), 1) == relief.end())
    {
      m_error = "there is no relief to edit (no relief vertex)";
      return;
    }
    const double mean_edge = m_arrays.mean_edge_length;
    m_step = choose_parameter(get_parameter(np, internal_np::step_length), 0.5 * mean_edge);
    m_iterations = choose_parameter(get_parameter(np, internal_np::constraint_iterations), 2);
    const int rings = choose_parameter(get_parameter(np, internal_np::transition_rings), 2);
    if(!(m_step > 0.) || m_iterations < 0 || rings < 1)
    {
      m_error = "step_length must be > 0, constraint_iterations >= 0 and transition_rings >= 1";
      return;
    }
    m_base = std::make_unique<internal::Base_locator>(m_arrays, base);
    if(!internal::make_patch(m_arrays, *m_base, internal::patch_vertices(m_arrays, relief, rings, 1), m_patch, m_error))
      return;
    m_rest = pose();
    // targets are found with a tree; built here so that the first move does not stall
    m_base->prepare_global_search();
    // a target is on the surface when it is within the relief's height (or a few
    // edges on a flat relief) of the base
    double hmax = 0.;
    for(double h : m_patch.height)
      hmax = std::max(hmax, std::abs(h));
    m_target_tolerance = std::max(2. * hmax, 4. * mean_edge);
  }

  Edit_result check_vertex(vertex_descriptor v, const char* what) const
  {
    if(!is_valid())
      return failure(m_error);
    const std::size_t i = m_number(v);
    if(i >= m_relief.size() || !m_relief[i])
      return failure(std::string("the ") + what + " is not a relief vertex");
    return Edit_result();
  }

  template <typename Move>
  Edit_result run(Move move)
  {
    const auto start = std::chrono::steady_clock::now();
    const Pose before = pose(); // only what a move changes, not the patch's topology
    std::size_t steps = 0;
    const internal::Move_status s = move(steps);
    if(!s.success)
    {
      restore(before); // a refused move leaves the relief where it was
      return failure(s.reason);
    }
    Edit_result r;
    r.steps = steps;
    r.move_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
  }

  // the state of the moving patch that the moves change
  struct Pose
  {
    std::vector<internal::Surface_location> foot;
    std::vector<internal::Vec3> position;
    double footprint_scale = 1., height_scale = 1.;
  };
  Pose pose() const { return Pose{m_patch.foot, m_patch.position, m_patch.footprint_scale, m_patch.height_scale}; }
  void restore(const Pose& p)
  {
    m_patch.foot = p.foot;
    m_patch.position = p.position;
    m_patch.footprint_scale = p.footprint_scale;
    m_patch.height_scale = p.height_scale;
  }

  static Edit_result failure(const std::string& message)
  {
    Edit_result r;
    r.success = false;
    r.message = message;
    return r;
  }

  internal::Vertex_numbering<TriangleMesh> m_number;
  internal::Mesh_arrays m_arrays;
  // what the arrays were moved by (see internal::move_near_origin()): the
  // positions given lose it, those returned get it back
  internal::Vec3 m_origin = internal::Vec3::Zero();
  std::vector<char> m_relief;
  std::unique_ptr<internal::Base_locator> m_base;
  internal::Moving_patch m_patch;
  Pose m_rest;
  double m_step = 0., m_target_tolerance = 0.;
  int m_iterations = 2;
  std::string m_error;
};

} // namespace Relief
} // namespace CGAL

#endif // CGAL_RELIEF_RELIEF_EDITOR_H
