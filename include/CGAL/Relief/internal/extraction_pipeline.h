// Copyright (c) 2026 CGAL Relief contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The whole extraction on Mesh_arrays: the paper's chain gives a first
// segmentation; then the base is refilled under the detected relief and the
// region grown until the relief's foot is inside it (see doc/Relief/Relief.txt).

#ifndef CGAL_RELIEF_INTERNAL_EXTRACTION_PIPELINE_H
#define CGAL_RELIEF_INTERNAL_EXTRACTION_PIPELINE_H

#include <CGAL/Relief/internal/extraction_core.h>

#include <chrono>
#include <functional>
#include <iomanip>
#include <limits>
#include <map>
#include <memory>
#include <sstream>
#include <type_traits>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#endif

namespace CGAL {
namespace Relief {
namespace internal {

class Stopwatch
{
public:
  Stopwatch() : m_start(std::chrono::steady_clock::now()) {}
  double lap()
  {
    const auto now = std::chrono::steady_clock::now();
    const double s = std::chrono::duration<double>(now - m_start).count();
    m_start = now;
    return s;
  }

private:
  std::chrono::steady_clock::time_point m_start;
};

using Progress = std::function<void(const std::string&)>;

/// The detail scale's candidates, finest first: multiples of `spacing`, the
/// reference spacing (reference_spacing()), so that a texture of a given
/// wavelength meets the same candidates on a finer scan of the same surface.
inline std::vector<double> detail_scale_candidates(double spacing)
{
  return {0., 2. * spacing, 4. * spacing, 6. * spacing, 8. * spacing, 12. * spacing, 16. * spacing};
}

/// What the detail scale's search computed, kept for a later run: the
/// low-passed positions of each candidate (they depend on the mesh only) and
/// the smoothed normals of those surfaces at one smoothing scale.
struct Detail_cache
{
  std::map<double, std::vector<Vec3> > positions;
  std::map<double, std::vector<Vec3> > normals;
  double normals_smoothing_scale = -1.;
  // a surface that may be run again at a lower smoothing scale needs them all
  bool keep_every_position = false;

  /// Whether the smoothed normals at `smoothing_scale` of the surface low-passed at `scale` are kept.
  bool has_normals(double smoothing_scale, double scale) const
  {
    return normals_smoothing_scale == smoothing_scale && normals.count(scale) > 0;
  }

  /// Keeps those normals; the normals of another smoothing scale go.
  void keep_normals(double smoothing_scale, double scale, std::vector<Vec3> smoothed)
  {
    if(normals_smoothing_scale != smoothing_scale)
      normals.clear();
    normals_smoothing_scale = smoothing_scale;
    normals[scale] = std::move(smoothed);
  }

  /// Drops what a run with detail scale `scale` at the current smoothing scale
  /// alone may use again: every other candidate (positions too unless
  /// `keep_every_position`).
  void keep_only(double scale)
  {
    for(auto* kept : {&normals, &positions})
    {
      if(kept == &positions && keep_every_position)
        continue;
      for(auto it = kept->begin(); it != kept->end();)
        it = it->first == scale ? std::next(it) : kept->erase(it);
    }
  }
};

/// The candidate just below `scale`, 0 when there is none.
inline double finer_detail_scale(double spacing, double scale)
{
  double finer = 0.;
  for(double candidate : detail_scale_candidates(spacing))
    if(candidate < scale * (1. - 1e-9))
      finer = candidate;
  return finer;
}

/// The widest candidate that the smoothing at `smoothing_scale` leaves room
/// for (a quarter of it), 0 when there is none.
inline double widest_detail_scale(double spacing, double smoothing_scale)
{
  double widest = 0.;
  for(double candidate : detail_scale_candidates(spacing))
    if(candidate <= 0.25 * smoothing_scale)
      widest = candidate;
  return widest;
}

/// `points` receives the positions of `m` low-passed at `scale`, from `cache`
/// when it has them (which then keeps them).
template <typename Solver>
Solve_status cached_low_pass(const Mesh_arrays& m, double scale, const Bilaplacian_on_demand& bilaplacian,
                             Solver& solver, Detail_cache& cache, std::vector<Vec3>& points)
{
  if(cache.positions.count(scale) > 0)
  {
    points = cache.positions.at(scale);
    return Solve_status();
  }
  const Solve_status status = low_pass_positions(m, scale, points, solver, bilaplacian());
  if(status.success)
    cache.positions[scale] = points;
  return status;
}

/// `normals` receives the smoothed normals at `smoothing_scale` of `low`, the
/// surface low-passed at `scale`, from `cache` when it has them.
template <typename Solver>
Solve_status cached_smoothed_normals(const Mesh_arrays& low, double scale, double smoothing_scale,
                                     const Bilaplacian_on_demand& bilaplacian, Solver& solver, Detail_cache& cache,
                                     std::vector<Vec3>& normals)
{
  if(cache.has_normals(smoothing_scale, scale))
  {
    normals = cache.normals.at(scale);
    return Solve_status();
  }
  const Solve_status status = smoothed_surface_normals(low, smoothing_scale, solver, normals, bilaplacian);
  if(status.success)
    cache.keep_normals(smoothing_scale, scale, normals);
  return status;
}

/// Below this many nonzeros in the bilaplacian (about 50,000 vertices), two
/// factorizations at once take little memory, and each candidate's solver
/// factors on one core (`SimplicialLDLT`): side by side they take both cores,
/// as CHOLMOD's blocks would for one candidate at a time.
constexpr Eigen::Index side_by_side_below = 1000000;

/// A solver for one of the side-by-side candidates: its own, on one core (two
/// CHOLMOD factorizations at once, each with BLAS threads on both cores, made
/// the textured and noisy scan cases 1.3 to 1.6 times slower).
template <typename Solver>
Solver side_by_side_solver()
{
  return Solver();
}
#if defined(CGAL_RELIEF_USE_CHOLMOD)
template <>
inline Cholmod_solver side_by_side_solver<Cholmod_solver>()
{
  return Cholmod_solver(side_by_side_below);
}
#endif

/// The detail scale's candidates are independent solves (a low-pass, then the
/// smoothed normals of the low-passed surface): on a system that one core
/// factors, they are run side by side, each with a solver of its own, and
/// their results go to `cache`, where the search then finds them. A candidate
/// that fails is left out, for the search to compute and report.
template <typename Solver>
void cache_candidates_side_by_side(const Mesh_arrays& m, const std::vector<double>& candidates,
                                   double smoothing_scale, const Bilaplacian_on_demand& bilaplacian,
                                   Detail_cache& cache)
{
#ifdef CGAL_LINKED_WITH_TBB
  if constexpr(std::is_default_constructible<Solver>::value)
  {
    // built before the tasks, which share it
    const Sparse& A = bilaplacian();
    if(A.nonZeros() >= side_by_side_below)
      return;
    std::vector<double> missing;
    for(double c : candidates)
      if(c > 0. && !cache.has_normals(smoothing_scale, c))
        missing.push_back(c);
    if(missing.size() < 2)
      return;
    std::vector<std::vector<Vec3> > points(missing.size()), normals(missing.size());
    std::vector<char> solved(missing.size(), 0);
    tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, missing.size(), 1),
      [&](const tbb::blocked_range<std::size_t>& range) {
        for(std::size_t k = range.begin(); k != range.end(); ++k)
        {
          Solver solver = side_by_side_solver<Solver>();
          Mesh_arrays low = m;
          const auto known = cache.positions.find(missing[k]); // read only while the tasks run
          if(known != cache.positions.end())
            low.points = known->second;
          else if(!low_pass_positions(m, missing[k], low.points, solver, A).success)
            continue;
          solved[k] = smoothed_surface_normals(low, smoothing_scale, solver, normals[k], &A).success;
          points[k] = std::move(low.points);
        }
      },
      tbb::simple_partitioner());
    for(std::size_t k = 0; k < missing.size(); ++k)
      if(solved[k])
      {
        cache.positions[missing[k]] = std::move(points[k]);
        cache.keep_normals(smoothing_scale, missing[k], std::move(normals[k]));
      }
  }
#else
  (void)m, (void)candidates, (void)smoothing_scale, (void)bilaplacian, (void)cache;
#endif
}

/// The vertices of `m` whose vertex normal agrees with `smoothed_normals` and
/// stays so after the erosion of the reliable set.
inline std::ptrdiff_t eroded_agreement(const Mesh_arrays& m, const std::vector<Vec3>& normals,
                                       const std::vector<Vec3>& smoothed_normals, const Extraction_options& opt)
{
  const std::vector<char> agree = normals_agreeing(m, normals, smoothed_normals, opt.reliable_normal_cosine);
  const std::vector<char> eroded = dilate(m, agree, opt.reliable_erosion_rings, false);
  return std::count(eroded.begin(), eroded.end(), 1);
}

/// Fine detail (a texture, scan noise) makes every normal disagree with the
/// smoothed surface, so that the reliable set shrinks to scattered points that
/// the erosion removes. The positions are low-passed at 0, 2h, 4h, 6h, 8h, 12h, 16h (h
/// the mean edge length, never beyond a quarter of the smoothing scale); the
/// eroded reliable set grows with the scale until the detail is gone, then
/// stays (the relief, much wider, keeps its slopes). The chosen scale is the
/// smallest that keeps 90% of the largest eroded reliable set: as little
/// low-pass as the data allow (and none when no scale gives back a tenth of
/// the surface or ten times the set of the surface as it is); when the surface
/// as it is already keeps half of its vertices reliable, nothing is removed and
/// no other scale is tried (`coherent` is then set; extract_core() runs the
/// widest candidate if that surface shows no relief). The extraction may then
/// keep the next finer candidate instead (try_finer_detail_scale()).
/// `filtered` receives the positions at that scale; `cache` keeps what was
/// computed for every candidate, for this call and the next ones.
/// `kept_as_it_is` is the first candidate's count, eroded_agreement() of the
/// surface as it is with `input_smoothed_normals`, which the caller has measured.
///
/// The smoothed normals are those of each low-passed surface: eq. (1)'s weights
/// fall where the normals vary, so on the raw textured surface they would fall
/// everywhere and flatten a curved base with the texture.
template <typename Solver>
Solve_status choose_detail_scale(const Mesh_arrays& m, const Extraction_options& opt, double smoothing_scale,
                                 const std::vector<Vec3>& input_smoothed_normals,
                                 const Bilaplacian_on_demand& bilaplacian, Solver& solver, double& scale,
                                 std::vector<Vec3>& filtered,
                                 std::vector<Vec3>& smoothed_normals,
                                 Detail_cache& cache, bool& coherent, std::ptrdiff_t kept_as_it_is)
{
  coherent = false;
  const double spacing = reference_spacing(m);
  const double largest = widest_detail_scale(spacing, smoothing_scale);
  const std::size_t active = m.number_of_used_vertices();
  Solve_status status;
  std::vector<double> scales;
  std::vector<std::ptrdiff_t> kept;
  Mesh_arrays low; // the mesh with the positions of each candidate in turn
  for(double candidate : detail_scale_candidates(spacing))
  {
    if(candidate > largest)
      break;
    std::vector<Vec3> normals = input_smoothed_normals;
    if(candidate > 0.)
    {
      if(low.points.empty())
      {
        low = m;
        // every candidate up to the widest is needed from here on
        std::vector<double> remaining;
        for(double c : detail_scale_candidates(spacing))
          if(c <= largest)
            remaining.push_back(c);
        cache_candidates_side_by_side<Solver>(m, remaining, smoothing_scale, bilaplacian, cache);
      }
      status = cached_low_pass(m, candidate, bilaplacian, solver, cache, low.points);
      if(!status.success)
        return status;
      status = cached_smoothed_normals(low, candidate, smoothing_scale, bilaplacian, solver, cache, normals);
      if(!status.success)
        return status;
    }
    scales.push_back(candidate);
    kept.push_back(candidate > 0. ? eroded_agreement(m, vertex_normals(m, low.points), normals, opt) : kept_as_it_is);
    // coherent background over most of the surface as it is: no detail to remove
    if(candidate == 0. && 2 * kept.back() >= std::ptrdiff_t(active))
    {
      coherent = true;
      break;
    }
  }
  const std::ptrdiff_t best = *std::max_element(kept.begin(), kept.end());
  std::size_t k = 0;
  // Low-pass must give back a background of at least a tenth of the surface,
  // or multiply the reliable set tenfold (a coherent background, small because
  // wide reliefs cover the rest, whose detail it removes); otherwise the
  // disagreeing normals come from the shape itself (a relief over most of it,
  // sharp features), which low-passing would only blur.
  if(10 * best >= std::ptrdiff_t(active) || best >= 10 * std::max<std::ptrdiff_t>(kept.front(), 1))
    while(10 * kept[k] < 9 * best)
      ++k;
  scale = scales[k];
  filtered = scale > 0. ? cache.positions.at(scale) : m.points;
  smoothed_normals = scale > 0. ? cache.normals.at(scale) : input_smoothed_normals;
  return status;
}

/// A relief must stand clear of its background. The mixture's relief mean must
/// lie 4 background deviations above the background mean (when it does not,
/// the two components split one background distribution: texture, noise or the
/// fill's own error), and each connected relief region must reach higher than
/// the background can: the largest of n Gaussian samples is about
/// sigma sqrt(2 ln n), and a region's top must be 2 deviations above that.
/// There sigma is the smaller of the mixture's and the robust deviation of the
/// background heights (from their median absolute deviation): a smooth bump
/// that the first base leaves in the background (inside a ring) widens the
/// mixture's background component, not the median.
///
/// A mixture that does not separate may still hold a relief: wide domes whose
/// slopes fill the relief component with low heights drag its mean down (on a
/// textured sphere at 22,500 vertices, mean 0.002 against the tops' 0.011 to
/// 0.028: 3.3 background deviations above the background's). Such a region is
/// kept when the means still lie farther apart than the two halves of one
/// Gaussian split at its median, 2 sqrt(2 / pi) / sqrt(1 - 2 / pi) = 2.65 of
/// their deviations, and its top stands out of all the heights, by the same
/// rule for n samples with the robust deviation of all of them (a relief only
/// widens it). The mixture's soft split of one distribution stays far below
/// that separation (0 to 0.94 on the no-relief surfaces of the scan suite's
/// three instances, where regions of the low-pass's residue stood up to 2.7
/// times that level: the residue is smooth, not Gaussian; the three lost
/// reliefs: 3.1 to 3.9). It is asked over a surface whose fine detail was
/// removed only, and while the regions leave most of the surface to the
/// background (the median of all heights is then the background's).
struct Significance
{
  bool separated = false;    // the mixture's relief mean 4 background deviations above its background's
  double separation = 0.;    // the mixture's means apart, in background deviations (0 without a relief component)
  double top_level = 0.;     // the height a relief region's top must reach, along the relief's direction
  double outlier_level = std::numeric_limits<double>::infinity(); // the level where the mixture does not separate
};

/// The tests above for the labels of `seg`; the outlier level only where
/// `detail_removed` and the other conditions let it apply.
inline Significance significance(const Mesh_arrays& m, const std::vector<double>& heights,
                                 const Segmentation_output& seg, bool detail_removed = false)
{
  const Mixture_fit& f = seg.mixture;
  // below sqrt(machine epsilon) of the size, heights are the solvers' rounding
  const double rounding = 1e-8 * bounding_box_diagonal(m.points);
  const double sigma = std::max(f.sigma[0], rounding);
  const std::size_t n = heights.size();
  const std::size_t active = m.number_of_used_vertices();
  Significance out;
  out.separation = f.has_relief_component ? (f.mean[1] - f.mean[0]) / sigma : 0.;
  out.separated = out.separation >= 4.;
  // 1.4826 median absolute deviations: one deviation of a Gaussian
  const auto median_and_robust_sigma = [&](bool background_only) {
    std::vector<double> x;
    for(std::size_t i = 0; i < n; ++i)
      if(m.valence(i) > 0 && !(background_only && seg.relief[i]))
        x.push_back(seg.orientation * heights[i]);
    const double median = quantile(x, 0.5);
    for(double& v : x)
      v = std::abs(v - median);
    return std::make_pair(median, 1.4826 * quantile(x, 0.5));
  };
  const double spread = std::sqrt(2. * std::log(double(std::max<std::size_t>(active, 2)))) + 2.;
  const double robust_sigma = median_and_robust_sigma(true).second;
  out.top_level = f.mean[0] + spread * std::max(std::min(sigma, robust_sigma), rounding);
  const double halves_of_one_gaussian = 2. * std::sqrt(2. / pi) / std::sqrt(1. - 2. / pi);
  if(detail_removed && out.separation >= halves_of_one_gaussian && 2 * seg.number_of_relief < active)
  {
    const auto all = median_and_robust_sigma(false);
    out.outlier_level = all.first + spread * std::max(all.second, rounding);
  }
  return out;
}

/// The relief components `c` of `seg` (ids from 1) for which `drops(id)` go
/// back to the background; with none left the threshold is infinite.
template <typename Drops>
void drop_components(const std::vector<int>& c, const Drops& drops, Segmentation_output& seg)
{
  seg.number_of_relief = 0;
  for(std::size_t i = 0; i < c.size(); ++i)
  {
    if(c[i] > 0 && drops(c[i]))
      seg.relief[i] = 0;
    seg.number_of_relief += seg.relief[i] != 0;
  }
  if(seg.number_of_relief == 0)
    seg.threshold = seg.orientation * std::numeric_limits<double>::infinity();
}

/// Insignificant relief regions (see Significance) go back to the background;
/// `detail_removed` says whether the heights were measured over a surface whose
/// fine detail was removed.
inline void keep_significant_relief(const Mesh_arrays& m, const std::vector<double>& heights, Segmentation_output& seg,
                                    bool detail_removed = false)
{
  const Significance level = significance(m, heights, seg, detail_removed);
  const double top_level =
    std::min(level.separated ? level.top_level : std::numeric_limits<double>::infinity(), level.outlier_level);
  const std::size_t n = heights.size();
  int count = 0;
  const std::vector<int> c = connected_components(m, seg.relief, &count);
  std::vector<double> top(std::size_t(count) + 1, -std::numeric_limits<double>::max());
  for(std::size_t i = 0; i < n; ++i)
    if(c[i] > 0)
      top[std::size_t(c[i])] = std::max(top[std::size_t(c[i])], seg.orientation * heights[i]);
  drop_components(c, [&](int k) { return top[std::size_t(k)] < top_level; }, seg);
}

/// The area of each component of `components` (ids from 1 to `count`, 0 the
/// background, at index 0): a third of each face's area to each of its vertices.
inline std::vector<double> component_areas(const Mesh_arrays& m, const std::vector<int>& components, int count)
{
  std::vector<double> area(std::size_t(std::max(count, 0)) + 1, 0.);
  for(std::size_t f = 0; f < m.faces.size(); ++f)
  {
    const double third = face_normal(m, m.points, f).norm() / 6.;
    for(std::size_t v : m.faces[f])
      area[std::size_t(std::max(components[v], 0))] += third;
  }
  return area;
}

/// The area of a crest of fine detail of wavelength `detail_scale`: the crests
/// are half as wide as the wavelength, a disc of area pi (detail_scale / 4)^2.
inline double crest_area(double detail_scale) { return pi * std::pow(detail_scale / 4., 2); }

/// Relief regions no wider than a crest of the fine detail go back to the
/// background: where the base is a little off, such a crest stands above the
/// level alone (one vertex beside a lowered ring on waves under periodic
/// texture at 22,500 vertices). The relief was found on the surface without
/// that detail, so a relief is wider.
inline void drop_regions_within_detail(const Mesh_arrays& m, double detail_scale, Segmentation_output& seg)
{
  if(!(detail_scale > 0.) || seg.number_of_relief == 0)
    return;
  int count = 0;
  const std::vector<int> c = connected_components(m, seg.relief, &count);
  const std::vector<double> area = component_areas(m, c, count);
  const double crest = crest_area(detail_scale);
  drop_components(c, [&](int k) { return area[std::size_t(k)] < crest; }, seg);
}

/// Background regions enclosed by the relief and no wider than a crest of the
/// fine detail join the relief: there a trough of the texture sinks a relief's
/// low part (the saddle between two overlapping domes) under the threshold,
/// and the relief, found on the surface without that detail, cannot enclose a
/// background that narrow. The largest background region, those reaching
/// the boundary and those the relief does not touch (a small part of the mesh
/// of its own) stay.
inline void fill_holes_within_detail(const Mesh_arrays& m, double detail_scale, Segmentation_output& seg)
{
  if(!(detail_scale > 0.) || seg.number_of_relief == 0)
    return;
  const std::size_t n = m.number_of_vertices();
  std::vector<char> background(n, 0);
  for(std::size_t i = 0; i < n; ++i)
    background[i] = !seg.relief[i] && m.valence(i) > 0;
  int count = 0;
  const std::vector<int> c = connected_components(m, background, &count);
  if(count < 2)
    return;
  const std::vector<double> area = component_areas(m, c, count);
  const double crest = crest_area(detail_scale);
  std::vector<char> touches_relief(std::size_t(count) + 1, 0), open(std::size_t(count) + 1, 0);
  open[1] = 1; // the largest
  for(std::size_t i = 0; i < n; ++i)
  {
    const std::size_t k = std::size_t(c[i]);
    if(k == 0)
      continue;
    open[k] |= m.on_border[i];
    for(std::size_t r = m.ring_begin[i]; r < m.ring_begin[i + 1] && !touches_relief[k]; ++r)
      touches_relief[k] = seg.relief[m.ring[r]] != 0;
  }
  for(std::size_t i = 0; i < n; ++i)
  {
    const std::size_t k = std::size_t(c[i]);
    if(k > 0 && touches_relief[k] && !open[k] && area[k] < crest)
    {
      seg.relief[i] = 1;
      ++seg.number_of_relief;
    }
  }
}

inline std::vector<Component_summary> summarize_components(const Mesh_arrays& m, const std::vector<double>& heights,
                                                           const std::vector<int>& components, int count)
{
  std::vector<Component_summary> s(components.size() == m.number_of_vertices() ? std::size_t(std::max(count, 0)) : 0);
  if(s.empty())
    return s;
  const std::vector<double> area = component_areas(m, components, count);
  for(std::size_t k = 0; k < s.size(); ++k)
  {
    s[k].id = int(k) + 1;
    s[k].area = area[k + 1];
  }
  for(std::size_t i = 0; i < components.size(); ++i)
  {
    if(components[i] <= 0)
      continue;
    Component_summary& c = s[std::size_t(components[i] - 1)];
    ++c.vertices;
    c.max_height = std::max(c.max_height, std::abs(heights[i]));
    c.lo = c.lo.cwiseMin(m.points[i]);
    c.hi = c.hi.cwiseMax(m.points[i]);
    bool near_border = m.on_border[i] != 0;
    for(std::size_t k = m.ring_begin[i]; k < m.ring_begin[i + 1] && !near_border; ++k)
      near_border = m.on_border[m.ring[k]] != 0;
    c.touches_boundary = c.touches_boundary || near_border;
  }
  return s;
}

/// The reliable vertices that belong to a face (isolated ones count as
/// reliable, and are not used).
inline std::size_t number_of_used_reliable(const Mesh_arrays& m, const std::vector<char>& reliable)
{
  std::size_t count = 0;
  for(std::size_t i = 0; i < reliable.size(); ++i)
    count += reliable[i] && m.valence(i) > 0;
  return count;
}

/// "No relief" is an answer only where there is a background to compare with:
/// the reliable normals, those that follow the smoothed surface. When they
/// cover less than a tenth of the surface (the share the detail scale's search
/// asks of a usable background), the surface disagrees with any smooth base
/// nearly everywhere, as a surface covered with relief does (`pizza.obj`: 5%;
/// the synthetic surfaces without relief keep 51 to 100%, textured and noisy
/// ones included), so the empty result gets a warning instead of high confidence.
inline void warn_without_background(const Mesh_arrays& m, Extraction_output& out)
{
  if(out.segmentation.number_of_relief > 0 || out.reliable.size() != m.number_of_vertices())
    return;
  const std::size_t reliable = number_of_used_reliable(m, out.reliable), used = m.number_of_used_vertices();
  if(used > 0 && 10 * reliable < used)
    out.warnings.push_back("no relief stands out, but only " +
                           std::to_string(int(100. * double(reliable) / double(used) + 0.5)) +
                           "% of the surface follows the smoothed surface: the surface may be relief all over, "
                           "with no clear base");
}

/// What makes the base partly a guess: a relief that reaches the boundary (the
/// base there is extrapolated from one side), a relief that covers most of the
/// surface (the background is then the smaller part and may not be one), and no
/// relief where there is no background (warn_without_background()).
inline void add_warnings(const Mesh_arrays& m, Extraction_output& out)
{
  warn_without_background(m, out);
  out.component_summaries = summarize_components(m, out.heights, out.components, out.number_of_components);
  double relief_area = 0., total_area = 0.;
  for(std::size_t f = 0; f < m.faces.size(); ++f)
    total_area += 0.5 * face_normal(m, m.points, f).norm();
  for(const Component_summary& c : out.component_summaries)
  {
    relief_area += c.area;
    if(c.touches_boundary)
      out.warnings.push_back("relief component " + std::to_string(c.id) +
                             " reaches the boundary: the base under it is extrapolated there");
  }
  if(total_area > 0. && relief_area > 0.5 * total_area)
    out.warnings.push_back("the relief covers " + std::to_string(int(100. * relief_area / total_area + 0.5)) +
                           "% of the surface: there is no clear base, the background may be relief too");
}

/// Whether the heights `h` over `band` vary from vertex to vertex independently
/// (white scan noise) rather than together (a texture, a fill's error): the
/// correlation of the heights at the two ends of the band's edges is under a
/// quarter (independent heights give about 0, a texture of 6 spacings about a
/// half, a smooth error nearly 1). Only the heights below the base enter, as for
/// the band's spread: a relief's foot only rises.
inline bool white_heights(const Mesh_arrays& m, const std::vector<double>& h, const std::vector<char>& band,
                          int orientation)
{
  const auto below = [&](std::size_t i) { return std::min(orientation * h[i], 0.); };
  double sum = 0., count = 0.;
  for(std::size_t i = 0; i < band.size(); ++i)
    if(band[i])
    {
      sum += below(i);
      count += 1.;
    }
  const double mean = count > 0. ? sum / count : 0.;
  double product = 0., square = 0.;
  for(std::size_t i = 0; i < band.size(); ++i)
    if(band[i])
      for(std::size_t k = m.ring_begin[i]; k < m.ring_begin[i + 1]; ++k)
        if(band[m.ring[k]])
        {
          const double a = below(i) - mean, b = below(m.ring[k]) - mean;
          product += a * b;
          square += 0.5 * (a * a + b * b);
        }
  return square > 0. && product < 0.25 * square;
}

/// The vertices within a number of rings of a vertex that lie outside a set,
/// visited breadth first; the scratch is kept from call to call.
class Rings_outside
{
public:
  Rings_outside(const Mesh_arrays& m, const std::vector<char>& set)
    : m_mesh(m), m_set(set), m_stamp(m.number_of_vertices(), 0)
  {}

  template <typename F>
  void visit(std::size_t v, int rings, const F& f)
  {
    if(++m_visit == 0) // the stamps wrapped: start them again
    {
      std::fill(m_stamp.begin(), m_stamp.end(), 0u);
      m_visit = 1;
    }
    m_queue.assign(1, v);
    m_stamp[v] = m_visit;
    std::size_t begin = 0;
    for(int r = 0; r <= rings; ++r)
    {
      const std::size_t end = m_queue.size();
      for(std::size_t q = begin; q < end; ++q)
      {
        const std::size_t u = m_queue[q];
        if(!m_set[u])
          f(u);
        if(r < rings)
          for(std::size_t k = m_mesh.ring_begin[u]; k < m_mesh.ring_begin[u + 1]; ++k)
            if(m_stamp[m_mesh.ring[k]] != m_visit)
            {
              m_stamp[m_mesh.ring[k]] = m_visit;
              m_queue.push_back(m_mesh.ring[k]);
            }
      }
      begin = end;
    }
  }

private:
  const Mesh_arrays& m_mesh;
  const std::vector<char>& m_set;
  std::vector<unsigned> m_stamp;
  unsigned m_visit = 0;
  std::vector<std::size_t> m_queue;
};

/// Grows `relief` into the foot of its regions where a texture or noise hides
/// it: a relief's foot rises from its background by less than the texture's
/// amplitude, so its vertices fall below a threshold drawn on single heights,
/// but the mean height over a texture's wavelength drops the texture and keeps
/// the foot. A vertex next to the relief joins it when the mean of the heights
/// outside the relief within `mean_rings` of it stands 4 deviations of such
/// means (those of the background, scaled by the number of heights averaged)
/// above the median height outside the relief within `reference_rings`: a base
/// that the refill leaves off the background (inside a ring: 7% of the relief's
/// height) shifts that median as well, and is not taken for a foot. Returns the
/// number of vertices added.
inline std::size_t grow_into_hidden_foot(const Mesh_arrays& m, const std::vector<double>& heights, int orientation,
                                         int mean_rings, int reference_rings, std::vector<char>& relief)
{
  const std::size_t n = heights.size();
  Rings_outside around(m, relief);
  const auto outside_mean = [&](std::size_t v, std::size_t& count) {
    double sum = 0.;
    count = 0;
    around.visit(v, mean_rings, [&](std::size_t u) {
      sum += orientation * heights[u];
      ++count;
    });
    return count > 0 ? sum / double(count) : 0.;
  };
  // The deviation of the means over the background, from a sample of its
  // vertices (4,000 give it within about 2%).
  std::vector<std::size_t> background;
  for(std::size_t i = 0; i < n; ++i)
    if(m.valence(i) > 0 && !relief[i])
      background.push_back(i);
  if(background.empty() || background.size() == m.number_of_used_vertices())
    return 0;
  const std::size_t stride = std::max<std::size_t>(1, background.size() / 4000);
  std::vector<double> means, counts;
  for(std::size_t j = 0; j < background.size(); j += stride)
  {
    std::size_t count = 0;
    means.push_back(outside_mean(background[j], count));
    counts.push_back(double(count));
  }
  const double median_mean = quantile(means, 0.5);
  for(double& x : means)
    x = std::abs(x - median_mean);
  // 1.4826 median absolute deviations: one deviation of a Gaussian
  const double mean_sigma = 1.4826 * quantile(means, 0.5);
  const double typical_count = quantile(counts, 0.5);

  std::vector<char> frontier(n, 0);
  const auto mark_neighbours = [&](std::size_t v) {
    for(std::size_t k = m.ring_begin[v]; k < m.ring_begin[v + 1]; ++k)
      if(!relief[m.ring[k]])
        frontier[m.ring[k]] = 1;
  };
  for(std::size_t i = 0; i < n; ++i)
    if(relief[i])
      mark_neighbours(i);
  std::vector<double> local;
  std::size_t added = 0;
  for(;;)
  {
    std::vector<std::size_t> joining;
    for(std::size_t i = 0; i < n; ++i)
    {
      if(!frontier[i])
        continue;
      frontier[i] = 0;
      std::size_t count = 0;
      const double mean = outside_mean(i, count);
      local.clear();
      around.visit(i, reference_rings, [&](std::size_t u) { local.push_back(orientation * heights[u]); });
      const double reference = quantile(local, 0.5);
      // written so that a height that is not finite stays out
      if(count > 0 && orientation * heights[i] > reference &&
         mean > reference + 4. * mean_sigma * std::sqrt(typical_count / double(count)))
        joining.push_back(i);
    }
    if(joining.empty())
      return added;
    // the frontier's vertices join together, as they were tested
    for(std::size_t i : joining)
      relief[i] = 1;
    added += joining.size();
    for(std::size_t i : joining)
      mark_neighbours(i);
  }
}

/// The spread of the heights over the outer `rings` rings of `region` (in
/// `band` if given), which were background when it was grown: those below the
/// base (against the relief's `orientation`) show the fill's error and the
/// noise, and cannot come from a relief's foot, which only rises; the other
/// half of the band is symmetric noise, hence the factor 2.
inline double band_spread(const Mesh_arrays& m, const std::vector<char>& region, int rings,
                          const std::vector<double>& h, int orientation, std::vector<char>* band = nullptr)
{
  const std::size_t n = m.number_of_vertices();
  const std::vector<char> core = dilate(m, region, rings, false);
  if(band)
    band->assign(n, 0);
  double below_sum = 0.;
  std::size_t band_count = 0;
  for(std::size_t i = 0; i < n; ++i)
    if(region[i] && !core[i])
    {
      if(band)
        (*band)[i] = 1;
      const double g = orientation * h[i];
      below_sum += g < 0. ? g * g : 0.;
      ++band_count;
    }
  return band_count > 0 ? std::sqrt(2. * below_sum / double(band_count)) : 0.;
}

template <typename Solver>
Extraction_output extract_at_scale(const Mesh_arrays& input, const Extraction_options& opt, double smoothing_scale,
                                   const Bilaplacian_on_demand& bilaplacian, Solver& solver, const Progress& progress,
                                   Detail_cache& cache)
{
  Extraction_output out;
  out.smoothing_scale = smoothing_scale;
  const std::size_t n = input.number_of_vertices();
  auto say = [&](const std::string& s) { if(progress) progress(s); };
  std::vector<char> active(n, 0);
  for(std::size_t i = 0; i < n; ++i)
    active[i] = input.valence(i) > 0;

  Stopwatch clock;
  // the input's vertex normals, computed once for the stages that read them
  std::vector<Vec3> input_vertex_normals;
  const auto input_normals = [&]() -> const std::vector<Vec3>& {
    if(input_vertex_normals.empty() && n > 0)
      input_vertex_normals = vertex_normals(input, input.points);
    return input_vertex_normals;
  };
  std::vector<Vec3> smoothed_normals;
  // eq. (1)'s coarse sampling of the input, if any, built when first needed; at
  // the reference sampling too (see coarse_sampling_for())
  Coarse_sampling input_sampling;
  const Coarse_sampling* input_sampling_used = nullptr;
  // the vertices that stay reliable on the surface as it is, when the detail
  // scale is searched (its first candidate)
  std::ptrdiff_t kept_as_it_is = 0;
  const auto agreement_as_it_is = [&] { return eroded_agreement(input, input_normals(), smoothed_normals, opt); };
  // a given detail scale uses the normals of its low-passed surface only
  if(opt.detail_scale <= 0.)
  {
    say("smoothing normals");
    input_sampling_used =
      coarse_sampling_for(input, smoothing_scale, nullptr, input_sampling, opt.sampled_at_reference);
    out.status = smoothed_surface_normals(input, smoothing_scale, solver, smoothed_normals, bilaplacian,
                                          input_sampling_used, &input_normals());
    if(!out.status.success)
      return out;
    out.on_reference_sampling = input_sampling_used != nullptr && input_sampling_used->low_pass_of_means;
    // The detail scale's search measures low-pass against the surface as it is,
    // whose reliable set the fine solve's normals set: the means' normals agree
    // at more textured vertices (on a textured sphere 1.0% of them against 0.4%),
    // enough to fail the search's tenfold test. A surface that is not coherent
    // as it is goes back to the fine solve.
    if(opt.detail_scale < 0.)
    {
      kept_as_it_is = agreement_as_it_is();
      if(out.on_reference_sampling && 2 * kept_as_it_is < std::ptrdiff_t(input.number_of_used_vertices()))
      {
        input_sampling_used = nullptr;
        out.on_reference_sampling = false;
        out.status = smoothed_surface_normals(input, smoothing_scale, solver, smoothed_normals, bilaplacian, nullptr,
                                              &input_normals());
        if(!out.status.success)
          return out;
        kept_as_it_is = agreement_as_it_is();
      }
    }
  }
  out.times.smooth_normals = clock.lap();

  // The base and the labels are sought on the surface without its fine detail;
  // the heights are measured on the input.
  Mesh_arrays without_detail;
  if(opt.detail_scale != 0.)
  {
    say("measuring fine detail");
    std::vector<Vec3> filtered;
    if(opt.detail_scale < 0.)
    {
      const std::vector<Vec3> input_smoothed = smoothed_normals;
      out.status = choose_detail_scale(input, opt, smoothing_scale, input_smoothed, bilaplacian, solver,
                                       out.detail_scale, filtered, smoothed_normals, cache, out.coherent_surface,
                                       kept_as_it_is);
      // what the finer detail scale's run needs, or the next run's search
      cache.keep_only(finer_detail_scale(reference_spacing(input), out.detail_scale));
    }
    else
    {
      out.detail_scale = opt.detail_scale;
      out.status = cached_low_pass(input, opt.detail_scale, bilaplacian, solver, cache, filtered);
    }
    if(!out.status.success)
      return out;
    if(out.detail_scale > 0.)
    {
      without_detail = input;
      without_detail.points.swap(filtered);
      // the finer detail scale's run finds its normals in the search's cache
      if(opt.detail_scale > 0.)
        out.status = cached_smoothed_normals(without_detail, opt.detail_scale, smoothing_scale, bilaplacian, solver,
                                             cache, smoothed_normals);
      if(!out.status.success)
        return out;
    }
  }
  const Mesh_arrays& m = out.detail_scale > 0. ? without_detail : input;
  out.times.remove_detail = clock.lap();

  // eq. (3) and the first base share eq. (1)'s coarse sampling of the surface, if
  // any: that of the input when no detail was removed (0.35 s at 1M vertices)
  Coarse_sampling own_sampling;
  const Coarse_sampling* sampling =
    coarse_sampling_for(m, smoothing_scale, &m == &input ? input_sampling_used : nullptr, own_sampling);
  Normal_smoothing_output ns = smooth_normals_core(m, smoothing_scale, opt.reliable_normal_cosine,
                                                   opt.reliable_erosion_rings, nullptr, solver, &smoothed_normals,
                                                   bilaplacian.if_built(), sampling,
                                                   &m == &input ? &input_normals() : nullptr);
  out.times.smooth_normals += clock.lap();
  release_factor(solver); // each stage's factor goes back before the next stage's data
  if(!ns.status.success)
  {
    out.status = ns.status;
    return out;
  }
  out.normals = ns.normals;
  out.reliable = ns.reliable;

  say("reconstructing the base surface");
  std::vector<char> anchored_off_background;
  const std::vector<char> anchors =
    base_anchors(m, ns.reliable, &out.anchored_on_reliable, out.detail_scale == 0., &anchored_off_background);
  out.status = reconstructed_base(m, ns.normals, anchors, smoothing_scale, out.base, solver, sampling);
  release_factor(solver);
  // The refill keeps the boundary anchors only: on a closed part the region
  // grows into the background patch wherever the relief's foot reaches it.
  std::vector<char> fixed(n, 0);
  for(std::size_t i = 0; i < n; ++i)
    fixed[i] = anchors[i] && m.on_border[i];
  out.times.reconstruct_base = clock.lap();
  if(!out.status.success)
    return out;

  say("computing heights");
  // a first base fitted from the coarse sampling's seeds only has to set the
  // relief apart: its tangent planes do that as well as the search
  const bool plane_heights = sampling != nullptr;
  out.heights = plane_heights ? tangent_plane_heights(m, out.base) : heights_core(m, out.base);
  // a result that keeps the first base gets the search's heights of the input
  const bool search_first_heights_again = &m != &input || plane_heights;
  out.times.compute_heights = clock.lap();
  say("segmenting");
  out.segmentation = segment_core(out.heights, active, opt.orientation, opt.height_threshold);
  out.times.segment = clock.lap();
  // Nothing stands out of the first heights: there is no relief to refill under.
  if(!out.segmentation.user_threshold)
  {
    keep_significant_relief(m, out.heights, out.segmentation, out.detail_scale > 0.);
    // The side carrying more height mass is not always the relief's: a relief
    // cut by the boundary pulls a wide shallow moat of the other sign around
    // it. When nothing stands out on that side, the other side is tried; its
    // relief must leave most of the surface to the background, or it is the
    // first side's background seen from below.
    if(out.segmentation.number_of_relief == 0 && opt.orientation == AUTOMATIC_ORIENTATION)
    {
      Segmentation_output other =
        segment_core(out.heights, active, -out.segmentation.orientation, opt.height_threshold);
      keep_significant_relief(m, out.heights, other, out.detail_scale > 0.);
      if(other.number_of_relief > 0 && 2 * other.number_of_relief < m.number_of_used_vertices())
        out.segmentation = std::move(other);
    }
    if(out.segmentation.number_of_relief == 0)
    {
      if(search_first_heights_again)
        out.heights = heights_core(input, out.base);
      out.components.assign(n, 0);
      add_warnings(input, out);
      return out;
    }
  }

  // Refinement: the base under a known relief is the fill of the surrounding
  // background, so refill it under the detected relief, re-measure, and grow the
  // region wherever its rim still stands above the background's spread.
  say("refining the base under the relief");
  const int rings = std::max(1, opt.region_dilation_rings);
  std::vector<char> region = dilate(m, out.segmentation.relief, rings);
  for(std::size_t i = 0; i < n; ++i)
    if(fixed[i])
      region[i] = 0;
  // A run of boundary anchors off the background that the region reaches was
  // the relief cut by the boundary: it is freed and refilled with the region,
  // unless nothing would then anchor the fill.
  {
    int runs = 0;
    const std::vector<int> run = connected_components(m, anchored_off_background, &runs);
    const std::vector<char> reach = dilate(m, region, 1);
    std::vector<char> cut(std::size_t(runs) + 1, 0);
    for(std::size_t i = 0; i < n; ++i)
      if(run[i] > 0 && reach[i])
        cut[std::size_t(run[i])] = 1;
    std::vector<char> freed_region = region, freed_fixed = fixed;
    bool freed = false;
    for(std::size_t i = 0; i < n; ++i)
      if(run[i] > 0 && cut[std::size_t(run[i])])
      {
        freed_region[i] = 1;
        freed_fixed[i] = 0;
        freed = true;
      }
    if(freed && every_free_component_is_anchored(m, pinned_outside(m, freed_region, freed_fixed)))
    {
      region.swap(freed_region);
      fixed.swap(freed_fixed);
    }
  }
  // Rounds fill positions while the region grows; once it is stable (or the
  // rounds are spent), one last round fills normals for the final base.
  bool final_round = false;
  // Over a textured or noisy background the fill smooths the data around the
  // region instead of interpolating it. Its cut-off is an octave above the
  // detail scale: eq. (1) passes half of the detail at its own cut-off (the
  // detail scale only had to clean the normals), and 1 / (1 + 2^4), 6%, an
  // octave below, so that a texture of 15% of the relief's height leaves about
  // 1% in the base.
  const bool smooth_fill = out.detail_scale > 0.;
  const double data_weight = smooth_fill ? std::pow(pi * input.mean_edge_length / (2. * out.detail_scale), 4) : 0.;
  // the surface that the background follows around the region is fitted
  // within the fill's cut-off (twice the detail scale) of it
  const int band_rings = smooth_fill ? std::max(1, int(std::ceil(2. * out.detail_scale / input.mean_edge_length))) : 0;
  // the normals filled with the positions of the last round, while its region stands
  Eigen::MatrixXd filled_normals;
  // The fill of a clean surface and its heights read the region and four rings
  // around it only: the 2-ring stencils of the free vertices, the normals of
  // their pinned neighbours (whose fans reach a ring farther) and the faces
  // that the heights search, with their vertices' normals. On that part,
  // numbered in the mesh's order, every sum runs as on the whole mesh, so the
  // results are the same, without arrays over every vertex and face.
  std::unique_ptr<Submesh> part;
  const std::size_t used_vertices = input.number_of_used_vertices();
  // On a mesh finer than eq. (1)'s cut-off needs, the position rounds fill its
  // coarse sampling (see coarse_filled_base()); the normals that the last round
  // takes from them, while the region stands, are these. A sampling of a mesh
  // at the reference sampling (the one whose means eq. (1) filters) is too
  // coarse for them.
  std::vector<Vec3> coarse_filled_normals;
  const bool coarse_rounds = sampling != nullptr && !smooth_fill && !sampling->low_pass_of_means;
  for(int round = 0; round < opt.refinement_iterations; ++round)
  {
    if(round + 1 >= opt.refinement_iterations)
      final_round = true;
    std::vector<Vec3> base = input.points;
    std::vector<double> h;
    Solve_status s;
    if(smooth_fill)
    {
      // A cubic follows a base that bends back within the band (a wave), which
      // a quadric cannot; but while the region grows, the band may still hold
      // the relief's foot, and the cubic bends to it and carries the bend under
      // the region. The last round's band lies beyond the region the rounds
      // grew, so the cubic is taken there only.
      s = smoothing_fill_core(input, region, base, solver, bilaplacian(), data_weight, fixed, band_rings,
                              final_round ? 3 : 2);
      if(s.success)
        h = heights_core(input, base);
    }
    else if(coarse_rounds && !final_round &&
            (s = coarse_filled_base(input, *sampling, region, fixed, out.normals, input_normals(), base,
                                    coarse_filled_normals, solver))
              .success)
      h = tangent_plane_heights(input, base);
    else
    {
      if(!part)
        part = std::make_unique<Submesh>(input, region, 4);
      const std::vector<char> part_region = part->gather(region), part_fixed = part->gather(fixed);
      // After a last growth, the last round's first normal fill comes from the
      // coarse sampling too, as it does when the region stands: it only sets
      // the offsets of the second fill, which makes the base. Over a curved
      // base that fill is the mesh's bilaplacian otherwise (the disc on a
      // sphere at 60K vertices: 11,129 unknowns, 70 ms); over a flat one it
      // needs no system (see common_pinned_row()), and none is made here.
      if(final_round && coarse_rounds && coarse_filled_normals.empty() && filled_normals.size() == 0 &&
         first_fill_solves_before_a_second(part->arrays, part_region, part_fixed, used_vertices))
      {
        std::vector<Vec3> coarse_base;
        if(!coarse_filled_base(input, *sampling, region, fixed, out.normals, input_normals(), coarse_base,
                               coarse_filled_normals, solver)
              .success)
          coarse_filled_normals.clear();
      }
      if(!coarse_filled_normals.empty() && filled_normals.size() == 0)
        filled_normals = to_matrix(part->gather(coarse_filled_normals));
      std::vector<Vec3> part_base = part->arrays.points;
      s = fill_base_core(part->arrays, part_region, part_base, solver, !final_round, nullptr, &part_fixed,
                         &filled_normals, used_vertices);
      if(s.success)
      {
        part->scatter(part_base, base);
        h.assign(n, 0.);
        // A growing round's heights only decide where the region grows, from
        // the heights near its rim, where the base lies close under the input
        // and its tangent planes give the closest points' heights (as on the
        // coarse sampling) without the search: the 15K extraction's median went
        // from 0.043 to 0.040 s. The last round measures with the search.
        part->scatter(final_round ? heights_core(part->arrays, part_base, &part_region)
                                  : tangent_plane_heights(part->arrays, part_base),
                      h);
      }
    }
    if(!s.success)
    {
      out.status = s;
      break;
    }
    // Outside the region the base is the input itself and every height is zero:
    // those vertices say nothing about the background's spread. The outer rings
    // of the region were background when it was grown; the heights there that
    // lie below the base (against the relief's direction) show the fill error
    // and the noise, and cannot come from the relief's foot, which only rises.
    // The side is the one the relief was found on: the refill refines it.
    const int orientation = out.segmentation.orientation;
    std::vector<char> band;
    const double band_sigma = band_spread(m, region, rings, h, orientation, &band);
    // A clean surface (no detail scale) has no scan noise: the few heights of
    // its fill's error below the base would pass for white on a small band.
    const bool white_band = smooth_fill && white_heights(m, h, band, orientation);
    Segmentation_output seg = segment_core(h, active, orientation, opt.height_threshold, band_sigma);
    out.base.swap(base);
    out.heights.swap(h);
    out.segmentation = seg;
    out.refinement_rounds = round + 1;

    // The region's rim must lie on background: where the base there is off the
    // input by more than the background's spread (or 1% of the relief's height,
    // the accuracy asked of the base), in either direction, the region was
    // pinned on the relief's foot and grows.
    const Mixture_fit& f = seg.mixture;
    std::vector<double> relief_heights;
    for(std::size_t i = 0; i < n; ++i)
      if(seg.relief[i])
        relief_heights.push_back(orientation * out.heights[i]);
    const double relief_top = quantile(relief_heights, 0.99);
    const double rim_level = std::max(2. * f.sigma[0], 0.01 * relief_top);
    // written so that a height that is not finite is off the background
    const auto off_level = [&](double oriented_height) {
      return !(std::abs(oriented_height - f.mean[0]) <= rim_level);
    };
    const auto off_background = [&](std::size_t i) { return off_level(orientation * out.heights[i]); };
    // Over white noise a rim vertex is off the background when the mean height
    // of its 1-ring in the region is: a foot keeps its height over a ring, the
    // noise drops by the square root of the ring's size, where it would put
    // about 5% of the rim beyond two deviations in every round.
    const auto rim_off_background = [&](std::size_t i) {
      if(!white_band)
        return off_background(i);
      double sum = orientation * out.heights[i], count = 1.;
      for(std::size_t k = m.ring_begin[i]; k < m.ring_begin[i + 1]; ++k)
        if(region[m.ring[k]])
        {
          sum += orientation * out.heights[m.ring[k]];
          count += 1.;
        }
      return off_level(sum / count);
    };
    std::vector<char> rim_seeds(n, 0);
    for(std::size_t i = 0; i < n; ++i)
    {
      if(!region[i] || !rim_off_background(i))
        continue;
      for(std::size_t k = m.ring_begin[i]; k < m.ring_begin[i + 1]; ++k)
        if(!region[m.ring[k]] && !fixed[m.ring[k]])
        {
          rim_seeds[i] = 1;
          break;
        }
    }
    // A growth asked for only by relief whose heights lie within that level is
    // the last one: there the base is as accurate as asked, and on a clean
    // curved base the position fill's own sag lifts the band's heights over a
    // threshold drawn at the clean background's spread, round after round (a
    // disc on a sphere at 60K vertices: 12 rounds, each growing the region by
    // 0.03 to 1.2%, where it now takes 3).
    std::vector<char> standing = seg.relief;
    for(std::size_t i = 0; i < n; ++i)
      if(standing[i] && !off_background(i))
        standing[i] = 0;
    const std::vector<char> grown = dilate(m, seg.relief, rings), grown_standing = dilate(m, standing, rings);
    const std::vector<char> grown_rim = dilate(m, rim_seeds, 2 * rings);
    std::vector<char> next_region = region;
    bool changed = false, asked_above_level = false;
    for(std::size_t i = 0; i < n; ++i)
      if(!region[i] && !fixed[i] && (grown[i] || grown_rim[i]))
      {
        next_region[i] = 1;
        changed = true;
        asked_above_level = asked_above_level || grown_standing[i] || grown_rim[i];
      }
    // A region that would cover a whole closed part leaves nothing to anchor
    // its fill: the growth chases the fill's own error or the noise, not a
    // relief's foot, so the region stays as it is.
    if(changed && !every_free_component_is_anchored(m, pinned_outside(m, next_region, fixed)))
      changed = false;
    if(changed)
    {
      region.swap(next_region);
      filled_normals.resize(0, 3);
      coarse_filled_normals.clear();
      part.reset();
    }
    if(final_round)
      break;
    if(!changed || !asked_above_level)
      final_round = true;
  }
  // Over a textured or noisy background the threshold on single heights leaves
  // out the part of a relief's foot that the texture hides. The means are taken
  // over a texture's wavelength (at most the detail scale) and their reference
  // within the fill's cut-off (twice the detail scale), the distance at which
  // the background's own shape was fitted.
  //
  // A region whose rim lies on that foot bends its base down to it: the
  // surface fitted around the region (a cubic over the band) follows the foot
  // and carries the bend under the whole region (lowered domes side by side on
  // waves under periodic texture at 22,500 vertices: base error 12.8% of the
  // relief's height). So while the foot grows the relief out of the region, the
  // region grows with it and is refilled, and the relief is sought again on the
  // new heights, until the foot stays within the region, at most as many times
  // as the rounds above may run. The base does not settle before: between two
  // refills it may move by less than 1% of the relief's height and by more again
  // once the region has grown on (lowered domes on a noisy saddle at 40,000
  // vertices: stopped there, base error 8.9%; 1.1% once the foot stayed
  // within the region, after 8 to 11 refills). At 22,500
  // vertices the domes on a plane under periodic texture took 7 refills (base
  // error 9.8% before, 3.4%).
  if(out.status.success && smooth_fill && out.refinement_rounds > 0 && !out.segmentation.user_threshold &&
     out.segmentation.number_of_relief > 0)
  {
    const int mean_rings = std::max(1, int(std::ceil(0.5 * out.detail_scale / input.mean_edge_length)));
    const int orientation = out.segmentation.orientation;
    for(int refill = 0;; ++refill)
    {
      const std::size_t added =
        grow_into_hidden_foot(input, out.heights, orientation, mean_rings, band_rings, out.segmentation.relief);
      out.segmentation.number_of_relief += added;
      if(added == 0 || refill == opt.refinement_iterations)
        break;
      std::vector<char> grown = dilate(m, out.segmentation.relief, rings);
      bool grew = false;
      for(std::size_t i = 0; i < n; ++i)
      {
        if(fixed[i] || region[i])
          grown[i] = !fixed[i];
        else
          grew = grew || grown[i];
      }
      if(!grew || !every_free_component_is_anchored(m, pinned_outside(m, grown, fixed)))
        break;
      std::vector<Vec3> base = input.points;
      const Solve_status s =
        smoothing_fill_core(input, grown, base, solver, bilaplacian(), data_weight, fixed, band_rings, 3);
      if(!s.success)
      {
        out.status = s;
        break;
      }
      region.swap(grown);
      out.base.swap(base);
      out.heights = heights_core(input, out.base);
      out.segmentation = segment_core(out.heights, active, orientation, opt.height_threshold,
                                      band_spread(m, region, rings, out.heights, orientation));
      ++out.refinement_rounds;
    }
  }
  if(out.status.success)
  {
    if(out.refinement_rounds == 0 && search_first_heights_again)
      out.heights = heights_core(input, out.base);
    if(!out.segmentation.user_threshold)
    {
      keep_significant_relief(input, out.heights, out.segmentation, out.detail_scale > 0.);
      drop_regions_within_detail(input, out.detail_scale, out.segmentation);
      fill_holes_within_detail(input, out.detail_scale, out.segmentation);
    }
    out.components = connected_components(input, out.segmentation.relief, &out.number_of_components);
    add_warnings(input, out);
  }
  out.times.refine = clock.lap();
  return out;
}

/// How clearly the relief stands out of its background: the distance between
/// the mixture's two means in background deviations.
inline double relief_separation(const Extraction_output& out)
{
  const Mixture_fit& f = out.segmentation.mixture;
  return (f.mean[1] - f.mean[0]) / std::max(f.sigma[0], std::numeric_limits<double>::min());
}

/// The chosen detail scale is the start of the eroded reliable set's plateau,
/// which the set reaches only once the texture's bumps are gone everywhere: one
/// candidate finer often cleans the background enough, keeps more of the
/// relief's slopes, and its smoothing refill (whose error grows as the fourth
/// power of its cut-off on a curved base) bends less. The extraction is run
/// again there, and the run whose relief stands out more clearly from its
/// background (relief_separation()) is kept; a finer run that finds no relief
/// is not, nor one that loses a relief region of the chosen run. On the scan
/// suite (`evaluate_extraction --suite scan`) the finer run wins where the
/// plateau comes too late (strokes and four reliefs on a sphere under periodic
/// texture at 12 h: base error 7.8% and 9.2% before) and loses where it is
/// right, its separation then being the lower.
template <typename Solver>
void try_finer_detail_scale(const Mesh_arrays& input, const Extraction_options& opt, double smoothing_scale,
                            const Bilaplacian_on_demand& bilaplacian, Solver& solver, const Progress& progress,
                            Detail_cache& cache, Extraction_output& out, Stage_times& spent)
{
  if(!out.status.success || out.detail_scale <= 0. || out.segmentation.number_of_relief == 0 ||
     out.segmentation.user_threshold)
    return;
  const double finer = finer_detail_scale(reference_spacing(input), out.detail_scale);
  if(finer <= 0.)
    return;
  if(progress)
    progress("trying the next finer detail scale");
  Extraction_options finer_options = opt;
  finer_options.detail_scale = finer;
  Extraction_output other = extract_at_scale(input, finer_options, smoothing_scale, bilaplacian, solver, progress,
                                             cache);
  spent += other.times;
  if(!other.status.success || other.segmentation.number_of_relief == 0 ||
     !(relief_separation(other) > relief_separation(out)))
    return;
  // A finer run may stand out more clearly for having lost a relief (a low
  // dome among four under random texture at 22,500 vertices: its first heights
  // under the finer run's threshold, so its region is never refilled). It is
  // not kept when the chosen run's relief that it leaves out, a ring away from
  // its own, holds a region that would stand as a relief on its own there.
  const std::vector<char> near_other = dilate(input, other.segmentation.relief, 1);
  const double top_level = significance(input, out.heights, out.segmentation).top_level;
  for(std::size_t i = 0; i < near_other.size(); ++i)
    if(out.segmentation.relief[i] && !near_other[i] && out.segmentation.orientation * out.heights[i] >= top_level)
      return;
  out = std::move(other);
}

/// The whole extraction. On a closed surface the default smoothing scale, half
/// the bounding box's diagonal, is the size of the object itself: the smoothed
/// surface is a blob that agrees with the base nowhere but at a few points
/// (`bumpy-cube.obj`: 6 reliable vertices, the tops of its six bumps). With no
/// boundary to pin it, the first base then finds nothing. So when a surface
/// without boundary was anchored on its background patch and no relief stands out, the scale is
/// lowered by half an octave and the extraction run again, until a relief is
/// found, or every vertex is reliable (the smoothed surface is the input: a
/// lower scale cannot tell more), or the scale reaches 16 mean edge lengths,
/// the widest detail the detail scale removes. A scale given by the user is
/// kept.
template <typename Solver>
Extraction_output extract_core(const Mesh_arrays& input, const Extraction_options& given, Solver& solver,
                               const Progress& progress = Progress())
{
  double scale = effective_smoothing_scale(input, given.smoothing_scale);
  std::string out_of_range;
  if(given.smoothing_scale > 0.)
    out_of_range = scale_out_of_range(input, given.smoothing_scale, "smoothing scale");
  if(out_of_range.empty() && given.detail_scale > 0.)
    out_of_range = scale_out_of_range(input, given.detail_scale, "detail scale");
  // Detail is the finest part of what the smoothing calls relief: a low-pass
  // at or beyond the smoothing's own cut-off would remove the relief itself.
  if(out_of_range.empty() && given.detail_scale > 0. && given.detail_scale >= scale)
  {
    std::ostringstream reason;
    reason << std::setprecision(6) << "the detail scale (" << given.detail_scale
           << ") must be smaller than the smoothing scale (" << scale
           << "): the low-pass would remove the relief with the detail";
    out_of_range = reason.str();
  }
  if(!out_of_range.empty())
  {
    Extraction_output refused;
    refused.status.success = false;
    refused.status.reason = out_of_range;
    return refused;
  }
  Extraction_options opt = given;
  opt.reliable_erosion_rings = rings_spanning_width(input, given.reliable_erosion_rings);
  opt.region_dilation_rings = rings_spanning_width(input, given.region_dilation_rings);
  // L^T L depends on the connectivity only: built once, when a system needs it
  const Bilaplacian_on_demand bilaplacian(input);
  const double lowest_scale = 16. * input.mean_edge_length;
  const std::size_t used = input.number_of_used_vertices();
  // only a surface without boundary may be run again; the low-passed positions
  // of the detail scale's candidates are then kept for the next run, and for
  // the finer detail scale's run
  const bool may_lower = opt.smoothing_scale <= 0. && !input.has_border();
  Detail_cache cache;
  cache.keep_every_position = may_lower;
  Stage_times spent;
  for(;;)
  {
    Extraction_output out =
      extract_at_scale(input, opt, scale, bilaplacian, solver, progress, cache);
    spent += out.times;
    // A relief cut by the boundary of a clean plane was found by the fine solve
    // and missed on the coarse sampling of the reference sampling: where that
    // sampling finds nothing, the fine solve decides.
    if(out.on_reference_sampling && out.status.success && out.segmentation.number_of_relief == 0 &&
       !out.segmentation.user_threshold)
    {
      Extraction_options fine = opt;
      fine.sampled_at_reference = false;
      out = extract_at_scale(input, fine, scale, bilaplacian, solver, progress, cache);
      spent += out.times;
    }
    const auto used_reliable = [&] { return number_of_used_reliable(input, out.reliable); };
    // Half of the surface reliable as it is skips the detail scale's search.
    // A wide smooth relief can keep that many: the scallop height map at
    // 65,536 vertices keeps 51%, among them 11% of its relief, whose gentle
    // slopes pin tilted normals; the first base is then off by as much as the
    // relief is high and nothing stands out. The surface low-passed at the
    // widest detail scale is then tried, and kept if it shows a relief; the
    // search's rule (the least low-pass that keeps 90% of the largest reliable
    // set) would keep the surface as it is, whose set is that large (the
    // scallop at 262,144 vertices: 95%). Not where 19 vertices in 20 are
    // reliable, the base then being the input nearly everywhere (the synthetic
    // surfaces without relief keep 98 to 100%, those with one at most 88%;
    // these shares were measured with an erosion of 2 rings).
    const double widest_scale = widest_detail_scale(reference_spacing(input), scale);
    if(opt.detail_scale < 0. && widest_scale > 0. && out.status.success && out.coherent_surface &&
       out.segmentation.number_of_relief == 0 && !out.segmentation.user_threshold && 20 * used_reliable() < 19 * used)
    {
      if(progress)
        progress("no relief on the surface as it is: trying it low-passed");
      Extraction_options widest = opt;
      widest.detail_scale = widest_scale;
      Extraction_output other = extract_at_scale(input, widest, scale, bilaplacian, solver, progress, cache);
      spent += other.times;
      if(other.status.success && other.segmentation.number_of_relief > 0)
        out = std::move(other);
    }
    const double lower = scale / std::sqrt(2.);
    if(!may_lower || !out.status.success || !out.anchored_on_reliable ||
       out.segmentation.number_of_relief > 0 || lower < lowest_scale || lower <= opt.detail_scale ||
       used_reliable() >= used)
    {
      if(opt.detail_scale < 0.)
        try_finer_detail_scale(input, opt, scale, bilaplacian, solver, progress, cache, out, spent);
      out.times = spent;
      return out;
    }
    scale = lower;
    if(progress)
      progress("no relief on the closed surface: smoothing at a lower scale");
  }
}

#if defined(CGAL_RELIEF_SEPARATE_EXTRACTION_CORE)
// The pipeline with the default solver is instantiated once, in
// src/Relief/extraction_core.cpp, which the program then links: every
// translation unit that extracts compiled it otherwise (about half of the
// compile time of each of the project's tests, examples and benchmarks).
extern template Extraction_output extract_core<Default_solver>(const Mesh_arrays&, const Extraction_options&,
                                                               Default_solver&, const Progress&);
#endif

} // namespace internal
} // namespace Relief
} // namespace CGAL

#endif // CGAL_RELIEF_INTERNAL_EXTRACTION_PIPELINE_H
