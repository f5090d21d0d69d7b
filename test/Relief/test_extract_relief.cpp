// Copyright (c) 2026 CGAL Relief contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The whole extraction: quality on the synthetic suite, invariance, another
// face graph model, failure reporting, and the real meshes where available.

#include <CGAL/Relief/extract_relief.h>

#include "synthetic/relief_metrics.h"
#include "synthetic/synthetic_relief.h"

#include <CGAL/Aff_transformation_3.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/generators.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <set>

namespace RS = Relief_synthetic;
namespace RP = CGAL::Relief::parameters;
using Mesh = RS::Mesh;
using V = Mesh::Vertex_index;

namespace {

constexpr int test_resolution = 70; // 4,900 vertices: strokes stay 6 samples wide

struct Suite_case
{
  RS::Base base;
  RS::Shape shape;
  bool lowered;
  bool irregular;
};

std::string case_name(const testing::TestParamInfo<Suite_case>& info)
{
  const Suite_case& c = info.param;
  return RS::name(c.base) + "_" + RS::name(c.shape) + (c.lowered ? "_lowered" : "_raised") +
         (c.irregular ? "_irregular" : "_regular");
}

std::vector<Suite_case> all_cases()
{
  std::vector<Suite_case> v;
  for(RS::Base b : RS::all_bases())
    for(RS::Shape s : RS::all_shapes())
      for(bool lowered : {false, true})
        for(bool irregular : {true, false})
          v.push_back({b, s, lowered, irregular});
  return v;
}

RS::Ground_truth make(const Suite_case& s)
{
  RS::Case c;
  c.base = s.base;
  c.shape = s.shape;
  c.lowered = s.lowered;
  c.irregular = s.irregular;
  c.resolution = test_resolution;
  c.seed = 11;
  return RS::generate(c);
}

std::string real_data_dir()
{
  if(const char* env = std::getenv("RELIEF_REAL_DATA"))
    return env;
  return RELIEF_DEFAULT_REAL_DATA;
}

// The path of a file of the shared real data, and in `skip` why the test is
// skipped (the file is absent), or nothing.
std::string real_data_path(const std::string& name, std::string& skip)
{
  const std::string path = real_data_dir() + "/" + name;
  skip = std::filesystem::exists(path)
           ? std::string()
           : "real data not found at " + path + " (set RELIEF_REAL_DATA to the folder of shared/data/real)";
  return path;
}

// Reads a mesh of the shared real data. An empty string, or why the test is
// skipped: the data are absent.
std::string read_real_mesh(const std::string& name, Mesh& mesh)
{
  std::string skip;
  const std::string path = real_data_path(name, skip);
  if(!skip.empty())
    return skip;
  if(!CGAL::IO::read_polygon_mesh(path, mesh))
    ADD_FAILURE() << "cannot read " << path;
  return std::string();
}

} // namespace

class Synthetic_suite : public testing::TestWithParam<Suite_case>
{
};

TEST_P(Synthetic_suite, MeetsTheQualityBar)
{
  const RS::Ground_truth g = make(GetParam());
  const auto r = CGAL::Relief::extract_relief(g.mesh);
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_EQ(r.orientation,
            GetParam().lowered ? CGAL::Relief::Relief_orientation::lowered : CGAL::Relief::Relief_orientation::raised);
  EXPECT_GE(RS::label_iou(r.is_relief, g.label), 0.97);
  EXPECT_LE(RS::base_rms_error(g.base, r.base_points, g.label), 0.03 * g.relief_height);
  // heights measured from the computed base match the true heights on the relief
  double s = 0.;
  std::size_t count = 0;
  for(std::size_t i = 0; i < g.height.size(); ++i)
  {
    ASSERT_TRUE(std::isfinite(r.heights[i]));
    if(g.label[i] == 1)
    {
      s += (r.heights[i] - g.height[i]) * (r.heights[i] - g.height[i]);
      ++count;
    }
  }
  ASSERT_GT(count, 0u);
  EXPECT_LE(std::sqrt(s / double(count)), 0.03 * g.relief_height);
  EXPECT_GE(r.times.total(), 0.);
  EXPECT_EQ(r.vertices.size(), g.mesh.number_of_vertices());
}

INSTANTIATE_TEST_SUITE_P(AllCases, Synthetic_suite, testing::ValuesIn(all_cases()), case_name);

// 90,000 vertices, more than 300 edge lengths along the diagonal: finer than the suites,
// so eq. (1), eq. (3) and the first base go to the coarse sampling. With seeds
// kept within one reference spacing instead of two this mesh was solved on
// itself and one dome was lost (IoU 0.9718, base error 6.24%).
TEST(ExtractRelief, FinerThanTheSuitesOnTheCoarseSampling)
{
  const RS::Case c = RS::labelled_case(RS::Base::saddle, RS::Shape::domes, true, 300, 0., false, 0., true);
  const RS::Ground_truth g = RS::generate(c);
  namespace I = CGAL::Relief::internal;
  const I::Mesh_context<Mesh> ctx(g.mesh, get(CGAL::vertex_point, g.mesh));
  ASSERT_EQ(I::coarse_smoothing_radius(ctx.arrays, I::effective_smoothing_scale(ctx.arrays, 0.)), 1);
  const auto r = CGAL::Relief::extract_relief(g.mesh);
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_GE(RS::label_iou(r.is_relief, g.label), 0.97);
  EXPECT_LE(RS::base_rms_error(g.base, r.base_points, g.label), 0.03 * g.relief_height);

  // Without refinement the result is the first base, whose segmentation read the
  // heights over its tangent planes on this sampling; the heights returned are
  // still those of the closest-point search.
  const auto first = CGAL::Relief::extract_relief(g.mesh, RP::refinement_iterations(0));
  ASSERT_TRUE(first.success) << first.message;
  ASSERT_EQ(first.base_points.size(), ctx.arrays.number_of_vertices());
  std::vector<I::Vec3> base;
  for(const auto& p : first.base_points)
    base.emplace_back(p.x(), p.y(), p.z());
  const std::vector<double> searched = I::heights_core(ctx.arrays, base);
  const std::vector<double> over_planes = I::tangent_plane_heights(ctx.arrays, base);
  double planes_off = 0., returned_off = 0.;
  for(std::size_t v = 0; v < searched.size(); ++v)
  {
    planes_off = std::max(planes_off, std::abs(over_planes[v] - searched[v]));
    returned_off = std::max(returned_off, std::abs(first.heights[v] - searched[v]));
  }
  ASSERT_GT(planes_off, 0.) << "the two kinds of heights must differ for this check to tell them apart";
  EXPECT_EQ(returned_off, 0.);
}

// A clean curved base: the growing rounds' position fill sags a little under
// the sphere, and the band's heights pass the clean background's low threshold
// round after round. Growth asked for only by such heights is the last (this
// disc took all 12 rounds before, each growing the region by 0.03 to 1.2%).
TEST(ExtractRelief, CleanCurvedBaseStopsGrowingWithinTheAskedAccuracy)
{
  const RS::Ground_truth g = RS::generate(RS::labelled_case(RS::Base::sphere, RS::Shape::disc, false, 245));
#if defined(CGAL_RELIEF_USE_CHOLMOD)
  // The stages solve on the coarse sampling with solvers of their own; the one
  // given solves on the mesh itself. After the last growth the last round takes
  // its first normals from the coarse sampling too, so the mesh's only system
  // is the second normal fill's (it was two, the first fill's bilaplacian too).
  CGAL::Relief::internal::Cholmod_solver solver;
  const auto r = CGAL::Relief::extract_relief(g.mesh, CGAL::parameters::sparse_linear_solver(solver));
  EXPECT_EQ(solver.number_of_factorizations(), 1u);
#else
  const auto r = CGAL::Relief::extract_relief(g.mesh);
#endif
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_LE(r.refinement_rounds, 4);
  EXPECT_GE(RS::label_iou(r.is_relief, g.label), 0.99);
  EXPECT_LE(RS::base_rms_error(g.base, r.base_points, g.label), 0.005 * g.relief_height);
}

TEST(ExtractRelief, PaperChainAloneIsWorseThanTheRefinedOne)
{
  // refinement_iterations(0) is the method of the paper alone; on a dome
  // cluster it leaves the base high under the relief
  const RS::Ground_truth g = make({RS::Base::sphere, RS::Shape::domes, false, true});
  const auto paper = CGAL::Relief::extract_relief(g.mesh, RP::refinement_iterations(0));
  const auto refined = CGAL::Relief::extract_relief(g.mesh);
  ASSERT_TRUE(paper.success && refined.success);
  EXPECT_EQ(paper.refinement_rounds, 0);
  EXPECT_GT(refined.refinement_rounds, 0);
  EXPECT_LT(RS::base_rms_error(g.base, refined.base_points, g.label),
            0.5 * RS::base_rms_error(g.base, paper.base_points, g.label));
}

TEST(ExtractRelief, WritesTheOptionalPropertyMaps)
{
  RS::Ground_truth g = make({RS::Base::plane, RS::Shape::ring, false, true});
  auto base = g.mesh.add_property_map<V, RS::Point>("v:b").first;
  auto height = g.mesh.add_property_map<V, double>("v:h", 0.).first;
  auto relief = g.mesh.add_property_map<V, bool>("v:r", false).first;
  const auto r = CGAL::Relief::extract_relief(g.mesh, RP::base_point_map(base, RP::height_map(height, RP::is_relief_map(relief))));
  ASSERT_TRUE(r.success);
  std::size_t count = 0;
  for(V v : g.mesh.vertices())
  {
    EXPECT_EQ(base[v], r.base_points[v]);
    EXPECT_EQ(height[v], r.heights[v]);
    EXPECT_EQ(bool(relief[v]), bool(r.is_relief[v]));
    count += relief[v];
  }
  EXPECT_EQ(count, r.number_of_relief_vertices);
  // the ring's inner disc is background: a hole in the relief stays a hole
  std::size_t centre_relief = 0;
  for(V v : g.mesh.vertices())
    if(std::hypot(g.mesh.point(v).x() + 0.05, g.mesh.point(v).y() - 0.05) < 0.1)
      centre_relief += relief[v];
  EXPECT_EQ(centre_relief, 0u);
}

TEST(ExtractRelief, InvariantToSimilarityTransforms)
{
  const RS::Ground_truth g = make({RS::Base::cylinder, RS::Shape::strokes, false, true});
  const auto ref = CGAL::Relief::extract_relief(g.mesh);
  ASSERT_TRUE(ref.success);
  const double angle = 0.7;
  const std::vector<std::pair<std::string, CGAL::Aff_transformation_3<RS::Kernel> > > transforms = {
    {"x1000", CGAL::Aff_transformation_3<RS::Kernel>(CGAL::SCALING, 1000.)},
    {"x0.001", CGAL::Aff_transformation_3<RS::Kernel>(CGAL::SCALING, 0.001)},
    {"translate", CGAL::Aff_transformation_3<RS::Kernel>(CGAL::TRANSLATION, RS::Vector(1e3, -250., 42.))},
    // a scan in the frame of its site: 1e9 of its sizes away from the origin
    {"far", CGAL::Aff_transformation_3<RS::Kernel>(CGAL::TRANSLATION, RS::Vector(3e9, -2e9, 1e9))},
    {"rotate", CGAL::Aff_transformation_3<RS::Kernel>(std::cos(angle), 0., std::sin(angle), 0., 1., 0.,
                                                      -std::sin(angle), 0., std::cos(angle))}};
  for(const auto& t : transforms)
  {
    Mesh moved = g.mesh;
    for(V v : moved.vertices())
      moved.point(v) = t.second.transform(moved.point(v));
    const auto r = CGAL::Relief::extract_relief(moved);
    ASSERT_TRUE(r.success) << t.first;
    std::size_t differ = 0;
    double scale = t.first == "x1000" ? 1000. : (t.first == "x0.001" ? 0.001 : 1.);
    double height_error = 0.;
    for(std::size_t i = 0; i < r.is_relief.size(); ++i)
    {
      differ += r.is_relief[i] != ref.is_relief[i];
      height_error = std::max(height_error, std::abs(r.heights[i] / scale - ref.heights[i]));
    }
    EXPECT_LE(differ, r.is_relief.size() / 1000) << t.first;
    EXPECT_LE(height_error, 1e-3 * g.relief_height) << t.first;
    EXPECT_EQ(r.orientation, ref.orientation) << t.first;
    // the base comes back in the mesh's own frame
    double base_error = 0.;
    for(std::size_t i = 0; i < r.base_points.size(); ++i)
      base_error = std::max(base_error, std::sqrt(CGAL::squared_distance(t.second.inverse().transform(r.base_points[i]),
                                                                         ref.base_points[i])));
    EXPECT_LE(base_error, 1e-3 * g.relief_height) << t.first;
  }
}

TEST(ExtractRelief, WorksOnPolyhedron3)
{
  using Polyhedron = CGAL::Polyhedron_3<RS::Kernel>;
  const RS::Ground_truth g = make({RS::Base::saddle, RS::Shape::disc, false, true});
  Polyhedron poly;
  CGAL::copy_face_graph(g.mesh, poly);
  const auto on_poly = CGAL::Relief::extract_relief(poly);
  const auto on_sm = CGAL::Relief::extract_relief(g.mesh);
  ASSERT_TRUE(on_poly.success) << on_poly.message;
  ASSERT_EQ(on_poly.vertices.size(), num_vertices(poly));
  EXPECT_EQ(on_poly.number_of_relief_vertices, on_sm.number_of_relief_vertices);
  // The same vertex, found by its position, gets the same label and height, to
  // the error of eq. (1)'s coarse sampling, whose seeds follow the order of each
  // vertex's ring (up to 0.11% of the relief's height measured).
  std::map<RS::Point, std::size_t> index;
  for(V v : g.mesh.vertices())
    index[g.mesh.point(v)] = std::size_t(v);
  std::size_t differ = 0;
  for(std::size_t i = 0; i < on_poly.vertices.size(); ++i)
  {
    const std::size_t j = index.at(on_poly.vertices[i]->point());
    differ += on_poly.is_relief[i] != on_sm.is_relief[j];
    EXPECT_NEAR(on_poly.heights[i], on_sm.heights[j], 2e-3 * g.relief_height);
  }
  EXPECT_EQ(differ, 0u);
}

TEST(ExtractRelief, ClosedMeshWithoutReliefIsAnchoredOnItsBackground)
{
  Mesh sphere;
  CGAL::make_icosahedron(sphere, RS::Point(0, 0, 0), 1.);
  const auto r = CGAL::Relief::extract_relief(sphere);
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_TRUE(r.anchored_on_background_patch);
  EXPECT_EQ(r.number_of_relief_vertices, 0u);
  EXPECT_TRUE(r.components.empty());
}

TEST(ExtractRelief, ClosedMeshWithoutReliefIsTriedAtLowerScales)
{
  // noise leaves some normals unreliable at every scale, so the lower scales are
  // tried down to 16 mean edge lengths; none may invent a relief
  const RS::Case c = RS::labelled_case(RS::Base::closed_sphere, RS::Shape::none, false, 60, 0., false, 0.03);
  const RS::Ground_truth g = RS::generate(c);
  const auto r = CGAL::Relief::extract_relief(g.mesh);
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_TRUE(r.anchored_on_background_patch);
  EXPECT_EQ(r.number_of_relief_vertices, 0u);
  const double default_scale = std::sqrt(3.) * (1. + 0.03 * c.relief_height); // half the diagonal, about
  EXPECT_LT(r.smoothing_scale, 0.75 * default_scale);
  // a scale given by the user is kept
  const auto given = CGAL::Relief::extract_relief(g.mesh, RP::smoothing_scale(default_scale));
  ASSERT_TRUE(given.success) << given.message;
  EXPECT_EQ(given.smoothing_scale, default_scale);
}

// The cases of the scan suite (see benchmark/Relief/evaluate_extraction.cpp)
// at 10,000 vertices, with the bars of the issue on real scans.
RS::Case scan_case(RS::Base base, RS::Shape shape, double texture, bool random, double noise, bool lowered = false)
{
  return RS::labelled_case(base, shape, lowered, 100, texture, random, noise);
}

struct Scan_quality
{
  double iou, base_error;
  RS::Component_match components;
  CGAL::Relief::Extraction_result<Mesh> result;
};

Scan_quality run_scan_case(const RS::Case& c)
{
  const RS::Ground_truth g = RS::generate(c);
  Scan_quality q;
  q.result = CGAL::Relief::extract_relief(g.mesh);
  EXPECT_TRUE(q.result.success) << q.result.message;
  if(!q.result.success)
    return q;
  q.iou = RS::label_iou(q.result.is_relief, g.label);
  q.base_error = RS::base_rms_error(g.base, q.result.base_points, g.label) / c.relief_height;
  q.components = RS::match_components(q.result.component_ids, g.component, g.label, g.number_of_components);
  return q;
}

/// The textured and noisy cases' bar: every relief found, nothing spurious,
/// IoU >= 0.95, base error <= 5% of the relief height.
void expect_at_the_scan_bar(const RS::Case& c, int reliefs)
{
  const Scan_quality q = run_scan_case(c);
  EXPECT_EQ(q.components.found, reliefs) << c.label();
  EXPECT_EQ(q.components.spurious, 0) << c.label();
  EXPECT_GE(q.iou, 0.95) << c.label();
  EXPECT_LE(q.base_error, 0.05) << c.label();
}

TEST(ScanInput, TexturedBackgroundStaysBackground)
{
  // ten of the 40 textured cases of the evaluation, at least one per base (39 of the 40 meet the bar)
  for(const RS::Case& c : {scan_case(RS::Base::plane, RS::Shape::disc, 0.15, true, 0., true),
                           // half of the periodic texture left in the base by a refill at the detail
                           // scale bent it by 7.6% (plane) and 5.7% (sphere) of the relief's height
                           scan_case(RS::Base::plane, RS::Shape::disc, 0.15, false, 0.),
                           scan_case(RS::Base::sphere, RS::Shape::domes, 0.15, false, 0., true),
                           scan_case(RS::Base::cylinder, RS::Shape::disc, 0.15, false, 0.),
                           // the strokes cover so much that the low-passed background keeps only 8%
                           // of the vertices reliable, 34 times the textured surface's own
                           scan_case(RS::Base::sphere, RS::Shape::strokes, 0.15, true, 0., true),
                           scan_case(RS::Base::saddle, RS::Shape::ring, 0.15, true, 0.),
                           // the first base bulges inside the ring, which widened the mixture's
                           // background deviation until the ring was not significant
                           scan_case(RS::Base::sphere, RS::Shape::ring, 0.15, false, 0., true),
                           // the eroded reliable set's plateau starts at 12 h, where the smoothing
                           // refill sank the base by 7.8% and 9.2%: the next finer scale is kept
                           scan_case(RS::Base::sphere, RS::Shape::strokes, 0.15, false, 0.),
                           scan_case(RS::Base::sphere, RS::Shape::several, 0.15, false, 0.),
                           // the waves bend back within the band, which the last round's cubic
                           // follows: with the quadric the base was 6.4% off and the IoU 0.78
                           scan_case(RS::Base::waves, RS::Shape::domes, 0.15, true, 0.)})
  {
    const Scan_quality q = run_scan_case(c);
    EXPECT_GE(q.iou, 0.95) << c.label();
    EXPECT_LE(q.base_error, 0.05) << c.label();
    EXPECT_GT(q.result.detail_scale, 0.) << c.label();
    EXPECT_EQ(q.components.spurious, 0) << c.label();
  }
}

// At the suites' sampling the input's eq. (1) runs on a coarse sampling (see
// coarse_smoothing_radius()); two other instances of scan cases on which that
// sampling alone went wrong, and the fine solve decides instead: a textured
// surface (the detail search found no detail scale, three spurious
// components) and a clean plane whose relief the boundary cuts (no relief on
// the surface as it is, then a wrong one low-passed: IoU 0.596).
TEST(ScanInput, FineSolveDecidesWhereTheCoarseSamplingWouldNot)
{
  // the third instances of `evaluate_extraction --seeds 3`
  const RS::Case textured = RS::drawn_instance(scan_case(RS::Base::sphere, RS::Shape::strokes, 0.15, true, 0., true), 2);
  const RS::Case cut = RS::drawn_instance(RS::labelled_case(RS::Base::plane, RS::Shape::edge, false, 100), 2);
  const Scan_quality t = run_scan_case(textured);
  EXPECT_GE(t.iou, 0.95);
  EXPECT_LE(t.base_error, 0.05);
  EXPECT_GT(t.result.detail_scale, 0.);
  EXPECT_EQ(t.components.spurious, 0);
  const Scan_quality e = run_scan_case(cut);
  EXPECT_GE(e.iou, 0.97);
  EXPECT_LE(e.base_error, 0.05);
  EXPECT_EQ(e.result.detail_scale, 0.);
}

TEST(ScanInput, NoisyPositions)
{
  for(const RS::Case& c : {scan_case(RS::Base::plane, RS::Shape::strokes, 0., false, 0.03),
                           scan_case(RS::Base::sphere, RS::Shape::disc, 0., false, 0.03)})
  {
    const Scan_quality q = run_scan_case(c);
    EXPECT_GE(q.iou, 0.95) << c.label();
    EXPECT_LE(q.base_error, 0.05) << c.label();
    EXPECT_EQ(q.components.spurious, 0) << c.label();
  }
}

TEST(ScanInput, WhiteNoiseOnTheRimDoesNotGrowTheRegionRoundAfterRound)
{
  // White noise puts about 5% of a rim beyond two deviations in every round;
  // its rim vertices are off the background only when their 1-ring's mean is.
  // Both cases took all 12 rounds before.
  for(const RS::Case& c : {scan_case(RS::Base::plane, RS::Shape::disc, 0., false, 0.03),
                           scan_case(RS::Base::cylinder, RS::Shape::disc, 0., false, 0.03)})
  {
    const Scan_quality q = run_scan_case(c);
    EXPECT_LE(q.result.refinement_rounds, 4) << c.label();
    EXPECT_GE(q.iou, 0.95) << c.label();
    EXPECT_LE(q.base_error, 0.05) << c.label();
  }
}

TEST(ScanInput, WhiteHeightsAreTheUncorrelatedOnesBelowTheBase)
{
  namespace RI = CGAL::Relief::internal;
  const RS::Ground_truth g = RS::generate(RS::labelled_case(RS::Base::plane, RS::Shape::none, false, 60));
  const RI::Mesh_context<Mesh> c(g.mesh, get(CGAL::vertex_point, g.mesh));
  const RI::Mesh_arrays& m = c.arrays;
  const std::size_t n = m.number_of_vertices();
  const std::vector<char> band(n, 1);
  std::mt19937 random(7);
  std::normal_distribution<double> gaussian(0., 1.);
  std::vector<double> noise(n), texture(n), foot(n);
  for(std::size_t i = 0; i < n; ++i)
  {
    noise[i] = gaussian(random);
    // six edge lengths long, as the scan suite's texture
    texture[i] = std::sin(2. * CGAL_PI * m.points[i].x() / (6. * m.mean_edge_length));
    foot[i] = 1. + std::abs(m.points[i].x());
  }
  EXPECT_TRUE(RI::white_heights(m, noise, band, 1));
  EXPECT_FALSE(RI::white_heights(m, texture, band, 1));
  // a foot only rises: nothing below the base, nothing to call white
  EXPECT_FALSE(RI::white_heights(m, foot, band, 1));
  EXPECT_FALSE(RI::white_heights(m, std::vector<double>(n, 0.), band, 1));
}

TEST(ScanInput, HiddenFootJoinsTheReliefAndAnOffsetHoleDoesNot)
{
  namespace RI = CGAL::Relief::internal;
  const RS::Ground_truth g = RS::generate(RS::labelled_case(RS::Base::plane, RS::Shape::none, false, 100));
  const RI::Mesh_context<Mesh> c(g.mesh, get(CGAL::vertex_point, g.mesh));
  const RI::Mesh_arrays& m = c.arrays;
  const std::size_t n = m.number_of_vertices();
  // The scan suite's proportions: a ring of relief height 1 under a texture of
  // 0.15, six edges long; the ring's foot, outside it, rises by 0.2 over four
  // edges, and in its hole the base is off by 0.07 (as the refill left it in
  // a lowered ring on a cylinder). The foot is relief, the hole is not.
  const double edge = m.mean_edge_length;
  const auto texture = [&](std::size_t i) {
    return 0.15 * std::sin(2. * CGAL_PI * m.points[i].x() / (6. * edge)) *
           std::cos(2. * CGAL_PI * m.points[i].y() / (6. * edge));
  };
  enum Part { hole, ring, foot, outside };
  std::vector<Part> part(n);
  std::vector<double> heights(n), texture_only(n);
  std::vector<char> relief(n, 0);
  for(std::size_t i = 0; i < n; ++i)
  {
    const double r = std::hypot(m.points[i].x(), m.points[i].y());
    part[i] = r < 0.25 ? hole : r < 0.5 ? ring : r < 0.5 + 4. * edge ? foot : outside;
    heights[i] = texture(i) + (part[i] == ring ? 1. : part[i] == foot ? 0.2 : part[i] == hole ? 0.07 : 0.);
    texture_only[i] = part[i] == ring ? 1. : texture(i);
    relief[i] = part[i] == ring;
  }
  const int mean_rings = 4, reference_rings = 16; // half and twice a detail scale of 8 edges
  std::vector<char> grown = relief;
  const std::size_t added = RI::grow_into_hidden_foot(m, heights, 1, mean_rings, reference_rings, grown);
  std::size_t count[4] = {0, 0, 0, 0}, joined[4] = {0, 0, 0, 0};
  for(std::size_t i = 0; i < n; ++i)
  {
    ++count[part[i]];
    joined[part[i]] += grown[i] && !relief[i];
  }
  EXPECT_EQ(added, joined[hole] + joined[foot] + joined[outside]);
  EXPECT_GE(joined[foot], count[foot] * 7 / 10) << joined[foot] << " of " << count[foot];
  EXPECT_LE(joined[hole], count[hole] / 10) << joined[hole] << " of " << count[hole];
  EXPECT_LE(joined[outside], count[foot] / 10) << joined[outside] << " beyond the foot";
  // a texture alone has no foot to grow into
  std::vector<char> kept = relief;
  EXPECT_LE(RI::grow_into_hidden_foot(m, texture_only, 1, mean_rings, reference_rings, kept), count[foot] / 20);
}

namespace {
// the vertex of `m` nearest to (x, y) in the plane z = 0
std::size_t nearest_vertex(const CGAL::Relief::internal::Mesh_arrays& m, double x, double y)
{
  std::size_t best = 0;
  for(std::size_t i = 0; i < m.number_of_vertices(); ++i)
    if(std::hypot(m.points[i].x() - x, m.points[i].y() - y) <
       std::hypot(m.points[best].x() - x, m.points[best].y() - y))
      best = i;
  return best;
}
} // namespace

TEST(ScanInput, RegionsNoWiderThanACrestOfTheDetailAreDropped)
{
  namespace RI = CGAL::Relief::internal;
  const RS::Ground_truth g = RS::generate(RS::labelled_case(RS::Base::plane, RS::Shape::none, false, 100));
  const RI::Mesh_context<Mesh> context(g.mesh, get(CGAL::vertex_point, g.mesh));
  const RI::Mesh_arrays& m = context.arrays;
  const std::size_t n = m.number_of_vertices();
  const double edge = m.mean_edge_length;
  // a disc, a lone vertex and a patch of two rings around another vertex
  RI::Segmentation_output seg;
  seg.relief.assign(n, 0);
  std::vector<char> patch(n, 0), disc(n, 0);
  for(std::size_t i = 0; i < n; ++i)
    disc[i] = std::hypot(m.points[i].x(), m.points[i].y()) < 0.3;
  const std::size_t lone = nearest_vertex(m, 0.7, 0.7);
  patch[nearest_vertex(m, -0.7, 0.7)] = 1;
  patch = RI::dilate(m, patch, 2);
  for(std::size_t i = 0; i < n; ++i)
    seg.relief[i] = disc[i] || patch[i] || i == lone;
  const auto count_of = [&](const RI::Segmentation_output& s, const std::vector<char>& part) {
    std::size_t k = 0;
    for(std::size_t i = 0; i < n; ++i)
      k += s.relief[i] && part[i];
    return k;
  };
  const std::size_t disc_size = std::size_t(std::count(disc.begin(), disc.end(), 1));
  const std::size_t patch_size = std::size_t(std::count(patch.begin(), patch.end(), 1));
  seg.number_of_relief = disc_size + patch_size + 1;
  // crests of a detail 6 edges long cover about 7 edge lengths squared: the
  // lone vertex (about 0.9) goes, the two rings (about 16) stay
  RI::Segmentation_output six = seg;
  RI::drop_regions_within_detail(m, 6. * edge, six);
  EXPECT_FALSE(six.relief[lone]);
  EXPECT_EQ(count_of(six, patch), patch_size);
  EXPECT_EQ(count_of(six, disc), disc_size);
  EXPECT_EQ(six.number_of_relief, disc_size + patch_size);
  // at 12 edges (about 28) the two rings go too
  RI::Segmentation_output twelve = seg;
  RI::drop_regions_within_detail(m, 12. * edge, twelve);
  EXPECT_EQ(count_of(twelve, patch), 0u);
  EXPECT_EQ(twelve.number_of_relief, disc_size);
  // without detail nothing is dropped
  RI::Segmentation_output none = seg;
  RI::drop_regions_within_detail(m, 0., none);
  EXPECT_EQ(none.number_of_relief, seg.number_of_relief);
  EXPECT_TRUE(none.relief[lone]);
}

TEST(ScanInput, EnclosedHolesNoWiderThanACrestOfTheDetailAreFilled)
{
  namespace RI = CGAL::Relief::internal;
  const RS::Ground_truth g = RS::generate(RS::labelled_case(RS::Base::plane, RS::Shape::none, false, 100));
  // beside the patch a tiny closed shell of its own, which no relief touches
  Mesh with_shell = g.mesh;
  const std::size_t patch_vertices = num_vertices(g.mesh);
  CGAL::make_tetrahedron(RS::Point(-0.5, -0.5, 1.), RS::Point(-0.49, -0.5, 1.), RS::Point(-0.5, -0.49, 1.),
                         RS::Point(-0.5, -0.5, 1.01), with_shell);
  const RI::Mesh_context<Mesh> context(with_shell, get(CGAL::vertex_point, with_shell));
  const RI::Mesh_arrays& m = context.arrays;
  const std::size_t n = m.number_of_vertices();
  ASSERT_EQ(n, patch_vertices + 4);
  const double edge = m.mean_edge_length;
  // a disc with a hole of one vertex and a hole of two rings around another
  // vertex, and a strip along the boundary with a notch of one boundary vertex
  RI::Segmentation_output seg;
  seg.relief.assign(n, 0);
  const std::size_t lone = nearest_vertex(m, 0.1, 0.);
  std::vector<char> patch(n, 0);
  patch[nearest_vertex(m, -0.1, 0.05)] = 1;
  patch = RI::dilate(m, patch, 2);
  const std::size_t notch = nearest_vertex(m, 1., 0.);
  ASSERT_TRUE(m.on_border[notch]);
  for(std::size_t i = 0; i < n; ++i)
  {
    const bool disc = std::hypot(m.points[i].x(), m.points[i].y()) < 0.3;
    const bool strip = m.points[i].x() > 0.9;
    seg.relief[i] = (disc && !patch[i] && i != lone) || (strip && i != notch);
  }
  seg.number_of_relief = std::size_t(std::count(seg.relief.begin(), seg.relief.end(), 1));
  const std::size_t patch_size = std::size_t(std::count(patch.begin(), patch.end(), 1));
  // crests of a detail 6 edges long cover about 7 edge lengths squared: the
  // hole of one vertex (about 0.9) is filled, that of two rings (about 16) and
  // the notch on the boundary stay
  RI::Segmentation_output six = seg;
  RI::fill_holes_within_detail(m, 6. * edge, six);
  EXPECT_TRUE(six.relief[lone]);
  EXPECT_FALSE(six.relief[notch]);
  for(std::size_t i = 0; i < n; ++i)
    if(patch[i])
      EXPECT_FALSE(six.relief[i]);
  EXPECT_EQ(six.number_of_relief, seg.number_of_relief + 1);
  // at 12 edges (about 28) the hole of two rings is filled too, the notch stays
  RI::Segmentation_output twelve = seg;
  RI::fill_holes_within_detail(m, 12. * edge, twelve);
  EXPECT_FALSE(twelve.relief[notch]);
  EXPECT_EQ(twelve.number_of_relief, seg.number_of_relief + 1 + patch_size);
  for(std::size_t i = patch_vertices; i < n; ++i)
    EXPECT_FALSE(twelve.relief[i]);
  // without detail nothing is filled
  RI::Segmentation_output none = seg;
  RI::fill_holes_within_detail(m, 0., none);
  EXPECT_EQ(none.number_of_relief, seg.number_of_relief);
  EXPECT_FALSE(none.relief[lone]);
}

TEST(ScanInput, GivenDetailScaleIsKept)
{
  // the automatic choice may move to a finer scale after the fact; a given one never moves
  const RS::Ground_truth g = RS::generate(RS::labelled_case(RS::Base::plane, RS::Shape::disc, false, 60, 0., false, 0.03));
  const auto automatic = CGAL::Relief::extract_relief(g.mesh);
  ASSERT_TRUE(automatic.success) << automatic.message;
  ASSERT_GT(automatic.detail_scale, 0.);
  const double given_scale = 1.5 * automatic.detail_scale;
  const auto given = CGAL::Relief::extract_relief(g.mesh, RP::detail_scale(given_scale));
  ASSERT_TRUE(given.success) << given.message;
  EXPECT_EQ(given.detail_scale, given_scale);
  EXPECT_GT(given.number_of_relief_vertices, 0u);
}

TEST(ScanInput, DetailScaleAtTheSmoothingScaleIsRefused)
{
  // a low-pass at the smoothing's own cut-off would take the relief away with the detail
  const RS::Ground_truth g = RS::generate(RS::labelled_case(RS::Base::plane, RS::Shape::disc, false, 30));
  const auto at = CGAL::Relief::extract_relief(g.mesh, RP::smoothing_scale(0.5, RP::detail_scale(0.5)));
  EXPECT_FALSE(at.success);
  EXPECT_NE(at.message.find("detail scale (0.5) must be smaller than the smoothing scale (0.5)"), std::string::npos)
    << at.message;
  const auto below = CGAL::Relief::extract_relief(g.mesh, RP::smoothing_scale(0.5, RP::detail_scale(0.2)));
  ASSERT_TRUE(below.success) << below.message;
  EXPECT_EQ(below.detail_scale, 0.2);
  EXPECT_EQ(below.smoothing_scale, 0.5);
}

TEST(ScanInput, ScalesTheMeshCannotCarryAreRefused)
{
  // below two edge lengths nothing is filtered; far above, eq. (1)'s data
  // weight vanishes in double precision: both are refused with the reason
  // instead of a singular factorization
  const RS::Ground_truth g = RS::generate(RS::labelled_case(RS::Base::plane, RS::Shape::disc, false, 30));
  for(double tiny : {1e-300, 1e-5})
  {
    const auto smoothing = CGAL::Relief::extract_relief(g.mesh, RP::smoothing_scale(tiny));
    EXPECT_FALSE(smoothing.success);
    EXPECT_NE(smoothing.message.find("the smoothing scale ("), std::string::npos) << smoothing.message;
    EXPECT_NE(smoothing.message.find("below two mean edge lengths"), std::string::npos) << smoothing.message;
    const auto detail = CGAL::Relief::extract_relief(g.mesh, RP::detail_scale(tiny));
    EXPECT_FALSE(detail.success);
    EXPECT_NE(detail.message.find("the detail scale"), std::string::npos) << detail.message;
    EXPECT_NE(detail.message.find("below two mean edge lengths"), std::string::npos) << detail.message;
  }
  const auto huge = CGAL::Relief::extract_relief(g.mesh, RP::smoothing_scale(1e300));
  EXPECT_FALSE(huge.success);
  EXPECT_NE(huge.message.find("would vanish in double precision"), std::string::npos) << huge.message;
  // the stage on its own refuses the same
  Mesh mesh = g.mesh;
  auto normals = mesh.add_property_map<Mesh::Vertex_index, RS::Vector>("v:smoothed_normal").first;
  const auto stage = CGAL::Relief::smooth_normals(mesh, normals, RP::smoothing_scale(1e-300));
  EXPECT_FALSE(stage.success);
  EXPECT_NE(stage.message.find("below two mean edge lengths"), std::string::npos) << stage.message;
  // 0, which removes no detail, is not a scale to refuse
  EXPECT_TRUE(CGAL::Relief::extract_relief(g.mesh, RP::detail_scale(0.)).success);
}

TEST(ScanInput, FinerRunThatLosesAReliefIsNotKept)
{
  // At 22,500 vertices under random texture the next finer detail scale's run
  // stands out more clearly for having lost a relief (IoU 0.76, 3 of 4 found,
  // base error 19% when it was kept)
  expect_at_the_scan_bar(RS::labelled_case(RS::Base::plane, RS::Shape::several, true, 150, 0.15, true, 0.), 4);
}

TEST(ScanInput, WideDomesStandOutWhereTheMixtureDoesNotSeparate)
{
  // At 22,500 vertices under periodic texture the domes' slopes pull the
  // mixture's relief mean within 4 background deviations: the relief was lost
  // (IoU 0, base error 33%) although its tops stand 10 to 26 robust deviations
  // of all the heights out
  expect_at_the_scan_bar(RS::labelled_case(RS::Base::sphere, RS::Shape::domes, true, 150, 0.15, false, 0.), 1);
}

TEST(ScanInput, BaseUnderDomesSideBySideFollowsTheirHiddenFoot)
{
  // At 22,500 vertices under periodic texture the region's rim lay on the
  // domes' feet, which the texture hides, and the surface fitted around it bent
  // the base down under all of them (IoU 0.886, base error 12.8%) until the
  // region grew with the foot and was refilled
  expect_at_the_scan_bar(RS::labelled_case(RS::Base::waves, RS::Shape::domes, true, 150, 0.15, false, 0.), 1);
  // at 40,000 vertices under noise the base moved little between two refills
  // and then more again: stopping there left it at 8.9% (IoU 0.927)
  expect_at_the_scan_bar(RS::labelled_case(RS::Base::saddle, RS::Shape::domes, true, 200, 0., false, 0.03), 1);
}

TEST(ScanInput, SeveralReliefsGetOneComponentEach)
{
  const Scan_quality q = run_scan_case(scan_case(RS::Base::cylinder, RS::Shape::several, 0., false, 0.));
  EXPECT_EQ(q.components.found, 4);
  EXPECT_EQ(q.components.spurious, 0);
  ASSERT_EQ(q.result.components.size(), 4u);
  std::size_t labelled = 0;
  for(std::size_t k = 0; k < q.result.components.size(); ++k)
  {
    const auto& c = q.result.components[k];
    EXPECT_EQ(c.id, int(k) + 1);
    if(k > 0)
      EXPECT_LE(c.number_of_vertices, q.result.components[k - 1].number_of_vertices);
    EXPECT_GT(c.area, 0.);
    EXPECT_NEAR(c.max_height, 0.08, 0.08 * 0.35); // the dome is 0.7 high, the others 1
    EXPECT_FALSE(c.touches_boundary);
    labelled += c.number_of_vertices;
  }
  EXPECT_EQ(labelled, q.result.number_of_relief_vertices);
  for(std::size_t i = 0; i < q.result.is_relief.size(); ++i)
    EXPECT_EQ(q.result.is_relief[i], q.result.component_ids[i] > 0);
}

TEST(ScanInput, ClosedSphereWithSixReliefsNeedsNoOption)
{
  // the foundation's bars, raised and lowered (measured 1.05% and 1.46%)
  for(bool lowered : {false, true})
  {
    const Scan_quality q =
      run_scan_case(scan_case(RS::Base::closed_sphere, RS::Shape::several, 0., false, 0., lowered));
    EXPECT_TRUE(q.result.anchored_on_background_patch);
    EXPECT_EQ(q.components.found, 6);
    EXPECT_EQ(q.components.spurious, 0);
    EXPECT_GE(q.iou, 0.97);
    EXPECT_LE(q.base_error, 0.03) << (lowered ? "lowered" : "raised");
  }
}

TEST(ScanInput, TexturedAndNoisyClosedSpheres)
{
  // the smoothing refill alone sank the base under every relief (11.9% and
  // 9.1% of the relief's height): it now fills the offset from the sphere
  // fitted around each part of its region
  for(const RS::Case& c : {scan_case(RS::Base::closed_sphere, RS::Shape::several, 0.15, true, 0.),
                           scan_case(RS::Base::closed_sphere, RS::Shape::several, 0., false, 0.03)})
  {
    const Scan_quality q = run_scan_case(c);
    EXPECT_GT(q.result.detail_scale, 0.) << c.label();
    EXPECT_EQ(q.components.found, 6) << c.label();
    EXPECT_EQ(q.components.spurious, 0) << c.label();
    EXPECT_GE(q.iou, 0.95) << c.label();
    EXPECT_LE(q.base_error, 0.05) << c.label();
  }
}

TEST(ScanInput, NoReliefIsAValidAnswer)
{
  for(const RS::Case& c : {scan_case(RS::Base::plane, RS::Shape::none, 0., false, 0.),
                           scan_case(RS::Base::plane, RS::Shape::none, 0., false, 0.03),
                           scan_case(RS::Base::saddle, RS::Shape::none, 0.15, true, 0.),
                           // the base's own error is smooth, not Gaussian: a patch of it stands
                           // 7 robust deviations of all the heights out
                           scan_case(RS::Base::saddle, RS::Shape::none, 0., false, 0.),
                           scan_case(RS::Base::closed_sphere, RS::Shape::none, 0., false, 0.),
                           // the refill's region must not swallow a closed part chasing the noise
                           scan_case(RS::Base::closed_sphere, RS::Shape::none, 0., false, 0.03),
                           // nor its rounds turn to the other side of the base, where the texture
                           // left a spurious bump
                           scan_case(RS::Base::closed_sphere, RS::Shape::none, 0.15, true, 0.)})
  {
    const Scan_quality q = run_scan_case(c);
    EXPECT_EQ(q.result.number_of_relief_vertices, 0u) << c.label();
    EXPECT_TRUE(q.result.components.empty()) << c.label();
    EXPECT_FALSE(std::isfinite(q.result.threshold)) << c.label();
  }
}

TEST(ScanInput, ReliefCutByTheBoundaryIsFoundAndWarnedAbout)
{
  // On the cylinder the cut top is curved: no reliable normal on the boundary
  // frees it, the first base is pinned to it, and the moat this leaves around
  // the relief carries more height mass than the relief itself.
  for(RS::Base b : {RS::Base::plane, RS::Base::cylinder})
  {
    const RS::Case c = scan_case(b, RS::Shape::edge, 0., false, 0.);
    const Scan_quality q = run_scan_case(c);
    EXPECT_GE(q.iou, 0.97) << c.label();
    ASSERT_EQ(q.result.components.size(), 1u) << c.label();
    EXPECT_TRUE(q.result.components[0].touches_boundary) << c.label();
    EXPECT_EQ(q.result.confidence, CGAL::Relief::Extraction_confidence::low) << c.label();
    ASSERT_FALSE(q.result.warnings.empty()) << c.label();
    EXPECT_NE(q.result.warnings[0].find("boundary"), std::string::npos) << c.label();
  }
}

TEST(ScanInput, HighReliefWithoutClearBaseHasLowConfidence)
{
  Mesh mesh;
  if(const std::string skip = read_real_mesh("mountain.obj", mesh); !skip.empty())
    GTEST_SKIP() << skip;
  const auto r = CGAL::Relief::extract_relief(mesh);
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_EQ(r.confidence, CGAL::Relief::Extraction_confidence::low);
  EXPECT_FALSE(r.warnings.empty());
  for(double h : r.heights)
    ASSERT_TRUE(std::isfinite(h));
}

TEST(ScanInput, SurfaceCoveredWithReliefIsNotCalledReliefFree)
{
  // the toppings cover the pizza: 5% of its normals follow the smoothed surface,
  // and no relief stands out of a background that is not there
  Mesh mesh;
  if(const std::string skip = read_real_mesh("pizza.obj", mesh); !skip.empty())
    GTEST_SKIP() << skip;
  const auto r = CGAL::Relief::extract_relief(mesh);
  ASSERT_TRUE(r.success) << r.message;
  // found relief, or an empty answer that says it rests on no background
  EXPECT_TRUE(r.number_of_relief_vertices > 0 || r.confidence == CGAL::Relief::Extraction_confidence::low);
  if(r.number_of_relief_vertices == 0)
  {
    ASSERT_EQ(r.warnings.size(), 1u);
    EXPECT_NE(r.warnings.front().find("no clear base"), std::string::npos) << r.warnings.front();
  }
  for(double h : r.heights)
    ASSERT_TRUE(std::isfinite(h));
}

TEST(ScanInput, ClosedRoundedCubeFindsTheBumpOfEveryFace)
{
  // At the default smoothing scale (half the diagonal) the smoothed cube is a
  // blob and nothing stands out; the scale is lowered until the six bumps do.
  Mesh mesh;
  if(const std::string skip = read_real_mesh("bumpy-cube.obj", mesh); !skip.empty())
    GTEST_SKIP() << skip;
  const auto r = CGAL::Relief::extract_relief(mesh);
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_TRUE(r.anchored_on_background_patch);
  const CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(mesh);
  const double diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                    CGAL::square(box.zmax() - box.zmin()));
  EXPECT_LT(r.smoothing_scale, 0.5 * diagonal);
  ASSERT_EQ(r.components.size(), 6u);
  // one bump on each side of the cube, centred on its axis
  std::set<int> sides;
  for(const auto& c : r.components)
  {
    const RS::Vector centre = 0.5 * ((c.bbox_min - CGAL::ORIGIN) + (c.bbox_max - CGAL::ORIGIN));
    int axis = 0;
    for(int k = 1; k < 3; ++k)
      if(std::abs(centre[k]) > std::abs(centre[axis]))
        axis = k;
    sides.insert(centre[axis] > 0. ? axis : axis + 3);
    EXPECT_GT(std::abs(centre[axis]), 0.4 * box.xmax()) << "component " << c.id;
    EXPECT_GT(c.max_height, 0.1 * box.xmax()) << "component " << c.id;
  }
  EXPECT_EQ(sides.size(), 6u);
  for(double h : r.heights)
    ASSERT_TRUE(std::isfinite(h));
  // the lowering stops above a given detail scale: detail is finer than relief
  const double detail = 1.05 * r.smoothing_scale; // below the default, above where the lowering went
  const auto with_detail = CGAL::Relief::extract_relief(mesh, RP::detail_scale(detail));
  ASSERT_TRUE(with_detail.success) << with_detail.message;
  EXPECT_EQ(with_detail.detail_scale, detail);
  EXPECT_GT(with_detail.smoothing_scale, detail);
}

TEST(ScanInput, RegionOfInterestLimitsTheWork)
{
  const RS::Ground_truth g = RS::generate(scan_case(RS::Base::closed_sphere, RS::Shape::several, 0., false, 0.));
  // a cap around the +z disc (angular radius 0.55 with its slope), well inside the others
  Mesh mesh = g.mesh;
  auto in_roi = mesh.add_property_map<V, bool>("v:roi", false).first;
  for(V v : mesh.vertices())
    in_roi[v] = mesh.point(v).z() > std::cos(0.9);
  const auto r = CGAL::Relief::extract_relief(mesh, RP::region_of_interest_map(in_roi));
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_FALSE(r.anchored_on_background_patch);
  ASSERT_EQ(r.components.size(), 1u);
  std::vector<int> truth(g.label.size(), 0);
  for(V v : mesh.vertices())
  {
    if(!in_roi[v])
    {
      EXPECT_FALSE(r.is_relief[v]);
      EXPECT_EQ(r.heights[v], 0.);
      EXPECT_EQ(r.base_points[v], mesh.point(v));
    }
    else
      truth[v] = g.label[v];
  }
  // measured 0.89: a cap of 100 degrees is far from a height field over its base
  EXPECT_GE(RS::label_iou(r.is_relief, truth), 0.85);
}

TEST(ExtractRelief, ReportsNonFiniteInput)
{
  Mesh m = make({RS::Base::plane, RS::Shape::disc, false, false}).mesh;
  m.point(V(10)) = RS::Point(std::nan(""), 0., 0.);
  const auto r = CGAL::Relief::extract_relief(m);
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.message.find("finite"), std::string::npos);
}

class Real_mesh : public testing::TestWithParam<std::string>
{
};

TEST_P(Real_mesh, HeightFieldWithFlatBase)
{
  Mesh mesh;
  if(const std::string skip = read_real_mesh(GetParam(), mesh); !skip.empty())
    GTEST_SKIP() << skip;
  const RS::Flat_base_truth<Mesh> t(mesh);
  const auto r = CGAL::Relief::extract_relief(mesh);
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_EQ(r.orientation, CGAL::Relief::Relief_orientation::raised);
  EXPECT_GE(RS::label_iou(r.is_relief, t.truth), 0.97);
  EXPECT_LE(RS::base_rms_error(t.plane, r.base_points, t.truth), 0.03 * t.zmax);
}

INSTANTIATE_TEST_SUITE_P(SharedData, Real_mesh, testing::Values("bumpy_plane.off", "dragon_relief_256.off"),
                         [](const testing::TestParamInfo<std::string>& i) {
                           return i.param.substr(0, i.param.find('.'));
                         });

TEST(ScanInput, WideSmoothReliefOnACoherentSurface)
{
  // The scallop height map at every second sample: over half of the surface is
  // reliable as it is, so the detail scale is not searched at first. Eroded by
  // the default rings (4 here) the reliable set leaves the relief's gentle
  // slopes free and the relief stands out at once. Eroded by 2, as the
  // foundation suite's meshes are, the slopes pin the base inside the relief
  // and nothing stands out: the surface low-passed is then tried and shows it.
  std::string skip;
  const std::string path = real_data_path("modelrelief_scallop.sfp", skip);
  if(!skip.empty())
    GTEST_SKIP() << skip;
  const Mesh mesh = RS::height_map_mesh(path, 512, 512, 100. / 511., 2);
  ASSERT_EQ(mesh.number_of_vertices(), 256u * 256u);
  const RS::Flat_base_truth<Mesh> t(mesh);
  for(int rings : {-1, 2})
  {
    const auto r = rings < 0 ? CGAL::Relief::extract_relief(mesh)
                             : CGAL::Relief::extract_relief(
                                 mesh, RP::reliable_erosion_rings(rings, RP::region_dilation_rings(rings)));
    ASSERT_TRUE(r.success) << r.message;
    if(rings > 0)
      EXPECT_GT(r.detail_scale, 0.);
    ASSERT_EQ(r.components.size(), 1u) << rings;
    EXPECT_GE(RS::label_iou(r.is_relief, t.truth), 0.97) << rings;
    EXPECT_LE(RS::base_rms_error(t.plane, r.base_points, t.truth), 0.03 * t.zmax) << rings;
  }
}

TEST(HeightMap, RefusesAFileOfAnotherSize)
{
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "relief_test_height_map.sfp";
  {
    // little-endian, whatever the machine
    std::ofstream out(file, std::ios::binary);
    for(float value : {0.f, 1.f, 2.f, 3.f, 4.f, 5.f})
    {
      std::uint32_t bits;
      std::memcpy(&bits, &value, sizeof bits);
      for(int k = 0; k < 4; ++k)
        out.put(char((bits >> (8 * k)) & 0xffu));
    }
  }
  EXPECT_THROW(RS::height_map_mesh(file.string(), 3, 3, 1.), std::runtime_error);
  const Mesh m = RS::height_map_mesh(file.string(), 3, 2, 0.5);
  EXPECT_EQ(m.number_of_vertices(), 6u);
  EXPECT_EQ(m.number_of_faces(), 4u);
  EXPECT_EQ(m.point(V(5)), RS::Point(1., 0.5, 5.));
  EXPECT_THROW(RS::height_map_mesh(file.string(), 3, 2, 0.5, 2), std::runtime_error);
  std::filesystem::remove(file);
}

namespace {

// Either a result with finite values everywhere, or a failure that says why.
void expect_finite_or_refused(const Mesh& m, const std::string& what)
{
  const auto r = CGAL::Relief::extract_relief(m);
  if(!r.success)
  {
    EXPECT_FALSE(r.message.empty()) << what;
    return;
  }
  for(std::size_t i = 0; i < r.heights.size(); ++i)
  {
    ASSERT_TRUE(std::isfinite(r.heights[i])) << what << " vertex " << i;
    ASSERT_TRUE(std::isfinite(r.base_points[i].x()) && std::isfinite(r.base_points[i].y()) &&
                std::isfinite(r.base_points[i].z()))
      << what << " vertex " << i;
  }
}

} // namespace

TEST(ExtractRelief, NumericalStress)
{
  const RS::Ground_truth g = make({RS::Base::sphere, RS::Shape::disc, false, true});
  for(double s : {1e8, 1e-8})
  {
    Mesh m = g.mesh;
    for(V v : m.vertices())
      m.point(v) = CGAL::ORIGIN + s * (m.point(v) - CGAL::ORIGIN);
    expect_finite_or_refused(m, "scale " + std::to_string(s));
  }
  {
    Mesh m = g.mesh; // far from the origin: 1e8 offset, unit-size features
    for(V v : m.vertices())
      m.point(v) = m.point(v) + RS::Vector(1e8, -1e8, 1e8);
    expect_finite_or_refused(m, "offset 1e8");
  }
  {
    Mesh m = g.mesh; // thin triangles: one direction squeezed 1000 times
    for(V v : m.vertices())
      m.point(v) = RS::Point(m.point(v).x(), 1e-3 * m.point(v).y(), m.point(v).z());
    expect_finite_or_refused(m, "thin triangles");
  }
  {
    Mesh fan; // one vertex of valence 2,000
    const int n = 2000;
    const V centre = fan.add_vertex(RS::Point(0, 0, 0.05));
    std::vector<V> rim;
    for(int i = 0; i < n; ++i)
      rim.push_back(fan.add_vertex(RS::Point(std::cos(2 * M_PI * i / n), std::sin(2 * M_PI * i / n), 0.)));
    for(int i = 0; i < n; ++i)
      fan.add_face(centre, rim[std::size_t(i)], rim[std::size_t((i + 1) % n)]);
    expect_finite_or_refused(fan, "extreme valence");
  }
}
