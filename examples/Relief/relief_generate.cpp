// Copyright (c) 2026 CGAL Relief contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Writes a synthetic relief mesh with its ground truth.
//
//   relief_generate [--base plane|cylinder|sphere|saddle|waves|closed_sphere]
//                   [--shape disc|ring|strokes|domes|several|edge|none]
//                   [--lowered] [--regular] [--resolution N] [--seed S]
//                   [--texture FRACTION] [--random-texture] [--noise FRACTION]
//                   -o OUT.off [--truth-heights H.txt] [--truth-labels L.txt] [--truth-base B.off]
//                   [--truth-components C.txt]
//   relief_generate --height-map FILE --samples COLUMNS ROWS [--spacing S] [--stride K] -o OUT.off
//
// The second form triangulates a height map of raw little-endian 32-bit floats
// (the ModelRelief `.sfp` files of the shared real data: 512 x 512, spacing
// 100 / 511), keeping every K-th sample.

#include "synthetic/synthetic_relief.h"

#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <string>

namespace RS = Relief_synthetic;

int main(int argc, char** argv)
{
  RS::Case c;
  std::string out, truth_heights, truth_labels, truth_base, truth_components, height_map;
  long columns = 0, rows = 0, stride = 1;
  double spacing = 1.;
  for(int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if(a == "--base" && has_value)
    {
      const std::string v = argv[++i];
      bool found = false;
      for(RS::Base b : {RS::Base::plane, RS::Base::cylinder, RS::Base::sphere, RS::Base::saddle, RS::Base::waves,
                        RS::Base::closed_sphere})
        if(RS::name(b) == v)
        {
          c.base = b;
          found = true;
        }
      if(!found)
      {
        std::cerr << "relief_generate: unknown base '" << v << "'\n";
        return 1;
      }
    }
    else if(a == "--shape" && has_value)
    {
      const std::string v = argv[++i];
      bool found = false;
      std::vector<RS::Shape> shapes = RS::all_shapes();
      shapes.insert(shapes.end(), RS::special_shapes().begin(), RS::special_shapes().end());
      for(RS::Shape s : shapes)
        if(RS::name(s) == v)
        {
          c.shape = s;
          found = true;
        }
      if(!found)
      {
        std::cerr << "relief_generate: unknown shape '" << v << "'\n";
        return 1;
      }
    }
    else if(a == "--lowered")
      c.lowered = true;
    else if(a == "--regular")
      c.irregular = false;
    else if(a == "--resolution" && has_value)
      c.resolution = std::atoi(argv[++i]);
    else if(a == "--seed" && has_value)
      c.seed = unsigned(std::strtoul(argv[++i], nullptr, 10));
    else if(a == "--texture" && has_value)
      c.texture = std::atof(argv[++i]);
    else if(a == "--random-texture")
      c.random_texture = true;
    else if(a == "--noise" && has_value)
      c.noise = std::atof(argv[++i]);
    else if(a == "--truth-components" && has_value)
      truth_components = argv[++i];
    else if(a == "-o" && has_value)
      out = argv[++i];
    else if(a == "--truth-heights" && has_value)
      truth_heights = argv[++i];
    else if(a == "--truth-labels" && has_value)
      truth_labels = argv[++i];
    else if(a == "--truth-base" && has_value)
      truth_base = argv[++i];
    else if(a == "--height-map" && has_value)
      height_map = argv[++i];
    else if(a == "--samples" && i + 2 < argc)
    {
      columns = std::atol(argv[++i]);
      rows = std::atol(argv[++i]);
    }
    else if(a == "--spacing" && has_value)
      spacing = std::atof(argv[++i]);
    else if(a == "--stride" && has_value)
      stride = std::atol(argv[++i]);
    else
    {
      std::cerr << "usage: relief_generate [--base plane|cylinder|sphere|saddle|waves|closed_sphere] "
                   "[--shape disc|ring|strokes|domes|several|edge|none] [--lowered] [--regular] [--resolution N] "
                   "[--seed S] [--texture FRACTION] [--random-texture] [--noise FRACTION] -o OUT.off "
                   "[--truth-heights H.txt] [--truth-labels L.txt] [--truth-base B.off] [--truth-components C.txt]\n"
                   "       relief_generate --height-map FILE --samples COLUMNS ROWS [--spacing S] [--stride K] -o OUT.off\n";
      return 1;
    }
  }
  if(out.empty())
  {
    std::cerr << "relief_generate: -o OUT.off is required\n";
    return 1;
  }
  if(!height_map.empty())
  {
    if(columns <= 0 || rows <= 0 || stride <= 0 || !(spacing > 0. && std::isfinite(spacing)))
    {
      std::cerr << "relief_generate: --height-map needs --samples COLUMNS ROWS > 0, a --spacing > 0 and a --stride > 0\n";
      return 1;
    }
    RS::Mesh mesh;
    try
    {
      mesh = RS::height_map_mesh(height_map, std::size_t(columns), std::size_t(rows), spacing, std::size_t(stride));
    }
    catch(const std::runtime_error& e)
    {
      std::cerr << "relief_generate: " << e.what() << "\n";
      return 1;
    }
    if(!CGAL::IO::write_polygon_mesh(out, mesh, CGAL::parameters::stream_precision(17)))
    {
      std::cerr << "relief_generate: cannot write '" << out << "'\n";
      return 4;
    }
    std::cout << height_map << ": " << mesh.number_of_vertices() << " vertices, written to " << out << "\n";
    return 0;
  }
  if(!(c.texture >= 0. && c.texture <= 1.) || !(c.noise >= 0. && c.noise <= 1.))
  {
    std::cerr << "relief_generate: --texture and --noise take a fraction of the relief height in [0, 1]\n";
    return 1;
  }
  if(c.resolution < 8 || c.resolution > 4000)
  {
    std::cerr << "relief_generate: --resolution must be between 8 and 4000\n";
    return 1;
  }
  const RS::Ground_truth g = RS::generate(c);
  if(!CGAL::IO::write_polygon_mesh(out, g.mesh, CGAL::parameters::stream_precision(17)))
  {
    std::cerr << "relief_generate: cannot write '" << out << "'\n";
    return 4;
  }
  if(!truth_base.empty() && !CGAL::IO::write_polygon_mesh(truth_base, g.base, CGAL::parameters::stream_precision(17)))
  {
    std::cerr << "relief_generate: cannot write '" << truth_base << "'\n";
    return 4;
  }
  if(!truth_heights.empty())
  {
    std::ofstream s(truth_heights);
    s << std::setprecision(17);
    for(double h : g.height)
      s << h << '\n';
  }
  if(!truth_labels.empty())
  {
    std::ofstream s(truth_labels);
    for(int l : g.label)
      s << l << '\n';
  }
  if(!truth_components.empty())
  {
    std::ofstream s(truth_components);
    for(int k : g.component)
      s << k << '\n';
  }
  std::cout << c.label() << ": " << g.mesh.number_of_vertices() << " vertices, relief height " << g.relief_height
            << ", written to " << out << "\n";
  return 0;
}
