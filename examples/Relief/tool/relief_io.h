// Copyright (c) 2026 CGAL Relief contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Reading and writing for the `relief` tool: input meshes keep the vertex
// order of their file, and every output is written to a temporary file in the
// target folder and renamed, so a failure never leaves a partial file.

#ifndef CGAL_RELIEF_TOOL_RELIEF_IO_H
#define CGAL_RELIEF_TOOL_RELIEF_IO_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include <unistd.h>

namespace Relief_tool {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

struct Input_mesh
{
  Mesh mesh;
  // Surface_mesh vertex i is input vertex i, except for STL, whose facets carry
  // their own corners: identical corners are welded in order of first appearance.
  std::size_t number_of_input_vertices = 0;
  bool welded = false;
  bool triangulated = false;
};

inline std::string lower_extension(const std::string& path)
{
  std::string ext = std::filesystem::path(path).extension().string();
  for(char& c : ext)
    c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

/// CGAL's OFF reader reserves what the header declares before it reads the
/// data, and converts a face's vertex count to an unsigned integer unchecked.
/// An ASCII OFF file is therefore checked line by line first: counts that fit
/// the file, vertex lines with three coordinates, faces of at least three valid
/// vertex indices. An empty string means CGAL's reader may take it.
inline std::string check_off_file(const std::string& path)
{
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  std::ifstream in(path, std::ios::binary);
  if(ec || !in)
    return std::string();
  std::vector<std::string> header;
  std::string line;
  auto next_line = [&](std::vector<std::string>& tokens) -> bool {
    tokens.clear();
    while(tokens.empty() && std::getline(in, line))
    {
      const std::size_t hash = line.find('#');
      if(hash != std::string::npos)
        line.resize(hash);
      std::istringstream words(line);
      for(std::string w; words >> w;)
        tokens.push_back(w);
    }
    return !tokens.empty();
  };
  if(!next_line(header))
    return std::string();
  const std::string magic = header[0];
  if(magic != "OFF")
    return std::string(); // variants (COFF, NOFF, OFF BINARY...) are left to CGAL's reader
  std::vector<std::string> counts(header.begin() + 1, header.end());
  if(counts.empty() && !next_line(counts))
    return "'" + path + "': the OFF header has no vertex and face counts";
  auto as_count = [](const std::string& w, long long& v) {
    char* end = nullptr;
    v = std::strtoll(w.c_str(), &end, 10);
    return end != w.c_str() && *end == '\0' && v >= 0;
  };
  long long nv = 0, nf = 0;
  if(counts.size() < 2 || !as_count(counts[0], nv) || !as_count(counts[1], nf))
    return "'" + path + "': the OFF header's vertex and face counts are not non-negative integers";
  // a vertex takes at least 6 bytes ("0 0 0\n"), a triangle at least 8 ("3 0 1 2\n")
  if(6. * double(nv) + 8. * double(nf) > double(size))
    return "'" + path + "': the header declares " + counts[0] + " vertices and " + counts[1] +
           " faces, more than the file's " + std::to_string(size) + " bytes can hold";
  std::vector<std::string> tokens;
  for(long long i = 0; i < nv; ++i)
  {
    if(!next_line(tokens))
      return "'" + path + "': the file ends after " + std::to_string(i) + " of " + counts[0] + " vertices";
    if(tokens.size() < 3)
      return "'" + path + "': vertex " + std::to_string(i) + " has fewer than 3 coordinates";
  }
  for(long long f = 0; f < nf; ++f)
  {
    if(!next_line(tokens))
      return "'" + path + "': the file ends after " + std::to_string(f) + " of " + counts[1] + " faces";
    long long k = 0;
    if(!as_count(tokens[0], k) || k < 3 || k > nv || std::size_t(k) + 1 > tokens.size())
      return "'" + path + "': face " + std::to_string(f) + " does not list at least 3 vertex indices";
    for(long long j = 1; j <= k; ++j)
    {
      long long v = 0;
      if(!as_count(tokens[std::size_t(j)], v) || v >= nv)
        return "'" + path + "': face " + std::to_string(f) + " refers to vertex " + tokens[std::size_t(j)] +
               ", but there are " + counts[0] + " vertices";
    }
  }
  return std::string();
}

/// CGAL's PLY reader trusts the header: a property before any element, or
/// vertex coordinates that are not `float` or `double`, make it dereference
/// invalid memory. The header is therefore checked against the PLY grammar first.
inline std::string check_ply_header(const std::string& path)
{
  static const char* scalar_types[] = {"char",   "uchar",  "short",   "ushort",  "int",    "uint",
                                       "float",  "double", "int8",    "uint8",   "int16",  "uint16",
                                       "int32",  "uint32", "float32", "float64"};
  auto is_scalar = [](const std::string& t) {
    for(const char* s : scalar_types)
      if(t == s)
        return true;
    return false;
  };
  auto is_count = [](const std::string& t) {
    return !t.empty() && t.size() < 19 && std::all_of(t.begin(), t.end(), [](char c) { return c >= '0' && c <= '9'; });
  };
  const std::string bad = "'" + path + "': malformed PLY header: ";
  std::ifstream in(path, std::ios::binary);
  std::string line;
  if(!std::getline(in, line) || line.substr(0, 3) != "ply")
    return bad + "the first line is not 'ply'";
  bool has_format = false, in_element = false;
  std::string element;
  for(int count = 0; count < 100000 && std::getline(in, line); ++count)
  {
    std::istringstream words(line);
    std::vector<std::string> w;
    for(std::string t; words >> t;)
      w.push_back(t);
    if(w.empty() || w[0] == "comment" || w[0] == "obj_info")
      continue;
    if(w[0] == "end_header")
      return has_format ? std::string() : bad + "no format line";
    if(w[0] == "format")
    {
      if(w.size() != 3 || (w[1] != "ascii" && w[1] != "binary_little_endian" && w[1] != "binary_big_endian"))
        return bad + "unknown format line '" + line + "'";
      has_format = true;
    }
    else if(w[0] == "element")
    {
      if(w.size() != 3 || !is_count(w[2]))
        return bad + "element line '" + line + "' needs a name and a count";
      element = w[1];
      in_element = true;
    }
    else if(w[0] == "property")
    {
      if(!in_element)
        return bad + "a property comes before any element";
      if(w.size() == 5 && w[1] == "list")
      {
        if(!is_scalar(w[2]) || !is_scalar(w[3]))
          return bad + "unknown list types in '" + line + "'";
      }
      else if(w.size() == 3 && is_scalar(w[1]))
      {
        if(element == "vertex" && (w[2] == "x" || w[2] == "y" || w[2] == "z") && w[1] != "float" &&
           w[1] != "double" && w[1] != "float32" && w[1] != "float64")
          return "'" + path + "': vertex coordinate '" + w[2] + "' has type '" + w[1] + "'; expected float or double";
      }
      else
        return bad + "property line '" + line + "'";
    }
    else
      return bad + "unexpected line '" + line.substr(0, 40) + "'";
  }
  return bad + "no end_header line";
}

/// Reads OFF, OBJ, PLY or STL. Returns an empty string on success, or a one-line reason.
inline std::string read_input_mesh(const std::string& path, Input_mesh& in)
{
  std::error_code ec;
  if(!std::filesystem::exists(path, ec))
    return "cannot open '" + path + "': no such file";
  if(std::filesystem::is_directory(path, ec))
    return "'" + path + "' is a folder, not a mesh file";
  const std::string ext = lower_extension(path);
  if(ext != ".off" && ext != ".obj" && ext != ".ply" && ext != ".stl")
    return "'" + path + "': unsupported format '" + ext + "' (expected .off, .obj, .ply or .stl)";
  std::ifstream probe(path, std::ios::binary);
  if(!probe)
    return "cannot open '" + path + "' for reading";
  if(probe.peek() == std::ifstream::traits_type::eof())
    return "'" + path + "' is empty";
  probe.close();

  if(ext == ".off")
  {
    const std::string header_problem = check_off_file(path);
    if(!header_problem.empty())
      return header_problem;
  }
  if(ext == ".ply")
  {
    const std::string header_problem = check_ply_header(path);
    if(!header_problem.empty())
      return header_problem;
  }
  std::vector<Point> points;
  std::vector<std::vector<std::size_t> > polygons;
  bool read_ok = false;
  try
  {
    read_ok = CGAL::IO::read_polygon_soup(path, points, polygons);
  }
  catch(const std::exception& e)
  {
    return "'" + path + "' could not be parsed: " + e.what();
  }
  if(!read_ok)
    return "'" + path + "' could not be parsed as " + ext.substr(1) + " (malformed or truncated file)";
  if(polygons.empty())
    return "'" + path + "' has no faces";
  for(std::size_t i = 0; i < points.size(); ++i)
  {
    const Point& p = points[i];
    if(!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
      return "'" + path + "': vertex " + std::to_string(i) + " has a coordinate that is not finite";
  }
  for(std::size_t f = 0; f < polygons.size(); ++f)
  {
    if(polygons[f].size() < 3)
      return "'" + path + "': face " + std::to_string(f) + " has fewer than 3 vertices";
    for(std::size_t v : polygons[f])
      if(v >= points.size())
        return "'" + path + "': face " + std::to_string(f) + " refers to vertex " + std::to_string(v) +
               ", but there are only " + std::to_string(points.size());
  }
  in.number_of_input_vertices = points.size();
  if(ext == ".stl")
  {
    std::map<std::array<double, 3>, std::size_t> index;
    std::vector<Point> welded;
    std::vector<std::size_t> remap(points.size());
    for(std::size_t i = 0; i < points.size(); ++i)
    {
      const std::array<double, 3> key = {points[i].x(), points[i].y(), points[i].z()};
      auto it = index.emplace(key, welded.size()).first;
      if(it->second == welded.size())
        welded.push_back(points[i]);
      remap[i] = it->second;
    }
    for(auto& poly : polygons)
      for(std::size_t& v : poly)
        v = remap[v];
    in.welded = welded.size() != points.size();
    points.swap(welded);
    in.number_of_input_vertices = points.size();
  }
  namespace PMP = CGAL::Polygon_mesh_processing;
  if(!PMP::is_polygon_soup_a_polygon_mesh(polygons))
    return "'" + path + "' is not a manifold, consistently oriented surface "
           "(non-manifold edges or vertices, or faces with repeated vertices); repair it first";
  PMP::polygon_soup_to_polygon_mesh(points, polygons, in.mesh);
  if(!CGAL::is_triangle_mesh(in.mesh))
  {
    if(!PMP::triangulate_faces(in.mesh))
      return "'" + path + "': a polygonal face could not be triangulated";
    in.triangulated = true;
  }
  bool any_proper_face = false;
  for(auto f : in.mesh.faces())
    if(!PMP::is_degenerate_triangle_face(f, in.mesh))
    {
      any_proper_face = true;
      break;
    }
  if(!any_proper_face)
    return "'" + path + "': every face is degenerate (zero area): there is no surface";
  if(in.mesh.number_of_vertices() != in.number_of_input_vertices)
    return "'" + path + "': internal error, the vertex count changed while reading";
  return std::string();
}

inline bool same_file(const std::string& a, const std::string& b)
{
  std::error_code ec;
  if(std::filesystem::exists(a, ec) && std::filesystem::exists(b, ec))
    return std::filesystem::equivalent(a, b, ec);
  return std::filesystem::weakly_canonical(a, ec) == std::filesystem::weakly_canonical(b, ec);
}

/// An empty string when `path` can be created: its folder exists and is a folder.
inline std::string check_output_path(const std::string& path)
{
  std::filesystem::path p(path);
  std::filesystem::path dir = p.parent_path();
  if(dir.empty())
    dir = ".";
  std::error_code ec;
  if(!std::filesystem::is_directory(dir, ec))
    return "cannot write '" + path + "': folder '" + dir.string() + "' does not exist";
  if(std::filesystem::is_directory(p, ec))
    return "cannot write '" + path + "': it is a folder";
  return std::string();
}

/// Writes through `fill` into a temporary file beside `path`, then renames it.
inline std::string write_atomically(const std::string& path, const std::function<void(std::ostream&)>& fill)
{
  std::filesystem::path target(path);
  std::filesystem::path dir = target.parent_path();
  if(dir.empty())
    dir = ".";
  std::string tmpl = (dir / ("." + target.filename().string() + ".XXXXXX")).string();
  std::vector<char> name(tmpl.begin(), tmpl.end());
  name.push_back('\0');
  const int fd = mkstemp(name.data());
  if(fd < 0)
    return "cannot create a temporary file in '" + dir.string() + "'";
  close(fd);
  const std::string tmp(name.data());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if(out)
      fill(out);
    out.flush();
    if(!out)
    {
      std::remove(tmp.c_str());
      return "cannot write '" + path + "' (disk full or no permission?)";
    }
  }
  std::error_code ec;
  std::filesystem::permissions(tmp, std::filesystem::perms(0644), ec);
  std::filesystem::rename(tmp, target, ec);
  if(ec)
  {
    std::remove(tmp.c_str());
    return "cannot write '" + path + "': " + ec.message();
  }
  return std::string();
}

} // namespace Relief_tool

#endif // CGAL_RELIEF_TOOL_RELIEF_IO_H
