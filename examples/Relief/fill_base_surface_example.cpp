// Knowing where the relief is, restore the base under it: fill the region
// (here the true relief footprint of a generated dome cluster, grown by two
// rings) from the surface around it.

#include <CGAL/Relief/fill_base_surface.h>

#include "synthetic/synthetic_relief.h"

#include <boost/property_map/function_property_map.hpp>
#include <iostream>

namespace RS = Relief_synthetic;

int main()
{
  RS::Case c;
  c.shape = RS::Shape::domes;
  c.base = RS::Base::cylinder;
  c.resolution = 60;
  const RS::Ground_truth g = RS::generate(c);
  const RS::Mesh& mesh = g.mesh;

  std::vector<bool> in_region(mesh.number_of_vertices());
  for(auto v : mesh.vertices())
    in_region[v] = g.label[v] != 0;
  for(int ring = 0; ring < 2; ++ring)
  {
    std::vector<bool> grown = in_region;
    for(auto v : mesh.vertices())
      if(in_region[v])
        for(auto w : vertices_around_target(mesh.halfedge(v), mesh))
          grown[w] = true;
    in_region.swap(grown);
  }
  auto region = boost::make_function_property_map<RS::Mesh::Vertex_index>(
    [&](RS::Mesh::Vertex_index v) { return bool(in_region[v]); });
  std::vector<RS::Point> base(mesh.points().begin(), mesh.points().end());
  auto base_map = CGAL::make_property_map(base);

  const auto result = CGAL::Relief::fill_base_surface(mesh, region, base_map);
  if(!result)
  {
    std::cerr << "fill failed: " << result.message << "\n";
    return 3;
  }
  double worst = 0.;
  for(auto v : mesh.vertices())
    worst = std::max(worst, std::sqrt(CGAL::squared_distance(base[v], g.base.point(v))));
  std::cout << "largest distance of the filled base to the true base: " << worst << " (relief height "
            << g.relief_height << ")\n";
  return 0;
}
