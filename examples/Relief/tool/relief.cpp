// Copyright (c) 2026 CGAL Relief contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The `relief` command-line tool.

#include <CGAL/Relief/extract_relief.h>

#include "relief_io.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace RT = Relief_tool;
namespace RP = CGAL::Relief::parameters;

enum Exit_code
{
  EXIT_OK = 0,
  EXIT_USAGE = 1,     // bad command line, or an output path that cannot be created
  EXIT_INPUT = 2,     // unreadable or invalid input mesh
  EXIT_ALGORITHM = 3, // the algorithm cannot run on this input
  EXIT_WRITE = 4      // an output could not be written
};

const char* main_help =
  "relief - extract bas-reliefs from triangle meshes (CGAL Relief)\n"
  "\n"
  "usage: relief COMMAND [OPTIONS]\n"
  "\n"
  "commands:\n"
  "  extract   separate the relief from its base surface (run 'relief extract --help')\n"
  "\n"
  "exit codes: 0 success, 1 bad usage or output path, 2 unreadable or invalid input,\n"
  "            3 the algorithm cannot run on this input, 4 an output could not be written\n";

const char* extract_help =
  "usage: relief extract INPUT [options]\n"
  "\n"
  "Finds the smooth base surface under the relief of INPUT (OFF, OBJ, PLY or STL),\n"
  "the signed height of every vertex over it, and which vertices are relief.\n"
  "The mesh boundary anchors the base surface; a closed mesh is anchored on its\n"
  "largest patch of background (or give a region of interest). Fine texture and\n"
  "scan noise are recognised and kept in the background.\n"
  "Per-vertex outputs follow the vertex order of INPUT (for STL, identical facet\n"
  "corners are welded in order of first appearance).\n"
  "\n"
  "options:\n"
  "  -o OUT.ply          the mesh with per-vertex 'height' and 'label' properties and\n"
  "                      colours (grey background, relief from yellow to red by height)\n"
  "  --base BASE.off     the base surface: the input's vertex count, order and faces\n"
  "  --heights H.txt     one signed height per input vertex, in input units\n"
  "  --labels L.txt      one label per input vertex: 1 relief, 0 background\n"
  "  --relief-mesh R.off the faces whose three vertices are relief, with their vertices\n"
  "  --components C.txt  one relief component id per input vertex: 1, 2, ... by\n"
  "                      decreasing size, 0 background\n"
  "  --roi-sphere X Y Z R  process only the faces whose vertices lie within distance R\n"
  "                      of (X, Y, Z); the region's boundary anchors the base\n"
  "  --roi-vertices F    process only the faces whose vertices are listed in F\n"
  "                      (0-based input vertex indices, separated by white space)\n"
  "  --threshold T       relief is what stands more than T (input units, > 0) above the\n"
  "                      base (below it, for an engraved relief); default: automatic\n"
  "  --orientation O     raised, lowered or auto (default auto)\n"
  "  --report R.json     counts, threshold, orientation, components (vertices, area,\n"
  "                      maximum height, bounding box), warnings, confidence, seconds\n"
  "  --quiet             no progress messages (shown on stderr above 100,000 vertices)\n"
  "  -h, --help          this text\n"
  "\n"
  "No output file is written when the command fails; INPUT is never written.\n";

struct Extract_options
{
  std::string input, out_ply, base, heights, labels, relief_mesh, report, components, roi_vertices;
  std::vector<double> roi_sphere; // x, y, z, radius
  double threshold = std::numeric_limits<double>::quiet_NaN();
  CGAL::Relief::Relief_orientation orientation = CGAL::Relief::Relief_orientation::automatic;
  bool quiet = false;
};

int fail(int code, const std::string& message)
{
  std::cerr << "relief: " << message << "\n";
  return code;
}

bool parse_number(const char* text, double& value)
{
  char* end = nullptr;
  value = std::strtod(text, &end);
  return end != text && *end == '\0' && std::isfinite(value);
}

std::string json_escape(const std::string& s)
{
  std::string r;
  for(char c : s)
  {
    if(c == '"' || c == '\\')
      r += '\\';
    if(static_cast<unsigned char>(c) < 0x20)
      continue;
    r += c;
  }
  return r;
}

void relief_colour(double t, int& r, int& g, int& b)
{
  // yellow (low) to red (high)
  t = std::min(1., std::max(0., t));
  r = 230;
  g = int(220 * (1. - t) + 30 * t);
  b = int(60 * (1. - t));
}

int run_extract(int argc, char** argv)
{
  Extract_options o;
  const std::map<std::string, std::string*> file_options = {{"-o", &o.out_ply},          {"--base", &o.base},
                                                            {"--heights", &o.heights},   {"--labels", &o.labels},
                                                            {"--relief-mesh", &o.relief_mesh}, {"--report", &o.report},
                                                            {"--components", &o.components}};
  for(int i = 0; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto value = [&](std::string& target) -> bool {
      if(i + 1 >= argc)
        return false;
      target = argv[++i];
      return true;
    };
    if(a == "-h" || a == "--help")
    {
      std::cout << extract_help;
      return EXIT_OK;
    }
    else if(file_options.count(a) != 0)
    {
      if(!value(*file_options.at(a)))
        return fail(EXIT_USAGE, a + " needs a file name");
    }
    else if(a == "--threshold")
    {
      std::string t;
      if(!value(t) || !parse_number(t.c_str(), o.threshold) || !(o.threshold > 0.))
        return fail(EXIT_USAGE, "--threshold needs a positive number");
    }
    else if(a == "--orientation")
    {
      std::string t;
      if(!value(t))
        return fail(EXIT_USAGE, "--orientation needs raised, lowered or auto");
      if(t == "raised")
        o.orientation = CGAL::Relief::Relief_orientation::raised;
      else if(t == "lowered")
        o.orientation = CGAL::Relief::Relief_orientation::lowered;
      else if(t == "auto")
        o.orientation = CGAL::Relief::Relief_orientation::automatic;
      else
        return fail(EXIT_USAGE, "--orientation needs raised, lowered or auto, not '" + t + "'");
    }
    else if(a == "--roi-sphere")
    {
      o.roi_sphere.clear();
      for(int k = 0; k < 4; ++k)
      {
        double x;
        if(i + 1 >= argc || !parse_number(argv[i + 1], x))
          return fail(EXIT_USAGE, "--roi-sphere needs four numbers: X Y Z R");
        o.roi_sphere.push_back(x);
        ++i;
      }
      if(!(o.roi_sphere[3] > 0.))
        return fail(EXIT_USAGE, "--roi-sphere needs a positive radius");
    }
    else if(a == "--roi-vertices")
    {
      if(!value(o.roi_vertices))
        return fail(EXIT_USAGE, "--roi-vertices needs a file name");
    }
    else if(a == "--quiet")
      o.quiet = true;
    else if(!a.empty() && a[0] == '-')
      return fail(EXIT_USAGE, "unknown option '" + a + "' (see 'relief extract --help')");
    else if(o.input.empty())
      o.input = a;
    else
      return fail(EXIT_USAGE, "more than one input file ('" + o.input + "' and '" + a + "')");
  }
  if(o.input.empty())
    return fail(EXIT_USAGE, "extract needs an input mesh (see 'relief extract --help')");

  if(!o.roi_sphere.empty() && !o.roi_vertices.empty())
    return fail(EXIT_USAGE, "give --roi-sphere or --roi-vertices, not both");
  const std::vector<std::string> outputs = {o.out_ply,     o.base,   o.heights,   o.labels,
                                            o.relief_mesh, o.report, o.components};
  for(std::size_t i = 0; i < outputs.size(); ++i)
  {
    if(outputs[i].empty())
      continue;
    if(RT::same_file(outputs[i], o.input))
      return fail(EXIT_USAGE, "output '" + outputs[i] + "' is the input file; choose another name");
    const std::string problem = RT::check_output_path(outputs[i]);
    if(!problem.empty())
      return fail(EXIT_USAGE, problem);
    for(std::size_t j = 0; j < i; ++j)
      if(!outputs[j].empty() && RT::same_file(outputs[i], outputs[j]))
        return fail(EXIT_USAGE, "'" + outputs[i] + "' is named for two outputs");
  }
  if(!o.out_ply.empty() && RT::lower_extension(o.out_ply) != ".ply")
    return fail(EXIT_USAGE, "-o writes PLY: name the file *.ply");

  RT::Input_mesh in;
  const std::string read_error = RT::read_input_mesh(o.input, in);
  if(!read_error.empty())
    return fail(EXIT_INPUT, read_error);
  const RT::Mesh& mesh = in.mesh;
  const std::size_t nv = mesh.number_of_vertices();
  const bool verbose = !o.quiet && nv > 100000;
  if(!o.quiet && in.welded)
    std::cerr << "relief: note: welded identical STL corners into " << nv << " vertices\n";
  if(!o.quiet && in.triangulated)
    std::cerr << "relief: note: polygonal faces were triangulated\n";

  auto roi = in.mesh.add_property_map<RT::Mesh::Vertex_index, bool>("v:relief_roi", true).first;
  const bool has_roi = !o.roi_sphere.empty() || !o.roi_vertices.empty();
  if(!o.roi_sphere.empty())
  {
    const RT::Point c(o.roi_sphere[0], o.roi_sphere[1], o.roi_sphere[2]);
    for(auto v : mesh.vertices())
      roi[v] = CGAL::squared_distance(mesh.point(v), c) <= o.roi_sphere[3] * o.roi_sphere[3];
  }
  if(!o.roi_vertices.empty())
  {
    std::ifstream list(o.roi_vertices);
    if(!list)
      return fail(EXIT_USAGE, "cannot read the vertex list '" + o.roi_vertices + "'");
    for(auto v : mesh.vertices())
      roi[v] = false;
    std::string word;
    while(list >> word)
    {
      char* end = nullptr;
      const long long k = std::strtoll(word.c_str(), &end, 10);
      if(end == word.c_str() || *end != '\0' || k < 0 || std::size_t(k) >= nv)
        return fail(EXIT_USAGE, "'" + o.roi_vertices + "': '" + word + "' is not a vertex index below " +
                                  std::to_string(nv));
      roi[RT::Mesh::Vertex_index(static_cast<RT::Mesh::size_type>(k))] = true;
    }
  }

  std::function<void(const std::string&)> progress;
  if(verbose)
    progress = [](const std::string& stage) { std::cerr << "relief: " << stage << "...\n"; };
  const auto np = RP::height_threshold(o.threshold, RP::relief_orientation(o.orientation, RP::progress_callback(progress)));
  const auto result = has_roi ? CGAL::Relief::extract_relief(mesh, RP::region_of_interest_map(roi, np))
                              : CGAL::Relief::extract_relief(mesh, np);
  if(!result.success)
    return fail(EXIT_ALGORITHM, "extraction failed: " + result.message);
  if(!o.quiet)
    for(const std::string& w : result.warnings)
      std::cerr << "relief: warning: " << w << "\n";

  const bool lowered = result.orientation == CGAL::Relief::Relief_orientation::lowered;
  double hmax = 0.;
  for(std::size_t i = 0; i < nv; ++i)
    if(result.is_relief[i])
      hmax = std::max(hmax, std::abs(result.heights[i]));

  std::vector<std::pair<std::string, std::function<void(std::ostream&)> > > jobs;
  if(!o.heights.empty())
    jobs.emplace_back(o.heights, [&](std::ostream& s) {
      s << std::setprecision(17);
      for(double h : result.heights)
        s << h << '\n';
    });
  if(!o.labels.empty())
    jobs.emplace_back(o.labels, [&](std::ostream& s) {
      for(bool r : result.is_relief)
        s << (r ? 1 : 0) << '\n';
    });
  if(!o.components.empty())
    jobs.emplace_back(o.components, [&](std::ostream& s) {
      for(int c : result.component_ids)
        s << c << '\n';
    });
  auto write_off = [&](std::ostream& s, const std::vector<RT::Point>& pts, bool relief_only) {
    std::vector<long> new_index(nv, -1);
    std::vector<std::array<std::size_t, 3> > faces;
    for(auto f : mesh.faces())
    {
      std::array<std::size_t, 3> t;
      int k = 0;
      for(auto v : vertices_around_face(mesh.halfedge(f), mesh))
        t[std::size_t(k++)] = std::size_t(v);
      if(relief_only && !(result.is_relief[t[0]] && result.is_relief[t[1]] && result.is_relief[t[2]]))
        continue;
      faces.push_back(t);
    }
    std::vector<std::size_t> kept;
    for(std::size_t i = 0; i < nv; ++i)
      if(!relief_only || result.is_relief[i])
      {
        new_index[i] = long(kept.size());
        kept.push_back(i);
      }
    s << "OFF\n" << kept.size() << ' ' << faces.size() << " 0\n" << std::setprecision(17);
    for(std::size_t i : kept)
      s << pts[i].x() << ' ' << pts[i].y() << ' ' << pts[i].z() << '\n';
    for(const auto& t : faces)
      s << "3 " << new_index[t[0]] << ' ' << new_index[t[1]] << ' ' << new_index[t[2]] << '\n';
  };
  std::vector<RT::Point> input_points(nv);
  for(auto v : mesh.vertices())
    input_points[std::size_t(v)] = mesh.point(v);
  if(!o.base.empty())
    jobs.emplace_back(o.base, [&](std::ostream& s) { write_off(s, result.base_points, false); });
  if(!o.relief_mesh.empty())
    jobs.emplace_back(o.relief_mesh, [&](std::ostream& s) { write_off(s, input_points, true); });
  if(!o.out_ply.empty())
    jobs.emplace_back(o.out_ply, [&](std::ostream& s) {
      s << "ply\nformat ascii 1.0\ncomment CGAL Relief: height over the base surface, label 1 = relief\n"
        << "element vertex " << nv << "\nproperty double x\nproperty double y\nproperty double z\n"
        << "property double height\nproperty uchar label\n"
        << "property uchar red\nproperty uchar green\nproperty uchar blue\n"
        << "element face " << mesh.number_of_faces() << "\nproperty list uchar int vertex_indices\nend_header\n"
        << std::setprecision(17);
      for(std::size_t i = 0; i < nv; ++i)
      {
        int r = 170, g = 170, b = 170;
        if(result.is_relief[i])
          relief_colour(hmax > 0. ? std::abs(result.heights[i]) / hmax : 1., r, g, b);
        const RT::Point& p = input_points[i];
        s << p.x() << ' ' << p.y() << ' ' << p.z() << ' ' << result.heights[i] << ' ' << (result.is_relief[i] ? 1 : 0)
          << ' ' << r << ' ' << g << ' ' << b << '\n';
      }
      for(auto f : mesh.faces())
      {
        s << '3';
        for(auto v : vertices_around_face(mesh.halfedge(f), mesh))
          s << ' ' << std::size_t(v);
        s << '\n';
      }
    });
  if(!o.report.empty())
    jobs.emplace_back(o.report, [&](std::ostream& s) {
      s << std::setprecision(10) << "{\n"
        << "  \"input\": \"" << json_escape(o.input) << "\",\n"
        << "  \"vertices\": " << nv << ",\n"
        << "  \"faces\": " << mesh.number_of_faces() << ",\n"
        << "  \"orientation\": \"" << (lowered ? "lowered" : "raised") << "\",\n";
      if(std::isfinite(result.threshold))
        s << "  \"threshold\": " << result.threshold << ",\n";
      else
        s << "  \"threshold\": null,\n";
      s << "  \"threshold_from_user\": " << (result.threshold_from_user ? "true" : "false") << ",\n"
        << "  \"relief_vertices\": " << result.number_of_relief_vertices << ",\n"
        << "  \"relief_found\": " << (result.number_of_relief_vertices > 0 ? "true" : "false") << ",\n"
        << "  \"confidence\": \"" << (result.confidence == CGAL::Relief::Extraction_confidence::low ? "low" : "high")
        << "\",\n"
        << "  \"warnings\": [";
      for(std::size_t k = 0; k < result.warnings.size(); ++k)
        s << (k ? ", " : "") << '"' << json_escape(result.warnings[k]) << '"';
      s << "],\n"
        << "  \"detail_scale\": " << result.detail_scale << ",\n"
        << "  \"anchoring\": \"" << (result.anchored_on_background_patch ? "background patch" : "boundary") << "\",\n"
        << "  \"region_of_interest\": " << (has_roi ? "true" : "false") << ",\n"
        << "  \"components\": [";
      for(std::size_t k = 0; k < result.components.size(); ++k)
      {
        const auto& c = result.components[k];
        s << (k ? ",\n    " : "\n    ") << "{\"id\": " << c.id << ", \"vertices\": " << c.number_of_vertices
          << ", \"area\": " << c.area << ", \"max_height\": " << c.max_height << ", \"bbox\": [" << c.bbox_min.x()
          << ", " << c.bbox_min.y() << ", " << c.bbox_min.z() << ", " << c.bbox_max.x() << ", " << c.bbox_max.y()
          << ", " << c.bbox_max.z() << "], \"touches_boundary\": " << (c.touches_boundary ? "true" : "false") << "}";
      }
      s << (result.components.empty() ? "" : "\n  ") << "],\n"
        << "  \"max_relief_height\": " << hmax << ",\n"
        << "  \"refinement_rounds\": " << result.refinement_rounds << ",\n"
        << "  \"mixture\": {\"background\": {\"weight\": " << result.mixture.background_weight
        << ", \"mean\": " << result.mixture.background_mean << ", \"sigma\": " << result.mixture.background_sigma
        << "}, \"relief\": {\"weight\": " << result.mixture.relief_weight << ", \"mean\": " << result.mixture.relief_mean
        << ", \"sigma\": " << result.mixture.relief_sigma << "}},\n"
        << "  \"seconds\": {\"remove_detail\": " << result.times.remove_detail
        << ", \"smooth_normals\": " << result.times.smooth_normals
        << ", \"reconstruct_base\": " << result.times.reconstruct_base
        << ", \"compute_heights\": " << result.times.compute_heights << ", \"segment\": " << result.times.segment
        << ", \"refine\": " << result.times.refine << ", \"total\": " << result.times.total() << "}\n"
        << "}\n";
    });
  for(const auto& job : jobs)
  {
    const std::string problem = RT::write_atomically(job.first, job.second);
    if(!problem.empty())
      return fail(EXIT_WRITE, problem);
  }
  if(!o.quiet)
    std::cerr << "relief: " << result.number_of_relief_vertices << " of " << nv << " vertices are relief in "
              << result.components.size() << " component" << (result.components.size() == 1 ? "" : "s") << " ("
              << (lowered ? "lowered" : "raised") << ", threshold " << result.threshold << ", "
              << std::setprecision(3) << result.times.total() << " s)\n";
  return EXIT_OK;
}

} // namespace

int main(int argc, char** argv)
{
  if(argc < 2)
  {
    std::cerr << main_help;
    return EXIT_USAGE;
  }
  const std::string command = argv[1];
  if(command == "-h" || command == "--help" || command == "help")
  {
    std::cout << main_help;
    return EXIT_OK;
  }
  try
  {
    if(command == "extract")
      return run_extract(argc - 2, argv + 2);
  }
  catch(const std::bad_alloc&)
  {
    return fail(EXIT_ALGORITHM, "out of memory");
  }
  catch(const std::exception& e)
  {
    return fail(EXIT_ALGORITHM, std::string("unexpected error: ") + e.what());
  }
  return fail(EXIT_USAGE, "unknown command '" + command + "' (see 'relief --help')");
}
