// Copyright (c) 2026 CGAL Relief contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Two-component 1D Gaussian mixture fitted by EM, and the point between the
// means where the weighted densities are equal (Section 3.3 of Chen et al.).

#ifndef CGAL_RELIEF_INTERNAL_GAUSSIAN_MIXTURE_H
#define CGAL_RELIEF_INTERNAL_GAUSSIAN_MIXTURE_H

#include <CGAL/Relief/internal/mesh_arrays.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace CGAL {
namespace Relief {
namespace internal {

struct Mixture_fit
{
  // component 0 models the background, component 1 the relief
  double weight[2] = {1., 0.};
  double mean[2] = {0., 0.};
  double sigma[2] = {0., 0.};
  int iterations = 0;
  bool has_relief_component = false;
};

/// The rank of the `q` quantile among `count` > 0 sorted values.
inline std::size_t quantile_rank(std::size_t count, double q)
{
  return std::min(count - 1, std::size_t(q * double(count - 1) + 0.5));
}

inline double quantile(std::vector<double> v, double q)
{
  if(v.empty())
    return 0.;
  const std::size_t k = quantile_rank(v.size(), q);
  std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(k), v.end());
  return v[k];
}

/// The samples of a fit, those exactly zero held as a count: outside a refill
/// region the base is the input itself, so most heights are zero there (five
/// in six at a million vertices), and they enter the fit as one sample of that
/// multiplicity. The order statistics are those of the whole set.
struct Samples_with_zeros
{
  std::vector<double> nonzero; // in their order in the input
  std::size_t zeros = 0;

  explicit Samples_with_zeros(const std::vector<double>& g)
  {
    nonzero.reserve(g.size());
    for(double x : g)
    {
      if(x != 0.)
        nonzero.push_back(x);
      else
        ++zeros;
    }
  }
  std::size_t size() const { return nonzero.size() + zeros; }

  /// quantile() of the whole set
  double quantile(double q) const
  {
    const std::size_t k = quantile_rank(size(), q);
    std::vector<double> v = nonzero;
    const auto positive = std::partition(v.begin(), v.end(), [](double x) { return x < 0.; });
    const std::size_t below = std::size_t(positive - v.begin());
    if(k >= below && k < below + zeros)
      return 0.;
    const auto kth = v.begin() + std::ptrdiff_t(k < below ? k : k - zeros);
    std::nth_element(k < below ? v.begin() : positive, kth, k < below ? positive : v.end());
    return *kth;
  }
  double max() const
  {
    const double top = nonzero.empty() ? 0. : *std::max_element(nonzero.begin(), nonzero.end());
    return zeros > 0 ? std::max(top, 0.) : top;
  }
};

/// Fits the mixture to `g` (heights oriented so that relief is positive).
/// `sigma_floor` keeps a noise-free background (all heights exactly zero) from
/// collapsing to a Dirac, which would leave the threshold undefined.
inline Mixture_fit fit_two_gaussians(const std::vector<double>& g, double sigma_floor)
{
  Mixture_fit fit;
  if(g.empty())
    return fit;
  Samples_with_zeros samples(g);
  const std::size_t n = samples.size(), zeros = samples.zeros;
  // Start from a two-means split seeded at the 10% and 90% quantiles: no
  // assumption on which class is the majority (inside a refill region the
  // relief usually is).
  double c0 = samples.quantile(0.1), c1 = samples.quantile(0.9);
  // a relief on fewer than a tenth of the vertices: seed its class at the top
  if(!(c1 - c0 > sigma_floor))
    c1 = samples.max();
  if(!(c1 - c0 > sigma_floor))
  {
    fit.mean[0] = samples.quantile(0.5);
    fit.sigma[0] = sigma_floor;
    return fit; // a single level: nothing stands out
  }
  double s[2] = {0., 0.}, q[2] = {0., 0.};
  std::size_t cnt[2] = {0, 0};
  for(int it = 0; it < 100; ++it)
  {
    s[0] = s[1] = q[0] = q[1] = 0.;
    cnt[0] = cnt[1] = 0;
    const double cut = 0.5 * (c0 + c1);
    for(double x : samples.nonzero)
    {
      const int c = x > cut ? 1 : 0;
      s[c] += x;
      q[c] += x * x;
      ++cnt[c];
    }
    cnt[0. > cut ? 1 : 0] += zeros;
    if(cnt[0] == 0 || cnt[1] == 0)
      break;
    const double n0 = s[0] / double(cnt[0]), n1 = s[1] / double(cnt[1]);
    if(n0 == c0 && n1 == c1)
      break;
    c0 = n0;
    c1 = n1;
  }
  if(cnt[0] == 0 || cnt[1] == 0)
  {
    fit.mean[0] = samples.quantile(0.5);
    fit.sigma[0] = sigma_floor;
    return fit;
  }
  fit.has_relief_component = true;
  for(int c = 0; c < 2; ++c)
  {
    const double mean = s[c] / double(cnt[c]);
    fit.mean[c] = mean;
    fit.sigma[c] = std::max(std::sqrt(std::max(q[c] / double(cnt[c]) - mean * mean, 0.)), sigma_floor);
    fit.weight[c] = double(cnt[c]) / double(n);
  }

  // the relief's responsibility for a sample, and the sample's log-likelihood
  const auto expectation = [&fit](double x, double& log_likelihood) {
    double p[2];
    for(int c = 0; c < 2; ++c)
    {
      const double z = (x - fit.mean[c]) / fit.sigma[c];
      p[c] = fit.weight[c] / fit.sigma[c] * std::exp(-0.5 * z * z);
    }
    const double sum = p[0] + p[1];
    log_likelihood = std::log(std::max(sum, 1e-300));
    return sum > 0. ? p[1] / sum : (x > fit.mean[1] ? 1. : 0.);
  };
  std::vector<double> r1(n - zeros), log_likelihood(n - zeros);
  double previous = -std::numeric_limits<double>::infinity();
  for(int it = 0; it < 300; ++it)
  {
    const std::vector<double>& x = samples.nonzero;
    // the exponentials and logarithms in parallel, the sums in order: the bits
    // of one loop (the first segmentation at 60K vertices in 7 to 11 ms instead
    // of 11 to 18 ms)
    for_each_index(x.size(), [&](std::size_t i) { r1[i] = expectation(x[i], log_likelihood[i]); });
    double loglik = 0., zero_loglik = 0.;
    for(double l : log_likelihood)
      loglik += l;
    const double r_zero = zeros > 0 ? expectation(0., zero_loglik) : 0.;
    loglik += double(zeros) * zero_loglik;
    double wsum[2] = {double(zeros) * (1. - r_zero), double(zeros) * r_zero}, msum[2] = {0., 0.};
    for(std::size_t i = 0; i < x.size(); ++i)
    {
      wsum[1] += r1[i];
      wsum[0] += 1. - r1[i];
      msum[1] += r1[i] * x[i];
      msum[0] += (1. - r1[i]) * x[i];
    }
    if(wsum[1] < 0.5 || wsum[0] < 0.5)
      break; // one component emptied: keep the last complete fit
    const double m0 = msum[0] / wsum[0], m1 = msum[1] / wsum[1];
    double vsum[2] = {double(zeros) * (1. - r_zero) * m0 * m0, double(zeros) * r_zero * m1 * m1};
    for(std::size_t i = 0; i < x.size(); ++i)
    {
      vsum[1] += r1[i] * (x[i] - m1) * (x[i] - m1);
      vsum[0] += (1. - r1[i]) * (x[i] - m0) * (x[i] - m0);
    }
    fit.mean[0] = m0;
    fit.mean[1] = m1;
    for(int c = 0; c < 2; ++c)
    {
      fit.weight[c] = wsum[c] / double(n);
      fit.sigma[c] = std::max(std::sqrt(vsum[c] / wsum[c]), sigma_floor);
    }
    fit.iterations = it + 1;
    if(std::abs(loglik - previous) <= 1e-10 * std::abs(loglik))
      break;
    previous = loglik;
  }
  if(fit.mean[1] < fit.mean[0])
  {
    std::swap(fit.weight[0], fit.weight[1]);
    std::swap(fit.mean[0], fit.mean[1]);
    std::swap(fit.sigma[0], fit.sigma[1]);
  }
  return fit;
}

/// The height between the two means where both weighted densities are equal;
/// falls back to the midpoint when the densities do not cross there.
inline double mixture_intersection(const Mixture_fit& f)
{
  const double m0 = f.mean[0], m1 = f.mean[1], s0 = f.sigma[0], s1 = f.sigma[1];
  // log(w0/s0) - (x-m0)^2/(2 s0^2) = log(w1/s1) - (x-m1)^2/(2 s1^2)
  const double a = 1. / (2. * s1 * s1) - 1. / (2. * s0 * s0);
  const double b = m0 / (s0 * s0) - m1 / (s1 * s1);
  const double c = m1 * m1 / (2. * s1 * s1) - m0 * m0 / (2. * s0 * s0) + std::log((f.weight[0] * s1) / (f.weight[1] * s0));
  std::vector<double> roots;
  if(std::abs(a) < 1e-300)
  {
    if(std::abs(b) > 0.)
      roots.push_back(-c / b);
  }
  else
  {
    const double disc = b * b - 4. * a * c;
    if(disc >= 0.)
    {
      const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
      roots.push_back(q / a);
      if(q != 0.)
        roots.push_back(c / q);
    }
  }
  double best = 0.5 * (m0 + m1);
  bool found = false;
  for(double x : roots)
    if(std::isfinite(x) && x > m0 && x < m1 && (!found || x < best))
    {
      best = x;
      found = true;
    }
  return best;
}

} // namespace internal
} // namespace Relief
} // namespace CGAL

#endif // CGAL_RELIEF_INTERNAL_GAUSSIAN_MIXTURE_H
