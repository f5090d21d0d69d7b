// Copyright (c) 2026 CGAL Relief contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Quality of relief extraction on the synthetic suite and, when the folder is
// given, on the real meshes whose true base is z = 0. Prints a Markdown table.
//
//   evaluate_extraction [--resolution N] [--real DIR] [--paper] [--filter TEXT]

#include <CGAL/Relief/extract_relief.h>

#include "synthetic/relief_metrics.h"
#include "synthetic/synthetic_relief.h"

#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <string>

namespace RS = Relief_synthetic;
namespace RP = CGAL::Relief::parameters;

struct Row
{
  std::string name;
  double iou, base_error, seconds;
  std::size_t vertices;
  int rounds;
  bool ok;
};

static void print(const Row& r, double iou_bar, double base_bar)
{
  const bool pass = r.ok && r.iou >= iou_bar && r.base_error <= base_bar;
  std::printf("| %-36s | %7zu | %6.4f | %6.2f%% | %5.2f | %2d | %s |\n", r.name.c_str(), r.vertices, r.iou,
              100. * r.base_error, r.seconds, r.rounds, pass ? "pass" : "FAIL");
  std::fflush(stdout);
}

int main(int argc, char** argv)
{
  int resolution = 150;
  std::string real_dir, filter;
  bool paper = false;
  for(int i = 1; i < argc; ++i)
  {
    if(!std::strcmp(argv[i], "--resolution") && i + 1 < argc)
      resolution = std::atoi(argv[++i]);
    else if(!std::strcmp(argv[i], "--real") && i + 1 < argc)
      real_dir = argv[++i];
    else if(!std::strcmp(argv[i], "--filter") && i + 1 < argc)
      filter = argv[++i];
    else if(!std::strcmp(argv[i], "--paper"))
      paper = true;
    else
    {
      std::fprintf(stderr, "usage: %s [--resolution N] [--real DIR] [--paper] [--filter TEXT]\n", argv[0]);
      return 1;
    }
  }
  const int rounds = paper ? 0 : 12;
  std::printf("| case | vertices | IoU | base error / relief height | seconds | rounds | bar |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  double iou_sum = 0., worst_iou = 1., worst_base = 0.;
  int count = 0, failures = 0;
  for(RS::Base b : RS::all_bases())
    for(RS::Shape s : RS::all_shapes())
      for(int lowered = 0; lowered < 2; ++lowered)
        for(int irregular = 1; irregular >= 0; --irregular)
        {
          RS::Case c;
          c.base = b;
          c.shape = s;
          c.lowered = lowered;
          c.irregular = irregular;
          c.resolution = resolution;
          c.seed = unsigned(std::hash<std::string>()(c.label()) % 100000u); // same case, same mesh, whatever the filter
          if(!filter.empty() && c.label().find(filter) == std::string::npos)
            continue;
          RS::Ground_truth g = RS::generate(c);
          auto r = CGAL::Relief::extract_relief(g.mesh, RP::refinement_iterations(rounds));
          Row row{c.label(), 0., 1., r.times.total(), g.mesh.number_of_vertices(), r.refinement_rounds, r.success};
          if(r.success)
          {
            row.iou = RS::label_iou(r.is_relief, g.label);
            row.base_error = RS::base_rms_error(g.base, r.base_points, g.label) / g.relief_height;
          }
          print(row, 0.97, 0.03);
          ++count;
          iou_sum += row.iou;
          worst_iou = std::min(worst_iou, row.iou);
          worst_base = std::max(worst_base, row.base_error);
          failures += !(row.ok && row.iou >= 0.97 && row.base_error <= 0.03);
        }
  std::printf("\nsynthetic: %d cases, mean IoU %.4f, worst IoU %.4f, worst base error %.2f%%, %d below the bar\n",
              count, count ? iou_sum / count : 0., worst_iou, 100. * worst_base, failures);

  if(!real_dir.empty())
  {
    std::printf("\n| real mesh (truth: z > 0.5%% of max) | vertices | IoU | base error / relief height | seconds | rounds | bar |\n");
    std::printf("|---|---|---|---|---|---|---|\n");
    for(const char* file : {"bumpy_plane.off", "dragon_relief_256.off"})
    {
      RS::Mesh mesh;
      const std::string path = real_dir + "/" + file;
      if(!CGAL::IO::read_polygon_mesh(path, mesh))
      {
        std::printf("| %s | unreadable | | | | | |\n", file);
        continue;
      }
      double zmax = 0.;
      for(auto v : vertices(mesh))
        zmax = std::max(zmax, mesh.point(v).z());
      std::vector<int> truth;
      RS::Mesh plane = mesh;
      for(auto v : vertices(mesh))
      {
        truth.push_back(mesh.point(v).z() > 0.005 * zmax ? 1 : 0);
        const auto& p = mesh.point(v);
        plane.point(v) = RS::Point(p.x(), p.y(), 0.);
      }
      auto r = CGAL::Relief::extract_relief(mesh, RP::refinement_iterations(rounds));
      Row row{file, 0., 1., r.times.total(), mesh.number_of_vertices(), r.refinement_rounds, r.success};
      if(r.success)
      {
        row.iou = RS::label_iou(r.is_relief, truth);
        row.base_error = RS::base_rms_error(plane, r.base_points, truth) / zmax;
      }
      print(row, 0.97, 0.03);
      failures += !(row.ok && row.iou >= 0.97 && row.base_error <= 0.03);
    }
  }
  return failures == 0 ? 0 : 4;
}
