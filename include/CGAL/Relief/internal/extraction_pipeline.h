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

template <typename Solver>
Extraction_output extract_core(const Mesh_arrays& m, const Extraction_options& opt, Solver& solver,
                               const Progress& progress = Progress())
{
  Extraction_output out;
  const std::size_t n = m.number_of_vertices();
  auto say = [&](const std::string& s) { if(progress) progress(s); };
  std::vector<char> active(n, 0);
  for(std::size_t i = 0; i < n; ++i)
    active[i] = m.valence(i) > 0;

  Stopwatch clock;
  say("smoothing normals");
  Normal_smoothing_output ns = smooth_normals_core(m, effective_smoothing_scale(m, opt.smoothing_scale),
                                                   opt.reliable_normal_cosine, opt.reliable_erosion_rings,
                                                   nullptr, solver);
  out.times.smooth_normals = clock.lap();
  if(!ns.status.success)
  {
    out.status = ns.status;
    return out;
  }
  out.normals = ns.normals;
  out.reliable = ns.reliable;

  say("reconstructing the base surface");
  out.status = reconstruct_base_core(m, ns.normals, m.on_border, out.base, solver);
  out.times.reconstruct_base = clock.lap();
  if(!out.status.success)
    return out;

  say("computing heights");
  out.heights = heights_core(m, out.base);
  out.times.compute_heights = clock.lap();
  say("segmenting");
  out.segmentation = segment_core(out.heights, active, opt.orientation, opt.height_threshold);
  out.times.segment = clock.lap();

  // Refinement: the base under a known relief is the fill of the surrounding
  // background, so refill it under the detected relief, re-measure, and grow the
  // region wherever its rim still stands above the background's spread.
  say("refining the base under the relief");
  const int rings = std::max(1, opt.region_dilation_rings);
  std::vector<char> region = dilate(m, out.segmentation.relief, rings);
  for(std::size_t i = 0; i < n; ++i)
    if(m.on_border[i])
      region[i] = 0;
  // Rounds fill positions while the region grows; once it is stable (or the
  // rounds are spent), one last round fills normals for the final base.
  bool final_round = false;
  const Sparse L = uniform_laplacian(m);
  const Sparse bilaplacian = Sparse(L.transpose()) * L;
  for(int round = 0; round < opt.refinement_iterations; ++round)
  {
    if(round + 1 >= opt.refinement_iterations)
      final_round = true;
    std::vector<Vec3> base = m.points;
    Solve_status s = fill_base_core(m, region, base, solver, !final_round, &bilaplacian);
    if(!s.success)
    {
      out.status = s;
      break;
    }
    std::vector<double> h = heights_core(m, base);
    // Outside the region the base is the input itself and every height is zero:
    // those vertices say nothing about the background's spread. The outer rings
    // of the region were background when it was grown; the heights there that
    // lie below the base (against the relief's direction) show the fill error
    // and the noise, and cannot come from the relief's foot, which only rises.
    const int orientation =
      opt.orientation == AUTOMATIC_ORIENTATION ? detect_orientation(h, active) : opt.orientation;
    const std::vector<char> core = dilate(m, region, rings, false);
    double below_sum = 0.;
    std::size_t band_count = 0;
    for(std::size_t i = 0; i < n; ++i)
      if(region[i] && !core[i])
      {
        const double g = orientation * h[i];
        below_sum += g < 0. ? g * g : 0.;
        ++band_count;
      }
    // the other half of the band is symmetric noise, hence the factor 2
    const double band_sigma = band_count > 0 ? std::sqrt(2. * below_sum / double(band_count)) : 0.;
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
    std::vector<char> rim_seeds(n, 0);
    for(std::size_t i = 0; i < n; ++i)
    {
      if(!region[i] || std::abs(orientation * out.heights[i] - f.mean[0]) <= rim_level)
        continue;
      for(std::size_t k = m.ring_begin[i]; k < m.ring_begin[i + 1]; ++k)
        if(!region[m.ring[k]] && !m.on_border[m.ring[k]])
        {
          rim_seeds[i] = 1;
          break;
        }
    }
    std::vector<char> grown = dilate(m, seg.relief, rings);
    std::vector<char> grown_rim = dilate(m, rim_seeds, 2 * rings);
    bool changed = false;
    for(std::size_t i = 0; i < n; ++i)
      if(!region[i] && !m.on_border[i] && (grown[i] || grown_rim[i]))
      {
        region[i] = 1;
        changed = true;
      }
    if(final_round)
      break;
    if(!changed)
      final_round = true;
  }
  out.times.refine = clock.lap();
  return out;
}

} // namespace internal
} // namespace Relief
} // namespace CGAL

#endif // CGAL_RELIEF_INTERNAL_EXTRACTION_PIPELINE_H
