// Copyright (c) 2026 CGAL Relief contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Speed of relief editing: one incremental step of Algorithm 1 with a relief of
// about 20,000 vertices, and a whole drag of 100 steps plus the composition on a
// 60,000-vertex mesh. The segmentation is the generator's truth (extraction is
// not what is measured here).
//
//   bench_editing [Google Benchmark options]

#include <CGAL/Relief/Relief_editor.h>

#include "synthetic/synthetic_relief.h"

#include <benchmark/benchmark.h>

#include <memory>

namespace RS = Relief_synthetic;
namespace RP = CGAL::Relief::parameters;
using Mesh = RS::Mesh;
using V = Mesh::Vertex_index;

namespace {

struct Scene
{
  Mesh mesh;
  Mesh::Property_map<V, bool> relief;
  Mesh::Property_map<V, RS::Point> base;
  V handle;
  std::size_t relief_vertices = 0;

  Scene(int resolution, RS::Base b)
  {
    const RS::Ground_truth g = RS::generate(RS::labelled_case(b, RS::Shape::disc, false, resolution));
    mesh = g.mesh;
    relief = mesh.add_property_map<V, bool>("v:relief", false).first;
    base = mesh.add_property_map<V, RS::Point>("v:base").first;
    double best = 1e9;
    for(auto v : mesh.vertices())
    {
      relief[v] = g.height[v.idx()] > 0.05 * g.relief_height;
      base[v] = g.base.point(V(v.idx()));
      relief_vertices += relief[v];
      // the disc's centre is (0.1, -0.05)
      const double d = std::hypot(mesh.point(v).x() - 0.1, mesh.point(v).y() + 0.05);
      if(relief[v] && d < best)
      {
        best = d;
        handle = v;
      }
    }
  }
};

const Scene& scene(int resolution, int base)
{
  static std::map<std::pair<int, int>, std::unique_ptr<Scene> > scenes;
  auto& s = scenes[{resolution, base}];
  if(!s)
    s = std::make_unique<Scene>(resolution, RS::Base(base));
  return *s;
}

// 365 x 365 samples: 133,225 vertices, a disc of about 20,000 relief vertices, on a
// plane (0: the constraints are met after one sweep) and on a sphere cap (2)
void BM_EditStep(benchmark::State& state)
{
  const Scene& s = scene(int(state.range(0)), int(state.range(1)));
  CGAL::Relief::Relief_editor<Mesh> editor(s.mesh, s.relief, RP::base_point_map(s.base));
  if(!editor.is_valid())
  {
    state.SkipWithError(editor.error().c_str());
    return;
  }
  const RS::Vector step(0.99 * editor.step_length(), 0., 0.);
  const RS::Point start = s.base[s.handle];
  std::size_t steps = 0;
  bool forth = true;
  // a move of 0.99 step is one step each way
  for(auto _ : state)
  {
    const auto r = editor.translate(s.handle, forth ? start + step : start);
    forth = !forth;
    steps += r.steps;
    if(!r.success)
      state.SkipWithError(r.message.c_str());
  }
  state.counters["relief_vertices"] = double(s.relief_vertices);
  state.counters["moving_vertices"] = double(editor.number_of_moving_vertices());
  state.counters["steps_per_iteration"] = double(steps) / double(state.iterations());
  state.counters["ms_per_step"] = benchmark::Counter(double(steps) * 1e-3, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_EditStep)->Args({365, 0})->Args({365, 2})->Unit(benchmark::kMillisecond);

// 245 x 245 samples: 60,025 vertices; a drag of 100 steps, then the composition
void BM_DragAndCompose(benchmark::State& state)
{
  const Scene& s = scene(int(state.range(0)), int(state.range(1)));
  std::size_t steps = 0;
  for(auto _ : state)
  {
    state.PauseTiming(); // the editor's set-up is paid once per editor, not per drag
    CGAL::Relief::Relief_editor<Mesh> editor(s.mesh, s.relief, RP::base_point_map(s.base));
    const RS::Vector direction = RS::Vector(-1., 1., 0.) / std::sqrt(2.);
    const RS::Point target = s.base[s.handle] + (100. * editor.step_length()) * direction;
    state.ResumeTiming();
    const auto r = editor.translate(s.handle, target);
    Mesh out;
    const auto c = editor.compose(out);
    if(!r.success || !c.success)
      state.SkipWithError((r.message + c.message).c_str());
    steps = r.steps;
  }
  state.counters["vertices"] = double(s.mesh.number_of_vertices());
  state.counters["relief_vertices"] = double(s.relief_vertices);
  state.counters["steps"] = double(steps);
}
BENCHMARK(BM_DragAndCompose)->Args({245, 0})->Args({245, 2})->Unit(benchmark::kMillisecond)->Iterations(3);

// the editor's set-up alone (base locator, patch, rest lengths), for reference
void BM_EditorSetup(benchmark::State& state)
{
  const Scene& s = scene(int(state.range(0)), int(state.range(1)));
  for(auto _ : state)
  {
    CGAL::Relief::Relief_editor<Mesh> editor(s.mesh, s.relief, RP::base_point_map(s.base));
    benchmark::DoNotOptimize(editor.number_of_moving_vertices());
  }
}
BENCHMARK(BM_EditorSetup)->Args({245, 0})->Unit(benchmark::kMillisecond)->Iterations(3);

} // namespace

BENCHMARK_MAIN();
