// Copyright (c) 2026 CGAL Relief contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Quality of relief extraction on the synthetic suite and, when the folder is
// given, on the real meshes whose true base is z = 0. Prints a Markdown table.
//
//   evaluate_extraction [--suite foundation|scan|finer|all] [--resolution N] [--real DIR] [--paper] [--filter TEXT]
//                       [--seeds N] [--rounds N]
//
// `--seeds N` runs every scan case on N random instances (its own, drawn from
// its label, and N - 1 others), so that a verdict does not rest on one draw of
// the triangulation, texture and noise. `--rounds N` caps the refill rounds
// (`refinement_iterations`, 12 by default; `--paper` is 0).
//
// The foundation suite: 5 bases x 4 reliefs x raised/lowered x irregular/regular.
// The scan suite: textured and noisy backgrounds, several reliefs, a closed
// sphere, reliefs cut by the boundary, and surfaces without relief. The finer
// suite: textured cases sampled three times finer, the texture's wavelength kept.

#include <CGAL/Relief/extract_relief.h>

#include "synthetic/relief_metrics.h"
#include "synthetic/synthetic_relief.h"

#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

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

struct Scan_case
{
  RS::Case c;
  double iou_bar, base_bar; // the foundation bars, or those of the scan issue
  int instance = 0;         // 0: the seed drawn from the label; k: the k-th other one
};

static std::vector<Scan_case> scan_cases(int resolution)
{
  std::vector<Scan_case> cases;
  auto add = [&](RS::Base b, RS::Shape s, bool lowered, double texture, bool random, double noise, double iou_bar,
                 double base_bar) {
    Scan_case k;
    k.c = RS::labelled_case(b, s, lowered, resolution, texture, random, noise);
    k.iou_bar = iou_bar;
    k.base_bar = base_bar;
    cases.push_back(k);
  };
  // waves last, so that the other bases keep their raised and lowered draws
  const RS::Base bases[] = {RS::Base::plane, RS::Base::cylinder, RS::Base::sphere, RS::Base::saddle, RS::Base::waves};
  int parity = 0;
  for(RS::Base b : bases)
    for(RS::Shape s : RS::all_shapes())
    {
      add(b, s, parity % 2, 0.15, false, 0., 0.95, 0.05);
      add(b, s, (parity + 1) % 2, 0.15, true, 0., 0.95, 0.05);
      add(b, s, parity % 2, 0., false, 0.03, 0.95, 0.05);
      ++parity;
    }
  for(RS::Base b : {RS::Base::plane, RS::Base::cylinder, RS::Base::sphere, RS::Base::saddle})
    add(b, RS::Shape::several, false, 0., false, 0., 0.97, 0.03);
  add(RS::Base::plane, RS::Shape::several, true, 0.15, true, 0., 0.95, 0.05);
  add(RS::Base::sphere, RS::Shape::several, false, 0.15, false, 0., 0.95, 0.05);
  add(RS::Base::cylinder, RS::Shape::several, false, 0., false, 0.03, 0.95, 0.05);
  add(RS::Base::closed_sphere, RS::Shape::several, false, 0., false, 0., 0.97, 0.03);
  add(RS::Base::closed_sphere, RS::Shape::several, true, 0., false, 0., 0.97, 0.03);
  add(RS::Base::closed_sphere, RS::Shape::several, false, 0.15, true, 0., 0.95, 0.05);
  add(RS::Base::closed_sphere, RS::Shape::several, false, 0., false, 0.03, 0.95, 0.05);
  for(RS::Base b : {RS::Base::plane, RS::Base::cylinder, RS::Base::sphere})
    add(b, RS::Shape::edge, false, 0., false, 0., 0., 1.);
  for(RS::Base b : {RS::Base::plane, RS::Base::cylinder, RS::Base::sphere, RS::Base::saddle, RS::Base::waves,
                    RS::Base::closed_sphere})
  {
    add(b, RS::Shape::none, false, 0., false, 0., 1., 1.);
    add(b, RS::Shape::none, false, 0., false, 0.03, 1., 1.);
    add(b, RS::Shape::none, false, 0.15, true, 0., 1., 1.);
  }
  return cases;
}

// The finer-sampling suite: textured surfaces of the scan suite sampled three
// times finer across, their texture keeping its wavelength on the surface (18
// samples instead of 6), as a finer scan of the same object would: what the
// extraction measures in edge lengths must follow.
static std::vector<Scan_case> finer_cases(int resolution)
{
  std::vector<Scan_case> cases;
  for(RS::Base b : {RS::Base::plane, RS::Base::sphere})
    for(RS::Shape s : {RS::Shape::disc, RS::Shape::strokes})
      for(bool random : {false, true})
      {
        Scan_case k;
        k.c = RS::labelled_case(b, s, false, 3 * resolution, 0.15, random, 0., true,
                                3. * RS::default_texture_wavelength);
        k.iou_bar = 0.95;
        k.base_bar = 0.05;
        cases.push_back(k);
      }
  return cases;
}

// A row of a summary table, in the order its kind of case first appears.
struct Category
{
  std::string name;
  int cases = 0, passed = 0, found = 0, reliefs = 0, spurious = 0;
  double iou_sum = 0., worst_iou = 1., worst_base_error = 0., seconds = 0.;

  void add(bool pass, double iou, double base_error, double case_seconds)
  {
    ++cases;
    passed += pass;
    iou_sum += iou;
    worst_iou = std::min(worst_iou, iou);
    worst_base_error = std::max(worst_base_error, base_error);
    seconds += case_seconds;
  }
};

static Category& category_named(std::vector<Category>& categories, const std::string& name)
{
  auto category = std::find_if(categories.begin(), categories.end(), [&](const Category& x) { return x.name == name; });
  if(category != categories.end())
    return *category;
  categories.emplace_back();
  categories.back().name = name;
  return categories.back();
}

// The foundation suite by base or by relief: the manual's tables.
static void print_foundation_summary(const char* kind, const std::vector<Category>& categories)
{
  std::printf("\n| %s | cases | mean IoU | worst IoU | worst base error | at the bar | mean seconds |\n", kind);
  std::printf("|---|---|---|---|---|---|---|\n");
  for(const Category& k : categories)
    std::printf("| %s | %d | %.4f | %.4f | %.2f%% | %d/%d | %.2f |\n", k.name.c_str(), k.cases, k.iou_sum / k.cases,
                k.worst_iou, 100. * k.worst_base_error, k.passed, k.cases, k.seconds / k.cases);
}

static std::string category_name(const RS::Case& c)
{
  const auto percent = [](double f) { return std::to_string(int(100. * f + 0.5)) + "%"; };
  if(c.base == RS::Base::closed_sphere)
    return c.shape == RS::Shape::none ? "closed sphere, no relief" : "closed sphere (6 reliefs)";
  if(c.shape == RS::Shape::none)
    return "no relief";
  if(c.shape == RS::Shape::edge)
    return "relief cut by the boundary";
  if(c.shape == RS::Shape::several)
    return "several reliefs (4)";
  if(c.texture > 0.)
    return std::string(c.random_texture ? "random" : "periodic") + " texture " + percent(c.texture) +
           (c.texture_wavelength != RS::default_texture_wavelength ? ", wavelength " + std::to_string(int(c.texture_wavelength + 0.5)) + " samples" : "");
  return c.noise > 0. ? "noise " + percent(c.noise) : "clean";
}

static void print_scan_summary(const std::vector<Category>& categories)
{
  std::printf("| cases | count | mean IoU | worst IoU | worst base error | reliefs found | spurious components | at the bar |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  int cases = 0, passed = 0;
  for(const Category& k : categories)
  {
    cases += k.cases;
    passed += k.passed;
    if(k.reliefs == 0)
      std::printf("| %s | %d | - | - | - | - | %d | %d/%d |\n", k.name.c_str(), k.cases, k.spurious, k.passed, k.cases);
    else
      std::printf("| %s | %d | %.4f | %.4f | %.2f%% | %d/%d | %d | %d/%d |\n", k.name.c_str(), k.cases,
                  k.iou_sum / k.cases, k.worst_iou, 100. * k.worst_base_error, k.found, k.reliefs, k.spurious, k.passed,
                  k.cases);
  }
  std::printf("\nall: %d/%d at the bar\n", passed, cases);
}

// One case of the scan suite. The bar: IoU and base error as given; every
// relief found and no spurious component; no relief where there is none; a
// warning when the relief reaches the boundary.
static bool run_scan_case(const Scan_case& k, int rounds, double& iou_sum, int& count,
                          std::vector<Category>& categories)
{
  RS::Ground_truth g = RS::generate(k.c);
  auto r = CGAL::Relief::extract_relief(g.mesh, RP::refinement_iterations(rounds));
  double iou = 0., base_error = 1.;
  RS::Component_match cm;
  bool warned = false;
  if(r.success)
  {
    iou = RS::label_iou(r.is_relief, g.label);
    base_error = RS::base_rms_error(g.base, r.base_points, g.label) / k.c.relief_height;
    cm = RS::match_components(r.component_ids, g.component, g.label, g.number_of_components);
    for(const auto& c : r.components)
      warned = warned || c.touches_boundary;
  }
  bool pass = r.success && cm.missed == 0 && cm.spurious == 0;
  if(k.c.shape == RS::Shape::none)
    pass = pass && r.number_of_relief_vertices == 0;
  else if(k.c.shape == RS::Shape::edge)
    pass = pass && warned;
  else
    pass = pass && iou >= k.iou_bar && base_error <= k.base_bar;
  const std::string label = k.c.label() + (k.instance > 0 ? " #" + std::to_string(k.instance) : std::string());
  std::printf("| %-52s | %6zu | %6.4f | %6.2f%% | %d/%d | %d | %4.1f | %-4s | %5.2f | %2d | %s |\n", label.c_str(),
              g.mesh.number_of_vertices(), iou, 100. * base_error, cm.found, g.number_of_components, cm.spurious,
              r.detail_scale / RS::mean_edge_length(g.mesh), r.confidence == CGAL::Relief::Extraction_confidence::low ? "low" : "high",
              r.times.total(), r.refinement_rounds, pass ? "pass" : "FAIL");
  std::fflush(stdout);
  if(k.c.shape != RS::Shape::none && k.c.shape != RS::Shape::edge)
  {
    iou_sum += iou;
    ++count;
  }
  Category& category = category_named(categories, category_name(k.c));
  category.add(pass, iou, base_error, r.times.total());
  category.found += cm.found;
  category.reliefs += g.number_of_components;
  category.spurious += cm.spurious;
  return pass;
}

int main(int argc, char** argv)
{
  int resolution = 150, seeds = 1, rounds = 12; // the library's default round cap
  std::string real_dir, filter, suite = "foundation";
  bool paper = false;
  for(int i = 1; i < argc; ++i)
  {
    if(!std::strcmp(argv[i], "--resolution") && i + 1 < argc)
      resolution = std::atoi(argv[++i]);
    else if(!std::strcmp(argv[i], "--real") && i + 1 < argc)
      real_dir = argv[++i];
    else if(!std::strcmp(argv[i], "--suite") && i + 1 < argc)
      suite = argv[++i];
    else if(!std::strcmp(argv[i], "--filter") && i + 1 < argc)
      filter = argv[++i];
    else if(!std::strcmp(argv[i], "--seeds") && i + 1 < argc)
      seeds = std::max(1, std::atoi(argv[++i]));
    else if(!std::strcmp(argv[i], "--rounds") && i + 1 < argc)
      rounds = std::atoi(argv[++i]);
    else if(!std::strcmp(argv[i], "--paper"))
      paper = true;
    else
    {
      std::fprintf(stderr, "usage: %s [--suite foundation|scan|finer|all] [--resolution N] [--real DIR] [--paper] [--filter TEXT] "
                           "[--seeds N] [--rounds N]\n", argv[0]);
      return 1;
    }
  }
  if(suite != "foundation" && suite != "scan" && suite != "finer" && suite != "all")
  {
    std::fprintf(stderr, "--suite takes foundation, scan, finer or all\n");
    return 1;
  }
  if(paper)
    rounds = 0;
  int failures = 0;
  if(suite != "foundation")
  {
    std::printf("| scan case | vertices | IoU | base error | reliefs found | spurious | detail / h | confidence | s | rounds | bar |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
    double iou_sum = 0.;
    int count = 0, total = 0, scan_failures = 0;
    std::vector<Category> categories;
    std::vector<Scan_case> suite_cases;
    if(suite != "finer")
      suite_cases = scan_cases(resolution);
    if(suite != "scan")
      for(const Scan_case& k : finer_cases(resolution))
        suite_cases.push_back(k);
    for(const Scan_case& k : suite_cases)
    {
      if(!filter.empty() && k.c.label().find(filter) == std::string::npos)
        continue;
      for(int instance = 0; instance < seeds; ++instance)
      {
        Scan_case drawn = k;
        drawn.instance = instance;
        drawn.c = RS::drawn_instance(k.c, instance);
        ++total;
        scan_failures += !run_scan_case(drawn, rounds, iou_sum, count, categories);
      }
    }
    std::printf("\n%s: %d cases, mean IoU %.4f over the %d with a relief, %d below the bar\n\n", suite == "finer" ? "finer" : "scan", total,
                count ? iou_sum / count : 0., count, scan_failures);
    print_scan_summary(categories);
    std::printf("\n");
    failures += scan_failures;
    if(suite != "all")
      return failures == 0 ? 0 : 4;
  }
  std::printf("| case | vertices | IoU | base error / relief height | seconds | rounds | bar |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  double iou_sum = 0., worst_iou = 1., worst_base = 0.;
  int count = 0;
  std::vector<Category> by_base, by_relief;
  for(RS::Base b : RS::all_bases())
    for(RS::Shape s : RS::all_shapes())
      for(int lowered = 0; lowered < 2; ++lowered)
        for(int irregular = 1; irregular >= 0; --irregular)
        {
          // same case, same mesh, whatever the filter
          const RS::Case c = RS::labelled_case(b, s, lowered, resolution, 0., false, 0., irregular);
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
          const bool pass = row.ok && row.iou >= 0.97 && row.base_error <= 0.03;
          failures += !pass;
          category_named(by_base, RS::name(b)).add(pass, row.iou, row.base_error, row.seconds);
          category_named(by_relief, RS::name(s)).add(pass, row.iou, row.base_error, row.seconds);
        }
  std::printf("\nsynthetic: %d cases, mean IoU %.4f, worst IoU %.4f, worst base error %.2f%%, %d below the bar\n",
              count, count ? iou_sum / count : 0., worst_iou, 100. * worst_base, failures);
  if(count > 0)
  {
    print_foundation_summary("base", by_base);
    print_foundation_summary("relief", by_relief);
  }

  if(!real_dir.empty())
  {
    std::printf("\n| real mesh (truth: z > 0.5%% of max) | vertices | IoU | base error / relief height | seconds | rounds | bar |\n");
    std::printf("|---|---|---|---|---|---|---|\n");
    // the meshes, then the ModelRelief height maps (512 x 512 samples 100 / 511
    // apart) triangulated at every second sample and at every sample
    struct Real_input
    {
      std::string file;
      std::size_t stride; // 0: a mesh file
    };
    const std::vector<Real_input> inputs = {{"bumpy_plane.off", 0},         {"dragon_relief_256.off", 0},
                                            {"modelrelief_scallop.sfp", 2}, {"modelrelief_scallop.sfp", 1},
                                            {"modelrelief_dragon.sfp", 1}};
    for(const Real_input& in : inputs)
    {
      RS::Mesh mesh;
      const std::string path = real_dir + "/" + in.file;
      std::string name = in.file;
      if(in.stride > 0)
      {
        name += in.stride == 1 ? " (every sample)" : " (every " + std::to_string(in.stride) + "nd sample)";
        try
        {
          mesh = RS::height_map_mesh(path, 512, 512, 100. / 511., in.stride);
        }
        catch(const std::runtime_error& e)
        {
          std::printf("| %s | unreadable: %s | | | | | |\n", name.c_str(), e.what());
          continue;
        }
      }
      else if(!CGAL::IO::read_polygon_mesh(path, mesh))
      {
        std::printf("| %s | unreadable | | | | | |\n", name.c_str());
        continue;
      }
      const RS::Flat_base_truth<RS::Mesh> t(mesh);
      auto r = CGAL::Relief::extract_relief(mesh, RP::refinement_iterations(rounds));
      Row row{name, 0., 1., r.times.total(), mesh.number_of_vertices(), r.refinement_rounds, r.success};
      if(r.success)
      {
        row.iou = RS::label_iou(r.is_relief, t.truth);
        row.base_error = RS::base_rms_error(t.plane, r.base_points, t.truth) / t.zmax;
      }
      print(row, 0.97, 0.03);
      failures += !(row.ok && row.iou >= 0.97 && row.base_error <= 0.03);
    }
  }
  return failures == 0 ? 0 : 4;
}
