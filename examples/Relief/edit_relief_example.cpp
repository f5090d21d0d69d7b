// Extracts the relief of a mesh, then moves, turns and resizes it over its base
// with the free functions, measuring each edit.
//   edit_relief_example [OUT_PREFIX]   (default: no files; a generated disc on a cylinder)

#include <CGAL/Relief/edit_relief.h>
#include <CGAL/Relief/measure_relief_distortion.h>

#include "synthetic/synthetic_relief.h"

#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <iostream>
#include <string>

namespace RS = Relief_synthetic;
namespace RP = CGAL::Relief::parameters;
using Mesh = RS::Mesh;
using V = Mesh::Vertex_index;

int main(int argc, char** argv)
{
  RS::Case c;
  c.base = RS::Base::cylinder;
  c.resolution = 80;
  const Mesh input = RS::generate(c).mesh;

  // the segmentation and base surface, kept in property maps of the mesh
  Mesh mesh = input;
  auto relief = mesh.add_property_map<V, bool>("v:relief", false).first;
  auto base = mesh.add_property_map<V, RS::Point>("v:base").first;
  const auto extraction = CGAL::Relief::extract_relief(mesh, RP::is_relief_map(relief, RP::base_point_map(base)));
  if(!extraction)
  {
    std::cerr << "extraction failed: " << extraction.message << "\n";
    return 3;
  }
  // a handle near the middle of the relief (the disc's centre is (0.1, -0.05))
  V handle;
  double best = 1e9;
  for(auto v : mesh.vertices())
    if(relief[v] && std::hypot(mesh.point(v).x() - 0.1, mesh.point(v).y() + 0.05) < best)
    {
      best = std::hypot(mesh.point(v).x() - 0.1, mesh.point(v).y() + 0.05);
      handle = v;
    }

  for(const std::string op : {"translate", "rotate", "rotate_keeping_lengths", "scale"})
  {
    Mesh edited = mesh; // the edit replaces the mesh it is given
    auto edited_relief = edited.property_map<V, bool>("v:relief").first;
    auto edited_base = edited.property_map<V, RS::Point>("v:base").first;
    CGAL::Relief::Edit_result r;
    if(op == "translate") // 0.2 along the cylinder's axis
      r = CGAL::Relief::translate_relief(edited, edited_relief, handle, base[handle] + RS::Vector(0., 0.2, 0.),
                                         RP::base_point_map(edited_base));
    else if(op == "rotate") // 30 degrees, the exact turn: it stretches the top across the axis
      r = CGAL::Relief::rotate_relief(edited, edited_relief, handle, M_PI / 6., RP::base_point_map(edited_base));
    else if(op == "rotate_keeping_lengths") // the same turn, keeping the edge lengths instead
      r = CGAL::Relief::rotate_relief(edited, edited_relief, handle, M_PI / 6.,
                                      RP::keep_edge_lengths(true, RP::base_point_map(edited_base)));
    else // 20% smaller, heights too
      r = CGAL::Relief::scale_relief(edited, edited_relief, handle, 0.8, RP::base_point_map(edited_base));
    if(!r)
    {
      std::cerr << op << " failed: " << r.message << "\n";
      return 3;
    }
    const auto d = CGAL::Relief::measure_relief_distortion(mesh, edited, r.source, relief, RP::base_point_map(base));
    std::cout << op << ": " << r.steps << " steps, " << edited.number_of_vertices() << " vertices; edge-length SD "
              << d.edge_length_ratio_sd << ", height error " << 100. * d.height_error << "%, "
              << (d.valid() ? "valid" : "NOT valid") << "\n";
    if(argc > 1)
      CGAL::IO::write_polygon_mesh(std::string(argv[1]) + "_" + op + ".off", edited,
                                   CGAL::parameters::stream_precision(17));
  }
  return 0;
}
