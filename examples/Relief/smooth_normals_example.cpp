// Estimates the normals of the base surface under a generated relief and
// counts the vertices whose normal was judged reliable.

#include <CGAL/Relief/smooth_normals.h>

#include "synthetic/synthetic_relief.h"

#include <iostream>

namespace RS = Relief_synthetic;

int main()
{
  RS::Case c;
  c.shape = RS::Shape::ring;
  c.resolution = 60;
  RS::Mesh mesh = RS::generate(c).mesh;

  auto normals = mesh.add_property_map<RS::Mesh::Vertex_index, RS::Vector>("v:base_normal").first;
  auto reliable = mesh.add_property_map<RS::Mesh::Vertex_index, bool>("v:reliable", false).first;
  const auto result = CGAL::Relief::smooth_normals(mesh, normals, CGAL::Relief::parameters::reliable_vertex_map(reliable));
  if(!result)
  {
    std::cerr << "normal smoothing failed: " << result.message << "\n";
    return 3;
  }
  std::cout << result.number_of_reliable_vertices << " reliable vertices of " << mesh.number_of_vertices()
            << " (smoothing scale " << result.smoothing_scale << ")\n";
  return 0;
}
