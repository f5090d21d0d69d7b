// The paper's base surface: smoothed normals integrated by a Poisson system
// anchored on the mesh boundary. Prints the largest base height over the relief.

#include <CGAL/Relief/compute_relief_heights.h>
#include <CGAL/Relief/reconstruct_base_surface.h>
#include <CGAL/Relief/smooth_normals.h>

#include "synthetic/synthetic_relief.h"

#include <algorithm>
#include <iostream>

namespace RS = Relief_synthetic;

int main()
{
  RS::Case c;
  c.resolution = 60;
  RS::Mesh mesh = RS::generate(c).mesh;
  auto normals = mesh.add_property_map<RS::Mesh::Vertex_index, RS::Vector>("v:base_normal").first;
  auto base = mesh.add_property_map<RS::Mesh::Vertex_index, RS::Point>("v:base_point").first;
  auto height = mesh.add_property_map<RS::Mesh::Vertex_index, double>("v:height", 0.).first;

  if(!CGAL::Relief::smooth_normals(mesh, normals))
    return 3;
  const auto result = CGAL::Relief::reconstruct_base_surface(mesh, normals, base);
  if(!result)
  {
    std::cerr << "base reconstruction failed: " << result.message << "\n";
    return 3;
  }
  CGAL::Relief::compute_relief_heights(mesh, base, height);
  double top = 0.;
  for(auto v : mesh.vertices())
    top = std::max(top, height[v]);
  std::cout << "highest vertex above the Poisson base: " << top << "\n";
  return 0;
}
