// Copyright (c) 2026 CGAL Relief contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The `relief` command-line tool.

#include <CGAL/Relief/edit_relief.h>
#include <CGAL/Relief/extract_relief.h>
#include <CGAL/Relief/measure_relief_distortion.h>

#include <CGAL/boost/graph/IO/OBJ.h>
#include <CGAL/boost/graph/IO/OFF.h>
#include <CGAL/boost/graph/IO/PLY.h>

#include "relief_io.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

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
  "  extract     separate the relief from its base surface (run 'relief extract --help')\n"
  "  translate   slide the relief over its base to a new place\n"
  "  rotate      turn the relief about the base normal at a vertex\n"
  "  scale       resize the relief from a vertex\n"
  "  distortion  measure an edit (edge lengths, angles, heights, validity) as JSON\n"
  "  (run 'relief COMMAND --help' for the options of each)\n"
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
  "  --smoothing-scale S the cut-off wavelength of the normal smoothing (input units,\n"
  "                      > 0): shapes narrower than S are relief; default: half the\n"
  "                      bounding box's diagonal, lowered on a closed mesh until a\n"
  "                      relief stands out (the report says which scale was used)\n"
  "  --detail-scale D    texture and scan noise narrower than D (input units, >= 0)\n"
  "                      are removed before the base is sought; 0 removes nothing;\n"
  "                      default: automatic (the report says which scale was used)\n"
  "  --report R.json     counts, threshold, orientation, components (vertices, area,\n"
  "                      maximum height, bounding box), warnings, confidence, the\n"
  "                      detail and smoothing scales used, seconds\n"
  "  --quiet             no progress messages (shown on stderr above 100,000 vertices)\n"
  "  -h, --help          this text\n"
  "\n"
  "No output file is written when the command fails; INPUT is never written.\n";

struct Extract_options
{
  std::string input, out_ply, base, heights, labels, relief_mesh, report, components, roi_vertices;
  std::vector<double> roi_sphere; // x, y, z, radius
  double threshold = std::numeric_limits<double>::quiet_NaN();
  double smoothing_scale = 0.; // 0: automatic
  double detail_scale = -1.;   // negative: automatic
  CGAL::Relief::Relief_orientation orientation = CGAL::Relief::Relief_orientation::automatic;
  bool quiet = false;
};

int fail(int code, const std::string& message)
{
  std::cerr << "relief: " << message << "\n";
  return code;
}

/// Empty when every named output can be created, is none of the inputs and is named once.
std::string check_outputs(const std::vector<std::string>& outputs, const std::vector<std::string>& inputs)
{
  for(std::size_t i = 0; i < outputs.size(); ++i)
  {
    if(outputs[i].empty())
      continue;
    for(const std::string& in : inputs)
      if(!in.empty() && RT::same_file(outputs[i], in))
        return "output '" + outputs[i] + "' is the input file '" + in + "'; choose another name";
    const std::string problem = RT::check_output_path(outputs[i]);
    if(!problem.empty())
      return problem;
    for(std::size_t j = 0; j < i; ++j)
      if(!outputs[j].empty() && RT::same_file(outputs[i], outputs[j]))
        return "'" + outputs[i] + "' is named for two outputs";
  }
  return std::string();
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
    else if(a == "--smoothing-scale")
    {
      std::string t;
      if(!value(t) || !parse_number(t.c_str(), o.smoothing_scale) || !(o.smoothing_scale > 0.))
        return fail(EXIT_USAGE, "--smoothing-scale needs a positive length, in input units");
    }
    else if(a == "--detail-scale")
    {
      std::string t;
      if(!value(t) || !parse_number(t.c_str(), o.detail_scale) || !(o.detail_scale >= 0.))
        return fail(EXIT_USAGE, "--detail-scale needs a length of at least 0, in input units (0: remove nothing)");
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
  const std::string output_problem = check_outputs(outputs, {o.input});
  if(!output_problem.empty())
    return fail(EXIT_USAGE, output_problem);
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
  const auto np = RP::height_threshold(
    o.threshold,
    RP::relief_orientation(o.orientation,
                           RP::smoothing_scale(o.smoothing_scale,
                                               RP::detail_scale(o.detail_scale, RP::progress_callback(progress)))));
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
      // JSON has no NaN or infinity: such a number is written as null
      auto num = [](double x) {
        std::ostringstream text;
        text << std::setprecision(10) << x;
        return std::isfinite(x) ? text.str() : std::string("null");
      };
      s << std::setprecision(10) << "{\n"
        << "  \"input\": \"" << json_escape(o.input) << "\",\n"
        << "  \"vertices\": " << nv << ",\n"
        << "  \"faces\": " << mesh.number_of_faces() << ",\n"
        << "  \"orientation\": \"" << (lowered ? "lowered" : "raised") << "\",\n";
      s << "  \"threshold\": " << num(result.threshold) << ",\n"
        << "  \"threshold_from_user\": " << (result.threshold_from_user ? "true" : "false") << ",\n"
        << "  \"relief_vertices\": " << result.number_of_relief_vertices << ",\n"
        << "  \"relief_found\": " << (result.number_of_relief_vertices > 0 ? "true" : "false") << ",\n"
        << "  \"confidence\": \"" << (result.confidence == CGAL::Relief::Extraction_confidence::low ? "low" : "high")
        << "\",\n"
        << "  \"warnings\": [";
      for(std::size_t k = 0; k < result.warnings.size(); ++k)
        s << (k ? ", " : "") << '"' << json_escape(result.warnings[k]) << '"';
      s << "],\n"
        << "  \"detail_scale\": " << num(result.detail_scale) << ",\n"
        << "  \"smoothing_scale\": " << num(result.smoothing_scale) << ",\n"
        << "  \"anchoring\": \"" << (result.anchored_on_background_patch ? "background patch" : "boundary") << "\",\n"
        << "  \"region_of_interest\": " << (has_roi ? "true" : "false") << ",\n"
        << "  \"components\": [";
      for(std::size_t k = 0; k < result.components.size(); ++k)
      {
        const auto& c = result.components[k];
        s << (k ? ",\n    " : "\n    ") << "{\"id\": " << c.id << ", \"vertices\": " << c.number_of_vertices
          << ", \"area\": " << num(c.area) << ", \"max_height\": " << num(c.max_height) << ", \"bbox\": [" << num(c.bbox_min.x())
          << ", " << num(c.bbox_min.y()) << ", " << num(c.bbox_min.z()) << ", " << num(c.bbox_max.x()) << ", " << num(c.bbox_max.y())
          << ", " << num(c.bbox_max.z()) << "], \"touches_boundary\": " << (c.touches_boundary ? "true" : "false") << "}";
      }
      s << (result.components.empty() ? "" : "\n  ") << "],\n"
        << "  \"max_relief_height\": " << num(hmax) << ",\n"
        << "  \"refinement_rounds\": " << result.refinement_rounds << ",\n"
        << "  \"mixture\": {\"background\": {\"weight\": " << num(result.mixture.background_weight)
        << ", \"mean\": " << num(result.mixture.background_mean) << ", \"sigma\": " << num(result.mixture.background_sigma)
        << "}, \"relief\": {\"weight\": " << num(result.mixture.relief_weight) << ", \"mean\": " << num(result.mixture.relief_mean)
        << ", \"sigma\": " << num(result.mixture.relief_sigma) << "}},\n"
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

const char* edit_help =
  "usage: relief translate INPUT --handle V --to X Y Z -o OUT [options]\n"
  "       relief rotate INPUT --center V --angle DEGREES [--keep-lengths] -o OUT [options]\n"
  "       relief scale INPUT --center V --factor S [--keep-height] -o OUT [options]\n"
  "\n"
  "Moves, turns or resizes the relief of INPUT over its base surface, keeping its\n"
  "shape and its height over the base (Chen et al. 2011, Section 4.1), and writes\n"
  "the edited surface to OUT (OFF, PLY or OBJ): where the relief was, the surface\n"
  "becomes the base; where it goes, the background under it is replaced.\n"
  "V is an input vertex index (0-based, input file order) on the relief; --to is a\n"
  "point near the surface, projected on the base; the angle is counterclockwise\n"
  "seen from above the base; the scale is isotropic (heights too) unless --keep-height.\n"
  "A turn is the exact rigid turn of the footprint over the base; on a base curved\n"
  "unequally in different directions (a cylinder, a saddle) that stretches the edges\n"
  "above it, and --keep-lengths turns the footprint so that their lengths stay instead.\n"
  "\n"
  "options:\n"
  "  --labels L.txt          reuse a segmentation of 'relief extract --labels' (one 1/0 per\n"
  "                          input vertex); otherwise the tool extracts the relief first\n"
  "  --labels-out LO.txt     one 1/0 per vertex of OUT: 1 for relief\n"
  "  --correspondence C.txt  per vertex of OUT, the input vertex it comes from, or -1 for a\n"
  "                          vertex the edit created; every input relief vertex appears once\n"
  "  --quiet                 no messages but errors\n"
  "\n"
  "exit codes: 0 success, 1 bad usage, 2 unreadable or invalid input, 3 the edit cannot\n"
  "be made (vertex not on the relief, target off the surface, relief pushed across the\n"
  "mesh boundary, factor <= 0, no relief), 4 an output could not be written.\n"
  "Nothing is written when the command fails; INPUT is never written.\n";

const char* distortion_help =
  "usage: relief distortion BEFORE AFTER --correspondence C.txt --labels L.txt [--keep-height]\n"
  "\n"
  "Prints as JSON how an edit changed the relief: the standard deviation of the relief\n"
  "edge-length ratios after/before with the scale factor taken out, the RMS change of\n"
  "the triangle angles, the RMS change of the heights over the base and the RMS height\n"
  "of the created background (both over the relief height), and the validity of AFTER\n"
  "(manifold, no self-intersection, boundary unchanged, background unchanged away from\n"
  "the relief). L.txt labels BEFORE; C.txt is the --correspondence of the edit.\n"
  "--keep-height: the heights were meant to stay (a footprint-only scaling).\n"
  "exit codes: 0 measured, 1 bad usage or side file, 2 unreadable mesh, 3 not measurable.\n";

bool read_vertex_index(const char* text, std::size_t count, std::size_t& index)
{
  char* end = nullptr;
  const long long k = std::strtoll(text, &end, 10);
  if(end == text || *end != '\0' || k < 0 || std::size_t(k) >= count)
    return false;
  index = std::size_t(k);
  return true;
}

/// One integer per line (white space separated), exactly `count` of them, each in [lo, hi].
std::string read_integers(const std::string& path, std::size_t count, long lo, long hi, std::vector<long>& values)
{
  std::ifstream in(path);
  if(!in)
    return "cannot read '" + path + "'";
  values.clear();
  std::string word;
  while(in >> word)
  {
    char* end = nullptr;
    const long long k = std::strtoll(word.c_str(), &end, 10);
    if(end == word.c_str() || *end != '\0' || k < lo || k > hi)
      return "'" + path + "': '" + word + "' is not an integer from " + std::to_string(lo) + " to " + std::to_string(hi);
    values.push_back(long(k));
  }
  if(values.size() != count)
    return "'" + path + "' has " + std::to_string(values.size()) + " values for " + std::to_string(count) + " vertices";
  return std::string();
}

void write_mesh(std::ostream& s, const std::string& path, const RT::Mesh& mesh)
{
  const std::string ext = RT::lower_extension(path);
  const auto np = CGAL::parameters::stream_precision(17);
  if(ext == ".off")
    CGAL::IO::write_OFF(s, mesh, np);
  else if(ext == ".ply")
    CGAL::IO::write_PLY(s, mesh, np);
  else
    CGAL::IO::write_OBJ(s, mesh, np);
}

int run_edit(const std::string& command, int argc, char** argv)
{
  std::string input, output, labels, labels_out, correspondence;
  std::vector<double> to;
  std::string vertex_text;
  double angle = std::numeric_limits<double>::quiet_NaN(), factor = std::numeric_limits<double>::quiet_NaN();
  bool keep_height = false, keep_lengths = false, quiet = false;
  const std::string vertex_option = command == "translate" ? "--handle" : "--center";
  for(int i = 0; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto value = [&](std::string& out) {
      if(i + 1 >= argc)
        return false;
      out = argv[++i];
      return true;
    };
    if(a == "-h" || a == "--help")
    {
      std::cout << edit_help;
      return EXIT_OK;
    }
    else if(a == "-o")
    {
      if(!value(output))
        return fail(EXIT_USAGE, "-o needs a file name");
    }
    else if(a == "--labels" || a == "--labels-out" || a == "--correspondence")
    {
      std::string& target = a == "--labels" ? labels : (a == "--labels-out" ? labels_out : correspondence);
      if(!value(target))
        return fail(EXIT_USAGE, a + " needs a file name");
    }
    else if(a == vertex_option)
    {
      if(!value(vertex_text))
        return fail(EXIT_USAGE, a + " needs a vertex index");
    }
    else if(a == "--to" && command == "translate")
    {
      to.clear();
      for(int k = 0; k < 3; ++k)
      {
        double x;
        if(i + 1 >= argc || !parse_number(argv[i + 1], x))
          return fail(EXIT_USAGE, "--to needs three numbers: X Y Z");
        to.push_back(x);
        ++i;
      }
    }
    else if(a == "--angle" && command == "rotate")
    {
      std::string t;
      if(!value(t) || !parse_number(t.c_str(), angle))
        return fail(EXIT_USAGE, "--angle needs a number of degrees");
    }
    else if(a == "--factor" && command == "scale")
    {
      std::string t;
      if(!value(t) || !parse_number(t.c_str(), factor))
        return fail(EXIT_USAGE, "--factor needs a number");
    }
    else if(a == "--keep-height" && command == "scale")
      keep_height = true;
    else if(a == "--keep-lengths" && command == "rotate")
      keep_lengths = true;
    else if(a == "--quiet")
      quiet = true;
    else if(!a.empty() && a[0] == '-')
      return fail(EXIT_USAGE, "unknown option '" + a + "' (see 'relief " + command + " --help')");
    else if(input.empty())
      input = a;
    else
      return fail(EXIT_USAGE, "more than one input file ('" + input + "' and '" + a + "')");
  }
  if(input.empty())
    return fail(EXIT_USAGE, command + " needs an input mesh (see 'relief " + command + " --help')");
  if(vertex_text.empty())
    return fail(EXIT_USAGE, command + " needs " + vertex_option + " V");
  if(command == "translate" && to.empty())
    return fail(EXIT_USAGE, "translate needs --to X Y Z");
  if(command == "rotate" && std::isnan(angle))
    return fail(EXIT_USAGE, "rotate needs --angle DEGREES");
  if(command == "scale" && std::isnan(factor))
    return fail(EXIT_USAGE, "scale needs --factor S");
  if(output.empty())
    return fail(EXIT_USAGE, command + " needs -o OUT");
  const std::string ext = RT::lower_extension(output);
  if(ext != ".off" && ext != ".ply" && ext != ".obj")
    return fail(EXIT_USAGE, "-o writes OFF, PLY or OBJ: name the file *.off, *.ply or *.obj");
  const std::vector<std::string> outputs = {output, labels_out, correspondence};
  const std::string output_problem = check_outputs(outputs, {input, labels});
  if(!output_problem.empty())
    return fail(EXIT_USAGE, output_problem);
  if(command == "scale" && !(factor > 0.))
    return fail(EXIT_ALGORITHM, "the scale factor must be > 0");

  RT::Input_mesh in;
  const std::string read_error = RT::read_input_mesh(input, in);
  if(!read_error.empty())
    return fail(EXIT_INPUT, read_error);
  RT::Mesh& mesh = in.mesh;
  const std::size_t nv = mesh.number_of_vertices();
  std::size_t vertex = 0;
  if(!read_vertex_index(vertex_text.c_str(), nv, vertex))
    return fail(EXIT_USAGE, vertex_option + " '" + vertex_text + "' is not a vertex index below " + std::to_string(nv));
  const RT::Mesh::Vertex_index v(static_cast<RT::Mesh::size_type>(vertex));

  auto relief = mesh.add_property_map<RT::Mesh::Vertex_index, bool>("v:relief_edit", false).first;
  auto base = mesh.add_property_map<RT::Mesh::Vertex_index, RT::Point>("v:relief_base").first;
  std::unique_ptr<CGAL::Relief::Relief_editor<RT::Mesh> > editor;
  if(!labels.empty())
  {
    std::vector<long> values;
    const std::string problem = read_integers(labels, nv, 0, 1, values);
    if(!problem.empty())
      return fail(EXIT_USAGE, problem);
    for(auto w : mesh.vertices())
      relief[w] = values[w.idx()] == 1;
    editor = std::make_unique<CGAL::Relief::Relief_editor<RT::Mesh> >(mesh, relief);
  }
  else
  {
    const auto r = CGAL::Relief::extract_relief(mesh);
    if(!r.success)
      return fail(EXIT_ALGORITHM, "extraction failed: " + r.message);
    for(auto w : mesh.vertices())
    {
      relief[w] = r.is_relief[w.idx()];
      base[w] = r.base_points[w.idx()];
    }
    if(!quiet)
      std::cerr << "relief: extracted " << r.number_of_relief_vertices << " relief vertices\n";
    editor = std::make_unique<CGAL::Relief::Relief_editor<RT::Mesh> >(mesh, relief,
                                                                         RP::base_point_map(base));
  }
  if(!editor->is_valid())
    return fail(EXIT_ALGORITHM, editor->error());
  CGAL::Relief::Edit_result moved;
  if(command == "translate")
    moved = editor->translate(v, RT::Point(to[0], to[1], to[2]));
  else if(command == "rotate")
    moved = editor->rotate(v, angle * M_PI / 180., keep_lengths);
  else
    moved = editor->scale(v, factor, keep_height);
  if(!moved.success)
    return fail(EXIT_ALGORITHM, moved.message);
  RT::Mesh out;
  const CGAL::Relief::Edit_result composed = editor->compose(out);
  if(!composed.success)
    return fail(EXIT_ALGORITHM, composed.message);

  std::vector<std::pair<std::string, std::function<void(std::ostream&)> > > jobs;
  jobs.emplace_back(output, [&](std::ostream& s) { write_mesh(s, output, out); });
  if(!labels_out.empty())
    jobs.emplace_back(labels_out, [&](std::ostream& s) {
      for(bool r : composed.is_relief)
        s << (r ? 1 : 0) << '\n';
    });
  if(!correspondence.empty())
    jobs.emplace_back(correspondence, [&](std::ostream& s) {
      for(long k : composed.source)
        s << k << '\n';
    });
  for(const auto& job : jobs)
  {
    const std::string problem = RT::write_atomically(job.first, job.second);
    if(!problem.empty())
    {
      for(const auto& done : jobs)
        if(&done == &job)
          break;
        else
          std::remove(done.first.c_str());
      return fail(EXIT_WRITE, problem);
    }
  }
  if(!quiet)
    std::cerr << "relief: " << command << ": " << editor->number_of_moving_vertices() << " vertices moved in "
              << moved.steps << " steps (" << std::setprecision(3) << moved.move_seconds + composed.compose_seconds
              << " s), " << out.number_of_vertices() << " vertices written\n";
  return EXIT_OK;
}

int run_distortion(int argc, char** argv)
{
  std::vector<std::string> files;
  std::string correspondence, labels;
  bool keep_height = false;
  for(int i = 0; i < argc; ++i)
  {
    const std::string a = argv[i];
    if(a == "-h" || a == "--help")
    {
      std::cout << distortion_help;
      return EXIT_OK;
    }
    else if((a == "--correspondence" || a == "--labels") && i + 1 < argc)
      (a == "--labels" ? labels : correspondence) = argv[++i];
    else if(a == "--keep-height")
      keep_height = true;
    else if(!a.empty() && a[0] == '-')
      return fail(EXIT_USAGE, "unknown or incomplete option '" + a + "' (see 'relief distortion --help')");
    else
      files.push_back(a);
  }
  if(files.size() != 2 || correspondence.empty() || labels.empty())
    return fail(EXIT_USAGE, "distortion needs BEFORE AFTER --correspondence C.txt --labels L.txt");
  RT::Input_mesh before, after;
  std::string problem = RT::read_input_mesh(files[0], before);
  if(problem.empty())
    problem = RT::read_input_mesh(files[1], after);
  if(!problem.empty())
    return fail(EXIT_INPUT, problem);
  const std::size_t nb = before.mesh.number_of_vertices(), na = after.mesh.number_of_vertices();
  std::vector<long> source, label;
  problem = read_integers(correspondence, na, -1, long(nb) - 1, source);
  if(problem.empty())
    problem = read_integers(labels, nb, 0, 1, label);
  if(!problem.empty())
    return fail(EXIT_USAGE, problem);
  auto relief = before.mesh.add_property_map<RT::Mesh::Vertex_index, bool>("v:relief_edit", false).first;
  for(auto w : before.mesh.vertices())
    relief[w] = label[w.idx()] == 1;
  const CGAL::Relief::Relief_distortion d = CGAL::Relief::measure_relief_distortion(
    before.mesh, after.mesh, source, relief, RP::keep_height(keep_height));
  if(!d.success)
    return fail(EXIT_ALGORITHM, "cannot measure: " + d.message);
  auto yes = [](bool b) { return b ? "true" : "false"; };
  std::cout << std::setprecision(6) << "{\n"
            << "  \"relief_vertices\": " << d.relief_vertices << ",\n"
            << "  \"relief_height\": " << d.relief_height << ",\n"
            << "  \"scale_factor\": " << d.scale_factor << ",\n"
            << "  \"edge_length_ratio_sd\": " << d.edge_length_ratio_sd << ",\n"
            << "  \"rms_angle_error_degrees\": " << d.rms_angle_error_degrees << ",\n"
            << "  \"height_error\": " << d.height_error << ",\n"
            << "  \"vacated_height\": " << d.vacated_height << ",\n"
            << "  \"created_vertices\": " << d.created_vertices << ",\n"
            << "  \"every_relief_vertex_once\": " << yes(d.every_relief_vertex_once) << ",\n"
            << "  \"manifold\": " << yes(d.manifold) << ",\n"
            << "  \"self_intersects\": " << yes(d.self_intersects) << ",\n"
            << "  \"boundary_unchanged\": " << yes(d.boundary_unchanged) << ",\n"
            << "  \"far_background_moved\": " << d.far_background_moved << ",\n"
            << "  \"valid\": " << yes(d.valid()) << "\n"
            << "}\n";
  return EXIT_OK;
}

/// Keeps the memory the stages free in the process. Each stage frees buffers
/// of tens to hundreds of MB that the next one allocates again (factors,
/// matrices, the textured refill's systems every round); glibc hands blocks
/// above its mmap threshold (at most 32 MB) back to the kernel, and the next
/// stage then faults in every page again. 1 GB keeps the largest buffer of a
/// million-vertex extraction (the base's factor, 646 MB). Measured: a textured
/// 250,000-vertex mesh 45.8 to 38.2 s (980K page faults to 227K), pizza.obj
/// 3.65 to 3.34 s, bumpy-cube.obj 6.2 to 5.6 s; the peak memory grows by at
/// most 8% (a million vertices, where every page is touched once anyway).
/// Allocator settings in the environment (MALLOC_*_ or GLIBC_TUNABLES) win.
void keep_freed_memory()
{
#if defined(__GLIBC__)
  if(std::getenv("MALLOC_MMAP_THRESHOLD_") != nullptr || std::getenv("MALLOC_TRIM_THRESHOLD_") != nullptr ||
     std::getenv("GLIBC_TUNABLES") != nullptr)
    return;
  constexpr int one_gigabyte = 1 << 30;
  mallopt(M_MMAP_THRESHOLD, one_gigabyte);
  mallopt(M_TRIM_THRESHOLD, one_gigabyte);
#endif
}

} // namespace

int main(int argc, char** argv)
{
  keep_freed_memory();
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
    if(command == "translate" || command == "rotate" || command == "scale")
      return run_edit(command, argc - 2, argv + 2);
    if(command == "distortion")
      return run_distortion(argc - 2, argv + 2);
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
