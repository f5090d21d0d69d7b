// Copyright (c) 2026 CGAL Relief contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// libFuzzer harness over what `relief extract` does with a file: read it as
// OFF, OBJ, PLY or STL (the first byte picks the format), then extract. A crash,
// a sanitizer report, a leak, or a NaN in a successful result is a finding.

#include <CGAL/Relief/extract_relief.h>

#include "../../../examples/Relief/tool/relief_io.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include <unistd.h>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  if(size < 1)
    return 0;
  static const char* extensions[] = {".off", ".obj", ".ply", ".stl"};
  const std::string path = "/tmp/relief_fuzz_" + std::to_string(::getpid()) + extensions[data[0] % 4];
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data + 1), std::streamsize(size - 1));
  }
  Relief_tool::Input_mesh in;
  const std::string error = Relief_tool::read_input_mesh(path, in);
  std::remove(path.c_str());
  // extraction is linear-system work: keep the inputs it runs on small
  if(!error.empty() || in.mesh.number_of_vertices() > 5000)
    return 0;
  const auto r = CGAL::Relief::extract_relief(in.mesh);
  if(r.success)
  {
    for(double h : r.heights)
      if(!std::isfinite(h))
        std::abort();
    for(const auto& p : r.base_points)
      if(!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
        std::abort();
  }
  else if(r.message.empty())
    std::abort(); // a failure must say why
  return 0;
}
