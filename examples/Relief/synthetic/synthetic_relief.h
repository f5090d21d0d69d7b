// Copyright (c) 2026 CGAL Relief contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Synthetic reliefs with known ground truth: a smooth base surface (plane,
// cylinder patch, sphere cap, saddle, waves, or a whole closed sphere) carrying
// a relief (disc, ring, strokes, overlapping domes, several separate reliefs, a
// relief cut by the boundary, or none), raised or lowered, on a regular or
// irregular triangulation, optionally with a background texture and scan noise.
// Used by the tests, the evaluation programs and `relief_generate`.

#ifndef CGAL_RELIEF_SYNTHETIC_RELIEF_H
#define CGAL_RELIEF_SYNTHETIC_RELIEF_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace Relief_synthetic {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;
using Mesh = CGAL::Surface_mesh<Point>;

enum class Base { plane, cylinder, sphere, saddle, waves, closed_sphere };
enum class Shape { disc, ring, strokes, domes, several, edge, none };

inline const std::vector<Base>& all_bases()
{
  static const std::vector<Base> b = {Base::plane, Base::cylinder, Base::sphere, Base::saddle, Base::waves};
  return b;
}
inline const std::vector<Shape>& all_shapes()
{
  static const std::vector<Shape> s = {Shape::disc, Shape::ring, Shape::strokes, Shape::domes};
  return s;
}
/// The shapes beyond the foundation suite: several separate reliefs, a relief
/// cut by the mesh boundary, and no relief at all.
inline const std::vector<Shape>& special_shapes()
{
  static const std::vector<Shape> s = {Shape::several, Shape::edge, Shape::none};
  return s;
}
inline std::string name(Base b)
{
  switch(b)
  {
    case Base::closed_sphere: return "closed_sphere";
    case Base::plane: return "plane";
    case Base::cylinder: return "cylinder";
    case Base::sphere: return "sphere";
    case Base::saddle: return "saddle";
    default: return "waves";
  }
}
inline std::string name(Shape s)
{
  switch(s)
  {
    case Shape::disc: return "disc";
    case Shape::ring: return "ring";
    case Shape::strokes: return "strokes";
    case Shape::several: return "several";
    case Shape::edge: return "edge";
    case Shape::none: return "none";
    default: return "domes";
  }
}

/// Wavelength of the background texture in sample spacings, by default: fine
/// detail, 4.5 times narrower than the narrowest relief slope of the suite at
/// any resolution.
constexpr double default_texture_wavelength = 6.;

struct Case
{
  Base base = Base::plane;
  Shape shape = Shape::disc;
  bool lowered = false;
  bool irregular = true;
  int resolution = 150;        // samples along each side of the parameter square
  double relief_height = 0.08; // the parameter square is [-1, 1]^2; the closed sphere has radius 1
  double texture = 0.;         // background texture amplitude, as a fraction of relief_height
  bool random_texture = false; // value noise instead of a periodic pattern
  // Wavelength of the texture in sample spacings: a finer scan of the same
  // textured surface has more samples per wavelength (18 at 300 samples across
  // for the default's at 100).
  double texture_wavelength = default_texture_wavelength;
  double noise = 0.;           // Gaussian noise on each coordinate, as a fraction of relief_height
  unsigned seed = 1;

  std::string label() const
  {
    std::string l = name(base) + "/" + name(shape) + (lowered ? "/lowered" : "/raised");
    if(base != Base::closed_sphere)
      l += irregular ? "/irregular" : "/regular";
    if(texture > 0.)
    {
      l += (random_texture ? "/random-texture-" : "/periodic-texture-") + std::to_string(int(100. * texture + 0.5)) + "%";
      if(texture_wavelength != default_texture_wavelength)
        l += "-wavelength-" + std::to_string(int(texture_wavelength + 0.5));
    }
    if(noise > 0.)
      l += "/noise-" + std::to_string(int(100. * noise + 0.5)) + "%";
    return l;
  }
};

/// A case whose seed comes from its label: the same case gives the same mesh in
/// the tests and in the evaluation, whatever else they run.
inline Case labelled_case(Base base, Shape shape, bool lowered, int resolution, double texture = 0.,
                          bool random_texture = false, double noise = 0., bool irregular = true,
                          double texture_wavelength = default_texture_wavelength)
{
  Case c;
  c.base = base;
  c.shape = shape;
  c.lowered = lowered;
  c.irregular = irregular;
  c.resolution = resolution;
  c.texture = texture;
  c.random_texture = random_texture;
  c.noise = noise;
  c.texture_wavelength = texture_wavelength;
  c.seed = unsigned(std::hash<std::string>()(c.label()) % 100000u);
  return c;
}

/// The `instance`-th draw of `c` (0: `c` itself): the same shapes and
/// amplitudes, another jitter, texture phase and noise.
inline Case drawn_instance(Case c, int instance)
{
  c.seed = (c.seed + unsigned(instance) * 7919u) % 100000u;
  return c;
}

struct Ground_truth
{
  Mesh mesh;                       // the relief mesh
  Mesh base;                       // the true base, same connectivity
  std::vector<double> height;      // signed true height of each vertex over the base
  std::vector<int> label;          // 1 relief, 0 background, -1 low slope (left out of IoU)
  std::vector<int> component;      // 1-based id of the relief a vertex belongs to (slopes included), 0 background
  int number_of_components = 0;    // separate reliefs on the surface
  double relief_height = 0.;       // largest |height|
};

/// Builds the case. Throws std::invalid_argument for a resolution below 8.
/// (Compiled once in synthetic_relief.cpp: the triangulations it builds take
/// half a minute to compile.)
Ground_truth generate(const Case& c);

/// A height map stored as raw little-endian 32-bit floats, row after row, with
/// no header (the `.sfp` files of ModelRelief): `columns` x `rows` samples, row 0
/// at y = 0. Every `stride`-th sample in both directions becomes a vertex of a
/// regular grid, sample (r, c) at (c * spacing, r * spacing, value), each cell
/// cut along the same diagonal. Throws std::runtime_error when the file cannot
/// be read, has another size, holds a non-finite sample, or the stride leaves
/// fewer than 2 x 2 samples.
Mesh height_map_mesh(const std::string& path, std::size_t columns, std::size_t rows, double spacing,
                     std::size_t stride = 1);

} // namespace Relief_synthetic

#endif // CGAL_RELIEF_SYNTHETIC_RELIEF_H
