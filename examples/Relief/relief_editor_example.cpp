// Interactive use of Relief_editor: the relief is extracted once, then follows a
// handle dragged in several moves, turned, and composed into one mesh at the end.
//   relief_editor_example [OUT.off]   (default: no file; generated domes on a plane)

#include <CGAL/Relief/Relief_editor.h>

#include "synthetic/synthetic_relief.h"

#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <iostream>

namespace RS = Relief_synthetic;
using Mesh = RS::Mesh;
using V = Mesh::Vertex_index;

int main(int argc, char** argv)
{
  RS::Case c;
  c.shape = RS::Shape::domes;
  c.resolution = 90;
  const Mesh mesh = RS::generate(c).mesh;

  // extracts the relief with the default parameters
  CGAL::Relief::Relief_editor<Mesh> editor(mesh, CGAL::Relief::parameters::default_values());
  if(!editor.is_valid())
  {
    std::cerr << "cannot edit: " << editor.error() << "\n";
    return 3;
  }
  // the handle: the vertex nearest the top of the largest dome, at (-0.25, -0.1)
  V handle;
  double best = 1e9;
  for(auto v : mesh.vertices())
    if(std::hypot(mesh.point(v).x() + 0.25, mesh.point(v).y() + 0.1) < best)
    {
      best = std::hypot(mesh.point(v).x() + 0.25, mesh.point(v).y() + 0.1);
      handle = v;
    }
  // a drag, as mouse events would give it; between moves, current_position() shows the relief
  const RS::Point start = mesh.point(handle);
  for(int k = 1; k <= 5; ++k)
  {
    const auto r = editor.translate(handle, start + RS::Vector(0.03 * k, 0.02 * k, 0.));
    if(!r)
    {
      std::cerr << "move " << k << " refused: " << r.message << "\n";
      return 3;
    }
    std::cout << "move " << k << ": " << r.steps << " steps in " << 1000. * r.move_seconds << " ms, handle at "
              << editor.current_position(handle) << "\n";
  }
  if(!editor.rotate(handle, -M_PI / 8.))
    return 3;
  Mesh out;
  const auto composed = editor.compose(out);
  if(!composed)
  {
    std::cerr << "composition failed: " << composed.message << "\n";
    return 3;
  }
  std::cout << "composed: " << out.number_of_vertices() << " vertices in " << 1000. * composed.compose_seconds
            << " ms\n";
  if(argc > 1)
    CGAL::IO::write_polygon_mesh(argv[1], out, CGAL::parameters::stream_precision(17));
  return 0;
}
