// Copyright (c) 2026 CGAL Relief contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Relief editing (Section 4.1): moves that keep the relief's shape and height,
// one valid mesh after the composition, and clear refusals.

#include <CGAL/Relief/edit_relief.h>
#include <CGAL/Relief/measure_relief_distortion.h>

#include "synthetic/edit_cases.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace RS = Relief_synthetic;
namespace RP = CGAL::Relief::parameters;
using Mesh = RS::Mesh;
using V = Mesh::Vertex_index;

namespace {

struct Labelled
{
  RS::Edit_case e;
  Mesh mesh;
  Mesh::Property_map<V, bool> relief;
  Mesh::Property_map<V, RS::Point> base;

  explicit Labelled(RS::Base b, RS::Shape s, int resolution = 70) : e(RS::make_edit_case(RS::labelled_case(b, s, false, resolution)))
  {
    mesh = e.mesh;
    relief = mesh.add_property_map<V, bool>("v:relief", false).first;
    base = mesh.add_property_map<V, RS::Point>("v:base").first;
    for(auto v : mesh.vertices())
    {
      relief[v] = e.is_relief[v.idx()];
      base[v] = e.base[v.idx()];
    }
  }
};

// RMS distance of the moved relief to the exact edit, over the relief height
double exact_error(const Labelled& l, const Mesh& out, const CGAL::Relief::Edit_result& r, double du, double dv,
                   double angle, double factor)
{
  double u0, v0, h0;
  RS::unrolled(l.e.c.base, l.mesh.point(l.e.handle), u0, v0, h0);
  double sq = 0., top = 0.;
  std::size_t n = 0;
  for(std::size_t j = 0; j < r.source.size(); ++j)
  {
    if(r.source[j] < 0 || !l.e.is_relief[std::size_t(r.source[j])])
      continue;
    const RS::Point& p = l.mesh.point(V(Mesh::size_type(r.source[j])));
    double u, v, h;
    RS::unrolled(l.e.c.base, p, u, v, h);
    top = std::max(top, std::abs(h));
    sq += CGAL::squared_distance(RS::exact_image(l.e.c.base, p, du, dv, u0, v0, angle, factor), out.point(V(Mesh::size_type(j))));
    ++n;
  }
  return std::sqrt(sq / double(n)) / (factor * top);
}

} // namespace

TEST(Editing, TranslationOnAPlaneIsExactAndTheMeshValid)
{
  const Labelled l(RS::Base::plane, RS::Shape::disc);
  CGAL::Relief::Relief_editor<Mesh> editor(l.mesh, l.relief, RP::base_point_map(l.base));
  ASSERT_TRUE(editor.is_valid()) << editor.error();
  const RS::Point target = l.mesh.point(l.e.handle) + l.e.translation;
  const auto moved = editor.translate(l.e.handle, target);
  ASSERT_TRUE(moved.success) << moved.message;
  EXPECT_GT(moved.steps, 5u);
  Mesh out;
  const auto r = editor.compose(out);
  ASSERT_TRUE(r.success) << r.message;
  ASSERT_EQ(r.source.size(), out.number_of_vertices());
  ASSERT_EQ(r.is_relief.size(), out.number_of_vertices());
  const auto d = CGAL::Relief::measure_relief_distortion(l.mesh, out, r.source, l.relief, RP::base_point_map(l.base));
  ASSERT_TRUE(d.success) << d.message;
  EXPECT_TRUE(d.valid());
  EXPECT_LT(d.edge_length_ratio_sd, 1e-3);
  EXPECT_LT(d.height_error, 0.005);
  EXPECT_LT(d.vacated_height, 0.005);
  EXPECT_NEAR(d.scale_factor, 1., 1e-3);
  EXPECT_LT(exact_error(l, out, r, l.e.translation.x(), l.e.translation.y(), 0., 1.), 0.01);
}

TEST(Editing, RotationAndScalingOnACylinderKeepTheShape)
{
  const Labelled l(RS::Base::cylinder, RS::Shape::domes);
  {
    CGAL::Relief::Relief_editor<Mesh> editor(l.mesh, l.relief, RP::base_point_map(l.base));
    ASSERT_TRUE(editor.rotate(l.e.handle, M_PI / 9.).success);
    Mesh out;
    const auto r = editor.compose(out);
    ASSERT_TRUE(r.success) << r.message;
    const auto d = CGAL::Relief::measure_relief_distortion(l.mesh, out, r.source, l.relief, RP::base_point_map(l.base));
    EXPECT_TRUE(d.valid());
    EXPECT_LT(d.edge_length_ratio_sd, 0.02);
    EXPECT_LT(d.height_error, 0.02);
    EXPECT_LT(exact_error(l, out, r, 0., 0., M_PI / 9., 1.), 0.03);
  }
  {
    CGAL::Relief::Relief_editor<Mesh> editor(l.mesh, l.relief, RP::base_point_map(l.base));
    ASSERT_TRUE(editor.scale(l.e.handle, l.e.factor).success);
    Mesh out;
    const auto r = editor.compose(out);
    ASSERT_TRUE(r.success) << r.message;
    const auto d = CGAL::Relief::measure_relief_distortion(l.mesh, out, r.source, l.relief, RP::base_point_map(l.base));
    EXPECT_TRUE(d.valid());
    EXPECT_NEAR(d.scale_factor, l.e.factor, 0.01);
    EXPECT_LT(d.edge_length_ratio_sd, 0.01);
    EXPECT_LT(d.height_error, 0.02);
    EXPECT_LT(exact_error(l, out, r, 0., 0., 0., l.e.factor), 0.02);
  }
}

// On a saddle the exact turn (every height kept) stretches the edges above the base
// by height times the difference of the principal curvatures; the length-keeping
// turn must not, and on a plane it must be the rigid turn itself.
TEST(Editing, TurningCanKeepTheEdgeLengths)
{
  const double angle = M_PI / 6.;
  auto turned = [&](const Labelled& l, bool keep_lengths, Mesh& m, CGAL::Relief::Relief_distortion& d) {
    m = l.mesh;
    auto relief = m.property_map<V, bool>("v:relief").first;
    auto base = m.property_map<V, RS::Point>("v:base").first;
    const auto r = CGAL::Relief::rotate_relief(m, relief, l.e.handle, angle,
                                               RP::keep_edge_lengths(keep_lengths, RP::base_point_map(base)));
    ASSERT_TRUE(r.success) << r.message;
    d = CGAL::Relief::measure_relief_distortion(l.mesh, m, r.source, l.relief, RP::base_point_map(l.base));
  };
  {
    const Labelled l(RS::Base::saddle, RS::Shape::disc);
    Mesh rigid, kept;
    CGAL::Relief::Relief_distortion rigid_d, kept_d;
    turned(l, false, rigid, rigid_d);
    turned(l, true, kept, kept_d);
    EXPECT_TRUE(kept_d.valid());
    EXPECT_GT(rigid_d.edge_length_ratio_sd, 0.015);
    EXPECT_LT(kept_d.edge_length_ratio_sd, 0.01);
    EXPECT_LT(kept_d.edge_length_ratio_sd, 0.5 * rigid_d.edge_length_ratio_sd);
    EXPECT_LT(kept_d.height_error, 0.02);
  }
  {
    const Labelled l(RS::Base::plane, RS::Shape::ring);
    Mesh rigid, kept;
    CGAL::Relief::Relief_distortion rigid_d, kept_d;
    turned(l, false, rigid, rigid_d);
    turned(l, true, kept, kept_d);
    ASSERT_EQ(rigid.number_of_vertices(), kept.number_of_vertices());
    double apart = 0.;
    for(auto v : rigid.vertices())
      apart = std::max(apart, std::sqrt(CGAL::squared_distance(rigid.point(v), kept.point(v))));
    EXPECT_LT(apart, 1e-7); // the parameter square is [-1, 1]^2
  }
}

TEST(Editing, ScalingCanKeepTheHeights)
{
  const Labelled l(RS::Base::sphere, RS::Shape::disc);
  Mesh m = l.mesh;
  auto relief = m.property_map<V, bool>("v:relief").first;
  auto base = m.property_map<V, RS::Point>("v:base").first;
  const auto r = CGAL::Relief::scale_relief(m, relief, l.e.handle, 0.8, RP::keep_height(true, RP::base_point_map(base)));
  ASSERT_TRUE(r.success) << r.message;
  ASSERT_EQ(r.source.size(), m.number_of_vertices());
  const auto d =
    CGAL::Relief::measure_relief_distortion(l.mesh, m, r.source, l.relief, RP::keep_height(true, RP::base_point_map(l.base)));
  EXPECT_TRUE(d.valid());
  EXPECT_LT(d.height_error, 0.02); // the same heights as before
  const auto iso = CGAL::Relief::measure_relief_distortion(l.mesh, m, r.source, l.relief, RP::base_point_map(l.base));
  EXPECT_GT(iso.height_error, 0.1); // and not those of an isotropic scaling
}

TEST(Editing, RingMovesWithItsCentreAndLeavesTheBase)
{
  const Labelled l(RS::Base::sphere, RS::Shape::ring);
  Mesh m = l.mesh;
  auto relief = m.property_map<V, bool>("v:relief").first;
  const RS::Point target = l.mesh.point(l.e.handle) + l.e.translation;
  // no base map: the editor fills the base under the labels itself
  const auto r = CGAL::Relief::translate_relief(m, relief, l.e.handle, target);
  ASSERT_TRUE(r.success) << r.message;
  const auto d = CGAL::Relief::measure_relief_distortion(l.mesh, m, r.source, l.relief, RP::base_point_map(l.base));
  EXPECT_TRUE(d.every_relief_vertex_once);
  EXPECT_TRUE(d.valid()) << d.far_background_moved;
  EXPECT_LT(d.vacated_height, 0.02);
  EXPECT_LT(d.edge_length_ratio_sd, 0.01);
  std::size_t relief_out = 0;
  for(bool b : r.is_relief)
    relief_out += b;
  EXPECT_EQ(relief_out, d.relief_vertices);
}

TEST(Editing, EditorAcceptsASequenceOfMovesAndResets)
{
  const Labelled l(RS::Base::plane, RS::Shape::domes);
  CGAL::Relief::Relief_editor<Mesh> editor(l.mesh, l.relief, RP::base_point_map(l.base));
  const RS::Point start = l.mesh.point(l.e.handle);
  const RS::Vector half = l.e.translation / 2.;
  ASSERT_TRUE(editor.translate(l.e.handle, start + half).success);
  ASSERT_TRUE(editor.translate(l.e.handle, start + 2. * half).success);
  // the handle ends on the target, and every relief vertex moved by the same vector
  EXPECT_LT(std::sqrt(CGAL::squared_distance(editor.current_position(l.e.handle), start + l.e.translation)), 1e-6);
  for(auto v : l.mesh.vertices())
  {
    if(l.relief[v])
    {
      ASSERT_LT(std::sqrt(CGAL::squared_distance(editor.current_position(v), l.mesh.point(v) + l.e.translation)), 1e-6);
    }
  }
  // a refused move leaves the relief where it was
  const RS::Point before = editor.current_position(l.e.handle);
  EXPECT_FALSE(editor.translate(l.e.handle, RS::Point(5., 0., 0.)).success);
  EXPECT_EQ(editor.current_position(l.e.handle), before);
  editor.reset();
  EXPECT_LT(std::sqrt(CGAL::squared_distance(editor.current_position(l.e.handle), start)), 1e-9);
}

TEST(Editing, FarFromTheOriginAsAtIt)
{
  // the same edit of the same relief, in place and 1e9 of its sizes away (a scan
  // in the frame of its site): the editor moves the mesh near the origin itself
  const Labelled l(RS::Base::sphere, RS::Shape::disc);
  const RS::Vector far(3e9, -2e9, 1e9);
  Mesh moved = l.mesh;
  auto moved_base = moved.property_map<V, RS::Point>("v:base").first;
  auto moved_relief = moved.property_map<V, bool>("v:relief").first;
  for(auto v : moved.vertices())
  {
    moved.point(v) = moved.point(v) + far;
    moved_base[v] = moved_base[v] + far;
  }
  CGAL::Relief::Relief_editor<Mesh> here(l.mesh, l.relief, RP::base_point_map(l.base));
  CGAL::Relief::Relief_editor<Mesh> there(moved, moved_relief, RP::base_point_map(moved_base));
  ASSERT_TRUE(here.is_valid() && there.is_valid()) << here.error() << there.error();
  const RS::Point target = l.mesh.point(l.e.handle) + l.e.translation;
  ASSERT_TRUE(here.translate(l.e.handle, target).success);
  ASSERT_TRUE(there.translate(l.e.handle, target + far).success);
  ASSERT_TRUE(here.rotate(l.e.handle, 0.4).success);
  ASSERT_TRUE(there.rotate(l.e.handle, 0.4).success);
  Mesh out_here, out_there;
  const auto a = here.compose(out_here), b = there.compose(out_there);
  ASSERT_TRUE(a.success && b.success) << a.message << b.message;
  ASSERT_EQ(a.source, b.source);
  double off = 0.;
  for(auto v : out_here.vertices())
    off = std::max(off, std::sqrt(CGAL::squared_distance(out_there.point(v) - far, out_here.point(v))));
  // the rounding of putting the positions back there, not that of editing there
  // (measured: 0.8 and, editing there, 3.2 times epsilon times the distance)
  EXPECT_LT(off, 2. * std::numeric_limits<double>::epsilon() * std::sqrt(far.squared_length()));
  const auto d = CGAL::Relief::measure_relief_distortion(moved, out_there, b.source, moved_relief,
                                                         RP::base_point_map(moved_base));
  ASSERT_TRUE(d.success) << d.message;
  EXPECT_TRUE(d.valid());
  EXPECT_LT(d.height_error, 0.005);
}

TEST(Editing, BadRequestsAreRefusedAndTheMeshIsKept)
{
  const Labelled l(RS::Base::plane, RS::Shape::disc, 50);
  Mesh m = l.mesh;
  auto relief = m.property_map<V, bool>("v:relief").first;
  V background;
  for(auto v : m.vertices())
    if(!relief[v])
      background = v;
  const std::size_t nv = m.number_of_vertices();
  auto expect_refused = [&](const CGAL::Relief::Edit_result& r, const std::string& words) {
    EXPECT_FALSE(r.success);
    EXPECT_NE(r.message.find(words), std::string::npos) << r.message;
    EXPECT_EQ(m.number_of_vertices(), nv);
  };
  expect_refused(CGAL::Relief::translate_relief(m, relief, background, RS::Point(0, 0, 0)), "not a relief vertex");
  expect_refused(CGAL::Relief::translate_relief(m, relief, l.e.handle, RS::Point(0, 0, 3)), "off the surface");
  expect_refused(CGAL::Relief::translate_relief(m, relief, l.e.handle, RS::Point(0.95, 0, 0)), "mesh boundary");
  expect_refused(CGAL::Relief::scale_relief(m, relief, l.e.handle, 0.), "factor");
  expect_refused(CGAL::Relief::scale_relief(m, relief, l.e.handle, 3.), "mesh boundary");
  expect_refused(CGAL::Relief::rotate_relief(m, relief, l.e.handle, std::nan("")), "not finite");
  for(auto v : m.vertices())
    EXPECT_EQ(m.point(v), l.mesh.point(v));
  auto none = m.add_property_map<V, bool>("v:none", false).first;
  CGAL::Relief::Relief_editor<Mesh> empty(m, none);
  EXPECT_FALSE(empty.is_valid());
  EXPECT_NE(empty.error().find("no relief"), std::string::npos);
  // a relief cut by the boundary cannot move
  const RS::Edit_case edge = RS::make_edit_case(RS::labelled_case(RS::Base::plane, RS::Shape::edge, false, 50));
  Mesh em = edge.mesh;
  auto er = em.add_property_map<V, bool>("v:relief", false).first;
  for(auto v : em.vertices())
    er[v] = edge.is_relief[v.idx()];
  CGAL::Relief::Relief_editor<Mesh> cut(em, er);
  EXPECT_FALSE(cut.is_valid());
  EXPECT_NE(cut.error().find("boundary"), std::string::npos) << cut.error();
}

TEST(Editing, TheExtractingEditorFindsTheReliefItself)
{
  const RS::Ground_truth g = RS::generate(RS::labelled_case(RS::Base::saddle, RS::Shape::domes, false, 60));
  CGAL::Relief::Relief_editor<Mesh> editor(g.mesh, RP::detail_scale(0.));
  ASSERT_TRUE(editor.is_valid()) << editor.error();
  EXPECT_GT(editor.number_of_moving_vertices(), 0u);
  V centre;
  double best = 1e9;
  for(auto v : g.mesh.vertices())
    if(g.label[v.idx()] == 1 && std::abs(g.mesh.point(v).x() + 0.1) + std::abs(g.mesh.point(v).y()) < best)
    {
      best = std::abs(g.mesh.point(v).x() + 0.1) + std::abs(g.mesh.point(v).y());
      centre = v;
    }
  ASSERT_TRUE(editor.rotate(centre, 0.1).success);
  Mesh out;
  const auto r = editor.compose(out);
  EXPECT_TRUE(r.success) << r.message;
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(out));
}
