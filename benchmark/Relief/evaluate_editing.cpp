// Copyright (c) 2026 CGAL Relief contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Quality of relief editing (Section 4.1) on the synthetic suite: every base of
// plane, cylinder, sphere, saddle with every relief of disc, ring, strokes, domes,
// translated, rotated (the exact turn, and the turn that keeps edge lengths) and
// scaled. Prints a Markdown table and, per edit, the targets it misses; exit 1
// when an edit misses one, except the two a turn cannot meet together: the exact
// turn's edge SD and the length-keeping turn's exact error (see the manual).

//
//   evaluate_editing [--resolution N] [--filter TEXT] [--iterations K] [--true-base] [--save DIR]

#include <CGAL/Relief/edit_relief.h>
#include <CGAL/Relief/measure_relief_distortion.h>

#include "synthetic/edit_cases.h"

#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace RS = Relief_synthetic;
namespace RP = CGAL::Relief::parameters;

struct Totals
{
  double sd = 0., angle = 0., height = 0., vacated = 0., exact = 0., exact_sd = 0.;
  int runs = 0, valid = 0, failed = 0;
};

int main(int argc, char** argv)
{
  int resolution = 100, iterations = 2;
  bool true_base = false;
  std::string filter, save;
  for(int i = 1; i < argc; ++i)
  {
    if(!std::strcmp(argv[i], "--resolution") && i + 1 < argc)
      resolution = std::atoi(argv[++i]);
    else if(!std::strcmp(argv[i], "--filter") && i + 1 < argc)
      filter = argv[++i];
    else if(!std::strcmp(argv[i], "--iterations") && i + 1 < argc)
      iterations = std::atoi(argv[++i]);
    else if(!std::strcmp(argv[i], "--true-base"))
      true_base = true;
    else if(!std::strcmp(argv[i], "--save") && i + 1 < argc)
      save = argv[++i];
    else
    {
      std::fprintf(stderr, "usage: evaluate_editing [--resolution N] [--filter TEXT] [--iterations K] [--true-base] [--save DIR]\n");
      return 2;
    }
  }
  std::printf("| case | edit | moved vertices | steps | edge SD | exact edit's edge SD | angle RMS (deg) | height err | vacated | exact err | valid | move ms | compose ms |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  const RS::Edit_operation operations[] = {RS::Edit_operation::translate, RS::Edit_operation::rotate,
                                           RS::Edit_operation::rotate_keeping_lengths, RS::Edit_operation::scale};
  Totals totals[4];
  const RS::Base bases[] = {RS::Base::plane, RS::Base::cylinder, RS::Base::sphere, RS::Base::saddle};
  const RS::Shape shapes[] = {RS::Shape::disc, RS::Shape::ring, RS::Shape::strokes, RS::Shape::domes};
  for(RS::Base b : bases)
    for(RS::Shape s : shapes)
    {
      const RS::Case c = RS::labelled_case(b, s, false, resolution);
      if(!filter.empty() && c.label().find(filter) == std::string::npos)
        continue;
      const RS::Edit_case e = RS::make_edit_case(c);
      RS::Mesh labelled = e.mesh;
      auto relief_map = labelled.add_property_map<RS::Mesh::Vertex_index, bool>("v:relief", false).first;
      auto base_map = labelled.add_property_map<RS::Mesh::Vertex_index, RS::Point>("v:base").first;
      for(auto v : labelled.vertices())
      {
        relief_map[v] = e.is_relief[v.idx()];
        base_map[v] = true_base ? e.true_base[v.idx()] : e.base[v.idx()];
      }
      for(RS::Edit_operation op : operations)
      {
        CGAL::Relief::Relief_editor<RS::Mesh> editor(
          labelled, relief_map, RP::constraint_iterations(iterations, RP::base_point_map(base_map)));
        Totals& t = totals[int(op)];
        ++t.runs;
        CGAL::Relief::Edit_result moved;
        const RS::Point target = e.base[e.handle.idx()] + e.translation;
        if(!editor.is_valid())
        {
          moved.success = false;
          moved.message = editor.error();
        }
        else if(op == RS::Edit_operation::translate)
          moved = editor.translate(e.handle, target);
        else if(RS::is_turn(op))
          moved = editor.rotate(e.handle, e.angle, op == RS::Edit_operation::rotate_keeping_lengths);
        else
          moved = editor.scale(e.handle, e.factor);
        RS::Mesh out;
        CGAL::Relief::Edit_result composed = moved.success ? editor.compose(out) : moved;
        if(!composed.success)
        {
          ++t.failed;
          std::printf("| %s | %s | - | - | - | - | - | - | - | - | FAILED: %s | - | - |\n", c.label().c_str(),
                      RS::name(op).c_str(), composed.message.c_str());
          continue;
        }
        const CGAL::Relief::Relief_distortion d =
          CGAL::Relief::measure_relief_distortion(labelled, out, composed.source, relief_map, RP::base_point_map(base_map));
        // the exact answer, where the base unrolls onto a plane
        double exact = -1., exact_sd = -1.;
        double u0, v0, h0;
        // the handle's foot (along the normal) is the unrolled position of the handle itself
        if(RS::unrolled(b, e.mesh.point(e.handle), u0, v0, h0))
        {
          double du = 0., dv = 0., angle = 0., factor = 1.;
          if(op == RS::Edit_operation::translate)
          {
            // the handle's foot goes to the projection of the target on the base
            double ut, vt, ht;
            RS::unrolled(b, target, ut, vt, ht);
            du = ut - u0;
            dv = vt - v0;
          }
          else if(RS::is_turn(op))
            angle = e.angle;
          else
            factor = e.factor;
          double sq = 0.;
          std::size_t n = 0;
          std::vector<long> image(e.mesh.number_of_vertices(), -1);
          for(std::size_t j = 0; j < composed.source.size(); ++j)
            if(composed.source[j] >= 0)
              image[std::size_t(composed.source[j])] = long(j);
          for(auto v : e.mesh.vertices())
            if(e.is_relief[v.idx()] && image[v.idx()] >= 0)
            {
              const RS::Point want = RS::exact_image(b, e.mesh.point(v), du, dv, u0, v0, angle, factor);
              sq += CGAL::squared_distance(want, out.point(RS::Mesh::Vertex_index(RS::Mesh::size_type(image[v.idx()]))));
              ++n;
            }
          exact = std::sqrt(sq / double(std::max<std::size_t>(n, 1))) / (d.relief_height * factor);
          // the edge-length spread of the exact edit itself: on a cylinder, turning a
          // relief stretches it by up to height / radius across the axis
          std::vector<double> ratios;
          for(auto h : e.mesh.halfedges())
          {
            const auto a = e.mesh.source(h), z = e.mesh.target(h);
            if(a < z && e.is_relief[a.idx()] && e.is_relief[z.idx()])
              ratios.push_back(std::sqrt(CGAL::squared_distance(
                                 RS::exact_image(b, e.mesh.point(a), du, dv, u0, v0, angle, factor),
                                 RS::exact_image(b, e.mesh.point(z), du, dv, u0, v0, angle, factor))) /
                               std::sqrt(CGAL::squared_distance(e.mesh.point(a), e.mesh.point(z))));
          }
          double mean = 0., var = 0.;
          for(double r : ratios)
            mean += r / double(ratios.size());
          for(double r : ratios)
            var += (r / mean - 1.) * (r / mean - 1.) / double(ratios.size());
          exact_sd = std::sqrt(var);
          t.exact_sd = std::max(t.exact_sd, exact_sd);
          t.exact = std::max(t.exact, exact);
        }
        t.sd = std::max(t.sd, d.edge_length_ratio_sd);
        t.angle = std::max(t.angle, d.rms_angle_error_degrees);
        t.height = std::max(t.height, d.height_error);
        t.vacated = std::max(t.vacated, d.vacated_height);
        t.valid += d.valid() ? 1 : 0;
        char exact_text[32] = "-", exact_sd_text[32] = "-";
        if(exact >= 0.)
        {
          std::snprintf(exact_text, sizeof exact_text, "%.2f%%", 100. * exact);
          std::snprintf(exact_sd_text, sizeof exact_sd_text, "%.4f", exact_sd);
        }
        std::string validity = d.valid() ? "yes" : "NO";
        if(!d.valid())
          validity += std::string(d.manifold ? "" : " non-manifold") + (d.self_intersects ? " self-intersecting" : "") +
                      (d.boundary_unchanged ? "" : " boundary") + (d.every_relief_vertex_once ? "" : " correspondence") +
                      (d.far_background_moved ? " far-background" : "");
        std::printf("| %s | %s | %zu | %zu | %.4f | %s | %.2f | %.2f%% | %.2f%% | %s | %s | %.1f | %.1f |\n",
                    c.label().c_str(), RS::name(op).c_str(), editor.number_of_moving_vertices(), moved.steps,
                    d.edge_length_ratio_sd, exact_sd_text, d.rms_angle_error_degrees, 100. * d.height_error, 100. * d.vacated_height,
                    exact_text, validity.c_str(), 1000. * moved.move_seconds, 1000. * composed.compose_seconds);
        std::fflush(stdout);
        if(!save.empty())
        {
          const std::string stem = save + "/" + RS::name(b) + "_" + RS::name(s) + "_" + RS::name(op);
          CGAL::IO::write_polygon_mesh(stem + ".off", out, CGAL::parameters::stream_precision(10));
        }
      }
    }
  std::printf("\n| edit | runs | failed | valid | max edge SD | max angle RMS | max height err | max vacated | max exact err (plane, cylinder) | max edge SD of the exact edit |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  bool all_met = true;
  std::string verdicts;
  for(int op = 0; op < 4; ++op)
  {
    const Totals& t = totals[op];
    const auto kind = RS::Edit_operation(op);
    std::printf("| %s | %d | %d | %d | %.4f | %.2f | %.2f%% | %.2f%% | %.2f%% | %.4f |\n", RS::name(kind).c_str(), t.runs,
                t.failed, t.valid, t.sd, t.angle, 100. * t.height, 100. * t.vacated, 100. * t.exact, t.exact_sd);
    if(t.runs == 0)
      continue;
    std::string missed, waived;
    const bool sd_waived = kind == RS::Edit_operation::rotate, exact_waived = kind == RS::Edit_operation::rotate_keeping_lengths;
    auto check = [&](bool met, const char* what, bool may_miss) {
      std::string& list = may_miss ? waived : missed;
      if(!met)
        list += std::string(list.empty() ? "" : ", ") + what;
      all_met = all_met && (met || may_miss);
    };
    check(t.failed == 0 && t.valid == t.runs, "all valid", false);
    check(t.sd <= 0.01, "edge SD <= 0.01", sd_waived);
    check(t.height <= 0.02 && t.vacated <= 0.02, "height and vacated <= 2%", false);
    check(t.exact <= 0.02, "exact <= 2%", exact_waived);
    verdicts += "  " + RS::name(kind) + ": " + (missed.empty() ? "met" : "NOT met: " + missed) +
                (waived.empty() ? "" : " (misses " + waived + ", which it is not held to)") + "\n";
  }
  std::printf("\ntargets (edge SD <= 0.01, height and vacated <= 2%%, exact <= 2%%, all valid; the exact turn is\n"
              "not held to the edge SD, the length-keeping turn not to the exact error):\n%s", verdicts.c_str());
  return all_met ? 0 : 1;
}
