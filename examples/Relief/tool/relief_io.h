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
#include <cctype>
#include <cmath>
#include <cstdint>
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

/// CGAL's OFF reader converts what it reads to integers unchecked: a negative
/// or huge face size or vertex index, a colour out of range, or a header count
/// that overflows is undefined behaviour, and it reserves what the header
/// declares. The file is therefore read first with the same stream operations
/// as CGAL's reader, checking every value it would convert. The ASCII variants
/// OFF, COFF, NOFF and CNOFF are accepted; texture coordinates (ST),
/// homogeneous (4) or n-dimensional (n) coordinates and binary OFF are refused.
/// An empty string means CGAL's reader may take the file.
inline std::string check_off_file(const std::string& path)
{
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  std::ifstream in(path);
  if(ec || !in)
    return std::string();
  const std::string where = "'" + path + "': ";
  auto is_alnum = [](char ch) { return std::isalnum(static_cast<unsigned char>(ch)) != 0; };
  auto printable = [](std::string w) {
    for(char& ch : w)
      if(!std::isprint(static_cast<unsigned char>(ch)))
        ch = '?';
    return w;
  };
  auto text = [](double d) {
    std::ostringstream out;
    out.precision(17);
    out << d;
    return out.str();
  };
  auto is_index = [](double d, double end) { return d >= 0 && d < end && std::floor(d) == d; };

  // the keyword: after comment lines, one character and the letters and digits after it
  char c = 0;
  while((in >> c) && c == '#')
    in >> CGAL::skip_until_EOL;
  if(!in)
    return where + "no OFF header";
  std::string keyword(1, c);
  while(keyword.size() < 41 && in.get(c) && is_alnum(c))
    keyword += c;
  std::size_t j = 0;
  const bool textures = keyword.compare(0, 2, "ST") == 0;
  j += textures ? 2 : 0;
  const bool colors = j < keyword.size() && keyword[j] == 'C';
  j += colors ? 1 : 0;
  const bool normals = j < keyword.size() && keyword[j] == 'N';
  j += normals ? 1 : 0;
  const bool homogeneous = j < keyword.size() && keyword[j] == '4';
  j += homogeneous ? 1 : 0;
  const bool dimensional = j < keyword.size() && keyword[j] == 'n';
  j += dimensional ? 1 : 0;
  if(keyword.size() < 2 || keyword.compare(j, std::string::npos, "OFF") != 0 ||
     (keyword.size() > 1 && std::isdigit(static_cast<unsigned char>(keyword[1]))))
    return where + "not an OFF file: its header is '" + printable(keyword) + "'";
  if(textures || homogeneous || dimensional)
    return where + "the OFF variant '" + keyword +
           "' (texture, homogeneous or n-dimensional coordinates) is not read; save the mesh as OFF, PLY, OBJ or STL";

  in >> CGAL::skip_comment_OFF >> c;
  if(!in)
    return where + "the OFF header has no vertex and face counts";
  if(!std::isdigit(static_cast<unsigned char>(c)))
  {
    std::string word(1, c);
    while(word.size() < 41 && in.get(c) && is_alnum(c))
      word += c;
    if(word == "BINARY")
      return where + "binary OFF is not read; save the mesh as ASCII OFF or as PLY";
    return where + "the OFF header's vertex and face counts are not non-negative integers";
  }
  in.putback(c);
  int nv = -1, nf = -1, ne = -1;
  in >> nv >> nf >> ne;
  // CGAL doubles the edge count and sizes its halfedge estimate in an int
  if(!in || nv < 0 || nf < 0 || ne < 0 || ne > (1 << 29))
    return where + "the OFF header's vertex, face and edge counts are not non-negative integers";
  // a vertex takes at least 6 bytes ("0 0 0\n"), a triangle at least 8 ("3 0 1 2\n")
  if(6. * nv + 8. * nf > double(size) || double(nv) + double(nf) > 1e9)
    return where + "the header declares " + std::to_string(nv) + " vertices and " + std::to_string(nf) +
           " faces, more than the file's " + std::to_string(size) + " bytes can hold";

  // One line as CGAL's scanner reads it: comment lines skipped, the numbers
  // before any '#' or other word.
  std::vector<double> entries;
  std::string line;
  auto read_line = [&]() {
    in >> CGAL::skip_comment_OFF;
    line.clear();
    std::getline(in, line);
    const std::size_t hash = line.find('#');
    if(hash != std::string::npos)
      line.resize(hash);
    std::istringstream words(line);
    entries.clear();
    for(double d; words >> CGAL::IO::iformat(d);)
      entries.push_back(d);
  };
  // A colour of `count` entries from `first` (CGAL's count of 0 means none).
  // One entry indexes a colour map; three or four are integers 0..255 or reals 0..1.
  auto color_problem = [&](std::size_t first, std::size_t count) -> std::string {
    if(count == 0)
      return "has no colour, but an earlier one has";
    if(count != 1 && count != 3 && count != 4)
      return "has " + std::to_string(count) + " colour components; COFF expects 1, 3 or 4";
    if(count == 1)
      return entries[first] >= 0 && entries[first] < 2147483647. ? std::string() : "has a colour index out of range";
    bool integral = true;
    for(std::size_t k = first; k < first + 3; ++k)
      integral = integral && std::floor(entries[k]) == entries[k];
    for(std::size_t k = first; k < first + 3; ++k)
      if(!(entries[k] >= 0 && entries[k] <= (integral ? 255. : 1.)))
        return "has a colour component " + text(entries[k]) + " outside " + (integral ? "0..255" : "0..1");
    return std::string();
  };

  const std::size_t normal_entries = normals ? 3 : 0;
  bool has_vertex_colors = false;
  for(int i = 0; i < nv; ++i)
  {
    read_line();
    if(entries.empty() && !in)
      return where + "the file ends after " + std::to_string(i) + " of " + std::to_string(nv) + " vertices";
    if(entries.size() < 3 + normal_entries)
      return where + "vertex " + std::to_string(i) + " has fewer than " + std::to_string(3 + normal_entries) +
             (normals ? " numbers (a point and a normal)" : " coordinates");
    if(colors)
    {
      const std::size_t color_entries = entries.size() - 3 - normal_entries;
      has_vertex_colors = has_vertex_colors || color_entries != 0; // as in CGAL, once set it stays
      if(has_vertex_colors)
      {
        const std::string problem = color_problem(3 + normal_entries, color_entries);
        if(!problem.empty())
          return where + "vertex " + std::to_string(i) + " " + problem;
      }
    }
    if(!in.good())
      return std::string(); // CGAL stops here and reports the failure
  }
  bool has_face_colors = false;
  for(int f = 0; f < nf; ++f)
  {
    read_line();
    if(entries.empty() && !in)
      return where + "the file ends after " + std::to_string(f) + " of " + std::to_string(nf) + " faces";
    if(entries.empty() || !(entries[0] >= 3) || std::floor(entries[0]) != entries[0] ||
       entries[0] + 1 > double(entries.size()))
      return where + "face " + std::to_string(f) + " does not list at least 3 vertex indices";
    const std::size_t k = std::size_t(entries[0]);
    for(std::size_t v = 1; v <= k; ++v)
      if(!is_index(entries[v], nv))
        return where + "face " + std::to_string(f) + " refers to vertex " + text(entries[v]) + ", but there are " +
               std::to_string(nv) + " vertices";
    if(colors)
    {
      const std::size_t color_entries = entries.size() - (k + 1);
      has_face_colors = has_face_colors || color_entries != 0;
      if(has_face_colors)
      {
        const std::string problem = color_problem(k + 1, color_entries);
        if(!problem.empty())
          return where + "face " + std::to_string(f) + " " + problem;
      }
    }
  }
  return std::string();
}

/// What the header of a PLY file declares: its format, where its body starts,
/// and each element's count and properties (a list's count type, or "").
struct Ply_layout
{
  struct Property
  {
    std::string count_type, type;
  };
  struct Element
  {
    std::string name;
    unsigned long long count = 0;
    std::vector<Property> properties;
  };
  std::string format;
  std::streamoff body = 0;
  std::vector<Element> elements;
};

/// CGAL's PLY reader trusts the header: a property before any element, vertex
/// coordinates that are not `float` or `double`, or a list counted by a real
/// number make it dereference invalid memory or convert unchecked. The header
/// is therefore checked against the PLY grammar first, into `layout`.
inline std::string check_ply_header(const std::string& path, Ply_layout& layout)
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
  auto is_real = [](const std::string& t) {
    return t == "float" || t == "double" || t == "float32" || t == "float64";
  };
  const std::string bad = "'" + path + "': malformed PLY header: ";
  std::ifstream in(path, std::ios::binary);
  std::string line;
  if(!std::getline(in, line) || line.substr(0, 3) != "ply")
    return bad + "the first line is not 'ply'";
  bool has_format = false;
  for(int count = 0; count < 100000 && std::getline(in, line); ++count)
  {
    std::istringstream words(line);
    std::vector<std::string> w;
    for(std::string t; words >> t;)
      w.push_back(t);
    if(w.empty() || w[0] == "comment" || w[0] == "obj_info")
      continue;
    if(w[0] == "end_header")
    {
      layout.body = in.tellg();
      if(!has_format)
        return bad + "no format line";
      // every item takes a byte at least (CGAL's reader loops over the items of
      // an element without properties too)
      std::error_code ec;
      const auto size = std::filesystem::file_size(path, ec);
      for(const auto& e : layout.elements)
        if(!ec && e.count > size)
          return "'" + path + "': the header declares " + std::to_string(e.count) + " " + e.name +
                 " items, more than the file's " + std::to_string(size) + " bytes can hold";
      return std::string();
    }
    if(w[0] == "format")
    {
      if(w.size() != 3 || (w[1] != "ascii" && w[1] != "binary_little_endian" && w[1] != "binary_big_endian"))
        return bad + "unknown format line '" + line + "'";
      has_format = true;
      layout.format = w[1];
    }
    else if(w[0] == "element")
    {
      if(w.size() != 3 || !is_count(w[2]))
        return bad + "element line '" + line + "' needs a name and a count";
      layout.elements.push_back({w[1], std::stoull(w[2]), {}});
    }
    else if(w[0] == "property")
    {
      if(layout.elements.empty())
        return bad + "a property comes before any element";
      const std::string& element = layout.elements.back().name;
      if(w.size() == 5 && w[1] == "list")
      {
        if(!is_scalar(w[2]) || !is_scalar(w[3]))
          return bad + "unknown list types in '" + line + "'";
        if(is_real(w[2]))
          return bad + "a list is counted by a real number in '" + line + "'";
        layout.elements.back().properties.push_back({w[2], w[3]});
      }
      else if(w.size() == 3 && is_scalar(w[1]))
      {
        if(element == "vertex" && (w[2] == "x" || w[2] == "y" || w[2] == "z") && !is_real(w[1]))
          return "'" + path + "': vertex coordinate '" + w[2] + "' has type '" + w[1] + "'; expected float or double";
        layout.elements.back().properties.push_back({std::string(), w[1]});
      }
      else
        return bad + "property line '" + line + "'";
    }
    else
      return bad + "unexpected line '" + line.substr(0, 40) + "'";
  }
  return bad + "no end_header line";
}

/// CGAL's PLY reader sizes a list from its count before it reads the entries:
/// a 32-bit count of a few billion allocates gigabytes, a negative one turns
/// into a huge size, and a binary file that ends inside a count leaves it
/// undefined. When a list is counted by a 32-bit or a signed integer, the body
/// is therefore walked first as CGAL's reader reads it, and a negative count or
/// one larger than the rest of the file can hold is refused. Unsigned 8- and
/// 16-bit counts (the usual `list uchar int`) are bounded by their type and
/// need no walk.
inline std::string check_ply_lists(const std::string& path, const Ply_layout& layout)
{
  auto is_checked = [](const std::string& t) {
    return !t.empty() && t != "uchar" && t != "uint8" && t != "ushort" && t != "uint16";
  };
  bool walk = false;
  for(const auto& e : layout.elements)
    for(const auto& p : e.properties)
      walk = walk || is_checked(p.count_type);
  if(!walk)
    return std::string();
  std::error_code ec;
  const auto size = std::streamoff(std::filesystem::file_size(path, ec));
  std::ifstream in(path, std::ios::binary);
  if(ec || !in.seekg(layout.body))
    return std::string();
  const bool ascii = layout.format == "ascii";
  const bool swap = layout.format == "binary_big_endian";
  auto bytes = [](const std::string& t) -> std::streamsize {
    if(t == "char" || t == "uchar" || t == "int8" || t == "uint8")
      return 1;
    if(t == "short" || t == "ushort" || t == "int16" || t == "uint16")
      return 2;
    return (t == "double" || t == "float64") ? 8 : 4;
  };
  auto is_signed = [](const std::string& t) { return t == "char" || t == "int8" || t == "short" || t == "int16" ||
                                                      t == "int" || t == "int32"; };
  // One value of type `t`, read as CGAL's reader reads it; false where it stops.
  auto read = [&](const std::string& t, double& value) -> bool {
    if(ascii)
    {
      auto get = [&](auto v) {
        const bool ok = bool(in >> v);
        value = double(v);
        return ok;
      };
      if(bytes(t) <= 2) // CGAL reads bytes as short or unsigned short too
        return is_signed(t) ? get(short(0)) : get((unsigned short)0);
      if(t == "int" || t == "int32")
        return get(std::int32_t(0));
      if(t == "uint" || t == "uint32")
        return get(std::uint32_t(0));
      if(bytes(t) == 4)
      {
        float v = 0.f;
        const bool ok = bool(in >> CGAL::IO::iformat(v));
        value = v;
        return ok;
      }
      double v = 0.;
      const bool ok = bool(in >> CGAL::IO::iformat(v));
      value = v;
      return ok;
    }
    // binary: only counts are decoded, all of them integers of up to 4 bytes
    unsigned char b[4] = {0, 0, 0, 0};
    const std::streamsize n = bytes(t);
    if(!in.read(reinterpret_cast<char*>(b), n))
      return false;
    if(swap)
      std::reverse(b, b + n);
    std::uint64_t u = 0;
    for(std::streamsize k = n; k-- > 0;)
      u = (u << 8) | b[k];
    const std::uint64_t range = std::uint64_t(1) << (8 * n);
    value = (is_signed(t) && u >= range / 2) ? double(u) - double(range) : double(u);
    return true;
  };
  for(const auto& e : layout.elements)
    for(unsigned long long item = 0; item < e.count; ++item)
      for(const auto& p : e.properties)
      {
        double count = 1.;
        if(!p.count_type.empty() && !read(p.count_type, count))
          return std::string(); // CGAL stops here and reports the failure
        if(is_checked(p.count_type))
        {
          const std::streamoff left = size - std::streamoff(in.tellg());
          // CGAL converts the count to an unsigned size: a negative one is huge
          const double room = ascii ? double(left + 1) / 2. : double(left) / double(bytes(p.type));
          if(count < 0 || count > room)
            return "'" + path + "': " + e.name + " " + std::to_string(item) + " declares a list of " +
                   std::to_string(static_cast<long long>(count)) + " entries" +
                   (count < 0 ? std::string() : ", more than the rest of the file holds");
        }
        if(!ascii)
        {
          const std::streamsize skip = std::streamsize(count) * bytes(p.type);
          if(!in.ignore(skip) || in.gcount() != skip)
            return std::string();
          continue;
        }
        double ignored = 0.;
        for(double k = 0; k < count; ++k)
          if(!read(p.type, ignored))
            return std::string();
      }
  return std::string();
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
    Ply_layout layout;
    std::string header_problem = check_ply_header(path, layout);
    if(header_problem.empty())
      header_problem = check_ply_lists(path, layout);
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
  // Polygons are triangulated by hole filling over their own corners, which
  // always gives a consistent triangulation: CGAL 5.5.1's default, a constrained
  // Delaunay triangulation of the projected polygon, writes out of bounds on some
  // self-intersecting polygons. Hole filling costs the cube of a polygon's
  // corner count (and its square in memory), hence the bound.
  constexpr std::size_t largest_polygon = 100;
  for(std::size_t f = 0; f < polygons.size(); ++f)
  {
    if(polygons[f].size() < 3)
      return "'" + path + "': face " + std::to_string(f) + " has fewer than 3 vertices";
    if(polygons[f].size() > largest_polygon)
      return "'" + path + "': face " + std::to_string(f) + " has " + std::to_string(polygons[f].size()) +
             " corners; polygons of more than " + std::to_string(largest_polygon) +
             " are not triangulated here: triangulate the mesh first";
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
    if(!PMP::triangulate_faces(in.mesh, CGAL::parameters::use_delaunay_triangulation(false)))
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
