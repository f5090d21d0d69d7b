// Heights of a generated relief over its known base, compared with the truth.

#include <CGAL/Relief/compute_relief_heights.h>

#include "synthetic/synthetic_relief.h"

#include <cmath>
#include <iostream>

namespace RS = Relief_synthetic;

int main()
{
  RS::Case c;
  c.base = RS::Base::saddle;
  c.shape = RS::Shape::strokes;
  c.resolution = 60;
  const RS::Ground_truth g = RS::generate(c);
  std::vector<double> heights(g.mesh.number_of_vertices());
  const auto result = CGAL::Relief::compute_relief_heights(g.mesh, g.base.points(), CGAL::make_property_map(heights));
  if(!result)
    return 3;
  double worst = 0.;
  for(std::size_t i = 0; i < heights.size(); ++i)
    worst = std::max(worst, std::abs(heights[i] - g.height[i]));
  std::cout << "largest height error: " << worst << " (relief height " << g.relief_height << ")\n";
  return 0;
}
