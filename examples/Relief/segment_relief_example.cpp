// Thresholds given heights: automatically, then with a user threshold.

#include <CGAL/Relief/segment_relief.h>

#include "synthetic/synthetic_relief.h"

#include <iostream>

namespace RS = Relief_synthetic;

int main()
{
  RS::Case c;
  c.shape = RS::Shape::domes;
  c.lowered = true;
  c.resolution = 60;
  RS::Ground_truth g = RS::generate(c);
  const auto heights = CGAL::make_property_map(g.height);
  auto is_relief = g.mesh.add_property_map<RS::Mesh::Vertex_index, bool>("v:is_relief", false).first;

  const auto automatic = CGAL::Relief::segment_relief(g.mesh, heights, is_relief);
  std::cout << "automatic: threshold " << automatic.threshold << ", " << automatic.number_of_relief_vertices
            << " relief vertices, "
            << (automatic.orientation == CGAL::Relief::Relief_orientation::lowered ? "lowered" : "raised") << "\n";
  const auto manual = CGAL::Relief::segment_relief(g.mesh, heights, is_relief,
                                                   CGAL::Relief::parameters::height_threshold(0.5 * g.relief_height));
  std::cout << "half height: " << manual.number_of_relief_vertices << " relief vertices\n";
  return 0;
}
