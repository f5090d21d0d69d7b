// Extracts the relief of a mesh in one call and prints what was found.
//   extract_relief_example [mesh.off]   (default: a generated disc on a sphere cap)

#include <CGAL/Relief/extract_relief.h>

#include "synthetic/synthetic_relief.h"

#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <iostream>

namespace RS = Relief_synthetic;

int main(int argc, char** argv)
{
  RS::Mesh mesh;
  if(argc > 1)
  {
    if(!CGAL::IO::read_polygon_mesh(argv[1], mesh) || !CGAL::is_triangle_mesh(mesh))
    {
      std::cerr << "cannot read a triangle mesh from " << argv[1] << "\n";
      return 2;
    }
  }
  else
  {
    RS::Case c;
    c.base = RS::Base::sphere;
    c.resolution = 80;
    mesh = RS::generate(c).mesh;
  }
  // Results can also go to property maps of the mesh.
  auto height = mesh.add_property_map<RS::Mesh::Vertex_index, double>("v:relief_height", 0.).first;
  const auto result = CGAL::Relief::extract_relief(mesh, CGAL::Relief::parameters::height_map(height));
  if(!result)
  {
    std::cerr << "extraction failed: " << result.message << "\n";
    return 3;
  }
  std::cout << result.number_of_relief_vertices << " of " << mesh.number_of_vertices() << " vertices are relief, "
            << (result.orientation == CGAL::Relief::Relief_orientation::raised ? "raised" : "lowered")
            << ", threshold " << result.threshold << ", " << result.times.total() << " s\n";
  return 0;
}
