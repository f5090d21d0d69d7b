// Copyright (c) 2026 CGAL Relief contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Each stage on its own, on synthetic cases with known ground truth.

#include <CGAL/Relief/compute_relief_heights.h>
#include <CGAL/Relief/fill_base_surface.h>
#include <CGAL/Relief/reconstruct_base_surface.h>
#include <CGAL/Relief/segment_relief.h>
#include <CGAL/Relief/smooth_normals.h>
#include <CGAL/Relief/internal/extraction_core.h>

#include "synthetic/relief_metrics.h"
#include "synthetic/synthetic_relief.h"

#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/boost/graph/generators.h>

#include <boost/property_map/function_property_map.hpp>

#include <gtest/gtest.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <set>
#include <thread>

namespace RS = Relief_synthetic;
namespace RP = CGAL::Relief::parameters;
using Mesh = RS::Mesh;
using V = Mesh::Vertex_index;

namespace {

RS::Ground_truth make_case(RS::Base b, RS::Shape s, bool lowered = false, bool irregular = true, int resolution = 60)
{
  RS::Case c;
  c.base = b;
  c.shape = s;
  c.lowered = lowered;
  c.irregular = irregular;
  c.resolution = resolution;
  return RS::generate(c);
}

/// Runs `check(base, truth, context, smoothing scale)` on the cases of the
/// coarse sampling's tests: three bases, a disc and strokes, 10,000 vertices.
template <typename Check>
void on_coarse_sampling_cases(const Check& check)
{
  for(RS::Base b : {RS::Base::plane, RS::Base::sphere, RS::Base::saddle})
    for(RS::Shape shape : {RS::Shape::disc, RS::Shape::strokes})
    {
      const RS::Ground_truth g = make_case(b, shape, false, true, 100);
      const CGAL::Relief::internal::Mesh_context<RS::Mesh> c(g.mesh, get(CGAL::vertex_point, g.mesh));
      check(b, g, c, CGAL::Relief::internal::effective_smoothing_scale(c.arrays, 0.));
    }
}

/// The true relief of `g` grown by two rings, off the border: the region the
/// refill's tests fill (the border never moves).
std::vector<char> refill_region(const RS::Ground_truth& g, const CGAL::Relief::internal::Mesh_context<RS::Mesh>& c)
{
  const CGAL::Relief::internal::Mesh_arrays& m = c.arrays;
  std::vector<char> relief(m.number_of_vertices());
  for(std::size_t v = 0; v < relief.size(); ++v)
    relief[v] = g.label[c.number[v]] != 0;
  std::vector<char> region = CGAL::Relief::internal::dilate(m, relief, 2);
  for(std::size_t v = 0; v < region.size(); ++v)
    region[v] = region[v] && !m.on_border[v];
  return region;
}

std::vector<bool> grown_truth_region(const RS::Ground_truth& g, int rings)
{
  std::vector<bool> in(g.mesh.number_of_vertices());
  for(V v : g.mesh.vertices())
    in[v] = g.height[v] != 0.;
  for(int r = 0; r < rings; ++r)
  {
    std::vector<bool> next = in;
    for(V v : g.mesh.vertices())
      if(in[v])
        for(V w : vertices_around_target(g.mesh.halfedge(v), g.mesh))
          next[w] = true;
    in.swap(next);
  }
  return in;
}

double angle_to_true_normal(const RS::Ground_truth& g, V v, const RS::Vector& n)
{
  // the true base normal at v, from the true base mesh
  RS::Vector t = CGAL::Polygon_mesh_processing::compute_vertex_normal(v, g.base);
  return std::acos(std::min(1., std::max(-1., CGAL::scalar_product(t, n))));
}

} // namespace

TEST(SmoothNormals, FollowTheBaseUnderTheRelief)
{
  for(RS::Base b : {RS::Base::plane, RS::Base::sphere, RS::Base::cylinder})
  {
    RS::Ground_truth g = make_case(b, RS::Shape::disc);
    auto normals = g.mesh.add_property_map<V, RS::Vector>("v:n").first;
    auto reliable = g.mesh.add_property_map<V, bool>("v:reliable", false).first;
    const auto r = CGAL::Relief::smooth_normals(g.mesh, normals, RP::reliable_vertex_map(reliable));
    ASSERT_TRUE(r.success) << r.message;
    EXPECT_GT(r.number_of_reliable_vertices, g.mesh.number_of_vertices() / 3);
    EXPECT_LT(r.number_of_reliable_vertices, g.mesh.number_of_vertices());
    // on the relief's plateau and on the background far from it, the smoothed
    // normal is the base normal; on the slopes it is much closer to it than the
    // input normal, which is tilted by the slope
    double slope_in = 0., slope_out = 0.;
    std::size_t slopes = 0;
    for(V v : g.mesh.vertices())
    {
      const double length = std::sqrt(normals[v].squared_length());
      EXPECT_NEAR(length, 1., 1e-9);
      if(g.label[v] == -1)
      {
        slope_in += angle_to_true_normal(g, v, CGAL::Polygon_mesh_processing::compute_vertex_normal(v, g.mesh));
        slope_out += angle_to_true_normal(g, v, normals[v]);
        ++slopes;
      }
      else if(g.height[v] == 0. && reliable[v])
        EXPECT_LT(angle_to_true_normal(g, v, normals[v]), 0.1) << RS::name(b);
    }
    ASSERT_GT(slopes, 0u);
    EXPECT_LT(slope_out, 0.5 * slope_in) << RS::name(b);
  }
}

TEST(SmoothNormals, ErosionKeepsItsWidthOnAFinerMesh)
{
  // 122,500 vertices, 3.5 times as fine across as the foundation suite: the
  // slopes' chance agreements are bands wider than 2 rings here, and pinned they
  // tilt the normals over the disc's top; the default erosion spans 1% of the
  // bounding-box diagonal (5 rings here) and removes them
  RS::Ground_truth g = make_case(RS::Base::plane, RS::Shape::disc, false, true, 350);
  auto normals = g.mesh.add_property_map<V, RS::Vector>("v:n").first;
  const auto largest_tilt = [&] {
    double tilt = 0.;
    for(V v : g.mesh.vertices())
      tilt = std::max(tilt, angle_to_true_normal(g, v, normals[v]));
    return tilt * 180. / CGAL_PI;
  };
  ASSERT_TRUE(CGAL::Relief::smooth_normals(g.mesh, normals));
  EXPECT_LT(largest_tilt(), 0.1);
  ASSERT_TRUE(CGAL::Relief::smooth_normals(g.mesh, normals, RP::reliable_erosion_rings(2)));
  EXPECT_GT(largest_tilt(), 0.5);
}

TEST(MeshArrays, WidthsFollowTheSamplingBeyondTheSuites)
{
  namespace I = CGAL::Relief::internal;
  // at 100 samples across (the scan suite) the mesh's own spacing and 2 rings
  RS::Ground_truth coarse = make_case(RS::Base::plane, RS::Shape::disc, false, true, 100);
  I::Mesh_context<RS::Mesh> c(coarse.mesh, get(CGAL::vertex_point, coarse.mesh));
  EXPECT_EQ(I::reference_spacing(c.arrays), c.arrays.mean_edge_length);
  EXPECT_EQ(I::rings_spanning_width(c.arrays, -1), 2);
  // three times finer: 1/200 of the diagonal, so the rings and the widest
  // detail candidate span what they span on the coarse mesh
  RS::Ground_truth fine = make_case(RS::Base::plane, RS::Shape::disc, false, true, 300);
  I::Mesh_context<RS::Mesh> f(fine.mesh, get(CGAL::vertex_point, fine.mesh));
  const double diagonal = 2. * I::effective_smoothing_scale(f.arrays, 0.);
  EXPECT_DOUBLE_EQ(I::reference_spacing(f.arrays), diagonal / 200.);
  const int rings = I::rings_spanning_width(f.arrays, -1);
  EXPECT_GE(rings * f.arrays.mean_edge_length, 0.01 * diagonal);
  EXPECT_LT((rings - 1) * f.arrays.mean_edge_length, 0.01 * diagonal);
  EXPECT_GE(rings, 4);
  EXPECT_EQ(I::rings_spanning_width(f.arrays, 3), 3);
  EXPECT_EQ(I::rings_spanning_width(f.arrays, 0), 0);
}

TEST(SmoothNormals, CoarseSamplingCarriesTheLowPass)
{
  namespace I = CGAL::Relief::internal;
  for(RS::Base b : {RS::Base::plane, RS::Base::sphere, RS::Base::saddle})
  {
    RS::Ground_truth g = make_case(b, RS::Shape::disc, false, true, 100);
    I::Mesh_context<RS::Mesh> c(g.mesh, get(CGAL::vertex_point, g.mesh));
    const I::Mesh_arrays& m = c.arrays;
    const double scale = I::effective_smoothing_scale(m, 0.);
    // the suites' sampling is the reference: solved on the mesh itself
    EXPECT_EQ(I::coarse_smoothing_radius(m, scale), 0);
    I::Default_solver solver;
    std::vector<I::Vec3> exact, coarse;
    ASSERT_TRUE(I::smoothed_surface_normals(m, scale, solver, exact).success);
    for(int radius : {1, 2})
    {
      const I::Coarse_sampling sampling = I::coarse_sampling(m, radius);
      // disjoint whole balls: every vertex within `radius` rings of a seed is its
      for(std::size_t s = 0; s < sampling.seed.size(); ++s)
      {
        std::vector<char> ball(m.number_of_vertices(), 0);
        ball[sampling.seed[s]] = 1;
        ball = I::dilate(m, ball, radius);
        for(std::size_t v = 0; v < ball.size(); ++v)
          if(ball[v])
            ASSERT_EQ(sampling.aggregate[v], s) << "seed " << s << ", vertex " << v;
      }
      for(std::size_t v = 0; v < m.number_of_vertices(); ++v)
        ASSERT_NE(sampling.aggregate[v], I::Coarse_sampling::none);
      EXPECT_LT(sampling.seed.size(), m.number_of_vertices() / (2 * radius * radius + 1));
      // a seed's ring: the other aggregates across a fine edge, each once, in order
      std::vector<std::set<std::size_t> > across(sampling.seed.size());
      for(std::size_t v = 0; v < m.number_of_vertices(); ++v)
        for(std::size_t k = m.ring_begin[v]; k < m.ring_begin[v + 1]; ++k)
          if(sampling.aggregate[m.ring[k]] != sampling.aggregate[v])
            across[sampling.aggregate[v]].insert(sampling.aggregate[m.ring[k]]);
      for(std::size_t s = 0; s < sampling.seed.size(); ++s)
        ASSERT_EQ(std::vector<std::size_t>(sampling.mesh.ring.begin() + std::ptrdiff_t(sampling.mesh.ring_begin[s]),
                                           sampling.mesh.ring.begin() + std::ptrdiff_t(sampling.mesh.ring_begin[s + 1])),
                  std::vector<std::size_t>(across[s].begin(), across[s].end()))
          << "seed " << s;
      ASSERT_TRUE(I::coarse_smoothed_surface_normals(m, scale, radius, solver, coarse).success);
      // mean angles in degrees: coarse to exact, and either to the true base normal
      double mean = 0., exact_off = 0., coarse_off = 0.;
      for(std::size_t v = 0; v < m.number_of_vertices(); ++v)
      {
        mean += std::acos(std::min(1., exact[v].dot(coarse[v])));
        const auto t = CGAL::Polygon_mesh_processing::compute_vertex_normal(c.number[v], g.base);
        const I::Vec3 truth(t.x(), t.y(), t.z());
        exact_off += std::acos(std::min(1., exact[v].dot(truth)));
        coarse_off += std::acos(std::min(1., coarse[v].dot(truth)));
      }
      mean *= 180. / CGAL_PI / double(m.number_of_vertices());
      exact_off *= 180. / CGAL_PI / double(m.number_of_vertices());
      coarse_off *= 180. / CGAL_PI / double(m.number_of_vertices());
      // a filter of its own (the uniform Laplacian of another graph), as close
      // to the true base normal as the mesh's (measured 1.45 to 3.01 degrees
      // against 1.85 to 2.90), and near it
      EXPECT_LT(coarse_off, 1.1 * exact_off) << RS::name(b) << ", radius " << radius;
      EXPECT_LT(mean, 2.) << RS::name(b) << ", radius " << radius;
    }
  }
  // seeds within two reference spacings (diagonal / 100): a mesh as fine as a
  // million vertices over the same square (7.07 edge lengths per reference
  // spacing) gets balls of 4 rings, seeds 9 to about 12 rings apart; a cut-off
  // of 100 edge lengths needs the mesh's own sampling, one of 150 edge lengths
  // balls of one ring
  RS::Ground_truth g = make_case(RS::Base::plane, RS::Shape::disc, false, true, 100);
  I::Mesh_context<RS::Mesh> c(g.mesh, get(CGAL::vertex_point, g.mesh));
  I::Mesh_arrays fine = c.arrays;
  const double diagonal = 2. * I::effective_smoothing_scale(fine, 0.);
  fine.mean_edge_length = diagonal / 1414.;
  EXPECT_EQ(I::coarse_smoothing_radius(fine, diagonal / 2.), 4);
  EXPECT_EQ(I::coarse_smoothing_radius(fine, 100. * fine.mean_edge_length), 0);
  EXPECT_EQ(I::coarse_smoothing_radius(fine, 150. * fine.mean_edge_length), 1);
  EXPECT_EQ(I::coarse_smoothing_radius(fine, 300. * fine.mean_edge_length), 2);
  // from 1.5 edge lengths per reference spacing (300 along the diagonal, 60K
  // vertices on a square) balls of one ring: seeds at most 3 rings apart
  fine.mean_edge_length = diagonal / 290.;
  EXPECT_EQ(I::coarse_smoothing_radius(fine, diagonal / 2.), 0);
  fine.mean_edge_length = diagonal / 310.;
  EXPECT_EQ(I::coarse_smoothing_radius(fine, diagonal / 2.), 1);
}

// At the suites' sampling the input's eq. (1) goes to balls of one ring too,
// seeds about 3 rings apart, filtering the means of the balls: on seeds alone
// the texture of 6 samples per wavelength aliases into the low-pass.
TEST(SmoothNormals, CoarseSamplingAtTheReferenceSamplingFiltersMeans)
{
  namespace I = CGAL::Relief::internal;
  for(bool random : {false, true})
  {
    const RS::Ground_truth g = RS::generate(RS::labelled_case(RS::Base::sphere, RS::Shape::domes, false, 100, 0.15, random));
    I::Mesh_context<RS::Mesh> c(g.mesh, get(CGAL::vertex_point, g.mesh));
    const I::Mesh_arrays& m = c.arrays;
    const double scale = I::effective_smoothing_scale(m, 0.);
    ASSERT_EQ(I::coarse_smoothing_radius(m, scale), 0);
    I::Coarse_sampling own;
    // 15 seeds per cut-off wavelength at least
    EXPECT_EQ(I::coarse_sampling_for(m, 44. * m.mean_edge_length, nullptr, own, true), nullptr);
    const I::Coarse_sampling* at_46 = I::coarse_sampling_for(m, 46. * m.mean_edge_length, nullptr, own, true);
    ASSERT_NE(at_46, nullptr);
    EXPECT_TRUE(at_46->low_pass_of_means);
    EXPECT_EQ(I::coarse_sampling_for(m, scale, nullptr, own, false), nullptr);
    const I::Coarse_sampling* sampling = I::coarse_sampling_for(m, scale, nullptr, own, true);
    ASSERT_NE(sampling, nullptr);
    EXPECT_TRUE(sampling->low_pass_of_means);
    I::Coarse_sampling of_seeds = *sampling;
    of_seeds.low_pass_of_means = false;
    I::Default_solver solver;
    std::vector<I::Vec3> exact, means, seeds;
    ASSERT_TRUE(I::smoothed_surface_normals_on_mesh(m, scale, solver, exact, nullptr).success);
    ASSERT_TRUE(I::coarse_smoothed_surface_normals(m, scale, *sampling, solver, means).success);
    ASSERT_TRUE(I::coarse_smoothed_surface_normals(m, scale, of_seeds, solver, seeds).success);
    // mean angles in degrees to the true base normal (measured: means 2.90 and
    // 4.17, seeds 4.33 and 5.18, the mesh's own solve 12.7 and 11.1, its vertex
    // normals keeping the texture that the aggregates average out)
    const auto off = [&](const std::vector<I::Vec3>& normals) {
      double sum = 0.;
      for(std::size_t v = 0; v < m.number_of_vertices(); ++v)
      {
        const auto t = CGAL::Polygon_mesh_processing::compute_vertex_normal(c.number[v], g.base);
        sum += std::acos(std::min(1., normals[v].dot(I::Vec3(t.x(), t.y(), t.z()))));
      }
      return sum * 180. / CGAL_PI / double(m.number_of_vertices());
    };
    const double exact_off = off(exact), means_off = off(means), seeds_off = off(seeds);
    EXPECT_LT(means_off, seeds_off) << "random " << random << ": mesh " << exact_off;
    EXPECT_LT(means_off, exact_off) << "random " << random << ": seeds " << seeds_off;
  }
  // a mesh finer than the reference keeps the seeds' points
  RS::Ground_truth g = make_case(RS::Base::plane, RS::Shape::disc, false, true, 100);
  I::Mesh_context<RS::Mesh> c(g.mesh, get(CGAL::vertex_point, g.mesh));
  I::Mesh_arrays fine = c.arrays;
  const double diagonal = 2. * I::effective_smoothing_scale(fine, 0.);
  fine.mean_edge_length = diagonal / 310.;
  I::Coarse_sampling own;
  const I::Coarse_sampling* sampling = I::coarse_sampling_for(fine, diagonal / 2., nullptr, own, true);
  ASSERT_NE(sampling, nullptr);
  EXPECT_FALSE(sampling->low_pass_of_means);
}

TEST(SmoothNormals, CoarseSamplingFillsTheUnreliableNormals)
{
  namespace I = CGAL::Relief::internal;
  on_coarse_sampling_cases(
    [](RS::Base b, const RS::Ground_truth& g, const I::Mesh_context<RS::Mesh>& c, double scale) {
      const I::Mesh_arrays& m = c.arrays;
      I::Default_solver solver;
      // at the suites' sampling eq. (3) is solved on the mesh itself
      const I::Normal_smoothing_output fine = I::smooth_normals_core(m, scale, 0.99, 2, nullptr, solver);
      ASSERT_TRUE(fine.status.success);
      const std::vector<I::Vec3> normals = I::vertex_normals(m, m.points);
      for(int radius : {1, 2})
      {
        std::vector<I::Vec3> coarse;
        ASSERT_TRUE(
          I::coarse_filled_normals(m, I::coarse_sampling(m, radius), fine.reliable, normals, solver, coarse).success);
        // mean angles in degrees over the unreliable vertices: coarse to fine, and
        // either to the true base normal
        double mean = 0., fine_off = 0., coarse_off = 0.;
        std::size_t unreliable = 0;
        for(std::size_t v = 0; v < m.number_of_vertices(); ++v)
        {
          if(fine.reliable[v])
          {
            ASSERT_LT((coarse[v] - fine.normals[v]).norm(), 1e-12) << "a reliable normal is a constraint";
            continue;
          }
          ++unreliable;
          mean += std::acos(std::min(1., fine.normals[v].dot(coarse[v])));
          const auto t = CGAL::Polygon_mesh_processing::compute_vertex_normal(c.number[v], g.base);
          const I::Vec3 truth(t.x(), t.y(), t.z());
          fine_off += std::acos(std::min(1., fine.normals[v].dot(truth)));
          coarse_off += std::acos(std::min(1., coarse[v].dot(truth)));
        }
        ASSERT_GT(unreliable, 0u);
        const double degrees = 180. / CGAL_PI / double(unreliable);
        mean *= degrees;
        fine_off *= degrees;
        coarse_off *= degrees;
        // measured: 0 on the plane (the fill is its normal), 0.31 to 0.43 degrees
        // from the fine fill on the sphere and saddle, 0.43 to 0.52 from the true
        // base normal against the fine fill's 0.31 to 0.35
        EXPECT_LT(mean, 0.6) << RS::name(b) << ", radius " << radius;
        EXPECT_LT(coarse_off, fine_off + 0.25) << RS::name(b) << ", radius " << radius;
      }
    });
}

TEST(SmoothNormals, ReliableSetExcludesTheRelief)
{
  RS::Ground_truth g = make_case(RS::Base::plane, RS::Shape::ring);
  auto normals = g.mesh.add_property_map<V, RS::Vector>("v:n").first;
  auto reliable = g.mesh.add_property_map<V, bool>("v:reliable", false).first;
  ASSERT_TRUE(CGAL::Relief::smooth_normals(g.mesh, normals, RP::reliable_vertex_map(reliable)));
  std::size_t slope_reliable = 0, slope = 0;
  for(V v : g.mesh.vertices())
    if(g.label[v] == -1)
    {
      ++slope;
      slope_reliable += reliable[v];
    }
  EXPECT_LT(double(slope_reliable), 0.05 * double(slope));
}

TEST(ReconstructBaseSurface, PlaneBaseComesOutFlatUnderAPlateau)
{
  RS::Ground_truth g = make_case(RS::Base::plane, RS::Shape::disc);
  auto normals = g.mesh.add_property_map<V, RS::Vector>("v:n").first;
  auto base = g.mesh.add_property_map<V, RS::Point>("v:b").first;
  ASSERT_TRUE(CGAL::Relief::smooth_normals(g.mesh, normals));
  const auto r = CGAL::Relief::reconstruct_base_surface(g.mesh, normals, base);
  ASSERT_TRUE(r.success) << r.message;
  double worst = 0.;
  for(V v : g.mesh.vertices())
  {
    if(is_border(v, g.mesh))
      EXPECT_EQ(base[v], g.mesh.point(v)); // the boundary is the constraint
    if(g.label[v] == 1)
      worst = std::max(worst, std::abs(base[v].z()));
  }
  // the plateau's normals are reliable, so the base under it is the plane
  EXPECT_LT(worst, 0.2 * g.relief_height);
}

TEST(ReconstructBaseSurface, CoarseSamplingFindsTheSameHeights)
{
  namespace I = CGAL::Relief::internal;
  on_coarse_sampling_cases(
    [](RS::Base b, const RS::Ground_truth& g, const I::Mesh_context<RS::Mesh>& c, double scale) {
      const I::Mesh_arrays& m = c.arrays;
      I::Default_solver solver;
      std::vector<I::Vec3> smoothed;
      ASSERT_TRUE(I::smoothed_surface_normals(m, scale, solver, smoothed).success);
      std::vector<I::Vec3> fine;
      ASSERT_TRUE(I::reconstruct_base_core(m, smoothed, m.on_border, fine, solver).success);
      const std::vector<double> fine_heights = I::heights_core(m, fine);
      for(int radius : {1, 2})
      {
        std::vector<I::Vec3> coarse;
        ASSERT_TRUE(
          I::coarse_reconstructed_base(m, smoothed, m.on_border, I::coarse_sampling(m, radius), coarse, solver).success);
        const std::vector<double> heights = I::heights_core(m, coarse);
        const std::vector<double> over_plane = I::tangent_plane_heights(m, coarse);
        double off = 0., fine_error = 0., coarse_error = 0., plane_off = 0.;
        for(std::size_t v = 0; v < m.number_of_vertices(); ++v)
        {
          if(m.on_border[v])
            ASSERT_EQ(coarse[v], m.points[v]) << "the border is the constraint";
          off = std::max(off, std::abs(heights[v] - fine_heights[v]));
          plane_off = std::max(plane_off, std::abs(over_plane[v] - heights[v]));
          const double truth = g.height[c.number[v]];
          fine_error += std::pow(fine_heights[v] - truth, 2);
          coarse_error += std::pow(heights[v] - truth, 2);
        }
        // the first base only has to set the relief apart for the segmentation:
        // as far from the truth as the fine solve's (RMS 6 to 21% of the relief
        // height against 9 to 20%: the refinement refills it), and near it
        // (measured within 0.8 to 12% everywhere)
        const double count = double(m.number_of_vertices());
        EXPECT_LT(std::sqrt(coarse_error / count), 1.15 * std::sqrt(fine_error / count))
          << RS::name(b) << ", radius " << radius;
        EXPECT_LT(off, 0.15 * g.relief_height) << RS::name(b) << ", radius " << radius;
        // its tangent planes, which the extraction reads its first heights from
        // on that sampling, are nearer the search's heights than the fine
        // solve's are (measured 0.15 to 1.8% of the relief height, 7 to 41% of
        // the departure above)
        EXPECT_LT(plane_off, 0.03 * g.relief_height) << RS::name(b) << ", radius " << radius;
        EXPECT_LT(plane_off, 0.5 * off) << RS::name(b) << ", radius " << radius;
      }
    });
}

TEST(ReconstructBaseSurface, ReportsAMissingAnchor)
{
  Mesh sphere;
  CGAL::make_icosahedron(sphere, RS::Point(0, 0, 0), 1.);
  auto normals = sphere.add_property_map<V, RS::Vector>("v:n", RS::Vector(0, 0, 1)).first;
  auto base = sphere.add_property_map<V, RS::Point>("v:b").first;
  const auto r = CGAL::Relief::reconstruct_base_surface(sphere, normals, base);
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.message.find("anchor"), std::string::npos) << r.message;
  // a user-given constraint set makes it solvable
  auto fixed = boost::make_function_property_map<V>([](V v) { return std::size_t(v) == 0; });
  EXPECT_TRUE(CGAL::Relief::reconstruct_base_surface(sphere, normals, base, RP::fixed_vertex_map(fixed)));
}

TEST(FillBaseSurface, RestoresTheTrueBaseUnderAKnownRelief)
{
  for(RS::Base b : RS::all_bases())
    for(RS::Shape s : {RS::Shape::disc, RS::Shape::domes})
    {
      RS::Ground_truth g = make_case(b, s, false, true, 80);
      const std::vector<bool> in = grown_truth_region(g, 2);
      auto region = boost::make_function_property_map<V>([&](V v) { return bool(in[v]); });
      std::vector<RS::Point> base(g.mesh.points().begin(), g.mesh.points().end());
      const auto r = CGAL::Relief::fill_base_surface(g.mesh, region, CGAL::make_property_map(base));
      ASSERT_TRUE(r.success) << r.message;
      const double err = RS::base_rms_error(g.base, base, g.label) / g.relief_height;
      EXPECT_LT(err, 0.03) << RS::name(b) << "/" << RS::name(s);
      for(V v : g.mesh.vertices())
        if(!in[v])
          EXPECT_EQ(base[v], g.mesh.point(v));
    }
}

TEST(FillBaseSurface, KeepsTheCurvatureOfAJitteredClosedSphere)
{
  // The unit sphere, irregularly sampled, with reliefs 0.08 high over caps up
  // to 25 degrees wide: the uniform bilaplacian alone (not exact on linear
  // functions there) and the edges' offset left in (8% longer over the raised
  // reliefs) put the fill 3.5 to 4.7% of the relief's height off the sphere.
  for(bool lowered : {false, true})
  {
    const RS::Ground_truth g =
      RS::generate(RS::labelled_case(RS::Base::closed_sphere, RS::Shape::several, lowered, 80));
    const std::vector<bool> in = grown_truth_region(g, 2);
    auto region = boost::make_function_property_map<V>([&](V v) { return bool(in[v]); });
    std::vector<RS::Point> base(g.mesh.points().begin(), g.mesh.points().end());
    const auto r = CGAL::Relief::fill_base_surface(g.mesh, region, CGAL::make_property_map(base));
    ASSERT_TRUE(r.success) << r.message;
    EXPECT_LT(RS::base_rms_error(g.base, base, g.label) / g.relief_height, 0.01) << (lowered ? "lowered" : "raised");
  }
}

TEST(FillBaseSurface, OnTheRegionAndFourRingsAsOnTheWholeMesh)
{
  // The extraction fills and measures on the region and four rings around it:
  // both fills and the heights must come out as on the whole mesh, to the bit.
  namespace RI = CGAL::Relief::internal;
  for(RS::Base b : {RS::Base::plane, RS::Base::sphere, RS::Base::closed_sphere})
  {
    const RS::Ground_truth g = b == RS::Base::closed_sphere
                                 ? RS::generate(RS::labelled_case(b, RS::Shape::several, false, 80))
                                 : make_case(b, RS::Shape::domes, false, true, 50);
    const RI::Mesh_context<RS::Mesh> c(g.mesh, get(CGAL::vertex_point, g.mesh));
    const RI::Mesh_arrays& m = c.arrays;
    const std::size_t n = m.number_of_vertices();
    const std::vector<char> fixed = m.on_border, region = refill_region(g, c);
    // positions (with their normals) then the normal fill, as the refinement runs them
    const auto fill = [&](const RI::Mesh_arrays& mesh, const std::vector<char>& reg, const std::vector<char>& fix,
                          std::size_t used, std::vector<RI::Vec3>& positions, std::vector<RI::Vec3>& base,
                          std::vector<double>& heights) {
      RI::Default_solver solver;
      Eigen::MatrixXd normals;
      positions = mesh.points;
      ASSERT_TRUE(RI::fill_base_core(mesh, reg, positions, solver, true, nullptr, &fix, &normals, used).success);
      base = mesh.points;
      ASSERT_TRUE(RI::fill_base_core(mesh, reg, base, solver, false, nullptr, &fix, &normals, used).success);
      heights = RI::heights_core(mesh, base, &reg);
    };
    std::vector<RI::Vec3> whole_positions, whole_base;
    std::vector<double> whole_heights;
    fill(m, region, fixed, 0, whole_positions, whole_base, whole_heights);
    for(int rings : {4, 1})
    {
      const RI::Submesh part(m, region, rings);
      ASSERT_LT(part.vertex.size(), n) << RS::name(b);
      std::vector<RI::Vec3> part_positions, part_base;
      std::vector<double> part_heights;
      fill(part.arrays, part.gather(region), part.gather(fixed), m.number_of_used_vertices(), part_positions,
           part_base, part_heights);
      std::size_t differ = 0;
      for(std::size_t k = 0; k < part.vertex.size(); ++k)
      {
        const std::size_t v = part.vertex[k];
        differ += part_positions[k] != whole_positions[v] || part_base[k] != whole_base[v] ||
                  part_heights[k] != whole_heights[v];
      }
      // one ring cuts the stencils and fans: the comparison sees it
      if(rings == 4)
        EXPECT_EQ(differ, 0u) << RS::name(b);
      else
        EXPECT_GT(differ, 0u) << RS::name(b);
    }
  }
}

TEST(FillBaseSurface, CoarsePositionRoundsGiveTheLastRoundTheFineOnesBase)
{
  // On a mesh finer than eq. (1) needs, the refill's position rounds fill the
  // coarse sampling: their heights only set the region, and their normals feed
  // the last round, which fills the mesh itself.
  namespace I = CGAL::Relief::internal;
  on_coarse_sampling_cases(
    [](RS::Base b, const RS::Ground_truth& g, const I::Mesh_context<RS::Mesh>& c, double scale) {
      const I::Mesh_arrays& m = c.arrays;
      const std::size_t n = m.number_of_vertices();
      I::Default_solver solver;
      std::vector<I::Vec3> smoothed;
      ASSERT_TRUE(I::smoothed_surface_normals(m, scale, solver, smoothed).success);
      const std::vector<char> fixed = m.on_border, region = refill_region(g, c);
      // the fine rounds: positions with their normals, then the normal fill
      Eigen::MatrixXd fine_normals;
      std::vector<I::Vec3> fine_positions = m.points, fine_base = m.points;
      ASSERT_TRUE(I::fill_base_core(m, region, fine_positions, solver, true, nullptr, &fixed, &fine_normals).success);
      const std::vector<double> fine_heights = I::heights_core(m, fine_positions, &region);
      ASSERT_TRUE(I::fill_base_core(m, region, fine_base, solver, false, nullptr, &fixed, &fine_normals).success);
      const std::vector<double> last_heights = I::heights_core(m, fine_base, &region);
      for(int radius : {1, 2})
      {
        std::vector<I::Vec3> positions, normals;
        ASSERT_TRUE(I::coarse_filled_base(m, I::coarse_sampling(m, radius), region, fixed, smoothed,
                                          I::vertex_normals(m, m.points), positions, normals, solver)
                      .success);
        const std::vector<double> heights = I::tangent_plane_heights(m, positions);
        Eigen::MatrixXd given = I::to_matrix(normals);
        std::vector<I::Vec3> base = m.points;
        ASSERT_TRUE(I::fill_base_core(m, region, base, solver, false, nullptr, &fixed, &given).success);
        const std::vector<double> last = I::heights_core(m, base, &region);
        double round_square = 0., last_off = 0., angle = 0.;
        for(std::size_t v = 0; v < n; ++v)
        {
          if(!region[v])
          {
            ASSERT_EQ(positions[v], m.points[v]) << "outside the region the base is the input";
            ASSERT_EQ(heights[v], 0.);
          }
          round_square += std::pow(heights[v] - fine_heights[v], 2);
          last_off = std::max(last_off, std::abs(last[v] - last_heights[v]));
          const I::Vec3 fine_normal = fine_normals.row(Eigen::Index(v)).transpose().normalized();
          angle = std::max(angle, std::acos(std::min(1., normals[v].dot(fine_normal))));
        }
        const std::size_t free_count = std::size_t(std::count(region.begin(), region.end(), 1));
        const std::string at = RS::name(b) + ", radius " + std::to_string(radius);
        // the round's heights only set the region: measured 0.8 to 1.2% of the
        // relief's height RMS off the fine round's with balls of 1 ring, 1.2 to
        // 4% with balls of 2 (coarser than the extraction samples these meshes)
        EXPECT_LT(std::sqrt(round_square / double(free_count)), (radius == 1 ? 0.02 : 0.06) * g.relief_height) << at;
        // the normals, 1.2 to 1.8 degrees off, and the last round's heights
        // from them, 0.01 to 0.03% of the relief's height
        EXPECT_LT(angle, 2.5 * CGAL_PI / 180.) << at;
        EXPECT_LT(last_off, 1e-3 * g.relief_height) << at;
      }
    });
}

TEST(SegmentRelief, ZeroHeightsEnterTheMixtureAsOneWeightedSample)
{
  namespace RI = CGAL::Relief::internal;
  // a noisy background, a relief, and about five times as many heights exactly zero
  std::vector<double> g, almost;
  unsigned state = 12345u;
  const auto uniform = [&state]() {
    state = state * 1664525u + 1013904223u;
    return (double(state >> 8) + 0.5) / double(1u << 24);
  };
  for(int i = 0; i < 4000; ++i)
  {
    g.push_back(i % 4 == 3 ? 1. + 0.1 * (uniform() - 0.5) : 0.01 * (uniform() + uniform() + uniform() - 1.5));
    for(int k = int(10. * uniform()); k >= 0; --k)
      g.push_back(0.);
  }
  const std::size_t zeros = std::size_t(std::count(g.begin(), g.end(), 0.));
  for(double x : g)
    almost.push_back(x == 0. ? 1e-300 : x); // not zero, hence one sample each
  const RI::Samples_with_zeros samples(g);
  EXPECT_GT(zeros, 4u * 4000u);
  EXPECT_EQ(samples.zeros, zeros);
  for(double q : {0., 0.1, 0.4, 0.5, 0.85, 0.9, 1.})
    EXPECT_EQ(samples.quantile(q), RI::quantile(g, q)) << q;
  EXPECT_EQ(samples.max(), *std::max_element(g.begin(), g.end()));
  const RI::Mixture_fit fit = RI::fit_two_gaussians(g, 1e-4), reference = RI::fit_two_gaussians(almost, 1e-4);
  ASSERT_TRUE(fit.has_relief_component);
  EXPECT_EQ(fit.iterations, reference.iterations);
  for(int c = 0; c < 2; ++c)
  {
    EXPECT_NEAR(fit.weight[c], reference.weight[c], 1e-12);
    EXPECT_NEAR(fit.mean[c], reference.mean[c], 1e-12);
    EXPECT_NEAR(fit.sigma[c], reference.sigma[c], 1e-12);
  }
  EXPECT_NEAR(fit.weight[1], 1000. / double(g.size()), 1e-3);
  EXPECT_NEAR(fit.mean[1], 1., 0.01);
}

TEST(SegmentRelief, MixtureFitHasTheSameBitsOnOneThreadAsOnAll)
{
#if !defined(CGAL_LINKED_WITH_TBB)
  GTEST_SKIP() << "compares one thread with several; built without TBB";
#else
  // The fit's expectations run in parallel and its sums in order: the thread
  // count must not move a bit (a reduction in parallel would).
  namespace RI = CGAL::Relief::internal;
  std::vector<double> g;
  std::uint32_t state = 7u;
  const auto uniform = [&state]() {
    state = state * 1664525u + 1013904223u;
    return (double(state >> 8) + 0.5) / double(1u << 24);
  };
  // overlapping components, so that EM runs for many iterations
  for(int i = 0; i < 100000; ++i)
    g.push_back(i % 3 == 0 ? 0.02 + 0.02 * (uniform() - 0.5) : 0.01 * (uniform() + uniform() + uniform() - 1.5));
  const RI::Mixture_fit on_all = RI::fit_two_gaussians(g, 1e-6);
  RI::Mixture_fit on_one;
  {
    const tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
    on_one = RI::fit_two_gaussians(g, 1e-6);
  }
  ASSERT_TRUE(on_all.has_relief_component);
  EXPECT_GT(on_all.iterations, 10);
  EXPECT_EQ(on_one.iterations, on_all.iterations);
  for(int c = 0; c < 2; ++c)
  {
    EXPECT_EQ(on_one.weight[c], on_all.weight[c]);
    EXPECT_EQ(on_one.mean[c], on_all.mean[c]);
    EXPECT_EQ(on_one.sigma[c], on_all.sigma[c]);
  }
#endif
}

TEST(MeshArrays, MaxWeightedNormalsAreExactOnASphere)
{
  const RS::Ground_truth g = RS::generate(RS::labelled_case(RS::Base::closed_sphere, RS::Shape::none, false, 40));
  namespace RI = CGAL::Relief::internal;
  const RI::Vertex_numbering<Mesh> number(g.base);
  const RI::Mesh_arrays m = RI::make_mesh_arrays(g.base, get(CGAL::vertex_point, g.base), number);
  const std::vector<RI::Vec3> exact = RI::max_weighted_vertex_normals(m, m.points), area = RI::vertex_normals(m, m.points);
  double worst_exact = 0., worst_area = 0.;
  for(std::size_t i = 0; i < m.number_of_vertices(); ++i)
  {
    const RI::Vec3 radial = m.points[i].normalized();
    worst_exact = std::max(worst_exact, (exact[i] - radial).norm());
    worst_area = std::max(worst_area, (area[i] - radial).norm());
  }
  EXPECT_LT(worst_exact, 1e-9);
  EXPECT_GT(worst_area, 1e-3); // the jittered sampling, which area weights follow
}

TEST(FillBaseSurface, RefusesARegionWithoutAnchor)
{
  Mesh sphere;
  CGAL::make_icosahedron(sphere, RS::Point(0, 0, 0), 1.);
  auto all = boost::make_function_property_map<V>([](V) { return true; });
  std::vector<RS::Point> base(sphere.points().begin(), sphere.points().end());
  const auto r = CGAL::Relief::fill_base_surface(sphere, all, CGAL::make_property_map(base));
  EXPECT_FALSE(r.success);
  EXPECT_FALSE(r.message.empty());
}

// The textured background's fill is corrected by the surface fitted around
// the region: each model must reproduce its own shape, and the choice between
// them must follow the points.
TEST(LocalBaseModel, FitsSpheresPlanesAndSaddles)
{
  namespace RI = CGAL::Relief::internal;
  using Vec3 = RI::Vec3;
  // an annulus of points around a region, as the band around a relief
  const auto annulus = [](const auto& surface, const auto& normal) {
    std::vector<Vec3> points, normals;
    for(int r = 0; r < 8; ++r)
      for(int k = 0; k < 60; ++k)
      {
        const double radius = 0.3 + 0.03 * r, angle = 2. * 3.141592653589793 * (k + 0.5 * r) / 60.;
        points.push_back(surface(radius * std::cos(angle), radius * std::sin(angle)));
        normals.push_back(normal(points.back()));
      }
    return std::make_pair(points, normals);
  };
  const Vec3 center(0.2, -0.1, 0.4);
  const double R = 1.3;
  const auto on_sphere = [&](double x, double y) { return Vec3(center + Vec3(x, y, std::sqrt(R * R - x * x - y * y))); };
  const auto sphere_normal = [&](const Vec3& p) { return Vec3((p - center).normalized()); };
  const auto [sphere_points, sphere_normals] = annulus(on_sphere, sphere_normal);
  const RI::Local_base_model sphere = RI::fit_local_base_model(sphere_points, sphere_normals);
  ASSERT_TRUE(sphere.valid);
  EXPECT_TRUE(sphere.use_sphere);
  // a point above the cap's middle goes down onto the sphere, along its radius
  const Vec3 above = center + 1.1 * R * Vec3(0.05, 0.02, 1.).normalized();
  EXPECT_NEAR((sphere.project(above) - center).norm(), R, 1e-9);
  EXPECT_NEAR((sphere.project(above) - center).normalized().dot((above - center).normalized()), 1., 1e-9);

  // a height function over the plane of its mean normal, which is z here
  const auto on_saddle = [](double x, double y) { return Vec3(x, y, 0.5 * x * y); };
  const auto saddle_normal = [](const Vec3& p) { return Vec3(Vec3(-0.5 * p.y(), -0.5 * p.x(), 1.).normalized()); };
  auto [saddle_points, saddle_normals] = annulus(on_saddle, saddle_normal);
  const std::vector<Vec3> plain_saddle_points = saddle_points;
  const RI::Local_base_model saddle = RI::fit_local_base_model(saddle_points, saddle_normals);
  ASSERT_TRUE(saddle.valid);
  EXPECT_FALSE(saddle.use_sphere);
  const auto off_saddle = [&](const Vec3& p) { return std::abs(p.z() - on_saddle(p.x(), p.y()).z()); };
  EXPECT_LT(off_saddle(saddle.project(Vec3(0.1, 0.05, 0.3))), 1e-9);

  // a relief's foot left in the band's inner ring (a tenth of the points,
  // raised by 0.05) does not bend the fit: those points are dropped
  for(std::size_t i = 0; i < saddle_points.size(); i += 10)
    saddle_points[i].z() += 0.05;
  const RI::Local_base_model robust = RI::fit_local_base_model(saddle_points, saddle_normals);
  const RI::Local_base_model plain = RI::fit_local_base_model(saddle_points, saddle_normals, false);
  const Vec3 middle(0.02, -0.03, 0.);
  EXPECT_LT(off_saddle(robust.project(middle)), 1e-6);
  EXPECT_GT(off_saddle(plain.project(middle)), 1e-3);

  // a plane is a sphere of the algebraic family (a = 0), and a height function
  const auto on_plane = [](double x, double y) { return Vec3(x, y, 0.3 * x - 0.2 * y + 1.); };
  const auto plane_normal = [](const Vec3&) { return Vec3(Vec3(-0.3, 0.2, 1.).normalized()); };
  const auto [plane_points, plane_normals] = annulus(on_plane, plane_normal);
  const RI::Algebraic_sphere flat = RI::fit_algebraic_sphere(plane_points);
  ASSERT_TRUE(flat.valid);
  const Vec3 onto_flat = flat.project(Vec3(0.05, 0.05, 2.));
  EXPECT_NEAR(onto_flat.z(), on_plane(onto_flat.x(), onto_flat.y()).z(), 1e-9);
  const RI::Local_base_model plane = RI::fit_local_base_model(plane_points, plane_normals);
  ASSERT_TRUE(plane.valid);
  const Vec3 p = plane.project(Vec3(0.05, -0.02, 3.));
  EXPECT_NEAR(p.z(), on_plane(p.x(), p.y()).z(), 1e-9);
  // too few points give no model, and no model is used then
  EXPECT_FALSE(RI::fit_local_base_model(std::vector<Vec3>(plane_points.begin(), plane_points.begin() + 4),
                                        std::vector<Vec3>(plane_normals.begin(), plane_normals.begin() + 4))
                 .valid);

  // a base that bends back within the band, as a wave does: the cubic height
  // function follows it under the region, the quadric and the sphere cannot
  // (x^3 - 3 x y^2 has no mean slope over the annulus, so that its mean normal is z)
  const auto on_wave = [](double x, double y) { return Vec3(x, y, 2. * (x * x * x - 3. * x * y * y)); };
  const auto wave_normal = [](const Vec3& p) {
    const double x = p.x(), y = p.y();
    return Vec3(Vec3(-6. * (x * x - y * y), 12. * x * y, 1.).normalized());
  };
  const auto [wave_points, wave_normals] = annulus(on_wave, wave_normal);
  const auto off_wave = [&](const Vec3& q) { return std::abs(q.z() - on_wave(q.x(), q.y()).z()); };
  const Vec3 inside(0.2, 0.05, 0.5);
  const RI::Local_base_model cubic = RI::fit_local_base_model(wave_points, wave_normals, true, 3);
  ASSERT_TRUE(cubic.valid);
  EXPECT_FALSE(cubic.use_sphere);
  EXPECT_EQ(cubic.height_function.degree, 3);
  EXPECT_LT(off_wave(cubic.project(inside)), 1e-9);
  const RI::Local_base_model quadric = RI::fit_local_base_model(wave_points, wave_normals);
  ASSERT_TRUE(quadric.valid);
  EXPECT_GT(off_wave(quadric.project(inside)), 1e-3);
  // on the saddle, the cubic's extra terms vanish
  const RI::Height_polynomial saddle_cubic = RI::fit_height_polynomial(plain_saddle_points, saddle_normals, 3);
  ASSERT_TRUE(saddle_cubic.valid);
  EXPECT_LT(saddle_cubic.c.tail<4>().cwiseAbs().maxCoeff(), 1e-9);
}

TEST(ComputeReliefHeights, MatchTheTrueHeightsOverTheTrueBase)
{
  for(RS::Base b : RS::all_bases())
    for(bool lowered : {false, true})
    {
      RS::Ground_truth g = make_case(b, RS::Shape::strokes, lowered);
      std::vector<double> h(g.mesh.number_of_vertices());
      const auto r = CGAL::Relief::compute_relief_heights(g.mesh, g.base.points(), CGAL::make_property_map(h));
      ASSERT_TRUE(r.success) << r.message;
      for(V v : g.mesh.vertices())
        EXPECT_NEAR(h[v], g.height[v], 0.01 * g.relief_height) << RS::name(b) << " vertex " << v;
    }
}

TEST(ComputeReliefHeights, ReportsANonFiniteBase)
{
  RS::Ground_truth g = make_case(RS::Base::plane, RS::Shape::disc, false, false, 20);
  std::vector<RS::Point> base(g.base.points().begin(), g.base.points().end());
  base[5] = RS::Point(std::numeric_limits<double>::quiet_NaN(), 0, 0);
  std::vector<double> h(g.mesh.number_of_vertices(), -7.);
  const auto r = CGAL::Relief::compute_relief_heights(g.mesh, CGAL::make_property_map(base), CGAL::make_property_map(h));
  EXPECT_FALSE(r.success);
  EXPECT_EQ(h[0], -7.); // outputs untouched on failure
}

TEST(SegmentRelief, ThresholdSeparatesTrueHeights)
{
  for(RS::Shape s : RS::all_shapes())
    for(bool lowered : {false, true})
    {
      RS::Ground_truth g = make_case(RS::Base::plane, s, lowered);
      auto is_relief = g.mesh.add_property_map<V, bool>("v:r", false).first;
      const auto r = CGAL::Relief::segment_relief(g.mesh, CGAL::make_property_map(g.height), is_relief);
      ASSERT_TRUE(r.success);
      EXPECT_EQ(r.orientation, lowered ? CGAL::Relief::Relief_orientation::lowered : CGAL::Relief::Relief_orientation::raised);
      EXPECT_FALSE(r.threshold_from_user);
      EXPECT_GT(r.mixture.relief_mean, r.mixture.background_mean);
      std::vector<bool> labels(g.mesh.number_of_vertices());
      for(V v : g.mesh.vertices())
        labels[v] = is_relief[v];
      EXPECT_GE(RS::label_iou(labels, g.label), 0.99) << RS::name(s);
      EXPECT_LT(std::abs(r.threshold), 0.3 * g.relief_height);
    }
}

TEST(SegmentRelief, UserThresholdAndOrientation)
{
  RS::Ground_truth g = make_case(RS::Base::plane, RS::Shape::domes);
  auto is_relief = g.mesh.add_property_map<V, bool>("v:r", false).first;
  const auto heights = CGAL::make_property_map(g.height);
  const double t = 0.5 * g.relief_height;
  const auto r = CGAL::Relief::segment_relief(g.mesh, heights, is_relief, RP::height_threshold(t));
  EXPECT_TRUE(r.threshold_from_user);
  EXPECT_DOUBLE_EQ(r.threshold, t);
  std::size_t expected = 0;
  for(V v : g.mesh.vertices())
  {
    expected += g.height[v] > t;
    EXPECT_EQ(bool(is_relief[v]), g.height[v] > t);
  }
  EXPECT_EQ(r.number_of_relief_vertices, expected);
  // forcing the wrong side finds nothing above a raised relief's background
  const auto wrong = CGAL::Relief::segment_relief(
    g.mesh, heights, is_relief, RP::relief_orientation(CGAL::Relief::Relief_orientation::lowered, RP::height_threshold(t)));
  EXPECT_EQ(wrong.number_of_relief_vertices, 0u);
  EXPECT_EQ(wrong.orientation, CGAL::Relief::Relief_orientation::lowered);
}

TEST(SegmentRelief, FlatHeightsGiveNoRelief)
{
  RS::Ground_truth g = make_case(RS::Base::plane, RS::Shape::disc, false, false, 20);
  std::vector<double> zero(g.mesh.number_of_vertices(), 0.);
  auto is_relief = g.mesh.add_property_map<V, bool>("v:r", true).first;
  const auto r = CGAL::Relief::segment_relief(g.mesh, CGAL::make_property_map(zero), is_relief);
  EXPECT_TRUE(r.success);
  EXPECT_EQ(r.number_of_relief_vertices, 0u);
  EXPECT_FALSE(std::isfinite(r.threshold));
  for(V v : g.mesh.vertices())
    EXPECT_FALSE(is_relief[v]);
}

TEST(SegmentRelief, RejectsNonFiniteHeights)
{
  RS::Ground_truth g = make_case(RS::Base::plane, RS::Shape::disc, false, false, 20);
  std::vector<double> h = g.height;
  h[3] = std::numeric_limits<double>::infinity();
  auto is_relief = g.mesh.add_property_map<V, bool>("v:r", false).first;
  EXPECT_FALSE(CGAL::Relief::segment_relief(g.mesh, CGAL::make_property_map(h), is_relief).success);
}

TEST(Stages, RejectNonTriangleFaces)
{
  Mesh quad;
  CGAL::make_grid(4, 4, quad); // quadrilaterals
  auto normals = quad.add_property_map<V, RS::Vector>("v:n").first;
  const auto r = CGAL::Relief::smooth_normals(quad, normals);
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.message.find("triangle"), std::string::npos);
}

TEST(Stages, RejectDegenerateGeometry)
{
  // one triangle each, and the reason its refusal must give
  const std::vector<std::pair<std::array<RS::Point, 3>, std::string> > cases = {
    {{RS::Point(1, 1, 1), RS::Point(1, 1, 1), RS::Point(1, 1, 1)}, "coincide"},
    {{RS::Point(0, 0, 0), RS::Point(1, 0, 0), RS::Point(2, 0, 0)}, "zero area"}, // collinear: edges, no area
    // finite coordinates whose squares overflow or vanish in double precision
    {{RS::Point(0, 0, 0), RS::Point(1e80, 0, 0), RS::Point(0, 1e80, 0)}, "too large"},
    {{RS::Point(0, 0, 0), RS::Point(1e-90, 0, 0), RS::Point(0, 1e-90, 0)}, "squared area vanishes"},
    {{RS::Point(0, 0, 0), RS::Point(1e-170, 0, 0), RS::Point(0, 1e-170, 0)}, "edge length vanishes"},
  };
  for(const auto& c : cases)
  {
    Mesh m;
    m.add_face(m.add_vertex(c.first[0]), m.add_vertex(c.first[1]), m.add_vertex(c.first[2]));
    auto normals = m.add_property_map<V, RS::Vector>("v:n").first;
    const auto r = CGAL::Relief::smooth_normals(m, normals);
    EXPECT_FALSE(r.success) << c.second;
    EXPECT_NE(r.message.find(c.second), std::string::npos) << r.message;
  }
}

namespace {

// the 5-point Laplacian on a k x k grid
CGAL::Relief::internal::Sparse grid_laplacian(int k)
{
  using Sparse = CGAL::Relief::internal::Sparse;
  std::vector<Eigen::Triplet<double> > t;
  for(int i = 0; i < k; ++i)
    for(int j = 0; j < k; ++j)
    {
      const int r = i * k + j;
      t.emplace_back(r, r, 4.);
      if(i > 0) t.emplace_back(r, r - k, -1.);
      if(i + 1 < k) t.emplace_back(r, r + k, -1.);
      if(j > 0) t.emplace_back(r, r - 1, -1.);
      if(j + 1 < k) t.emplace_back(r, r + 1, -1.);
    }
  Sparse L(k * k, k * k);
  L.setFromTriplets(t.begin(), t.end());
  return L;
}

CGAL::Relief::internal::Sparse identity(int n)
{
  CGAL::Relief::internal::Sparse I(n, n);
  I.setIdentity();
  return I;
}

// L^T L + w I of the grid's Laplacian: the shape of eq. (1)
CGAL::Relief::internal::Sparse grid_bilaplacian(int k, double w)
{
  using Sparse = CGAL::Relief::internal::Sparse;
  const Sparse L = grid_laplacian(k);
  return Sparse(Sparse(L.transpose()) * L + w * identity(k * k));
}

} // namespace

TEST(DefaultSolver, SolvesLikeSimplicialLDLTAndReportsFailure)
{
#if !defined(CGAL_RELIEF_USE_CHOLMOD)
  GTEST_SKIP() << "built without CHOLMOD: the default solver is SimplicialLDLT itself";
#else
  namespace RI = CGAL::Relief::internal;
  using Solver = RI::Cholmod_solver;
  const RI::Sparse A = grid_bilaplacian(30, 1e-3), A2 = grid_bilaplacian(30, 0.5), B = grid_bilaplacian(24, 1e-2);
  auto check = [](Solver& solver, const RI::Sparse& M, bool expect_cholmod) {
    const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(M.rows(), -1., 2.);
    double d = 0.;
    ASSERT_TRUE(solver.factor(Solver::Matrix(M), d));
    EXPECT_EQ(solver.used_cholmod(), expect_cholmod);
    Solver::Vector x(std::size_t(M.rows())), rhs(std::size_t(M.rows()));
    for(Eigen::Index i = 0; i < M.rows(); ++i)
      rhs.set(std::size_t(i), b(i));
    ASSERT_TRUE(solver.linear_solver(rhs, x));
    const Eigen::SimplicialLDLT<RI::Sparse> reference(M);
    const Eigen::VectorXd ref = reference.solve(b);
    EXPECT_LT((Eigen::VectorXd(x) - ref).norm(), 1e-9 * ref.norm());
    // every column at once (CHOLMOD's blocked solve) is each column's solve
    Eigen::MatrixXd columns(M.rows(), 3), solved;
    columns << b, b.reverse(), Eigen::VectorXd::Ones(M.rows());
    ASSERT_TRUE(RI::solve_columns(solver, columns, solved));
    const Eigen::MatrixXd expected = reference.solve(columns);
    EXPECT_LT((solved - expected).norm(), 1e-9 * expected.norm());
  };
  Solver large(0); // every system is large enough for CHOLMOD
  check(large, A, true);
  // the numerical factor given back: no solve until the next factorization
  large.release_factor();
  {
    Solver::Vector x(std::size_t(A.rows())), rhs(std::size_t(A.rows()));
    EXPECT_FALSE(large.linear_solver(rhs, x));
    Eigen::MatrixXd solved;
    EXPECT_FALSE(RI::solve_columns(large, Eigen::MatrixXd::Ones(A.rows(), 2), solved));
  }
  check(large, A2, true); // same pattern: the analysis is reused with the new values
  EXPECT_EQ(large.number_of_analyses(), 1u);
  check(large, B, true); // another pattern: analysed anew
  // the previous pattern's analysis is kept beside: the two alternate without a new one
  check(large, A, true);
  check(large, B, true);
  EXPECT_EQ(large.number_of_analyses(), 2u);
  Solver small;           // the default threshold: these go to SimplicialLDLT
  check(small, A, false);
  // SimplicialLDLT orders a pattern once: another matrix of it (the refill's
  // cotangent fill after its position round) is factored on that ordering
  check(small, A2, false);
  EXPECT_EQ(small.number_of_ldlt_analyses(), 1u);
  check(small, B, false);
  EXPECT_EQ(small.number_of_ldlt_analyses(), 2u);
  EXPECT_EQ(small.number_of_analyses(), 0u);
  // the threshold counts the whole matrix's entries, also when only its lower
  // triangle is stored (as solve_pinned stores it for this solver)
  Solver at_threshold(A.nonZeros());
  check(at_threshold, A, true);
  check(at_threshold, RI::Sparse(A.triangularView<Eigen::Lower>()), true);
  Solver above_threshold(A.nonZeros() + 1);
  check(above_threshold, RI::Sparse(A.triangularView<Eigen::Lower>()), false);
  // by default the stencil counts as well as the size: a bilaplacian goes to
  // CHOLMOD, a Laplacian with more nonzeros but fewer per column does not
  const RI::Sparse wide = grid_bilaplacian(160, 1e-3);
  const RI::Sparse narrow = RI::Sparse(grid_laplacian(260) + 1e-3 * identity(260 * 260));
  ASSERT_GT(narrow.nonZeros(), wide.nonZeros());
  Solver by_default;
  check(by_default, wide, true);
  check(by_default, narrow, false);

  // not positive definite: a clear failure, no solution
  const RI::Sparse N = -A;
  for(Solver* s : {&large, &small})
  {
    double d = 0.;
    EXPECT_FALSE(s->factor(Solver::Matrix(N), d));
    Solver::Vector x(std::size_t(N.rows())), rhs(std::size_t(N.rows()));
    EXPECT_FALSE(s->linear_solver(rhs, x));
  }
#endif
}

TEST(DefaultSolver, OrdersItsSmallSystemsByTheAmdOfSuiteSparse)
{
#if !defined(CGAL_RELIEF_USE_CHOLMOD)
  GTEST_SKIP() << "built without CHOLMOD: SimplicialLDLT keeps Eigen's own AMD";
#else
  namespace RI = CGAL::Relief::internal;
  using Permutation = Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int>;
  const RI::Sparse A = grid_bilaplacian(40, 1e-3);
  const RI::Sparse full = A; // Eigen hands the ordering the whole symmetric pattern
  Permutation order;
  RI::Cholmod_amd_ordering()(full, order);
  ASSERT_EQ(order.size(), A.rows());
  std::vector<int> seen(std::size_t(A.rows()), 0);
  for(Eigen::Index k = 0; k < order.size(); ++k)
  {
    const int i = order.indices()[k];
    ASSERT_TRUE(i >= 0 && i < A.rows());
    ++seen[std::size_t(i)];
  }
  EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](int c) { return c == 1; }));
  // a fill-reducing order: as sparse a factor as Eigen's AMD gives, far sparser
  // than the grid's own order; and the same solution
  const auto factor_entries = [](const auto& ldlt) { return ldlt.matrixL().nestedExpression().nonZeros(); };
  const Eigen::SimplicialLDLT<RI::Sparse, Eigen::Lower, RI::Cholmod_amd_ordering> ours(A);
  const Eigen::SimplicialLDLT<RI::Sparse> eigens(A);
  const Eigen::SimplicialLDLT<RI::Sparse, Eigen::Lower, Eigen::NaturalOrdering<int> > natural(A);
  ASSERT_EQ(ours.info(), Eigen::Success);
  EXPECT_LT(double(factor_entries(ours)), 1.1 * double(factor_entries(eigens)));
  EXPECT_LT(2 * factor_entries(ours), factor_entries(natural));
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(A.rows(), -1., 2.);
  const Eigen::VectorXd expected = eigens.solve(b);
  EXPECT_LT((ours.solve(b) - expected).norm(), 1e-9 * expected.norm());
  // a matrix CHOLMOD cannot read in place (not compressed) gets Eigen's AMD
  RI::Sparse uncompressed = full;
  uncompressed.uncompress();
  Permutation fallback, eigen_order;
  RI::Cholmod_amd_ordering()(uncompressed, fallback);
  Eigen::AMDOrdering<int>()(uncompressed, eigen_order);
  EXPECT_TRUE(fallback.indices() == eigen_order.indices());
#endif
}

TEST(DefaultSolver, RunsCholmodsCopyLoopsOnTheCallingThreadAndRestoresItsOpenMPSettings)
{
#if !defined(CGAL_RELIEF_FINDS_OPENMP_RUNTIME)
  GTEST_SKIP() << "built without CHOLMOD or without dlsym: there are no OpenMP loops to bound";
#else
  namespace RI = CGAL::Relief::internal;
  using Guard = RI::Cholmod_loops_on_calling_thread;
  if(!Guard::finds_openmp_runtime())
    GTEST_SKIP() << "no OpenMP runtime in this process (a CHOLMOD built without OpenMP): the guard does nothing";
  const auto get_dynamic = reinterpret_cast<int (*)()>(dlsym(RTLD_DEFAULT, "omp_get_dynamic"));
  const auto set_dynamic = reinterpret_cast<void (*)(int)>(dlsym(RTLD_DEFAULT, "omp_set_dynamic"));
  const auto get_max_threads = reinterpret_cast<int (*)()>(dlsym(RTLD_DEFAULT, "omp_get_max_threads"));
  const auto set_num_threads = reinterpret_cast<void (*)(int)>(dlsym(RTLD_DEFAULT, "omp_set_num_threads"));
  ASSERT_TRUE(get_dynamic && set_dynamic && get_max_threads && set_num_threads);
  const int dynamic_at_start = get_dynamic(), threads_at_start = get_max_threads();
  set_dynamic(0);
  set_num_threads(3);
  int other_thread_before = 0, other_thread_during = 0;
  std::thread([&] { other_thread_before = get_max_threads(); }).join();
  {
    const Guard guard;
    EXPECT_EQ(get_dynamic(), 1);
    EXPECT_EQ(get_max_threads(), 1);
    // the settings are the calling thread's own
    std::thread([&] { other_thread_during = get_max_threads(); }).join();
    EXPECT_EQ(other_thread_during, other_thread_before);
  }
  EXPECT_EQ(get_dynamic(), 0);
  EXPECT_EQ(get_max_threads(), 3);
  // a CHOLMOD factorization leaves them as they were
  using Solver = RI::Cholmod_solver;
  Solver cholmod(0);
  double d = 0.;
  ASSERT_TRUE(cholmod.factor(Solver::Matrix(grid_bilaplacian(30, 1e-3)), d));
  EXPECT_TRUE(cholmod.used_cholmod());
  EXPECT_EQ(get_dynamic(), 0);
  EXPECT_EQ(get_max_threads(), 3);
  set_num_threads(threads_at_start);
  set_dynamic(dynamic_at_start);
#endif
}

TEST(DefaultSolver, AnalysesAPatternAheadOfItsFactorization)
{
#if !defined(CGAL_RELIEF_USE_CHOLMOD)
  GTEST_SKIP() << "built without CHOLMOD: SimplicialLDLT orders as it factors, there is no analysis to run ahead";
#else
  namespace RI = CGAL::Relief::internal;
  using Solver = RI::Cholmod_solver;
  const RI::Sparse A = grid_bilaplacian(30, 1e-3), B = grid_bilaplacian(30, 0.5);
  const Eigen::MatrixXd rhs = Eigen::MatrixXd::Ones(A.rows(), 3);
  double d = 0.;
  Solver ahead(0), plain(0);
  ahead.analyse(Solver::Matrix(A));
  EXPECT_EQ(ahead.number_of_analyses(), 1u);
  EXPECT_EQ(ahead.number_of_analyses_ahead(), 1u);
  // the factorization of another matrix of that pattern reuses the analysis
  ASSERT_TRUE(ahead.factor(Solver::Matrix(B), d));
  EXPECT_EQ(ahead.number_of_analyses(), 1u);
  ASSERT_TRUE(plain.factor(Solver::Matrix(B), d));
  Eigen::MatrixXd x, y;
  ASSERT_TRUE(RI::solve_columns(ahead, rhs, x));
  ASSERT_TRUE(RI::solve_columns(plain, rhs, y));
  EXPECT_EQ(x, y);
  // a system small enough for SimplicialLDLT has nothing to analyse ahead
  Solver by_default;
  by_default.analyse(Solver::Matrix(grid_bilaplacian(8, 1e-3)));
  EXPECT_EQ(by_default.number_of_analyses(), 0u);

  // The refill's last round analyses its cotangent system's pattern, the
  // uniform bilaplacian's, beside its first integration: its factorization
  // then analyses nothing (a second analysis would show another pattern).
  const RS::Ground_truth g = make_case(RS::Base::sphere, RS::Shape::disc, false, true, 60);
  const RI::Mesh_context<RS::Mesh> c(g.mesh, get(CGAL::vertex_point, g.mesh));
  const RI::Mesh_arrays& m = c.arrays;
  const std::vector<char> fixed = m.on_border, region = refill_region(g, c);
  Eigen::MatrixXd normals;
  std::vector<RI::Vec3> positions = m.points, base = m.points;
  Solver first(0), last(0);
  ASSERT_TRUE(RI::fill_base_core(m, region, positions, first, true, nullptr, &fixed, &normals).success);
  ASSERT_TRUE(RI::fill_base_core(m, region, base, last, false, nullptr, &fixed, &normals).success);
  EXPECT_EQ(last.number_of_analyses_ahead(), 1u);
  EXPECT_EQ(last.number_of_analyses(), 1u);
  EXPECT_NE(base, m.points);
#endif
}

TEST(FillBaseSurface, SecondFillFactorsItsSystemOnACurvedBaseOnly)
{
#if !defined(CGAL_RELIEF_USE_CHOLMOD)
  GTEST_SKIP() << "counts the factorizations of the CHOLMOD solver, which this build does not have";
#else
  // With the normals of a position round given, the last round's only normal
  // system is its second fill's: one factorization over a curved base, none
  // over the plane, whose background pins one normal. Either way the relief
  // is replaced.
  namespace RI = CGAL::Relief::internal;
  using Solver = RI::Cholmod_solver;
  for(RS::Base b : {RS::Base::plane, RS::Base::sphere, RS::Base::saddle})
  {
    const RS::Ground_truth g = make_case(b, RS::Shape::domes, false, true, 60);
    const RI::Mesh_context<RS::Mesh> c(g.mesh, get(CGAL::vertex_point, g.mesh));
    const RI::Mesh_arrays& m = c.arrays;
    const std::vector<char> fixed = m.on_border, region = refill_region(g, c);
    Eigen::MatrixXd normals;
    std::vector<RI::Vec3> positions = m.points;
    Solver first(0);
    ASSERT_TRUE(RI::fill_base_core(m, region, positions, first, true, nullptr, &fixed, &normals).success);
    EXPECT_EQ(first.number_of_factorizations(), 1u) << RS::name(b);
    std::vector<RI::Vec3> base = m.points;
    Solver last(0);
    ASSERT_TRUE(RI::fill_base_core(m, region, base, last, false, nullptr, &fixed, &normals).success);
    EXPECT_EQ(last.number_of_factorizations(), b == RS::Base::plane ? 0u : 1u) << RS::name(b);
    double moved = 0.;
    for(std::size_t v = 0; v < base.size(); ++v)
      moved = std::max(moved, (base[v] - m.points[v]).norm());
    EXPECT_GE(moved, 0.5 * g.relief_height) << RS::name(b);
  }
#endif
}

TEST(FillBaseSurface, FirstFillSolvesBeforeASecondOnACurvedBaseAroundAPartOnly)
{
  // The pipeline takes the last round's first normals from the coarse sampling
  // only where that fill would solve a system and a second fill follows it.
  namespace RI = CGAL::Relief::internal;
  for(RS::Base b : {RS::Base::plane, RS::Base::sphere, RS::Base::saddle})
  {
    const RS::Ground_truth g = make_case(b, RS::Shape::domes, false, true, 60);
    const RI::Mesh_context<RS::Mesh> c(g.mesh, get(CGAL::vertex_point, g.mesh));
    const RI::Mesh_arrays& m = c.arrays;
    const std::vector<char> region = refill_region(g, c);
    EXPECT_EQ(RI::first_fill_solves_before_a_second(m, region, m.on_border, 0), b != RS::Base::plane)
      << RS::name(b);
    // a region over nearly the whole surface fills its normals once
    std::vector<char> nearly_all(m.number_of_vertices(), 1);
    EXPECT_FALSE(RI::first_fill_solves_before_a_second(m, nearly_all, m.on_border, 0)) << RS::name(b);
  }
}

TEST(FillBaseSurface, CommonPinnedRowIsTheOneVectorOfThePinnedRowsOrZero)
{
  namespace RI = CGAL::Relief::internal;
  Eigen::MatrixXd normals(4, 3);
  normals << 0., 0., 1., 0.6, 0.8, 0., 0., 0., 1., 0., 0., 1.;
  const std::vector<char> pinned = {1, 0, 1, 1};
  // the free row does not count
  EXPECT_EQ(RI::common_pinned_row(normals, pinned), RI::Vec3(0., 0., 1.));
  // a pinned row off by more than 1e-9 of the vector's length breaks it
  normals(3, 0) = 1e-8;
  EXPECT_EQ(RI::common_pinned_row(normals, pinned), RI::Vec3::Zero());
  normals(3, 0) = 1e-10;
  EXPECT_EQ(RI::common_pinned_row(normals, pinned), RI::Vec3(0., 0., 1.));
  normals(3, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(RI::common_pinned_row(normals, pinned), RI::Vec3::Zero());
  EXPECT_EQ(RI::common_pinned_row(normals, std::vector<char>(4, 0)), RI::Vec3::Zero());
}

TEST(FillBaseSurface, FlatBackgroundFillsItsNormalWithoutASystem)
{
#if !defined(CGAL_RELIEF_USE_CHOLMOD)
  GTEST_SKIP() << "counts the factorizations of the CHOLMOD solver, which this build does not have";
#else
  // Pinned on one normal, both normal fills are that normal: no factorization,
  // and the base is the one of the fills solved when a background vertex
  // beside the region stands a millionth of the relief's height off the plane.
  namespace RI = CGAL::Relief::internal;
  using Solver = RI::Cholmod_solver;
  const RS::Ground_truth g = make_case(RS::Base::plane, RS::Shape::domes, false, true, 60);
  const RI::Mesh_context<RS::Mesh> c(g.mesh, get(CGAL::vertex_point, g.mesh));
  const RI::Mesh_arrays& m = c.arrays;
  const std::vector<char> region = refill_region(g, c);
  std::vector<RI::Vec3> flat = m.points;
  Solver on_flat(0);
  ASSERT_TRUE(RI::fill_base_core(m, region, flat, on_flat).success);
  EXPECT_EQ(on_flat.number_of_factorizations(), 0u);

  RI::Mesh_arrays lifted = m;
  std::size_t beside = m.number_of_vertices();
  for(std::size_t v = 0; v < m.number_of_vertices() && beside == m.number_of_vertices(); ++v)
    if(!region[v] && !m.on_border[v])
      for(std::size_t k = m.ring_begin[v]; k < m.ring_begin[v + 1]; ++k)
        if(region[m.ring[k]])
        {
          beside = v;
          break;
        }
  ASSERT_LT(beside, m.number_of_vertices());
  lifted.points[beside].z() += 1e-6 * g.relief_height;
  std::vector<RI::Vec3> solved = lifted.points;
  Solver on_lifted(0);
  ASSERT_TRUE(RI::fill_base_core(lifted, region, solved, on_lifted).success);
  EXPECT_EQ(on_lifted.number_of_factorizations(), 2u);
  double apart = 0., moved = 0.;
  for(std::size_t v = 0; v < flat.size(); ++v)
  {
    apart = std::max(apart, (flat[v] - solved[v]).norm());
    moved = std::max(moved, (flat[v] - m.points[v]).norm());
  }
  EXPECT_LE(apart, 1e-4 * g.relief_height);
  // the fill did replace the relief
  EXPECT_GE(moved, 0.5 * g.relief_height);
#endif
}

TEST(Bilaplacian, BuiltOnDemandAndOnTheColumnsAPinnedSolveReads)
{
  namespace RI = CGAL::Relief::internal;
  RS::Ground_truth g = make_case(RS::Base::saddle, RS::Shape::ring, false, true, 30);
  RI::Mesh_context<RS::Mesh> c(g.mesh, get(CGAL::vertex_point, g.mesh));
  const RI::Mesh_arrays& m = c.arrays;
  const std::size_t n = m.number_of_vertices();
  const RI::Sparse whole = RI::bilaplacian(m);
  const RI::Bilaplacian_on_demand on_demand(m);
  EXPECT_EQ(on_demand.if_built(), nullptr);
  const RI::Sparse& built = on_demand();
  ASSERT_EQ(on_demand.if_built(), &built);
  EXPECT_EQ((built - whole).norm(), 0.);
  // pinned outside the relief: the columns within two rings of a free vertex, exactly
  std::vector<char> pinned(n), free(n);
  for(std::size_t v = 0; v < n; ++v)
  {
    pinned[v] = g.label[c.number[v]] == 0;
    free[v] = !pinned[v];
  }
  RI::Sparse own;
  const RI::Sparse& part = RI::given_or_built_bilaplacian(m, nullptr, own, &pinned);
  const std::vector<char> read = RI::dilate(m, free, 2);
  std::size_t empty = 0;
  for(Eigen::Index col = 0; col < Eigen::Index(n); ++col)
  {
    const Eigen::VectorXd expected = read[std::size_t(col)] ? Eigen::VectorXd(whole.col(col))
                                                            : Eigen::VectorXd::Zero(Eigen::Index(n));
    ASSERT_EQ((Eigen::VectorXd(part.col(col)) - expected).norm(), 0.) << "column " << col;
    empty += part.col(col).nonZeros() == 0;
  }
  EXPECT_GT(empty, n / 4); // far from the relief nothing is assembled
  // the pinned solve is the one on the whole matrix, to the bit
  Eigen::MatrixXd X = Eigen::MatrixXd::Random(Eigen::Index(n), 3), Y = X;
  RI::Default_solver solver;
  ASSERT_TRUE(RI::solve_pinned(whole, Eigen::MatrixXd::Zero(Eigen::Index(n), 3), pinned, X, solver).success);
  // (an empty load stands for zero)
  ASSERT_TRUE(RI::solve_pinned(part, Eigen::MatrixXd(), pinned, Y, solver).success);
  EXPECT_EQ((X - Y).norm(), 0.);
}

TEST(Bilaplacian, AssembledInParallelBlocksIsTheSparseProductOnAnyNumberOfThreads)
{
  namespace RI = CGAL::Relief::internal;
  // 73,984 vertices: more columns than one window of blocks holds (65,536)
  RS::Ground_truth g = make_case(RS::Base::sphere, RS::Shape::strokes, false, true, 272);
  RI::Mesh_context<RS::Mesh> c(g.mesh, get(CGAL::vertex_point, g.mesh));
  const RI::Mesh_arrays& m = c.arrays;
  ASSERT_GT(m.number_of_vertices(), 65536u);
  const RI::Sparse L = RI::uniform_laplacian(m);
  const RI::Sparse product = RI::Sparse(L.transpose()) * L;
  RI::Sparse parallel = RI::bilaplacian(m);
  EXPECT_LE((parallel - product).norm(), 1e-12 * product.norm());
  EXPECT_EQ(parallel.nonZeros(), product.nonZeros());
  EXPECT_EQ((RI::Sparse(parallel.transpose()) - parallel).norm(), 0.); // exactly symmetric
#ifdef CGAL_LINKED_WITH_TBB
  RI::Sparse serial;
  {
    tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
    serial = RI::bilaplacian(m);
  }
  ASSERT_EQ(serial.nonZeros(), parallel.nonZeros());
  parallel.makeCompressed();
  serial.makeCompressed();
  EXPECT_TRUE(std::equal(serial.innerIndexPtr(), serial.innerIndexPtr() + serial.nonZeros(), parallel.innerIndexPtr()));
  EXPECT_TRUE(std::equal(serial.valuePtr(), serial.valuePtr() + serial.nonZeros(), parallel.valuePtr()));
  EXPECT_TRUE(std::equal(serial.outerIndexPtr(), serial.outerIndexPtr() + serial.outerSize() + 1,
                         parallel.outerIndexPtr()));
#endif
}

TEST(CotangentBilaplacian, EqualsTheSparseProductOnTheFreeRows)
{
  namespace RI = CGAL::Relief::internal;
  RS::Ground_truth g = make_case(RS::Base::sphere, RS::Shape::disc, false, true, 30);
  RI::Mesh_context<RS::Mesh> c(g.mesh, get(CGAL::vertex_point, g.mesh));
  const RI::Mesh_arrays& m = c.arrays;
  const std::size_t n = m.number_of_vertices();
  // free: the relief and a ring around it
  std::vector<char> pinned(n, 1);
  for(std::size_t v = 0; v < n; ++v)
    if(g.label[c.number[v]] != 0)
      pinned[v] = 0;
  pinned = RI::dilate(m, pinned, 1, false);
  auto edge = [&](std::size_t f, std::size_t k) {
    const auto& t = m.faces[f];
    return RI::Vec3(m.points[t[(k + 1) % 3]] - m.points[t[k]]);
  };
  const RI::Sparse A = RI::cotangent_bilaplacian(m, pinned, edge);
  // C M^-1 C by Eigen's product, C and M from the whole mesh
  std::vector<Eigen::Triplet<double> > t;
  Eigen::VectorXd mass = Eigen::VectorXd::Zero(Eigen::Index(n));
  for(std::size_t f = 0; f < m.faces.size(); ++f)
  {
    const auto& tri = m.faces[f];
    for(std::size_t k = 0; k < 3; ++k)
    {
      const RI::Vec3 u = edge(f, (k + 2) % 3), v = -edge(f, (k + 1) % 3);
      const double w = 0.5 * u.dot(v) / u.cross(v).norm();
      const int a = int(tri[k]), b = int(tri[(k + 1) % 3]);
      t.emplace_back(a, b, -w);
      t.emplace_back(b, a, -w);
      t.emplace_back(a, a, w);
      t.emplace_back(b, b, w);
    }
    for(std::size_t v : tri)
      mass[Eigen::Index(v)] += edge(f, 0).cross(edge(f, 1)).norm() / 6.;
  }
  RI::Sparse C{Eigen::Index(n), Eigen::Index(n)};
  C.setFromTriplets(t.begin(), t.end());
  // the masses relative to their mean over the free vertices and their rings
  const std::vector<char> near = RI::dilate(m, [&] {
    std::vector<char> free(n);
    for(std::size_t v = 0; v < n; ++v)
      free[v] = !pinned[v];
    return free;
  }(), 1);
  double mean = 0.;
  int counted = 0;
  for(std::size_t v = 0; v < n; ++v)
    if(near[v])
    {
      mean += mass[Eigen::Index(v)];
      ++counted;
    }
  mean /= counted;
  const Eigen::MatrixXd expected = Eigen::MatrixXd(C * (mean * mass.cwiseInverse()).asDiagonal() * C);
  const Eigen::MatrixXd got = Eigen::MatrixXd(A);
  const double scale = expected.cwiseAbs().maxCoeff();
  std::size_t free_rows = 0;
  for(std::size_t r = 0; r < n; ++r)
  {
    if(pinned[r])
      continue;
    ++free_rows;
    for(std::size_t col = 0; col < n; ++col)
    {
      ASSERT_NEAR(got(Eigen::Index(r), Eigen::Index(col)), expected(Eigen::Index(r), Eigen::Index(col)), 1e-12 * scale)
        << "row " << r << ", column " << col;
      ASSERT_NEAR(got(Eigen::Index(col), Eigen::Index(r)), expected(Eigen::Index(col), Eigen::Index(r)), 1e-12 * scale)
        << "column " << r << ", row " << col;
    }
  }
  EXPECT_GT(free_rows, 20u);
  EXPECT_LT(free_rows, n / 2);
}

TEST(DefaultSolver, PinnedSolveAddsTheDiagonalAsTheSumWould)
{
  namespace RI = CGAL::Relief::internal;
  // a grid bilaplacian whose stored diagonal is dropped on a few rows, to place the
  // added weight where A has no entry as well as where it has one
  RI::Sparse A = grid_bilaplacian(12, 0.);
  for(int r : {5, 40, 77})
    A.coeffRef(r, r) = 0.;
  A.prune(0.);
  const Eigen::Index n = A.rows();
  std::vector<double> d(static_cast<std::size_t>(n));
  std::vector<char> pinned(std::size_t(n), 0);
  for(Eigen::Index i = 0; i < n; ++i)
  {
    d[std::size_t(i)] = 20. + 0.01 * double(i % 7); // keeps A + diag(d) definite
    pinned[std::size_t(i)] = i % 11 == 0;
  }
  RI::Sparse D(n, n);
  for(Eigen::Index i = 0; i < n; ++i)
    D.insert(i, i) = d[std::size_t(i)];
  const Eigen::MatrixXd B = Eigen::MatrixXd::Random(n, 3);
  const Eigen::MatrixXd X0 = Eigen::MatrixXd::Random(n, 3);
  Eigen::MatrixXd with_sum = X0, with_diagonal = X0;
  RI::Default_solver s1, s2;
  ASSERT_TRUE(RI::solve_pinned(RI::Sparse(A + D), B, pinned, with_sum, s1).success);
  ASSERT_TRUE(RI::solve_pinned(A, B, pinned, with_diagonal, s2, &d).success);
  EXPECT_LT((with_sum - with_diagonal).norm(), 1e-12 * with_sum.norm());
  for(Eigen::Index i = 0; i < n; i += 11)
    EXPECT_EQ(with_diagonal.row(i), X0.row(i)) << "pinned row " << i << " moved";
}

TEST(DefaultSolver, PinnedSolveOnTheLowerTriangleEqualsTheFullSolve)
{
  namespace RI = CGAL::Relief::internal;
  using Eigen_matrix = CGAL::Eigen_sparse_matrix<double>::EigenType;
  // reads the upper triangle only: solve_pinned must hand it the whole matrix
  using Upper_solver = CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<Eigen_matrix, Eigen::Upper> >;
  static_assert(RI::Reads_lower_triangle<RI::Default_solver>::value, "the default solver reads one triangle");
  static_assert(!RI::Reads_lower_triangle<Upper_solver>::value, "a solver not named reads the whole matrix");
  const RI::Sparse A = grid_bilaplacian(16, 1e-3);
  const Eigen::Index n = A.rows();
  std::vector<char> pinned(std::size_t(n), 0);
  std::vector<double> d(std::size_t(n), 0.);
  for(Eigen::Index i = 0; i < n; ++i)
  {
    pinned[std::size_t(i)] = i % 13 == 0 || i < 16; // scattered and one whole side
    d[std::size_t(i)] = 0.05 * double(i % 5);
  }
  const Eigen::MatrixXd B = Eigen::MatrixXd::Random(n, 3), X0 = Eigen::MatrixXd::Random(n, 3);
  Eigen::MatrixXd lower = X0, full = X0;
  RI::Default_solver s1;
  Upper_solver s2;
  ASSERT_TRUE(RI::solve_pinned(A, B, pinned, lower, s1, &d).success);
  ASSERT_TRUE(RI::solve_pinned(A, B, pinned, full, s2, &d).success);
  EXPECT_LT((lower - full).norm(), 1e-10 * full.norm());
}
