// Copyright (c) 2026 CGAL Relief contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Writes the seed corpus of the fuzzer: small generated reliefs in each format,
// each file prefixed by the byte that selects its format in the harness. The
// OFF seeds take turns through the variants the reader accepts (OFF, COFF with
// colours on vertices and faces, NOFF, CNOFF), so the fuzzer starts from each.
//   make_fuzz_corpus DIR

#include "synthetic/synthetic_relief.h"

#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>

namespace RS = Relief_synthetic;

int main(int argc, char** argv)
{
  if(argc != 2)
  {
    std::cerr << "usage: make_fuzz_corpus DIR\n";
    return 1;
  }
  int count = 0;
  for(RS::Shape shape : RS::all_shapes())
    for(RS::Base base : {RS::Base::plane, RS::Base::sphere})
    {
      RS::Case c;
      c.base = base;
      c.shape = shape;
      c.resolution = 10;
      c.irregular = (count % 2) == 0;
      const RS::Mesh m = RS::generate(c).mesh;
      std::ostringstream off, obj, ply, stl;
      for(std::ostringstream* s : {&off, &obj, &ply, &stl})
        *s << std::setprecision(6);
      const bool colors = count % 2 == 1, normals = count % 4 >= 2;
      off << (colors ? "C" : "") << (normals ? "N" : "") << "OFF" << (count % 3 == 0 ? " " : "\n")
          << m.number_of_vertices() << ' ' << m.number_of_faces() << " 0\n";
      ply << "ply\nformat ascii 1.0\nelement vertex " << m.number_of_vertices()
          << "\nproperty double x\nproperty double y\nproperty double z\nelement face " << m.number_of_faces()
          << "\nproperty list uchar int vertex_indices\nend_header\n";
      for(auto v : m.vertices())
      {
        const auto& p = m.point(v);
        off << p << (normals ? " 0 0 1" : "") << (colors ? " 200 120 40" : "") << '\n';
        obj << "v " << p << '\n';
        ply << p << '\n';
      }
      stl << "solid s\n";
      for(auto f : m.faces())
      {
        off << '3';
        ply << '3';
        obj << 'f';
        stl << "facet normal 0 0 1\nouter loop\n";
        for(auto v : vertices_around_face(m.halfedge(f), m))
        {
          off << ' ' << std::size_t(v);
          ply << ' ' << std::size_t(v);
          obj << ' ' << std::size_t(v) + 1;
          stl << "vertex " << m.point(v) << '\n';
        }
        off << (colors ? " 0.5 0.25 1 1\n" : "\n");
        ply << '\n';
        obj << '\n';
        stl << "endloop\nendfacet\n";
      }
      stl << "endsolid s\n";
      const std::string texts[] = {off.str(), obj.str(), ply.str(), stl.str()};
      for(int format = 0; format < 4; ++format)
      {
        std::ofstream out(std::string(argv[1]) + "/seed_" + std::to_string(count) + "_" + std::to_string(format),
                          std::ios::binary);
        out.put(char(format));
        out << texts[format];
      }
      ++count;
    }
  std::cout << 4 * count << " seeds written to " << argv[1] << "\n";
  return 0;
}
