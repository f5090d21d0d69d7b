// Copyright (c) 2026 CGAL Relief contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Speed of extraction against what a user would compare it with, on the same
// generated meshes (a disc on a plane, irregular sampling) of 15K, 60K, 250K and
// 1M vertices, and the first three on the same disc on a sphere's patch at 15K
// and 60K (`...Sphere`):
//   Extraction        extract_relief(), with the seconds of each stage and the IoU and
//                     base error (over the relief height) of its result as counters
//   LaplacianLDLT     one SimplicialLDLT factorization and solve (3 right-hand sides)
//                     of the uniform graph Laplacian with the boundary fixed
//   FairKnownRegion   CGAL::Polygon_mesh_processing::fair() on the true relief grown by two rings
//   SmoothShapeStep   one step of CGAL::Polygon_mesh_processing::smooth_shape() on the whole mesh
//   BilaplacianAssembly  the whole L^T L from the rings (the textured refill's and the
//                     detail scale's systems), on one thread (second argument 1) and on
//                     every core (0)
//   SolverThreshold   where the default solver hands a system to CHOLMOD: one factorization
//                     and solve (3 right-hand sides) of the bilaplacian (second argument 1)
//                     or the graph Laplacian (0) pinned on the border, by SimplicialLDLT
//                     (third argument 0) and by CHOLMOD (1), on smaller meshes
//
//   bench_extraction [--benchmark_filter=/122$|/245$ ...]   (the side of the sample grid is the argument)

#include <CGAL/Relief/extract_relief.h>

#include "synthetic/relief_metrics.h"
#include "synthetic/synthetic_relief.h"

#include <CGAL/Polygon_mesh_processing/fair.h>
#include <CGAL/Polygon_mesh_processing/smooth_shape.h>

#include <Eigen/SparseCholesky>
#include <benchmark/benchmark.h>

#include <limits>
#include <map>
#include <memory>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

namespace RS = Relief_synthetic;
using Mesh = RS::Mesh;
using V = Mesh::Vertex_index;

namespace {

struct Scene
{
  RS::Ground_truth truth;
  std::vector<V> region; // the true relief grown by two rings
};

const Scene& scene(int side, RS::Base base = RS::Base::plane)
{
  static std::map<std::pair<int, RS::Base>, std::unique_ptr<Scene> > scenes;
  auto& s = scenes[{side, base}];
  if(!s)
  {
    s = std::make_unique<Scene>();
    s->truth = RS::generate(RS::labelled_case(base, RS::Shape::disc, false, side));
    const Mesh& m = s->truth.mesh;
    std::vector<char> in(m.number_of_vertices(), 0);
    for(auto v : m.vertices())
      in[v.idx()] = s->truth.label[v.idx()] != 0;
    for(int ring = 0; ring < 2; ++ring)
    {
      std::vector<char> next = in;
      for(auto v : m.vertices())
        if(in[v.idx()])
          for(auto w : CGAL::vertices_around_target(m.halfedge(v), m))
            next[w.idx()] = 1;
      in.swap(next);
    }
    for(auto v : m.vertices())
      if(in[v.idx()] && !m.is_border(v))
        s->region.push_back(v);
  }
  return *s;
}

void extraction(benchmark::State& state, RS::Base base)
{
  const RS::Ground_truth& truth = scene(int(state.range(0)), base).truth;
  const Mesh& m = truth.mesh;
  CGAL::Relief::Extraction_result<Mesh> r;
  for(auto _ : state)
  {
    r = CGAL::Relief::extract_relief(m);
    if(!r.success)
      state.SkipWithError(r.message.c_str());
  }
  // A time is only worth reporting for a right answer. The score is taken
  // outside the timed loop: its search tree over the true base alone takes
  // seconds at a million vertices.
  const CGAL::Relief::Extraction_times& times = r.times;
  state.counters["iou"] = RS::label_iou(r.is_relief, truth.label);
  state.counters["base_error"] = RS::base_rms_error(truth.base, r.base_points, truth.label) / truth.relief_height;
  state.counters["vertices"] = double(m.number_of_vertices());
  state.counters["s_remove_detail"] = times.remove_detail;
  state.counters["s_smooth_normals"] = times.smooth_normals;
  state.counters["s_reconstruct_base"] = times.reconstruct_base;
  state.counters["s_heights"] = times.compute_heights;
  state.counters["s_segment"] = times.segment;
  state.counters["s_refine"] = times.refine;
}

void laplacian_ldlt(benchmark::State& state, RS::Base base)
{
  const Mesh& m = scene(int(state.range(0)), base).truth.mesh;
  for(auto _ : state)
  {
    // unknowns: the interior vertices; the boundary is fixed at its position
    std::vector<int> slot(m.number_of_vertices(), -1);
    int n = 0;
    for(auto v : m.vertices())
      if(!m.is_border(v))
        slot[v.idx()] = n++;
    std::vector<Eigen::Triplet<double> > t;
    Eigen::MatrixXd b = Eigen::MatrixXd::Zero(n, 3);
    for(auto v : m.vertices())
    {
      const int i = slot[v.idx()];
      if(i < 0)
        continue;
      double degree = 0.;
      for(auto w : CGAL::vertices_around_target(m.halfedge(v), m))
      {
        degree += 1.;
        const int j = slot[w.idx()];
        if(j >= 0)
          t.emplace_back(i, j, -1.);
        else
          b.row(i) += Eigen::RowVector3d(m.point(w).x(), m.point(w).y(), m.point(w).z());
      }
      t.emplace_back(i, i, degree);
    }
    Eigen::SparseMatrix<double> L(n, n);
    L.setFromTriplets(t.begin(), t.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double> > ldlt(L);
    if(ldlt.info() != Eigen::Success)
      state.SkipWithError("factorization failed");
    const Eigen::MatrixXd x = ldlt.solve(b);
    benchmark::DoNotOptimize(x.data());
  }
  state.counters["vertices"] = double(m.number_of_vertices());
}

void fair_known_region(benchmark::State& state, RS::Base base)
{
  const Scene& s = scene(int(state.range(0)), base);
  for(auto _ : state)
  {
    state.PauseTiming();
    Mesh copy = s.truth.mesh;
    state.ResumeTiming();
    if(!CGAL::Polygon_mesh_processing::fair(copy, s.region))
      state.SkipWithError("fair failed");
  }
  state.counters["vertices"] = double(s.truth.mesh.number_of_vertices());
  state.counters["region"] = double(s.region.size());
}

void BM_Extraction(benchmark::State& state) { extraction(state, RS::Base::plane); }
void BM_LaplacianLDLT(benchmark::State& state) { laplacian_ldlt(state, RS::Base::plane); }
void BM_FairKnownRegion(benchmark::State& state) { fair_known_region(state, RS::Base::plane); }
// The same disc on a patch of a sphere, whose normals vary around the relief:
// the normal fills then need their systems (over a flat background they do not).
void BM_ExtractionSphere(benchmark::State& state) { extraction(state, RS::Base::sphere); }
void BM_LaplacianLDLTSphere(benchmark::State& state) { laplacian_ldlt(state, RS::Base::sphere); }
void BM_FairKnownRegionSphere(benchmark::State& state) { fair_known_region(state, RS::Base::sphere); }

void BM_SmoothShapeStep(benchmark::State& state)
{
  const Scene& s = scene(int(state.range(0)));
  for(auto _ : state)
  {
    state.PauseTiming();
    Mesh copy = s.truth.mesh;
    state.ResumeTiming();
    CGAL::Polygon_mesh_processing::smooth_shape(copy, 1e-4, CGAL::parameters::number_of_iterations(1));
  }
  state.counters["vertices"] = double(s.truth.mesh.number_of_vertices());
}

void BM_BilaplacianAssembly(benchmark::State& state)
{
  namespace RI = CGAL::Relief::internal;
  const Mesh& m = scene(int(state.range(0))).truth.mesh;
  const RI::Mesh_context<Mesh> context(m, get(CGAL::vertex_point, m));
#ifdef CGAL_LINKED_WITH_TBB
  std::unique_ptr<tbb::global_control> one_thread;
  if(state.range(1) == 1)
    one_thread = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, 1);
#endif
  RI::Sparse A;
  for(auto _ : state)
  {
    A = RI::bilaplacian(context.arrays);
    benchmark::DoNotOptimize(A.valuePtr());
  }
  state.counters["vertices"] = double(m.number_of_vertices());
  state.counters["nonzeros"] = double(A.nonZeros());
}

#if defined(CGAL_RELIEF_USE_CHOLMOD)
void BM_SolverThreshold(benchmark::State& state)
{
  namespace RI = CGAL::Relief::internal;
  const Mesh& m = scene(int(state.range(0))).truth.mesh;
  const RI::Mesh_context<Mesh> context(m, get(CGAL::vertex_point, m));
  const RI::Mesh_arrays& a = context.arrays;
  RI::Sparse A;
  if(state.range(1) == 1)
    A = RI::bilaplacian(a);
  else
  {
    std::vector<Eigen::Triplet<double> > t;
    for(std::size_t i = 0; i < a.number_of_vertices(); ++i)
    {
      t.emplace_back(int(i), int(i), double(a.valence(i)));
      for(std::size_t k = a.ring_begin[i]; k < a.ring_begin[i + 1]; ++k)
        t.emplace_back(int(i), int(a.ring[k]), -1.);
    }
    A.resize(int(a.number_of_vertices()), int(a.number_of_vertices()));
    A.setFromTriplets(t.begin(), t.end());
  }
  const bool cholmod = state.range(2) == 1;
  for(auto _ : state)
  {
    RI::Cholmod_solver solver(cholmod ? 0 : std::numeric_limits<Eigen::Index>::max());
    Eigen::MatrixXd X = RI::to_matrix(a.points);
    if(!RI::solve_pinned(A, Eigen::MatrixXd(), a.on_border, X, solver).success)
      state.SkipWithError("solve failed");
    benchmark::DoNotOptimize(X.data());
  }
  state.counters["nonzeros"] = double(A.nonZeros());
}
// 1,600 to 122,500 vertices
BENCHMARK(BM_SolverThreshold)->ArgsProduct({{40, 60, 100, 140, 200, 245, 350}, {0, 1}, {0, 1}})->Unit(benchmark::kMillisecond);
#endif

// sides 122, 245, 500, 1000: 14,884, 60,025, 250,000 and 1,000,000 vertices
#define RELIEF_SIZES ->Arg(122)->Arg(245)->Arg(500)->Arg(1000)->Unit(benchmark::kSecond)->Iterations(1)
BENCHMARK(BM_Extraction) RELIEF_SIZES;
BENCHMARK(BM_LaplacianLDLT) RELIEF_SIZES;
BENCHMARK(BM_FairKnownRegion) RELIEF_SIZES;
BENCHMARK(BM_SmoothShapeStep) RELIEF_SIZES;
#define RELIEF_SMALL_SIZES ->Arg(122)->Arg(245)->Unit(benchmark::kSecond)->Iterations(1)
BENCHMARK(BM_ExtractionSphere) RELIEF_SMALL_SIZES;
BENCHMARK(BM_LaplacianLDLTSphere) RELIEF_SMALL_SIZES;
BENCHMARK(BM_FairKnownRegionSphere) RELIEF_SMALL_SIZES;
BENCHMARK(BM_BilaplacianAssembly)->ArgsProduct({{122, 245, 500, 1000}, {1, 0}})->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
