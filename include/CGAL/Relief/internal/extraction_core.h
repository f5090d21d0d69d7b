// Copyright (c) 2026 CGAL Relief contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The numerical stages of relief extraction on Mesh_arrays. The public headers
// translate face graphs and property maps to and from these functions.

#ifndef CGAL_RELIEF_INTERNAL_EXTRACTION_CORE_H
#define CGAL_RELIEF_INTERNAL_EXTRACTION_CORE_H

#include <CGAL/Relief/internal/coarse_sampling.h>
#include <CGAL/Relief/internal/gaussian_mixture.h>
#include <CGAL/Relief/internal/linear_systems.h>
#include <CGAL/Relief/internal/mesh_arrays.h>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Relief {
namespace internal {

constexpr double pi = 3.14159265358979323846;

struct Normal_smoothing_output
{
  std::vector<Vec3> normals;        // smoothed unit normals
  std::vector<char> reliable;       // vertices whose normal constrained the smoothing
  std::size_t number_of_reliable = 0;
  Solve_status status;
};

/// Length below which a shape counts as detail to smooth away. Default: half the
/// bounding-box diagonal: the relief does not reach the region's boundary, so
/// none of its features is wider than about half the region.
inline double effective_smoothing_scale(const Mesh_arrays& m, double requested)
{
  if(requested > 0.)
    return requested;
  // the part that is processed: a region of interest leaves the rest isolated
  std::vector<Vec3> used;
  used.reserve(m.number_of_vertices());
  for(std::size_t i = 0; i < m.number_of_vertices(); ++i)
    if(m.valence(i) > 0)
      used.push_back(m.points[i]);
  return 0.5 * bounding_box_diagonal(used);
}

/// Why a given cut-off wavelength `scale` (named `what` in the message) is one
/// that the mesh cannot carry, or an empty string: below two mean edge lengths,
/// the shortest wavelength a sampling holds, a low-pass leaves everything as it
/// is; above pi h 2^13 the data weight (pi h / scale)^4 of eq. (1) falls below
/// 2^-52, the resolution of a double next to the bilaplacian's entries.
inline std::string scale_out_of_range(const Mesh_arrays& m, double scale, const std::string& what)
{
  const double lowest = 2. * m.mean_edge_length, highest = pi * m.mean_edge_length * 8192.;
  std::ostringstream reason;
  reason << std::setprecision(6);
  if(scale < lowest)
    reason << "the " << what << " (" << scale << ") is below two mean edge lengths (" << lowest
           << "), the shortest wavelength the mesh carries: there is nothing to filter below it";
  else if(scale > highest)
    reason << "the " << what << " (" << scale << ") is above pi 8192 mean edge lengths (" << highest
           << "): the smoothing's data weight would vanish in double precision";
  return reason.str();
}

/// The sampling the defaults were set at: 200 mean edge lengths along the
/// bounding-box diagonal (the synthetic suites, 100 and 150 samples across, have
/// 90 to 186), or the mesh's own edge length when it is coarser. Widths on the
/// surface (a relief's slope and foot, a texture's wavelength) span so many edges
/// at one sampling and twice as many on a mesh of the same surface twice as fine,
/// so the widths that the defaults give in edge lengths are measured in this
/// spacing: the same surface sampled finer then gives the same result.
inline double reference_spacing(const Mesh_arrays& m)
{
  return std::max(m.mean_edge_length, 2. * effective_smoothing_scale(m, 0.) / 200.);
}

/// Ring counts: 2 rings of the reference spacing (1% of the bounding-box
/// diagonal on a fine mesh), in the mesh's own rings. With 2 rings whatever the
/// sampling, the same disc on a plane came out with base error 0.00% at 60K
/// vertices and 88% of the relief's height at 1M (with 12 rings there, 0.00%).
/// A given count (>= 0) is kept.
inline int rings_spanning_width(const Mesh_arrays& m, int requested)
{
  if(requested >= 0)
    return requested;
  if(!(m.mean_edge_length > 0.))
    return 2;
  return int(std::min(std::ceil(2. * reference_spacing(m) / m.mean_edge_length - 1e-9), 1e6));
}

/// L^T L depends on the connectivity only: callers that solve repeatedly pass
/// it in; otherwise it is built into `own`, with the columns that a solve
/// pinned on `pinned` reads only (within two rings of a free vertex), when given.
inline const Sparse& given_or_built_bilaplacian(const Mesh_arrays& m, const Sparse* given, Sparse& own,
                                                const std::vector<char>* pinned = nullptr)
{
  if(given != nullptr)
    return *given;
  // swapped in: Eigen 3.4's SparseMatrix has no move assignment, and assigning
  // the returned matrix copied it (a quarter of the time spent building it)
  if(pinned == nullptr)
    bilaplacian(m).swap(own);
  else
  {
    std::vector<char> columns(m.number_of_vertices());
    for(std::size_t i = 0; i < columns.size(); ++i)
      columns[i] = !(*pinned)[i];
    columns = dilate(m, columns, 2);
    bilaplacian(m, &columns).swap(own);
  }
  return own;
}

/// L^T L of a mesh, assembled when first asked for. On a mesh finer than the
/// reference sampling, eq. (1) and the first base are solved on a coarse
/// sampling, and without fine detail to remove the refill reads the rows of
/// its region only: the whole matrix (1.4 s and 240 MB at a million vertices)
/// is then never needed.
class Bilaplacian_on_demand
{
public:
  explicit Bilaplacian_on_demand(const Mesh_arrays& m)
    : m_mesh(&m)
  {}

  /// the whole matrix, built on the first call (not thread-safe)
  const Sparse& operator()() const
  {
    if(!m_built)
    {
      bilaplacian(*m_mesh).swap(m_matrix); // see given_or_built_bilaplacian()
      m_built = true;
    }
    return m_matrix;
  }

  /// the whole matrix when it was built, else nullptr
  const Sparse* if_built() const { return m_built ? &m_matrix : nullptr; }

private:
  const Mesh_arrays* m_mesh;
  mutable Sparse m_matrix;
  mutable bool m_built = false;
};

/// The vertex normals of `m`: `given` when the caller has them (see
/// vertex_normals()), else computed into `own`.
inline const std::vector<Vec3>& given_or_own_vertex_normals(const Mesh_arrays& m, const std::vector<Vec3>* given,
                                                            std::vector<Vec3>& own)
{
  if(given != nullptr)
    return *given;
  own = vertex_normals(m, m.points);
  return own;
}

/// Runs `solve` on a coarse sampling's system with a solver of its own when one
/// can be made, else with `solver`: the caller's solver keeps its analysis of
/// the fine pattern, which the detail-scale search refactors between these
/// calls (a coarse system small enough for SimplicialLDLT would make the shared
/// solver drop CHOLMOD's analysis).
template <typename Solver, typename Solve>
Solve_status solve_with_own_solver(Solver& solver, const Solve& solve)
{
  if constexpr(std::is_default_constructible<Solver>::value)
  {
    (void)solver;
    Solver own;
    return solve(own);
  }
  else
    return solve(solver);
}

/// Eq. (1): the positions that minimise ||L X||^2 + sum_i weight_i ||x_i - p_i||^2,
/// the border and isolated vertices fixed.
template <typename Solver>
Solve_status weighted_low_pass(const Mesh_arrays& m, const std::vector<double>& weight, const Sparse& bilaplacian,
                               Solver& solver, std::vector<Vec3>& filtered)
{
  const std::size_t n = m.number_of_vertices();
  std::vector<char> pinned(n, 0);
  Eigen::MatrixXd X = to_matrix(m.points), B = Eigen::MatrixXd::Zero(Eigen::Index(n), 3);
  for(std::size_t i = 0; i < n; ++i)
  {
    pinned[i] = m.on_border[i] || m.valence(i) == 0;
    if(!pinned[i])
      B.row(Eigen::Index(i)) = weight[i] * X.row(Eigen::Index(i));
  }
  const Solve_status status = solve_pinned(bilaplacian, B, pinned, X, solver, &weight);
  if(status.success)
    filtered = to_points(X);
  return status;
}

/// Section 3.1, eq. (1)-(3), with weights made independent of the resolution.
///
/// Eq. (1) filters V with (L^T L + A)^-1 A. For a mode of wavelength w the
/// normalised uniform Laplacian has eigenvalue ~ (pi h / w)^2, so alpha =
/// (pi h / scale)^4 puts the cut-off at wavelength `scale` whatever the edge
/// length h. The paper's 1 / sum ||n_j - n_i||^2 survives as a factor in (0, 1],
/// relative to the normal variation a base curved at that scale would show.
/// Eq. (3): reliable normals are hard constraints (the limit of the paper's
/// large weight w), and the rest minimise ||L N||^2.
/// `normals_of_m`, when given, are vertex_normals() of `m`.
template <typename Solver>
Solve_status smoothed_surface_normals_on_mesh(const Mesh_arrays& m, double scale, Solver& solver,
                                              std::vector<Vec3>& smoothed_normals, const Sparse* bilaplacian,
                                              const std::vector<Vec3>* normals_of_m = nullptr)
{
  const std::size_t n = m.number_of_vertices();
  const double h = m.mean_edge_length;
  std::vector<Vec3> own_normals;
  const std::vector<Vec3>& normals = given_or_own_vertex_normals(m, normals_of_m, own_normals);

  const double cutoff = std::pow(pi * h / scale, 4);
  // normal variation over a 1-ring (valence 6) of a surface bent at radius `scale`
  const double base_variation = 6. * std::pow(h / scale, 2);
  Sparse own;
  const Sparse& A = given_or_built_bilaplacian(m, bilaplacian, own);
  std::vector<double> weight(n, 0.);
  for(std::size_t i = 0; i < n; ++i)
  {
    if(m.on_border[i] || m.valence(i) == 0)
      continue;
    double variation = 0.;
    for(std::size_t k = m.ring_begin[i]; k < m.ring_begin[i + 1]; ++k)
      variation += (normals[m.ring[k]] - normals[i]).squaredNorm();
    weight[i] = cutoff * base_variation / (base_variation + variation);
  }
  std::vector<Vec3> filtered;
  const Solve_status status = weighted_low_pass(m, weight, A, solver, filtered);
  if(status.success)
    smoothed_normals = vertex_normals(m, filtered);
  return status;
}

/// Whether the cut-off `scale` spans the 45 edge lengths that a sampling of
/// one-ring balls needs (see coarse_sampling_for()).
inline bool wide_enough_for_means(const Mesh_arrays& m, double scale)
{
  return m.mean_edge_length > 0. && scale >= 45. * m.mean_edge_length;
}

/// The radius of the balls of a coarse sampling (see coarse_sampling()) that
/// carries eq. (1) as faithfully as the samplings the defaults were set at, or 0
/// when the mesh itself is no finer. Eq. (1) passes wavelengths above `scale`
/// only, so its result varies on that scale. The defaults hold on the suites'
/// meshes, 90 to 186 edge lengths along the bounding-box diagonal: their
/// vertices are 1.1 to 2.2 reference spacings apart (see reference_spacing()).
/// Seeds 2 r + 1 to about 3 r rings apart stay within two such spacings (or
/// two hundredths of the cut-off, whichever is smaller; the default cut-off is
/// 100 reference spacings) for r = 2 k / 3, with k edge lengths per spacing.
inline int coarse_smoothing_radius(const Mesh_arrays& m, double scale)
{
  if(!(m.mean_edge_length > 0.))
    return 0;
  const double spacing = std::min(reference_spacing(m), scale / 100.);
  return int(std::min(std::floor(2. * spacing / m.mean_edge_length + 1e-9), 1e6)) / 3;
}

/// The coarse sampling on which eq. (1) with cut-off `scale` is solved over `m`:
/// `given` when there is one, else built into `own` when the mesh is finer than
/// the cut-off needs (see coarse_smoothing_radius()); null when it is not. The
/// stages after eq. (1) work on the same sampling of the same surface.
///
/// With `at_reference_sampling`, a mesh no finer than the reference sampling
/// (radius 0 by the rule) gets balls of one ring, seeds about 3 rings (3
/// spacings) apart, when the cut-off spans at least 45 edge lengths: 15 seeds
/// per cut-off wavelength, over which the linear interpolation of a sine errs by
/// (pi / 15)^2 / 8 < 0.6% of its amplitude (with 12, at 37 edge lengths, the
/// detail search missed the noise of six noisy cases of 3,600 vertices).
/// Smoothing a 15K-vertex disc then took 0.018 s instead of 0.25 s. The
/// refill's position rounds need seeds within two spacings (on such seeds the
/// spheres of the suite ran out of rounds), so they keep the rule. Where that
/// sampling's normals would decide what the fine solve's decide otherwise (a
/// surface not coherent as it is, no relief found), the fine solve is run
/// instead (see extract_at_scale() and extract_core()). Such a sampling, whose
/// seeds lie farther apart than the rule's, low-passes the means of its
/// aggregates: a texture a few spacings long, sampled every 3 spacings, aliases
/// to long waves that eq. (1) passes (two textured cases of the scan suite lost
/// their relief, a closed sphere all but a fifth of it), and the mean over a
/// ball of one ring is its prefilter.
inline const Coarse_sampling* coarse_sampling_for(const Mesh_arrays& m, double scale, const Coarse_sampling* given,
                                                  Coarse_sampling& own, bool at_reference_sampling = false)
{
  if(given != nullptr)
    return given;
  // the rule's radius, or balls of one ring whose means eq. (1) low-passes
  const int by_rule = coarse_smoothing_radius(m, scale);
  const bool of_means = by_rule == 0 && at_reference_sampling && wide_enough_for_means(m, scale);
  if(by_rule == 0 && !of_means)
    return nullptr;
  own = coarse_sampling(m, of_means ? 1 : by_rule);
  own.low_pass_of_means = of_means;
  return &own;
}

/// The means of the fine points of each aggregate of `c`.
inline std::vector<Vec3> aggregate_means(const Mesh_arrays& m, const Coarse_sampling& c)
{
  std::vector<Vec3> sum(c.seed.size(), Vec3::Zero());
  std::vector<double> count(c.seed.size(), 0.);
  for(std::size_t v = 0; v < m.number_of_vertices(); ++v)
    if(c.aggregate[v] != Coarse_sampling::none)
    {
      sum[c.aggregate[v]] += m.points[v];
      count[c.aggregate[v]] += 1.;
    }
  for(std::size_t s = 0; s < sum.size(); ++s)
    sum[s] /= count[s]; // a seed is in its own aggregate
  return sum;
}

/// Eq. (1) (see smoothed_surface_normals_on_mesh()) on the coarse sampling `c`
/// (see coarse_sampling()), the smoothed normals brought back to every vertex
/// (see interpolated_normals()); `normals_of_m`, when given, are vertex_normals() of `m`.
template <typename Solver>
Solve_status coarse_smoothed_surface_normals(const Mesh_arrays& m, double scale, const Coarse_sampling& c,
                                             Solver& solver, std::vector<Vec3>& smoothed_normals,
                                             const std::vector<Vec3>* normals_of_m = nullptr)
{
  std::vector<Vec3> coarse_normals;
  Mesh_arrays of_means;
  if(c.low_pass_of_means)
  {
    of_means = c.mesh;
    of_means.points = aggregate_means(m, c);
  }
  const Mesh_arrays& filtered = c.low_pass_of_means ? of_means : c.mesh;
  const Solve_status status = solve_with_own_solver(solver, [&](auto& coarse_solver) {
    return smoothed_surface_normals_on_mesh(filtered, scale, coarse_solver, coarse_normals, nullptr);
  });
  std::vector<Vec3> own_normals;
  if(status.success)
    smoothed_normals =
      interpolated_normals(m, c, coarse_normals, given_or_own_vertex_normals(m, normals_of_m, own_normals));
  return status;
}

/// As above, on the sampling with balls of `radius` rings.
template <typename Solver>
Solve_status coarse_smoothed_surface_normals(const Mesh_arrays& m, double scale, int radius, Solver& solver,
                                             std::vector<Vec3>& smoothed_normals)
{
  return coarse_smoothed_surface_normals(m, scale, coarse_sampling(m, radius), solver, smoothed_normals);
}

/// Eq. (1), on a coarse sampling when the mesh is finer than the filter needs
/// (see coarse_sampling_for(); `sampling`, when given, is that sampling of `m`):
/// the bilaplacian of a million vertices has a factor of 1.6 GB, that of its
/// sampling about 6 rings apart one of some tens of MB, and the smoothed normals
/// vary on the cut-off's scale, which the sampling resolves. `bilaplacian`, when
/// given, is the fine mesh's; `normals_of_m`, when given, are vertex_normals() of `m`.
template <typename Solver>
Solve_status smoothed_surface_normals(const Mesh_arrays& m, double scale, Solver& solver,
                                      std::vector<Vec3>& smoothed_normals, const Sparse* bilaplacian = nullptr,
                                      const Coarse_sampling* sampling = nullptr,
                                      const std::vector<Vec3>* normals_of_m = nullptr)
{
  Coarse_sampling own;
  const Coarse_sampling* c = coarse_sampling_for(m, scale, sampling, own);
  if(c == nullptr)
    return smoothed_surface_normals_on_mesh(m, scale, solver, smoothed_normals, bilaplacian, normals_of_m);
  return coarse_smoothed_surface_normals(m, scale, *c, solver, smoothed_normals, normals_of_m);
}

/// As above, the fine mesh's L^T L asked for only when it is solved on.
template <typename Solver>
Solve_status smoothed_surface_normals(const Mesh_arrays& m, double scale, Solver& solver,
                                      std::vector<Vec3>& smoothed_normals, const Bilaplacian_on_demand& bilaplacian,
                                      const Coarse_sampling* sampling = nullptr,
                                      const std::vector<Vec3>* normals_of_m = nullptr)
{
  const bool coarse = sampling != nullptr || coarse_smoothing_radius(m, scale) > 0;
  return smoothed_surface_normals(m, scale, solver, smoothed_normals, coarse ? nullptr : &bilaplacian(), sampling,
                                  normals_of_m);
}

/// The vertices whose normal is within `reliable_cosine` of the smoothed one.
inline std::vector<char> normals_agreeing(const Mesh_arrays& m, const std::vector<Vec3>& normals,
                                          const std::vector<Vec3>& smoothed_normals, double reliable_cosine)
{
  std::vector<char> agree(m.number_of_vertices(), 0);
  for(std::size_t i = 0; i < agree.size(); ++i)
    agree[i] = (m.valence(i) > 0 && normals[i].dot(smoothed_normals[i]) >= reliable_cosine) ? 1 : 0;
  return agree;
}

/// Eq. (3) on the coarse sampling `c` (see coarse_sampling()): the seeds of
/// reliable vertices keep their normals, the others minimise ||L N||^2 over the
/// seeds, and every unreliable vertex takes the fit of the seeds' normals around
/// it (see interpolated_normals()). The filled normals vary on the scale of the
/// unreliable patches' own width, which the sampling resolves as it resolves
/// eq. (1)'s cut-off; `filled` keeps `normals` at the reliable vertices. Fails
/// where a free part of the seeds has no pinned seed.
template <typename Solver>
Solve_status coarse_filled_normals(const Mesh_arrays& m, const Coarse_sampling& c, const std::vector<char>& reliable,
                                   const std::vector<Vec3>& normals, Solver& solver, std::vector<Vec3>& filled)
{
  const Mesh_arrays& coarse = c.mesh;
  const std::size_t nc = coarse.number_of_vertices();
  std::vector<char> pinned(nc);
  Eigen::MatrixXd N(Eigen::Index(nc), 3);
  for(std::size_t s = 0; s < nc; ++s)
  {
    pinned[s] = reliable[c.seed[s]] || coarse.valence(s) == 0;
    N.row(Eigen::Index(s)) = normals[c.seed[s]].transpose();
  }
  Solve_status status;
  if(!every_free_component_is_anchored(coarse, pinned))
  {
    status.success = false;
    status.reason = "the coarse sampling leaves unreliable seeds without a reliable one";
    return status;
  }
  status = solve_with_own_solver(solver, [&](auto& coarse_solver) {
    return solve_pinned(bilaplacian(coarse), Eigen::MatrixXd(), pinned, N, coarse_solver);
  });
  if(!status.success)
    return status;
  std::vector<Vec3> coarse_normals(nc);
  for(std::size_t s = 0; s < nc; ++s)
  {
    const Vec3 v = N.row(Eigen::Index(s)).transpose();
    coarse_normals[s] = v.norm() > 1e-12 ? Vec3(v.normalized()) : Vec3(Vec3::Zero());
  }
  filled = interpolated_normals(m, c, coarse_normals, normals, &reliable);
  return status;
}

/// `normals_of_m`, when given, are vertex_normals() of `m`.
template <typename Solver>
Normal_smoothing_output smooth_normals_core(const Mesh_arrays& m, double scale, double reliable_cosine,
                                            int erosion_rings, const std::vector<char>* forced_unreliable,
                                            Solver& solver, const std::vector<Vec3>* precomputed_smoothed = nullptr,
                                            const Sparse* bilaplacian = nullptr,
                                            const Coarse_sampling* sampling = nullptr,
                                            const std::vector<Vec3>* normals_of_m = nullptr)
{
  Normal_smoothing_output out;
  const std::size_t n = m.number_of_vertices();
  std::vector<Vec3> own_normals;
  const std::vector<Vec3>& normals = given_or_own_vertex_normals(m, normals_of_m, own_normals);
  std::vector<Vec3> smoothed_normals;
  if(precomputed_smoothed != nullptr)
    smoothed_normals = *precomputed_smoothed;
  else
  {
    out.status = smoothed_surface_normals(m, scale, solver, smoothed_normals, bilaplacian, nullptr, &normals);
    if(!out.status.success)
      return out;
  }

  std::vector<char> reliable = normals_agreeing(m, normals, smoothed_normals, reliable_cosine);
  if(forced_unreliable != nullptr)
    for(std::size_t i = 0; i < n; ++i)
      if((*forced_unreliable)[i])
        reliable[i] = 0;
  reliable = dilate(m, reliable, erosion_rings, false);
  for(std::size_t i = 0; i < n; ++i)
    if(m.valence(i) == 0)
      reliable[i] = 1; // isolated: nothing to smooth, keep its own normal

  out.number_of_reliable = std::size_t(std::count(reliable.begin(), reliable.end(), 1));
  Eigen::MatrixXd N = to_matrix(normals);
  if(out.number_of_reliable == 0 || !every_free_component_is_anchored(m, reliable))
  {
    out.status.success = false;
    out.status.reason = "no reliable normals anchor part of the surface (the whole region looks like relief)";
    return out;
  }
  // Where eq. (1) is solved on the coarse sampling, so is eq. (3) (at a million
  // vertices the fine system has some 100,000 unknowns, a factorization of 1 s)
  Coarse_sampling own_sampling;
  const Coarse_sampling* c = coarse_sampling_for(m, scale, sampling, own_sampling);
  if(c != nullptr && coarse_filled_normals(m, *c, reliable, normals, solver, out.normals).success)
  {
    out.reliable.swap(reliable);
    return out;
  }
  Sparse own;
  const Sparse& A = given_or_built_bilaplacian(m, bilaplacian, own, &reliable);
  out.status = solve_pinned(A, Eigen::MatrixXd(), reliable, N, solver);
  if(!out.status.success)
    return out;
  out.normals.resize(n);
  for(std::size_t i = 0; i < n; ++i)
  {
    Vec3 v = N.row(Eigen::Index(i)).transpose();
    const double l = v.norm();
    out.normals[i] = l > 1e-12 ? Vec3(v / l) : normals[i];
  }
  out.reliable.swap(reliable);
  return out;
}

/// Least-squares integration of a guidance field given per face edge: the
/// positions minimise sum over faces f and their edges (a, b) of
/// ||x_b - x_a - guide(f, k, p_b - p_a)||^2 (the edge from corner k of f to
/// corner k + 1), the pinned vertices keeping `X`'s
/// positions (a Poisson system on the graph Laplacian). `X` holds the input
/// positions on entry and the result on success.
template <typename Guide, typename Solver>
Solve_status integrate_edge_vectors(const Mesh_arrays& m, const Guide& guide, const std::vector<char>& pinned,
                                    std::vector<Vec3>& X, Solver& solver, bool factored = false)
{
  const std::size_t n = m.number_of_vertices();
  // faces per edge, at the edge's two places in the rings: the matrix is the
  // graph Laplacian with these weights, built in place (a list of 12 triplets
  // per face took 383 MB at a million vertices, more than the system itself)
  std::vector<int> faces_on_edge(m.ring.size(), 0);
  auto slot = [&](std::size_t a, std::size_t b) {
    return std::size_t(std::lower_bound(m.ring.begin() + std::ptrdiff_t(m.ring_begin[a]),
                                        m.ring.begin() + std::ptrdiff_t(m.ring_begin[a + 1]), b) -
                       m.ring.begin());
  };
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(Eigen::Index(n), 3);
  for(std::size_t f = 0; f < m.faces.size(); ++f)
  {
    const auto& tri = m.faces[f];
    if(pinned[tri[0]] && pinned[tri[1]] && pinned[tri[2]])
      continue; // only the free rows are solved for
    for(int k = 0; k < 3; ++k)
    {
      const std::size_t a = tri[std::size_t(k)], b = tri[std::size_t((k + 1) % 3)];
      const Vec3 g = guide(f, std::size_t(k), Vec3(X[b] - X[a]));
      ++faces_on_edge[slot(a, b)];
      ++faces_on_edge[slot(b, a)];
      B.row(Eigen::Index(a)) -= g.transpose();
      B.row(Eigen::Index(b)) += g.transpose();
    }
  }
  Sparse A(static_cast<int>(n), static_cast<int>(n));
  A.reserve(Eigen::Index(m.ring.size() + n));
  for(std::size_t i = 0; i < n; ++i)
  {
    A.startVec(Eigen::Index(i));
    double degree = 0.;
    for(std::size_t k = m.ring_begin[i]; k < m.ring_begin[i + 1]; ++k)
      degree += faces_on_edge[k];
    bool diagonal_placed = false;
    for(std::size_t k = m.ring_begin[i]; k < m.ring_begin[i + 1]; ++k)
    {
      if(!diagonal_placed && m.ring[k] > i && degree > 0.)
      {
        A.insertBack(Eigen::Index(i), Eigen::Index(i)) = degree;
        diagonal_placed = true;
      }
      if(faces_on_edge[k] > 0)
        A.insertBack(Eigen::Index(m.ring[k]), Eigen::Index(i)) = -double(faces_on_edge[k]);
    }
    if(!diagonal_placed && degree > 0.)
      A.insertBack(Eigen::Index(i), Eigen::Index(i)) = degree;
  }
  A.finalize();
  Eigen::MatrixXd Y = to_matrix(X);
  Solve_status status = solve_pinned(A, B, pinned, Y, solver, nullptr, factored);
  if(status.success)
    X = to_points(Y);
  return status;
}

/// Section 3.2: rotate every triangle onto the smoothed normal field and stitch
/// the triangles back together by least squares (a Poisson system on the edge
/// vectors), the pinned vertices keeping their input positions.
template <typename Solver>
Solve_status reconstruct_base_core(const Mesh_arrays& m, const std::vector<Vec3>& smoothed,
                                   const std::vector<char>& fixed, std::vector<Vec3>& base, Solver& solver)
{
  const std::size_t n = m.number_of_vertices();
  std::vector<char> pinned = fixed;
  for(std::size_t i = 0; i < n; ++i)
    if(m.valence(i) == 0)
      pinned[i] = 1;
  Solve_status status;
  if(std::find(fixed.begin(), fixed.end(), 1) == fixed.end() || !every_free_component_is_anchored(m, pinned))
  {
    status.success = false;
    status.reason = "nothing anchors the base surface on a closed part: it has neither a boundary nor a coherent patch of reliable normals (give a region of interest)";
    return status;
  }
  // quaternions: 64 MB at a million vertices where the matrices took 144 MB
  std::vector<Eigen::Quaterniond> rotation(m.faces.size(), Eigen::Quaterniond::Identity());
  for(std::size_t f = 0; f < m.faces.size(); ++f)
  {
    const auto& tri = m.faces[f];
    const Vec3 from = face_normal(m, m.points, f);
    const Vec3 to = smoothed[tri[0]] + smoothed[tri[1]] + smoothed[tri[2]];
    if(from.norm() > 0. && to.norm() > 0.)
      rotation[f] = Eigen::Quaterniond::FromTwoVectors(from, to);
  }
  base = m.points;
  return integrate_edge_vectors(
    m, [&](std::size_t f, std::size_t, const Vec3& e) { return Vec3(rotation[f].toRotationMatrix() * e); }, pinned,
    base, solver);
}

/// Section 3.2 on the coarse sampling `c` (see coarse_sampling()), the base
/// brought back to every free vertex by a linear
/// fit in the tangent plane of its smoothed normal (see fit_in_tangent_planes());
/// the `fixed` vertices keep their input positions. The base is integrated from
/// the smoothed normals and varies on their scale, which the sampling resolves;
/// the heights keep the input's finer detail. Fails where the seeds leave a free
/// part without anchors (a patch of anchors narrower than a ball).
template <typename Solver>
Solve_status coarse_reconstructed_base(const Mesh_arrays& m, const std::vector<Vec3>& smoothed,
                                       const std::vector<char>& fixed, const Coarse_sampling& c,
                                       std::vector<Vec3>& base, Solver& solver)
{
  const Mesh_arrays& coarse = c.mesh;
  const std::size_t nc = coarse.number_of_vertices();
  // a seed on no coarse face has no edge vector to follow: it is pinned and
  // takes no part in the fit
  const std::vector<char> on_face = seeds_on_faces(c);
  std::vector<Vec3> coarse_smoothed(nc);
  std::vector<char> coarse_fixed(nc);
  for(std::size_t s = 0; s < nc; ++s)
  {
    coarse_smoothed[s] = smoothed[c.seed[s]];
    coarse_fixed[s] = fixed[c.seed[s]] || !on_face[s];
  }
  std::vector<Vec3> coarse_base;
  const Solve_status status = reconstruct_base_core(coarse, coarse_smoothed, coarse_fixed, coarse_base, solver);
  if(!status.success)
    return status;
  base = m.points;
  fit_in_tangent_planes(
    m, c, coarse_base, on_face, [&](std::size_t v) { return smoothed[v]; },
    [&](std::size_t v, const Vec3& fitted) {
      if(!fixed[v])
        base[v] = fitted;
    });
  return status;
}

/// Section 3.2, on a coarse sampling when the mesh is finer than the smoothed
/// normals need (see coarse_sampling_for(); `sampling`, when given, is that
/// sampling of `m`), else on the mesh itself, as when the coarse seeds cannot
/// anchor the base.
template <typename Solver>
Solve_status reconstructed_base(const Mesh_arrays& m, const std::vector<Vec3>& smoothed,
                                const std::vector<char>& fixed, double smoothing_scale, std::vector<Vec3>& base,
                                Solver& solver, const Coarse_sampling* sampling = nullptr)
{
  Coarse_sampling own;
  const Coarse_sampling* c = coarse_sampling_for(m, smoothing_scale, sampling, own);
  if(c != nullptr && solve_with_own_solver(solver, [&](auto& coarse_solver) {
       return coarse_reconstructed_base(m, smoothed, fixed, *c, base, coarse_solver);
     }).success)
    return Solve_status();
  return reconstruct_base_core(m, smoothed, fixed, base, solver);
}

/// Eq. (1) with one weight for every vertex: the positions filtered with their
/// cut-off at wavelength `scale` (see smooth_normals_core()), the border fixed.
/// Detail narrower than `scale` (texture, scan noise) is removed; shapes wider
/// than it are kept.
template <typename Solver>
Solve_status low_pass_positions(const Mesh_arrays& m, double scale, std::vector<Vec3>& filtered, Solver& solver,
                                const Sparse& bilaplacian)
{
  const std::vector<double> weight(m.number_of_vertices(), std::pow(pi * m.mean_edge_length / scale, 4));
  return weighted_low_pass(m, weight, bilaplacian, solver, filtered);
}

/// Where the base is anchored. On every connected part, the largest connected
/// patch of reliable normals is its background: it surrounds the reliefs and
/// joins up around them, while reliable patches inside a relief are its flat
/// tops, cut off by slopes. A part with a boundary is anchored on its boundary,
/// except where the boundary cuts a relief (a run of boundary vertices off the
/// background that holds a relief's top): those stay free instead of pinning
/// the base to the relief. A closed part is anchored on the patch itself.
///
/// With `free_cut_reliefs` false the whole boundary anchors: over fine detail,
/// the boundary's normals are noisy and a reliable vertex on it proves nothing.
/// `anchored_off_background`, when given, receives the boundary vertices that
/// anchor although they lie off the background patch (with `free_cut_reliefs`
/// only): a relief cut by the boundary whose top is curved has no reliable
/// vertex on the boundary, and only the segmentation can tell it.
inline std::vector<char> base_anchors(const Mesh_arrays& m, const std::vector<char>& reliable, bool* closed_part = nullptr,
                                      bool free_cut_reliefs = true,
                                      std::vector<char>* anchored_off_background = nullptr)
{
  const std::size_t n = m.number_of_vertices();
  std::vector<char> all(n, 0);
  for(std::size_t i = 0; i < n; ++i)
    all[i] = m.valence(i) > 0;
  int parts = 0;
  const std::vector<int> part = connected_components(m, all, &parts);
  std::vector<char> part_has_border(std::size_t(parts) + 1, 0);
  for(std::size_t i = 0; i < n; ++i)
    if(m.on_border[i])
      part_has_border[std::size_t(part[i])] = 1;
  const std::vector<int> patch = connected_components(m, reliable);
  // components are numbered by decreasing size: the smallest id seen in a part is its largest
  std::vector<int> best(std::size_t(parts) + 1, 0);
  for(std::size_t i = 0; i < n; ++i)
  {
    const std::size_t p = std::size_t(part[i]);
    if(patch[i] != 0 && m.valence(i) > 0 && (best[p] == 0 || patch[i] < best[p]))
      best[p] = patch[i];
  }
  std::vector<char> border_in_patch(std::size_t(parts) + 1, 0), outside(n, 0);
  for(std::size_t i = 0; i < n; ++i)
  {
    const bool in_patch = patch[i] != 0 && patch[i] == best[std::size_t(part[i])];
    if(m.on_border[i] && in_patch)
      border_in_patch[std::size_t(part[i])] = 1;
    outside[i] = m.on_border[i] && !in_patch;
  }
  // A run of boundary vertices off the background is a relief cut by the
  // boundary when it holds a reliable vertex (the relief's top); without one it
  // is the base bending away from the smoothed surface, and stays anchored.
  int runs = 0;
  const std::vector<int> run = connected_components(m, outside, &runs);
  std::vector<char> run_is_relief(std::size_t(runs) + 1, 0);
  for(std::size_t i = 0; i < n; ++i)
    if(run[i] > 0 && patch[i] != 0)
      run_is_relief[std::size_t(run[i])] = 1;
  std::vector<char> anchors(n, 0);
  if(closed_part != nullptr)
    *closed_part = false;
  if(anchored_off_background != nullptr)
    anchored_off_background->assign(n, 0);
  for(std::size_t i = 0; i < n; ++i)
  {
    if(m.valence(i) == 0)
      continue;
    const std::size_t p = std::size_t(part[i]);
    const bool in_patch = patch[i] != 0 && patch[i] == best[p];
    if(part_has_border[p])
    {
      anchors[i] = m.on_border[i] &&
                   (!free_cut_reliefs || in_patch || !border_in_patch[p] || !run_is_relief[std::size_t(run[i])]);
      if(anchored_off_background != nullptr && free_cut_reliefs && anchors[i] && !in_patch && border_in_patch[p])
        (*anchored_off_background)[i] = 1;
    }
    else
    {
      anchors[i] = in_patch;
      if(closed_part != nullptr)
        *closed_part = true;
    }
  }
  return anchors;
}

/// The vertices that a fill of `region` keeps where they are: those outside
/// it, those that never move, and isolated ones.
inline std::vector<char> pinned_outside(const Mesh_arrays& m, const std::vector<char>& region,
                                        const std::vector<char>& never_moves)
{
  std::vector<char> pinned(m.number_of_vertices(), 1);
  for(std::size_t i = 0; i < pinned.size(); ++i)
    pinned[i] = !region[i] || never_moves[i] || m.valence(i) == 0;
  return pinned;
}

/// The vertices a fill of `region` keeps (pinned_outside()) in `pinned`, and a
/// failure when a free part has none of them to anchor it.
inline Solve_status pin_outside_region(const Mesh_arrays& m, const std::vector<char>& region,
                                       const std::vector<char>& never_moves, std::vector<char>& pinned)
{
  pinned = pinned_outside(m, region, never_moves);
  Solve_status status;
  if(!every_free_component_is_anchored(m, pinned))
  {
    status.success = false;
    status.reason = "the region to fill covers a whole connected component: nothing anchors the base there";
  }
  return status;
}

/// Unit face normals, each the mean of its vertices' rows of `N`.
inline std::vector<Vec3> mean_face_normals(const Mesh_arrays& m, const Eigen::MatrixXd& N)
{
  std::vector<Vec3> face_normals(m.faces.size());
  for(std::size_t f = 0; f < m.faces.size(); ++f)
  {
    const auto& tri = m.faces[f];
    Vec3 nf = (N.row(Eigen::Index(tri[0])) + N.row(Eigen::Index(tri[1])) + N.row(Eigen::Index(tri[2]))).transpose();
    const double len = nf.norm();
    face_normals[f] = len > 0. ? Vec3(nf / len) : nf;
  }
  return face_normals;
}

/// The guide that maps an edge of the input to its footprint on the base: a
/// vertex at height h over the base lies at p + h n, so the edge (a, b) is the
/// base's edge plus h_b n_b - h_a n_a (`offset`); that term taken out, what is
/// left of the normal component goes with the projection onto the face's
/// tangent plane. Over a curved base the offset also stretches the edge along
/// the surface, by h times the curvature (8% for a relief of height 0.08 on
/// the unit sphere): the projection alone keeps that.
inline auto footprint_edges(const Mesh_arrays& m, const std::vector<Vec3>& offset, const std::vector<Vec3>& face_normals)
{
  return [&m, &offset, &face_normals](std::size_t f, std::size_t k, const Vec3& e) {
    const auto& tri = m.faces[f];
    const Vec3 d = e - (offset[tri[(k + 1) % 3]] - offset[tri[k]]);
    return Vec3(d - d.dot(face_normals[f]) * face_normals[f]);
  };
}

/// The one vector that the rows of `normals` at the `pinned` vertices all are,
/// to 1e-9 of its length, or zero when they differ. A fill pinned on it by an
/// operator that vanishes on constants (as the Laplacians and bilaplacians here
/// do) is that vector, so it needs no system: over the flat background that
/// height maps, CAD models and stamped plates have around their reliefs. The
/// tolerance is below the relative error that a solve of the fills' systems
/// carries anyway (the condition of a bilaplacian grows as the fourth power of
/// the region's width in edges, 10^8 at 100 edges, times the unit roundoff).
inline Vec3 common_pinned_row(const Eigen::MatrixXd& normals, const std::vector<char>& pinned)
{
  Vec3 common = Vec3::Zero();
  bool first = true;
  for(std::size_t i = 0; i < pinned.size(); ++i)
    if(pinned[i])
    {
      const Vec3 row = normals.row(Eigen::Index(i)).transpose();
      if(first)
      {
        common = row;
        first = false;
      }
      // written so that a value that is not finite differs
      else if(!((row - common).norm() <= 1e-9 * common.norm()))
        return Vec3::Zero();
    }
  return common;
}

/// Whether a normal fill pinned on `pinned` fills its normals a second time
/// (see fill_base_core()): when it is pinned on a tenth of the surface or more.
/// `used_vertices` as in fill_base_core().
inline bool fills_normals_twice(const Mesh_arrays& m, const std::vector<char>& pinned, std::size_t used_vertices)
{
  const std::size_t number_free = std::size_t(std::count(pinned.begin(), pinned.end(), char(0)));
  return 10 * number_free <= 9 * (used_vertices > 0 ? used_vertices : m.number_of_used_vertices());
}

/// Whether the normal fill of `region` over the input positions of `m` (see
/// fill_base_core(), `fixed` and `used_vertices` as there) solves a system for
/// its first normals and fills them again after: then the first normals only
/// set the second fill's offsets, and a coarser fill of them serves.
inline bool first_fill_solves_before_a_second(const Mesh_arrays& m, const std::vector<char>& region,
                                              const std::vector<char>& fixed, std::size_t used_vertices)
{
  const std::vector<char> pinned = pinned_outside(m, region, fixed);
  return fills_normals_twice(m, pinned, used_vertices) &&
         common_pinned_row(to_matrix(vertex_normals(m, m.points)), pinned).squaredNorm() == 0.;
}

/// Replaces the base inside `region` by a surface that continues the base
/// around it. The normals are filled first: inside the region they minimise
/// ||L N||^2 with the normals around it fixed (eq. (3) with the region as the
/// unreliable set). Then every edge is projected onto the tangent plane of its
/// face's filled normal, which maps a relief edge to its footprint on the base,
/// and the projected edges are integrated by a Poisson system pinned outside the
/// region (Section 3.2 with projection instead of rotation, so that the lengths
/// are those of the base and not of the relief's slopes). Filling normals rather
/// than positions reproduces spheres and cylinders to high order: their normals
/// are nearly linear, while their positions are not. A second normal fill
/// follows: the edges' offset over the first base taken out, the cotangent
/// bilaplacian of their footprint, pinned Max-weighted normals (see the body;
/// exact where the uniform one follows the sampling). Border vertices never move.
///
/// With `fill_positions`, the positions themselves minimise ||L X||^2 instead:
/// less accurate on curved bases (quartic terms are lost), but a region pinned
/// a little inside a relief's foot only lifts the base by the foot's height
/// there, while pinned tilted normals would bend the whole fill. The extraction
/// grows its region with this variant and makes the final base with the other.
/// `fixed`, when given, replaces the border as the set that never moves (a
/// textured or noisy background takes smoothing_fill_core() instead).
///
/// Both fills solve the same system: with
/// `filled_normals`, a position fill also solves for the normals (one
/// factorization, six right-hand sides) and stores them, and a normal fill of
/// the same region and input takes them from there instead of solving again.
/// `used_vertices`, when `m` is a Submesh around the region, is the number of
/// used vertices of the whole mesh (0: those of `m`).
template <typename Solver>
Solve_status fill_base_core(const Mesh_arrays& m, const std::vector<char>& region, std::vector<Vec3>& base,
                            Solver& solver, bool fill_positions = false, const Sparse* bilaplacian = nullptr,
                            const std::vector<char>* fixed = nullptr, Eigen::MatrixXd* filled_normals = nullptr,
                            std::size_t used_vertices = 0)
{
  const std::size_t n = m.number_of_vertices();
  const std::vector<char>& never_moves = fixed != nullptr ? *fixed : m.on_border;
  std::vector<char> pinned;
  Solve_status status = pin_outside_region(m, region, never_moves, pinned);
  if(!status.success)
    return status;
  Sparse own;
  const auto region_bilaplacian = [&]() -> const Sparse& {
    return given_or_built_bilaplacian(m, bilaplacian, own, &pinned);
  };
  if(fill_positions)
  {
    const Sparse& A = region_bilaplacian();
    Eigen::MatrixXd X = to_matrix(base);
    if(filled_normals != nullptr)
    {
      Eigen::MatrixXd Y(Eigen::Index(n), 6);
      Y << X, to_matrix(vertex_normals(m, base));
      status = solve_pinned(A, Eigen::MatrixXd(), pinned, Y, solver);
      X = Y.leftCols(3);
      *filled_normals = Y.rightCols(3);
    }
    else
      status = solve_pinned(A, Eigen::MatrixXd(), pinned, X, solver);
    if(status.success)
      base = to_points(X);
    return status;
  }
  // a fill pinned on one normal (see common_pinned_row()) is that normal
  const auto fill_free_rows = [&](Eigen::MatrixXd& normals, const Vec3& normal) {
    for(std::size_t i = 0; i < n; ++i)
      if(!pinned[i])
        normals.row(Eigen::Index(i)) = normal.transpose();
  };
  Eigen::MatrixXd solved_normals;
  const bool given_normals = filled_normals != nullptr && filled_normals->rows() == Eigen::Index(n);
  if(!given_normals)
  {
    solved_normals = to_matrix(vertex_normals(m, base));
    // over a flat background the fill is the background's normal
    const Vec3 flat_normal = common_pinned_row(solved_normals, pinned);
    if(flat_normal.squaredNorm() > 0.)
      fill_free_rows(solved_normals, flat_normal);
    else
      status = solve_pinned(region_bilaplacian(), Eigen::MatrixXd(), pinned, solved_normals, solver);
    if(!status.success)
      return status;
  }
  const Eigen::MatrixXd& N = given_normals ? *filled_normals : solved_normals;
  // The two integrations below solve one Laplacian (the region's faces, the
  // same pins): with a solver of their own, its factor outlasts the cotangent
  // solve between them (a factorization of 0.7 s fewer at a million vertices).
  return solve_with_own_solver(solver, [&](Solver& integrator) -> Solve_status {
    const bool keeps_factor = &integrator != &solver;
    const std::vector<Vec3> input = base;
    std::vector<Vec3> face_normals = mean_face_normals(m, N);
    // The second fill below: the offset of the relief's edges taken out, the
    // normals filled again by the cotangent bilaplacian of the footprint's
    // triangles. Pinned on less than a tenth of the surface (a region grown over
    // nearly all of a noisy closed surface, chasing the noise), the fill
    // extrapolates from a patch: the first fill stays, which the uniform
    // operator keeps smoother (the second inflated such a sphere by 0.06 where
    // the first found nothing; the clean closed spheres of the evaluation are
    // pinned on 25% and more).
    const bool second_fill = fills_normals_twice(m, pinned, used_vertices);
    const std::vector<Vec3> no_offset(n, Vec3::Zero());
    // the second fill's pinned normals
    const Eigen::MatrixXd pinned_normals =
      second_fill ? to_matrix(max_weighted_vertex_normals(m, input)) : Eigen::MatrixXd();
    // Pinned on one normal, the second fill is that normal: at 60K vertices on
    // a plane, its factorization took 50 to 65 ms of the extraction's 160.
    const Vec3 flat_normal = second_fill ? common_pinned_row(pinned_normals, pinned) : Vec3::Zero();
    const bool flat_around = flat_normal.squaredNorm() > 0.;
    const auto integrate_as_they_are = [&] {
      status = integrate_edge_vectors(m, footprint_edges(m, no_offset, face_normals), pinned, base, integrator);
    };
    // the first fill integrates the edges as they are, while the other core
    // analyses the second fill's pattern, the uniform bilaplacian's (0.33 s
    // of the last round's 3 s at a million vertices)
    run_side_by_side(integrate_as_they_are, [&] {
      if(second_fill && keeps_factor && !flat_around)
      {
        analyse_pinned(region_bilaplacian(), pinned, solver);
        Sparse().swap(own);
      }
    });
    if(!status.success || !second_fill)
      return status;
    // the relief's offset over the first integration, along the filled normals
    std::vector<Vec3> offset(n, Vec3::Zero());
    for(std::size_t i = 0; i < n; ++i)
      if(!pinned[i])
      {
        Vec3 normal = N.row(Eigen::Index(i)).transpose();
        const double len = normal.norm();
        if(len > 0.)
          normal /= len;
        offset[i] = (input[i] - base[i]).dot(normal) * normal;
      }
    Eigen::MatrixXd second = pinned_normals;
    if(flat_around)
      fill_free_rows(second, flat_normal);
    else
    {
      const auto footprint = footprint_edges(m, offset, face_normals);
      const Sparse cotangent = cotangent_bilaplacian(m, pinned, [&](std::size_t f, std::size_t k) {
        const auto& tri = m.faces[f];
        return footprint(f, k, Vec3(input[tri[(k + 1) % 3]] - input[tri[k]]));
      });
      // a fill the cotangent system cannot give (a degenerate footprint) leaves the first one
      if(!solve_pinned(cotangent, Eigen::MatrixXd(), pinned, second, solver).success)
        return status;
    }
    face_normals = mean_face_normals(m, second);
    std::vector<Vec3> refilled = input;
    if(integrate_edge_vectors(m, footprint_edges(m, offset, face_normals), pinned, refilled, integrator, keeps_factor)
         .success)
      base.swap(refilled);
    return status;
  });
}

/// A position round of the refill (see fill_base_core()) on the coarse sampling
/// `c`: the seeds of `region` filled by the bilaplacian from the others, which
/// keep their input positions and the input's vertex normals (six right-hand
/// sides), the fill brought back to the region's fine vertices by a fit in the
/// tangent plane of `up` (see fit_in_tangent_planes()). `input_normals` are
/// the vertex normals of `m`, the same in every round. Such a round only sets
/// the region and gives the last round, which fills the mesh itself, its filled
/// normals (`filled_normals`: `input_normals`, filled in the region). The
/// fill is smooth where the region is, so the seeds resolve it; the heights of
/// the region then err by the fit's error, which the segmentation of a position
/// round tolerates since the last round measures again. Fails where no seed is
/// free or a free part of the sampling has no pinned seed.
template <typename Solver>
Solve_status coarse_filled_base(const Mesh_arrays& m, const Coarse_sampling& c, const std::vector<char>& region,
                                const std::vector<char>& fixed, const std::vector<Vec3>& up,
                                const std::vector<Vec3>& input_normals, std::vector<Vec3>& base,
                                std::vector<Vec3>& filled_normals, Solver& solver)
{
  const Mesh_arrays& coarse = c.mesh;
  const std::size_t nc = coarse.number_of_vertices();
  const std::vector<char> on_face = seeds_on_faces(c);
  std::vector<char> coarse_region(nc), coarse_fixed(nc);
  for(std::size_t s = 0; s < nc; ++s)
  {
    coarse_region[s] = region[c.seed[s]];
    coarse_fixed[s] = fixed[c.seed[s]] || !on_face[s];
  }
  std::vector<char> pinned;
  Solve_status status = pin_outside_region(coarse, coarse_region, coarse_fixed, pinned);
  if(status.success && std::find(pinned.begin(), pinned.end(), 0) == pinned.end())
  {
    status.success = false;
    status.reason = "no seed of the coarse sampling lies in the region";
  }
  if(!status.success)
    return status;
  Eigen::MatrixXd Y(Eigen::Index(nc), 6);
  for(std::size_t s = 0; s < nc; ++s)
    Y.row(Eigen::Index(s)) << coarse.points[s].transpose(), input_normals[c.seed[s]].transpose();
  Sparse own;
  const Sparse& A = given_or_built_bilaplacian(coarse, nullptr, own, &pinned);
  status = solve_with_own_solver(
    solver, [&](auto& coarse_solver) { return solve_pinned(A, Eigen::MatrixXd(), pinned, Y, coarse_solver); });
  if(!status.success)
    return status;
  const std::vector<Vec3> coarse_base = to_points(Y.leftCols(3)), coarse_normals = to_points(Y.rightCols(3));
  base = m.points;
  filled_normals = input_normals;
  const auto up_in_region = [&](std::size_t v) { return region[v] && !fixed[v] ? up[v] : Vec3(Vec3::Zero()); };
  fit_in_tangent_planes(m, c, coarse_base, on_face, up_in_region,
                        [&](std::size_t v, const Vec3& fitted) { base[v] = fitted; });
  fit_in_tangent_planes(m, c, coarse_normals, on_face, up_in_region, [&](std::size_t v, const Vec3& fitted) {
    if(fitted.squaredNorm() > 0.)
      filled_normals[v] = fitted.normalized();
  });
  return status;
}

/// The fits work in coordinates centred on the points and scaled by this, so
/// that their matrices are well conditioned whatever the units.
inline double rms_distance(const std::vector<Vec3>& points, const Vec3& origin)
{
  double sum = 0.;
  for(const Vec3& p : points)
    sum += (p - origin).squaredNorm();
  return points.empty() ? 0. : std::sqrt(sum / double(points.size()));
}

/// The zero set of a |y|^2 + b.y + c, y = (x - origin) / scale: a sphere, or a
/// plane when a = 0, so that a flat background is one of its shapes.
struct Algebraic_sphere
{
  Vec3 origin = Vec3::Zero();
  double scale = 1.;
  double a = 0., c = 0.;
  Vec3 b = Vec3::Zero();
  bool valid = false;

  /// The point of the sphere nearest `x`, by Newton steps along the gradient
  /// (radial on a sphere, constant on a plane); `x` itself when they fail.
  Vec3 project(const Vec3& x) const
  {
    Vec3 y = (x - origin) / scale;
    for(int step = 0; step < 8; ++step)
    {
      const Vec3 g = 2. * a * y + b;
      const double gg = g.squaredNorm();
      if(!(gg > 0.))
        return x;
      const double u = a * y.squaredNorm() + b.dot(y) + c;
      y -= (u / gg) * g;
      if(std::abs(u) < 1e-12 * std::sqrt(gg))
        break;
    }
    const Vec3 p = origin + scale * y;
    return std::isfinite(p.squaredNorm()) ? p : x;
  }
};

/// Pratt's fit: the algebraic distances squared summed over `points`, under
/// |b|^2 - 4ac = 1, which the plane (a = 0) meets as well as any sphere.
inline Algebraic_sphere fit_algebraic_sphere(const std::vector<Vec3>& points)
{
  Algebraic_sphere s;
  if(points.size() < 5)
    return s;
  for(const Vec3& p : points)
    s.origin += p;
  s.origin /= double(points.size());
  s.scale = rms_distance(points, s.origin);
  if(!(s.scale > 0.))
    return s;
  Eigen::Matrix<double, 5, 5> M = Eigen::Matrix<double, 5, 5>::Zero();
  for(const Vec3& p : points)
  {
    const Vec3 y = (p - s.origin) / s.scale;
    Eigen::Matrix<double, 5, 1> z;
    z << y.squaredNorm(), y.x(), y.y(), y.z(), 1.;
    M += z * z.transpose();
  }
  // an exact fit makes M singular: its null vector is the answer
  M += 1e-12 * M.trace() * Eigen::Matrix<double, 5, 5>::Identity();
  Eigen::Matrix<double, 5, 5> N = Eigen::Matrix<double, 5, 5>::Zero();
  N(1, 1) = N(2, 2) = N(3, 3) = 1.;
  N(0, 4) = N(4, 0) = -2.;
  // M v = eta N v with the least positive eta: with M = L L^T and v = L^-T w,
  // the largest eigenvalue of the symmetric L^-1 N L^-T
  const Eigen::LLT<Eigen::Matrix<double, 5, 5> > llt(M);
  if(llt.info() != Eigen::Success)
    return s;
  const Eigen::Matrix<double, 5, 5> L = llt.matrixL();
  const Eigen::Matrix<double, 5, 5> Linv = L.inverse();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 5, 5> > eigen(Linv * N * Linv.transpose());
  if(eigen.info() != Eigen::Success || !(eigen.eigenvalues()(4) > 0.))
    return s;
  const Eigen::Matrix<double, 5, 1> v = Linv.transpose() * eigen.eigenvectors().col(4);
  s.a = v(0);
  s.b = Vec3(v(1), v(2), v(3));
  s.c = v(4);
  s.valid = s.b.squaredNorm() - 4. * s.a * s.c > 0. && std::isfinite(s.a + s.c + s.b.squaredNorm());
  return s;
}

/// A quadratic or cubic height function over a plane, z = c0 + c1 x + c2 y +
/// c3 x^2 + c4 xy + c5 y^2 (+ c6 x^3 + c7 x^2 y + c8 x y^2 + c9 y^3) in the
/// frame (origin; u, v, w): a paraboloid, a parabolic cylinder or a saddle,
/// which a sphere cannot follow, and with the cubic terms a base that bends
/// back within the band (a wave).
struct Height_polynomial
{
  Vec3 origin = Vec3::Zero(), u = Vec3::UnitX(), v = Vec3::UnitY(), w = Vec3::UnitZ();
  double scale = 1.;
  int degree = 2; // 2 or 3
  Eigen::Matrix<double, 10, 1> c = Eigen::Matrix<double, 10, 1>::Zero();
  bool valid = false;

  static Eigen::Matrix<double, 10, 1> monomials(double x, double y)
  {
    Eigen::Matrix<double, 10, 1> z;
    z << 1., x, y, x * x, x * y, y * y, x * x * x, x * x * y, x * y * y, y * y * y;
    return z;
  }
  static int number_of_terms(int degree) { return degree == 3 ? 10 : 6; }
  double height(double x, double y) const
  {
    const double quadratic = c(0) + c(1) * x + c(2) * y + c(3) * x * x + c(4) * x * y + c(5) * y * y;
    if(degree != 3)
      return quadratic;
    return quadratic + c(6) * x * x * x + c(7) * x * x * y + c(8) * x * y * y + c(9) * y * y * y;
  }
  /// The point of the surface above or below `p`.
  Vec3 project(const Vec3& p) const
  {
    const Vec3 d = (p - origin) / scale;
    const double x = d.dot(u), y = d.dot(v);
    return origin + scale * (x * u + y * v + height(x, y) * w);
  }
  double distance(const Vec3& p) const { return (p - project(p)).norm(); }
};

/// The least-squares coefficients of the first `Terms` monomials of `q`'s frame.
template <int Terms>
bool fit_height_coefficients(const std::vector<Vec3>& points, Height_polynomial& q)
{
  Eigen::Matrix<double, Terms, Terms> M = Eigen::Matrix<double, Terms, Terms>::Zero();
  Eigen::Matrix<double, Terms, 1> r = Eigen::Matrix<double, Terms, 1>::Zero();
  for(const Vec3& p : points)
  {
    const Vec3 d = (p - q.origin) / q.scale;
    const Eigen::Matrix<double, Terms, 1> z =
      Height_polynomial::monomials(d.dot(q.u), d.dot(q.v)).template head<Terms>();
    M += z * z.transpose();
    r += d.dot(q.w) * z;
  }
  const Eigen::LDLT<Eigen::Matrix<double, Terms, Terms> > ldlt(M);
  if(ldlt.info() != Eigen::Success)
    return false;
  q.c.setZero();
  q.c.template head<Terms>() = ldlt.solve(r);
  return true;
}

/// The height function of `degree` 2 or 3 fitted to `points` by least squares
/// over the plane of their mean normal; not valid where the points do not form
/// a graph over it (a normal at more than 75 degrees from it).
inline Height_polynomial fit_height_polynomial(const std::vector<Vec3>& points, const std::vector<Vec3>& normals,
                                               int degree = 2)
{
  Height_polynomial q;
  q.degree = degree == 3 ? 3 : 2;
  if(points.size() < std::size_t(Height_polynomial::number_of_terms(q.degree)) || normals.size() != points.size())
    return q;
  Vec3 mean_normal = Vec3::Zero();
  for(std::size_t i = 0; i < points.size(); ++i)
  {
    q.origin += points[i];
    mean_normal += normals[i];
  }
  q.origin /= double(points.size());
  if(!(mean_normal.norm() > 0.))
    return q;
  q.w = mean_normal.normalized();
  for(const Vec3& n : normals)
    if(n.dot(q.w) < 0.25 * n.norm())
      return q;
  q.u = q.w.unitOrthogonal();
  q.v = q.w.cross(q.u);
  q.scale = rms_distance(points, q.origin);
  if(!(q.scale > 0.))
    return q;
  if(!(q.degree == 3 ? fit_height_coefficients<10>(points, q) : fit_height_coefficients<6>(points, q)))
    return q;
  q.valid = std::isfinite(q.c.squaredNorm());
  return q;
}

/// The surface a background is taken to follow around a part of the fill's
/// region: the sphere (or plane) or the height function that lies nearer the
/// points in the RMS.
struct Local_base_model
{
  Algebraic_sphere sphere;
  Height_polynomial height_function;
  bool use_sphere = false, valid = false;
  Vec3 project(const Vec3& p) const { return use_sphere ? sphere.project(p) : height_function.project(p); }
};

/// `height_degree` is that of the height function, 2 or 3.
inline Local_base_model fit_local_base_model(const std::vector<Vec3>& points, const std::vector<Vec3>& normals,
                                             bool robust = true, int height_degree = 2)
{
  Local_base_model model;
  model.sphere = fit_algebraic_sphere(points);
  model.height_function = fit_height_polynomial(points, normals, height_degree);
  model.valid = model.sphere.valid || model.height_function.valid;
  if(!model.valid)
    return model;
  std::vector<double> sphere_distance(points.size(), std::numeric_limits<double>::infinity());
  std::vector<double> height_distance = sphere_distance;
  double sphere_error = 0., height_error = 0.;
  for(std::size_t i = 0; i < points.size(); ++i)
  {
    if(model.sphere.valid)
      sphere_distance[i] = (points[i] - model.sphere.project(points[i])).norm();
    if(model.height_function.valid)
      height_distance[i] = model.height_function.distance(points[i]);
    sphere_error += sphere_distance[i] * sphere_distance[i];
    height_error += height_distance[i] * height_distance[i];
  }
  model.use_sphere = sphere_error < height_error;
  if(!robust)
    return model;
  // The band's inner rings may still hold a relief's foot, which would bend
  // the fit: points more than 3 robust deviations off the chosen model go.
  const std::vector<double>& distance = model.use_sphere ? sphere_distance : height_distance;
  std::vector<double> sorted = distance;
  std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(sorted.size() / 2), sorted.end());
  const double limit = 3. * 1.4826 * sorted[sorted.size() / 2];
  std::vector<Vec3> kept_points, kept_normals;
  for(std::size_t i = 0; i < points.size(); ++i)
    if(distance[i] <= limit)
    {
      kept_points.push_back(points[i]);
      kept_normals.push_back(normals[i]);
    }
  if(kept_points.size() == points.size() || 2 * kept_points.size() < points.size())
    return model;
  const Local_base_model refit = fit_local_base_model(kept_points, kept_normals, false, height_degree);
  return refit.valid ? refit : model;
}

/// The fill of a textured or noisy background: the vertices outside `region`
/// are not pinned but drawn to `base` with `data_weight`, as in eq. (1), so
/// that the fill also smooths the background (pinned, every bump of a texture
/// at the region's rim would bend it); `fixed` never moves.
///
/// Under the region the fill continues the background by a biharmonic
/// surface, which sinks under a curved base: a sphere's positions are not
/// biharmonic (a cap of 0.6 radian of the unit sphere sank by 0.0165 RMS at
/// 10,000 vertices, a fifth of the relief's height). So what is filled is the
/// offset from a surface fitted to the input around each connected part of
/// the region, within `band_rings` rings of it (fit_local_base_model()):
/// base = F(x) + S - F(S), F the fill and S the input projected onto that
/// surface. F(S) sinks as F(x) does, so the difference restores the fitted
/// surface's bend, and what F still smooths is the texture about it. The
/// correction fades out across the band's outer half; both fills take one
/// factorization. `height_degree` (2 or 3) is that of the height function
/// that the surface may be instead of a sphere.
template <typename Solver>
Solve_status smoothing_fill_core(const Mesh_arrays& m, const std::vector<char>& region, std::vector<Vec3>& base,
                                 Solver& solver, const Sparse& bilaplacian, double data_weight,
                                 const std::vector<char>& fixed, int band_rings, int height_degree = 2)
{
  const std::size_t n = m.number_of_vertices();
  std::vector<char> pinned;
  const Solve_status anchored = pin_outside_region(m, region, fixed, pinned);
  if(!anchored.success)
    return anchored;
  int parts = 0;
  const std::vector<int> part = connected_components(m, region, &parts);
  // every vertex within the band goes to the part that reaches it first
  std::vector<int> owner = part, distance(n, -1);
  std::vector<std::size_t> front;
  for(std::size_t i = 0; i < n; ++i)
    if(part[i] > 0)
    {
      distance[i] = 0;
      front.push_back(i);
    }
  for(int r = 1; r <= band_rings && !front.empty(); ++r)
  {
    std::vector<std::size_t> next;
    for(std::size_t i : front)
      for(std::size_t k = m.ring_begin[i]; k < m.ring_begin[i + 1]; ++k)
      {
        const std::size_t j = m.ring[k];
        if(distance[j] < 0)
        {
          distance[j] = r;
          owner[j] = owner[i];
          next.push_back(j);
        }
      }
    front.swap(next);
  }
  std::vector<std::vector<Vec3> > band(std::size_t(parts) + 1), band_normals(band.size());
  const std::vector<Vec3> normals = vertex_normals(m, base);
  for(std::size_t i = 0; i < n; ++i)
    if(distance[i] > 0 && m.valence(i) > 0)
    {
      band[std::size_t(owner[i])].push_back(base[i]);
      band_normals[std::size_t(owner[i])].push_back(normals[i]);
    }
  std::vector<Local_base_model> model(std::size_t(parts) + 1);
  for(int p = 1; p <= parts; ++p)
    model[std::size_t(p)] =
      fit_local_base_model(band[std::size_t(p)], band_normals[std::size_t(p)], true, height_degree);

  Eigen::MatrixXd X(Eigen::Index(n), 6), B = Eigen::MatrixXd::Zero(Eigen::Index(n), 6);
  std::vector<double> fade(n, 0.);
  for(std::size_t i = 0; i < n; ++i)
  {
    const Vec3 x = base[i];
    Vec3 on_model = x;
    if(distance[i] >= 0 && model[std::size_t(owner[i])].valid)
    {
      on_model = model[std::size_t(owner[i])].project(x);
      const double outer = 2. * double(distance[i]) / double(std::max(band_rings, 1)) - 1.;
      fade[i] = std::min(1., std::max(0., 1. - outer));
    }
    X.row(Eigen::Index(i)) << x.transpose(), on_model.transpose();
  }
  std::vector<double> weight(n, 0.);
  for(std::size_t i = 0; i < n; ++i)
    if(pinned[i] && !fixed[i] && m.valence(i) > 0)
    {
      pinned[i] = 0;
      weight[i] = data_weight;
      B.row(Eigen::Index(i)) = data_weight * X.row(Eigen::Index(i));
    }
  const Eigen::MatrixXd given = X;
  const Solve_status status = solve_pinned(bilaplacian, B, pinned, X, solver, &weight);
  if(!status.success)
    return status;
  for(std::size_t i = 0; i < n; ++i)
  {
    const Eigen::Index r = Eigen::Index(i);
    const Eigen::RowVector3d correction = given.block(r, 3, 1, 3) - X.block(r, 3, 1, 3);
    base[i] = (X.block(r, 0, 1, 3) + fade[i] * correction).transpose();
  }
  return status;
}

/// Signed distance of every vertex to the base surface: the closest point on
/// the base triangles (the limit of an MLS projection onto a piecewise-linear
/// surface), signed by the interpolated base normal at that point.
///
/// `changed`, when given, holds the vertices where the base is not the input
/// itself: every other vertex lies on the base (height 0), and the search only
/// needs the faces around the changed ones (two rings beyond them: a vertex
/// over the changed part is closer to the base below it than to any face
/// farther out).
inline std::vector<double> heights_core(const Mesh_arrays& m, const std::vector<Vec3>& base,
                                        const std::vector<char>* changed = nullptr)
{
  using K = CGAL::Simple_cartesian<double>;
  using Triangle = K::Triangle_3;
  using Iterator = std::vector<Triangle>::const_iterator;
  using Primitive = CGAL::AABB_triangle_primitive<K, Iterator>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive> >;

  const std::size_t n = m.number_of_vertices();
  std::vector<double> h(n, 0.);
  if(m.faces.empty())
    return h;
  std::vector<char> near;
  if(changed != nullptr)
  {
    if(std::find(changed->begin(), changed->end(), 1) == changed->end())
      return h;
    near = dilate(m, *changed, 2);
  }
  std::vector<std::size_t> face_of;
  face_of.reserve(m.faces.size());
  for(std::size_t f = 0; f < m.faces.size(); ++f)
  {
    const auto& t = m.faces[f];
    if(changed == nullptr || near[t[0]] || near[t[1]] || near[t[2]])
      face_of.push_back(f);
  }
  // The trees are built here, not on the first query, since the queries below
  // run in parallel; a tree's construction is sequential (0.9 s over two
  // million triangles), so the triangles are split in two halves at the median
  // of their centres along the widest axis, whose trees are built side by side.
  // A query asks both: the second prunes nearly everything with the first's
  // answer as its bound.
  auto centre = [&](std::size_t f, int axis) {
    const auto& t = m.faces[f];
    return base[t[0]][axis] + base[t[1]][axis] + base[t[2]][axis];
  };
  Vec3 low = Vec3::Constant(std::numeric_limits<double>::infinity()), high = -low;
  for(std::size_t f : face_of)
    for(std::size_t corner : m.faces[f])
    {
      low = low.cwiseMin(base[corner]);
      high = high.cwiseMax(base[corner]);
    }
  int axis = 0;
  (high - low).maxCoeff(&axis);
  const auto middle = face_of.begin() + std::ptrdiff_t(face_of.size() / 2);
  std::nth_element(face_of.begin(), middle, face_of.end(),
                   [&](std::size_t a, std::size_t b) { return centre(a, axis) < centre(b, axis); });
  std::vector<Triangle> triangles;
  triangles.reserve(face_of.size());
  auto P = [](const Vec3& v) { return K::Point_3(v.x(), v.y(), v.z()); };
  for(std::size_t f : face_of)
  {
    const auto& t = m.faces[f];
    triangles.emplace_back(P(base[t[0]]), P(base[t[1]]), P(base[t[2]]));
  }
  const auto split = triangles.cbegin() + (middle - face_of.begin());
  Tree first(triangles.cbegin(), split), second(split, triangles.cend());
  std::vector<Vec3> nb;
  // the triangles on each vertex
  Groups triangles_at;
  run_side_by_side([&] { run_side_by_side([&] { first.build(); }, [&] { second.build(); }); },
                   [&] {
                     nb = vertex_normals(m, base);
                     triangles_at = group_by_key(n, [&](const auto& emit) {
                       for(std::size_t k = 0; k < face_of.size(); ++k)
                         for(std::size_t corner : m.faces[face_of[k]])
                           emit(corner, k);
                     });
                   });
  const auto project = K().construct_projected_point_3_object();
  for_each_index(n, [&](std::size_t i) {
    if(m.valence(i) == 0 || (changed != nullptr && !(*changed)[i]))
      return;
    // The search starts from the closest point on the vertex's own base
    // triangles, which is the answer or near it: the tree then prunes almost
    // everything. (CGAL's hints, a search tree of a point per triangle, took as
    // long to build as the AABB tree: 2.4 s against 1.3 s at a million vertices.)
    const K::Point_3 query = P(m.points[i]);
    std::pair<K::Point_3, Iterator> hint(P(base[i]), triangles.cbegin());
    double hint_distance = std::numeric_limits<double>::infinity();
    for(std::size_t k = triangles_at.begin[i]; k < triangles_at.begin[i + 1]; ++k)
    {
      const Iterator triangle = triangles.cbegin() + std::ptrdiff_t(triangles_at.items[k]);
      const K::Point_3 c = project(*triangle, query);
      const double d = CGAL::squared_distance(query, c);
      if(d < hint_distance)
      {
        hint_distance = d;
        hint = std::make_pair(c, triangle);
      }
    }
    auto hit = first.empty() ? hint : first.closest_point_and_primitive(query, hint);
    hit = second.closest_point_and_primitive(query, hit);
    const Vec3 c(hit.first.x(), hit.first.y(), hit.first.z());
    const std::size_t f = face_of[std::size_t(hit.second - triangles.cbegin())];
    const auto& t = m.faces[f];
    // barycentric coordinates of the closest point, for a smooth normal
    const Vec3 e0 = base[t[1]] - base[t[0]], e1 = base[t[2]] - base[t[0]], d = c - base[t[0]];
    const double a00 = e0.dot(e0), a01 = e0.dot(e1), a11 = e1.dot(e1);
    const double det = a00 * a11 - a01 * a01;
    Vec3 normal = nb[t[0]] + nb[t[1]] + nb[t[2]];
    if(det > 0.)
    {
      const double b1 = (a11 * e0.dot(d) - a01 * e1.dot(d)) / det;
      const double b2 = (a00 * e1.dot(d) - a01 * e0.dot(d)) / det;
      normal = (1. - b1 - b2) * nb[t[0]] + b1 * nb[t[1]] + b2 * nb[t[2]];
    }
    const Vec3 offset = m.points[i] - c;
    const double dist = offset.norm();
    h[i] = offset.dot(normal) >= 0. ? dist : -dist;
  });
  return h;
}

/// The height of every vertex over the tangent plane of the base at its own
/// base point: the closest point on the base without the search, for the first
/// base on eq. (1)'s coarse sampling (see reconstructed_base()). That base is a
/// fit from seeds a few rings apart, which lets a base point drift along the
/// surface by about an edge length from its vertex, so that the vertex's own
/// base triangles often miss the closest point; the plane does not, and departs
/// from the closest point by the base's curvature times the square of the
/// drift: 0.15 to 1.8% of the relief's height on 10,000-vertex planes, spheres
/// and saddles sampled with balls of 1 and 2 rings (coarser than the
/// extraction samples them), under half of that base's own departure from the
/// fine solve's. At a million vertices the search, with its two trees over two
/// million triangles, took 1.7 s.
inline std::vector<double> tangent_plane_heights(const Mesh_arrays& m, const std::vector<Vec3>& base)
{
  const std::vector<Vec3> normals = vertex_normals(m, base);
  std::vector<double> h(m.number_of_vertices(), 0.);
  for_each_index(h.size(), [&](std::size_t i) { h[i] = (m.points[i] - base[i]).dot(normals[i]); });
  return h;
}

enum Orientation_choice { AUTOMATIC_ORIENTATION = 0, RAISED_ORIENTATION = 1, LOWERED_ORIENTATION = -1 };

struct Segmentation_output
{
  double threshold = 0.;   // on the signed height: relief is h > t (raised) or h < t (lowered)
  int orientation = 1;     // +1 raised, -1 lowered
  Mixture_fit mixture;     // fitted on orientation * height
  std::vector<char> relief;
  std::size_t number_of_relief = 0;
  bool user_threshold = false;
};

/// Heights below this fraction of the height range are at the level of the
/// base's own discretisation error; the mixture's deviations never go below it.
constexpr double relative_sigma_floor = 1e-3;

inline int detect_orientation(const std::vector<double>& h, const std::vector<char>& active)
{
  double up = 0., down = 0.;
  for(std::size_t i = 0; i < h.size(); ++i)
    if(active[i])
    {
      up += std::max(h[i], 0.);
      down += std::max(-h[i], 0.);
    }
  return down > up ? -1 : 1;
}

/// Labels the `active` vertices. `background_sigma` is a measured spread of the
/// background heights (fill error, noise) below which no deviation of the
/// mixture may go; 0 when unknown.
inline Segmentation_output segment_core(const std::vector<double>& h, const std::vector<char>& active,
                                        int orientation_choice, double user_threshold, double background_sigma = 0.)
{
  Segmentation_output out;
  out.orientation = orientation_choice == AUTOMATIC_ORIENTATION ? detect_orientation(h, active) : orientation_choice;
  std::vector<double> g;
  g.reserve(h.size());
  double lo = std::numeric_limits<double>::max(), hi = -lo;
  for(std::size_t i = 0; i < h.size(); ++i)
    if(active[i])
    {
      g.push_back(out.orientation * h[i]);
      lo = std::min(lo, g.back());
      hi = std::max(hi, g.back());
    }
  out.relief.assign(h.size(), 0);
  if(g.empty())
    return out;
  out.mixture = fit_two_gaussians(g, std::max(relative_sigma_floor * std::max(hi - lo, 0.), background_sigma));
  double t;
  if(std::isfinite(user_threshold))
  {
    out.user_threshold = true;
    t = user_threshold; // a magnitude along the relief's direction
  }
  else if(out.mixture.has_relief_component)
    t = mixture_intersection(out.mixture);
  else
    t = std::numeric_limits<double>::infinity();
  out.threshold = out.orientation * t;
  for(std::size_t i = 0; i < h.size(); ++i)
    if(active[i] && out.orientation * h[i] > t)
    {
      out.relief[i] = 1;
      ++out.number_of_relief;
    }
  return out;
}

struct Extraction_options
{
  double detail_scale = -1.;            // < 0: automatic, 0: none
  double smoothing_scale = 0.;          // <= 0: automatic
  double reliable_normal_cosine = 0.99; // the paper's fixed threshold
  int reliable_erosion_rings = -1; // < 0: rings_spanning_width()
  int region_dilation_rings = -1;  // < 0: rings_spanning_width()
  int refinement_iterations = 12;
  int orientation = AUTOMATIC_ORIENTATION;
  double height_threshold = std::numeric_limits<double>::quiet_NaN();
  bool sampled_at_reference = true; // the input's eq. (1) on a coarse sampling at the reference sampling too
};

struct Stage_times
{
  double remove_detail = 0., smooth_normals = 0., reconstruct_base = 0., compute_heights = 0., segment = 0., refine = 0.;
  double total() const { return remove_detail + smooth_normals + reconstruct_base + compute_heights + segment + refine; }
  Stage_times& operator+=(const Stage_times& t)
  {
    remove_detail += t.remove_detail;
    smooth_normals += t.smooth_normals;
    reconstruct_base += t.reconstruct_base;
    compute_heights += t.compute_heights;
    segment += t.segment;
    refine += t.refine;
    return *this;
  }
};

struct Component_summary
{
  int id = 0;
  std::size_t vertices = 0;
  double area = 0.;       // a third of the area of every face around each vertex
  double max_height = 0.; // largest |height|
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max()), hi = -lo;
  bool touches_boundary = false; // a vertex next to the mesh (or region) boundary
};

struct Extraction_output
{
  Solve_status status;
  std::vector<Vec3> normals;
  std::vector<char> reliable;
  std::vector<Vec3> base;
  std::vector<double> heights;
  Segmentation_output segmentation;
  int refinement_rounds = 0;
  double detail_scale = 0.;         // wavelength of the detail removed before the base was sought; 0: none
  double smoothing_scale = 0.;      // cut-off of eq. (1) that gave this result
  bool anchored_on_reliable = false; // a closed part was anchored on its background patch
  bool coherent_surface = false;     // half of it reliable as it is: the detail scale was not searched
  bool on_reference_sampling = false; // the input's eq. (1) was solved on the sampling of one-ring balls (see coarse_sampling_for())
  std::vector<int> components;      // 1, 2, ... per separate relief (largest first), 0 background
  int number_of_components = 0;
  std::vector<Component_summary> component_summaries; // one per component, in id order
  std::vector<std::string> warnings; // reasons for low confidence
  Stage_times times;
};

} // namespace internal
} // namespace Relief
} // namespace CGAL

#endif // CGAL_RELIEF_INTERNAL_EXTRACTION_CORE_H
