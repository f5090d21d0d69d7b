// Copyright (c) 2026 CGAL Relief contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Sparse operators on Mesh_arrays and one SPD solve with pinned unknowns, shared
// by the smoothing, base reconstruction and fill stages.

#ifndef CGAL_RELIEF_INTERNAL_LINEAR_SYSTEMS_H
#define CGAL_RELIEF_INTERNAL_LINEAR_SYSTEMS_H

#include <CGAL/Relief/internal/mesh_arrays.h>

#include <CGAL/Eigen_solver_traits.h>
#include <CGAL/Eigen_sparse_matrix.h>
#include <CGAL/Eigen_vector.h>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#if defined(CGAL_RELIEF_USE_CHOLMOD)
#include <Eigen/CholmodSupport>
#if defined(__unix__) || defined(__APPLE__)
#include <dlfcn.h>
#define CGAL_RELIEF_FINDS_OPENMP_RUNTIME
#endif
#endif

#include <algorithm>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Relief {
namespace internal {

using Sparse = Eigen::SparseMatrix<double>;

#if defined(CGAL_RELIEF_USE_CHOLMOD)
/// SuiteSparse's AMD (through CHOLMOD) as the ordering of Eigen's
/// `SimplicialLDLT`. The factors come out as sparse as with Eigen's own AMD
/// (their factorizations took the same time within 12% on the 15K and 60K
/// extractions' systems), but Eigen's port takes up to three times as long on
/// the refill's small bilaplacians: the 15K extraction's region, 2,661
/// unknowns, 5.8 ms against 2.0 ms, beside a factorization of 4.6 ms.
/// Eigen passes the whole symmetric pattern; its lower half is read.
struct Cholmod_amd_ordering
{
  template <typename SymmetricMatrix, typename Permutation>
  void operator()(const SymmetricMatrix& A, Permutation& inverse_permutation) const
  {
    static_assert(std::is_same<typename SymmetricMatrix::StorageIndex, int>::value, "CHOLMOD's int interface");
    const std::size_t n = std::size_t(A.rows());
    std::vector<int> order(n);
    bool ordered = false;
    if(A.isCompressed())
    {
      cholmod_common common;
      cholmod_start(&common);
      common.print = 0; // a failure falls back to Eigen's ordering below
      cholmod_sparse pattern{};
      pattern.nrow = pattern.ncol = n;
      pattern.nzmax = std::size_t(A.nonZeros());
      pattern.p = const_cast<int*>(A.outerIndexPtr());
      pattern.i = const_cast<int*>(A.innerIndexPtr());
      pattern.stype = -1;
      pattern.itype = CHOLMOD_INT;
      pattern.xtype = CHOLMOD_PATTERN;
      pattern.dtype = CHOLMOD_DOUBLE;
      pattern.sorted = 1;
      pattern.packed = 1;
      ordered = cholmod_amd(&pattern, nullptr, 0, order.data(), &common) != 0;
      cholmod_finish(&common);
    }
    if(!ordered)
    {
      Eigen::AMDOrdering<int>()(A, inverse_permutation);
      return;
    }
    // order[k] is the row that comes k-th: Eigen's orderings return that map
    inverse_permutation.resize(Eigen::Index(n));
    for(std::size_t k = 0; k < n; ++k)
      inverse_permutation.indices()[Eigen::Index(k)] = order[k];
  }
};

/// CHOLMOD's supernodal factorization clears and fills each supernode in
/// OpenMP loops of as many threads as CHOLMOD was built for (4 in Debian's),
/// whatever the cores and whatever else runs. On 2 cores, with the refill's
/// integration on the other one, each of those loops waits for threads that
/// have no core: the 60K extraction's cotangent system took 80 ms with them
/// and 65 ms without. While it lives, this guard has the OpenMP runtime give
/// the loops of the calling thread one thread (its own dyn-var and
/// nthreads-var, which bound a num_threads clause), and then restores both.
/// The loops copy; the arithmetic is BLAS's, whose threads it leaves alone.
/// It looks the runtime up in the process (CHOLMOD brings it), so nothing
/// links to OpenMP; without one it does nothing.
class Cholmod_loops_on_calling_thread
{
public:
  Cholmod_loops_on_calling_thread()
  {
    const Runtime& r = runtime();
    if(!r.found())
      return;
    m_dynamic = r.get_dynamic();
    m_threads = r.get_max_threads();
    r.set_dynamic(1);
    r.set_num_threads(1);
    m_restore = true;
  }
  ~Cholmod_loops_on_calling_thread()
  {
    if(!m_restore)
      return;
    const Runtime& r = runtime();
    r.set_num_threads(m_threads);
    r.set_dynamic(m_dynamic);
  }
  Cholmod_loops_on_calling_thread(const Cholmod_loops_on_calling_thread&) = delete;
  Cholmod_loops_on_calling_thread& operator=(const Cholmod_loops_on_calling_thread&) = delete;

  /// Whether an OpenMP runtime was found in the process.
  static bool finds_openmp_runtime() { return runtime().found(); }

private:
  struct Runtime
  {
    int (*get_dynamic)() = nullptr;
    void (*set_dynamic)(int) = nullptr;
    int (*get_max_threads)() = nullptr;
    void (*set_num_threads)(int) = nullptr;
    bool found() const
    {
      return get_dynamic != nullptr && set_dynamic != nullptr && get_max_threads != nullptr &&
             set_num_threads != nullptr;
    }
  };
  static const Runtime& runtime()
  {
    static const Runtime r = [] {
      Runtime found;
#if defined(CGAL_RELIEF_FINDS_OPENMP_RUNTIME)
      found.get_dynamic = reinterpret_cast<int (*)()>(dlsym(RTLD_DEFAULT, "omp_get_dynamic"));
      found.set_dynamic = reinterpret_cast<void (*)(int)>(dlsym(RTLD_DEFAULT, "omp_set_dynamic"));
      found.get_max_threads = reinterpret_cast<int (*)()>(dlsym(RTLD_DEFAULT, "omp_get_max_threads"));
      found.set_num_threads = reinterpret_cast<void (*)(int)>(dlsym(RTLD_DEFAULT, "omp_set_num_threads"));
#endif
      return found;
    }();
    return r;
  }
  int m_dynamic = 0, m_threads = 1;
  bool m_restore = false;
};

/// Eigen's CHOLMOD factorization that can give its numerical factor back and
/// keep the analysis, so that a later matrix of the same pattern is factored
/// without analysing it again.
template <typename SparseMatrix>
class Cholmod_factorization : public Eigen::CholmodDecomposition<SparseMatrix>
{
public:
  void keep_analysis_only()
  {
    if(this->m_cholmodFactor == nullptr || !this->m_factorizationIsOk)
      return;
    cholmod_factor* L = this->m_cholmodFactor;
    cholmod_change_factor(CHOLMOD_PATTERN, L->is_ll, L->is_super, true, true, L, &this->cholmod());
    this->m_factorizationIsOk = false;
  }
};

/// A model of `SparseLinearAlgebraTraits_d` (the part `solve_pinned` uses) that
/// factors large systems with CHOLMOD and small ones with Eigen's
/// `SimplicialLDLT`. CHOLMOD's supernodes turn a large factorization into dense
/// BLAS blocks; on a small one its analysis and workspace cost more than they
/// save. Where the two cross depends on the stencil, whose width sets the
/// factor's fill, and on the machine (`bench_extraction
/// --benchmark_filter=SolverThreshold`, one factorization and three solves
/// pinned on a plane's border, CHOLMOD's time over `SimplicialLDLT`'s, both in
/// one run, on the machine of the reference timings): the bilaplacian (19
/// nonzeros per column) 0.91 at 30K nonzeros, 0.72 at 69K, 0.47 at 194K, 0.21
/// at 1.2M; the graph Laplacian (7 per column) 1.13 at 25K, 1.37 at 69K, 1.10
/// at 136K, 0.93 at 278K, 0.80 at 418K. A measure of a factor's work must then
/// weigh the stencil more than the nonzeros do: by default a system goes to
/// CHOLMOD when its nonzeros times the square of its nonzeros per column reach
/// 1.5 10^7 (the bilaplacian from about 42K nonzeros, the Laplacian from about
/// 310K). An extraction factors each system once, into fresh memory, which
/// that loop does not: measured there, the rule sent the 60K extraction's
/// eq. (1) system (6,917 seeds, 133K nonzeros) to CHOLMOD and took the
/// extraction's median from 0.158 to 0.142 s (two alternating runs of eleven).
/// A machine whose `SimplicialLDLT` ran faster had put the crossings higher
/// (the bilaplacian at about 90K nonzeros, the Laplacian above 800K), and the
/// rule there at nonzeros times nonzeros per column from 4 10^6. CHOLMOD
/// picks supernodal or simplicial by its own rule; one fill-reducing ordering
/// is computed, not CHOLMOD's default of several: AMD, whose analysis is
/// cheap, below ten million nonzeros; METIS beyond, where its smaller factor
/// is worth its slower analysis (the bilaplacian at a million vertices, 19M
/// nonzeros: equal total time, 1.35 GB of factor against 1.9 GB; the Laplacian
/// there, 7M nonzeros: 12.2 s against 8.1 s).
/// A matrix with the pattern of one of the last two analysed reuses its
/// analysis (the detail-scale search refactors one pattern with other weights;
/// the refill alternates two). `SimplicialLDLT` likewise keeps the ordering of
/// its last pattern, SuiteSparse's AMD (Cholmod_amd_ordering).
/// Copies share the factorization, as with `CGAL::Eigen_solver_traits`.
class Cholmod_solver
{
public:
  using Matrix = CGAL::Eigen_sparse_matrix<double>;
  using Vector = CGAL::Eigen_vector<double>;
  using NT = double;
  static constexpr Eigen::Index nested_dissection_from = 10000000;
  static constexpr double cholmod_from_work = 1.5e7;

  /// Systems whose nonzeros times the square of their nonzeros per column
  /// reach `cholmod_from_work` go to CHOLMOD.
  Cholmod_solver() : m_state(std::make_shared<State>()) {}

  /// Systems with at least `cholmod_from_nonzeros` nonzeros go to CHOLMOD.
  explicit Cholmod_solver(Eigen::Index cholmod_from_nonzeros)
    : m_state(std::make_shared<State>()), m_cholmod_from(cholmod_from_nonzeros)
  {}

  /// How many patterns CHOLMOD has analysed (the rest reused an analysis).
  std::size_t number_of_analyses() const { return m_state->analyses; }

  /// How many patterns `SimplicialLDLT` has ordered (the rest reused an ordering).
  std::size_t number_of_ldlt_analyses() const { return m_state->ldlt_analyses; }

  /// How many of them analyse() ran ahead of a factorization.
  std::size_t number_of_analyses_ahead() const { return m_state->analyses_ahead; }

  /// How many factorizations it has been asked for.
  std::size_t number_of_factorizations() const { return m_state->factorizations; }

  /// Whether the last successful factorization was CHOLMOD's.
  bool used_cholmod() const { return m_state->factored && m_state->cholmod != nullptr; }

  bool factor(const Matrix& A, NT& D)
  {
    D = 1.;
    State& s = *m_state;
    const Matrix::EigenType& M = A.eigen_object();
    s.factored = false;
    ++s.factorizations;
    const Eigen::Index nonzeros = symmetric_nonzeros(M);
    // one factor held at a time: the previous one's memory goes back first
    if(goes_to_ldlt(nonzeros, M.cols()))
    {
      s.cholmod.reset();
      // The refill's position round and its cotangent fill factor one pattern:
      // its ordering (a quarter of either factorization on a region of 2,661
      // unknowns) is computed once.
      if(!s.ldlt || !same_pattern(s.ldlt_analysed, M))
      {
        s.ldlt = std::make_unique<Ldlt>();
        s.ldlt->analyzePattern(M);
        s.ldlt_analysed = pattern_of(M);
        ++s.ldlt_analyses;
      }
      s.ldlt->factorize(M);
      // LDL^T also factors indefinite matrices; the systems here must be definite
      s.factored = s.ldlt->info() == Eigen::Success && (s.ldlt->vectorD().array() > 0.).all();
      return s.factored;
    }
    if(!analysed_for(M, nonzeros))
      return false;
    {
      const Cholmod_loops_on_calling_thread copies_on_this_thread;
      s.cholmod->factorize(M);
    }
    s.factored = s.cholmod->info() == Eigen::Success;
    return s.factored;
  }

  /// Analyses the pattern of `A` for a later factor() of a matrix with that
  /// pattern, when it goes to CHOLMOD (`SimplicialLDLT` orders as it factors):
  /// the refill's last round analyses its cotangent system while its first
  /// integration factors on another solver. Drops the current factor.
  void analyse(const Matrix& A)
  {
    State& s = *m_state;
    const Matrix::EigenType& M = A.eigen_object();
    s.factored = false;
    const Eigen::Index nonzeros = symmetric_nonzeros(M);
    const std::size_t before = s.analyses;
    if(!goes_to_ldlt(nonzeros, M.cols()) && analysed_for(M, nonzeros))
      s.analyses_ahead += s.analyses - before;
  }

  bool linear_solver(const Vector& B, Vector& X) { return solve_with_factor(B, X); }

  /// Solves for every column of `B` at once: CHOLMOD's supernodal solve then
  /// runs on blocks of columns (BLAS 3) instead of one column at a time.
  bool solve_columns(const Eigen::MatrixXd& B, Eigen::MatrixXd& X) { return solve_with_factor(B, X); }

  /// Frees the numerical factor and keeps CHOLMOD's analysis. The stages keep
  /// one solver from system to system: without this, the factor of one stage's
  /// system (646 MB for the base at a million vertices) stays beside the next
  /// stage's data until the next factorization. Not after every solve: the
  /// detail-scale search refactors one pattern, and allocating its factor anew
  /// each time made a textured 202,500-vertex case 25 to 45% slower.
  void release_factor()
  {
    State& s = *m_state;
    s.ldlt.reset();
    if(s.cholmod)
      s.cholmod->keep_analysis_only();
    s.factored = false;
  }

  /// The nonzeros of the whole symmetric matrix, whether M stores it whole or
  /// only its lower triangle (as `solve_pinned` does for this solver): the
  /// thresholds are in whole-matrix entries.
  static Eigen::Index symmetric_nonzeros(const Matrix::EigenType& M)
  {
    Eigen::Index lower = 0, diagonal = 0;
    for(Eigen::Index c = 0; c < M.outerSize(); ++c)
      for(Matrix::EigenType::InnerIterator it(M, c); it; ++it)
      {
        lower += it.row() >= c;
        diagonal += it.row() == c;
      }
    return 2 * lower - diagonal;
  }

private:
  /// Makes `cholmod` hold an analysis of M's pattern: the current one, the one
  /// kept beside it, or a new one.
  bool analysed_for(const Matrix::EigenType& M, Eigen::Index nonzeros)
  {
    State& s = *m_state;
    s.ldlt.reset();
    if(s.cholmod && !same_pattern(s.analysed, M))
    {
      // The refill alternates two patterns (its bilaplacian and its Laplacian):
      // the other one's analysis is kept beside, without its numerical factor.
      s.cholmod->keep_analysis_only();
      std::swap(s.cholmod, s.other);
      std::swap(s.analysed, s.other_analysed);
    }
    if(!s.cholmod || !same_pattern(s.analysed, M))
    {
      s.cholmod.reset();
      s.cholmod = std::make_unique<Cholmod_factorization<Matrix::EigenType> >();
      s.cholmod->setMode(Eigen::CholmodAuto);
      cholmod_common& c = s.cholmod->cholmod();
      c.nmethods = 1;
      c.postorder = 1;
      c.print = 0; // failures are reported by the caller
      c.method[0].ordering = nonzeros >= nested_dissection_from ? CHOLMOD_METIS : CHOLMOD_AMD;
      s.cholmod->analyzePattern(M);
      // a CHOLMOD built without METIS says so only when asked for it
      if(s.cholmod->info() != Eigen::Success && c.status == CHOLMOD_NOT_INSTALLED)
      {
        c.method[0].ordering = CHOLMOD_AMD;
        s.cholmod->analyzePattern(M);
      }
      if(s.cholmod->info() != Eigen::Success)
      {
        s.cholmod.reset();
        return false;
      }
      ++s.analyses;
      s.analysed = pattern_of(M);
    }
    return true;
  }

  bool goes_to_ldlt(Eigen::Index nonzeros, Eigen::Index columns) const
  {
    if(m_cholmod_from >= 0)
      return nonzeros < m_cholmod_from;
    const double per_column = double(nonzeros) / double(std::max<Eigen::Index>(columns, 1));
    return double(nonzeros) * per_column * per_column < cholmod_from_work;
  }

  struct Pattern
  {
    std::vector<Matrix::EigenType::StorageIndex> outer, inner;
  };
  using Ldlt = Eigen::SimplicialLDLT<Matrix::EigenType, Eigen::Lower, Cholmod_amd_ordering>;
  struct State
  {
    std::unique_ptr<Ldlt> ldlt;
    std::unique_ptr<Cholmod_factorization<Matrix::EigenType> > cholmod, other;
    Pattern analysed, other_analysed, ldlt_analysed; // the patterns of `cholmod`, `other` and `ldlt`
    bool factored = false;
    std::size_t analyses = 0, analyses_ahead = 0, factorizations = 0, ldlt_analyses = 0;
  };

  template <typename Right_hand_side, typename Solution>
  bool solve_with_factor(const Right_hand_side& B, Solution& X)
  {
    State& s = *m_state;
    if(!s.factored)
      return false;
    if(s.cholmod)
    {
      X = s.cholmod->solve(B);
      return s.cholmod->info() == Eigen::Success;
    }
    X = s.ldlt->solve(B);
    return s.ldlt->info() == Eigen::Success;
  }

  static Pattern pattern_of(const Matrix::EigenType& M)
  {
    Pattern p;
    p.outer.assign(M.outerIndexPtr(), M.outerIndexPtr() + M.outerSize() + 1);
    p.inner.assign(M.innerIndexPtr(), M.innerIndexPtr() + M.nonZeros());
    return p;
  }

  static bool same_pattern(const Pattern& p, const Matrix::EigenType& M)
  {
    return M.isCompressed() && M.rows() + 1 == Eigen::Index(p.outer.size()) &&
           M.nonZeros() == Eigen::Index(p.inner.size()) &&
           std::equal(p.outer.begin(), p.outer.end(), M.outerIndexPtr()) &&
           std::equal(p.inner.begin(), p.inner.end(), M.innerIndexPtr());
  }

  std::shared_ptr<State> m_state;
  Eigen::Index m_cholmod_from = -1; // -1: by `cholmod_from_work`
};
using Default_solver = Cholmod_solver;
inline void release_factor(Cholmod_solver& solver) { solver.release_factor(); }
inline bool solve_columns(Cholmod_solver& solver, const Eigen::MatrixXd& B, Eigen::MatrixXd& X)
{
  return solver.solve_columns(B, X);
}
#else
using Default_solver =
  CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<CGAL::Eigen_sparse_matrix<double>::EigenType> >;
#endif

/// Other solvers keep their factor until the next one.
template <typename Solver>
void release_factor(Solver&)
{}

/// Other solvers (models of `SparseLinearAlgebraTraits_d`) solve one column at a time.
template <typename Solver>
bool solve_columns(Solver& solver, const Eigen::MatrixXd& B, Eigen::MatrixXd& X)
{
  using Vector = typename Solver::Vector;
  X.resize(B.rows(), B.cols());
  for(Eigen::Index col = 0; col < B.cols(); ++col)
  {
    Vector b(static_cast<std::size_t>(B.rows())), x(static_cast<std::size_t>(B.rows()));
    for(Eigen::Index i = 0; i < B.rows(); ++i)
      b.set(std::size_t(i), B(i, col));
    if(!solver.linear_solver(b, x))
      return false;
    for(Eigen::Index i = 0; i < B.rows(); ++i)
      X(i, col) = x(std::size_t(i));
  }
  return true;
}

/// Uniform Laplacian normalised by valence, (L x)_i = x_i - mean of the 1-ring.
/// Dimensionless, so a system built on it does not depend on the mesh's units.
inline Sparse uniform_laplacian(const Mesh_arrays& m)
{
  const std::size_t n = m.number_of_vertices();
  std::vector<Eigen::Triplet<double> > t;
  t.reserve(n + m.ring.size());
  for(std::size_t i = 0; i < n; ++i)
  {
    const std::size_t d = m.valence(i);
    if(d == 0)
      continue; // isolated vertex: its row stays empty and the callers pin it
    t.emplace_back(int(i), int(i), 1.);
    for(std::size_t k = m.ring_begin[i]; k < m.ring_begin[i + 1]; ++k)
      t.emplace_back(int(i), int(m.ring[k]), -1. / double(d));
  }
  Sparse L(static_cast<int>(n), static_cast<int>(n));
  L.setFromTriplets(t.begin(), t.end());
  return L;
}

/// G^T G for an operator G with the pattern of the 1-rings (row k: `diagonal(k)`
/// at k, `off_diagonal(k, r)` at ring slot r of k, zero for a vertex without a
/// ring), assembled column by column from the 2-rings: (G^T G)_ij = sum over k
/// of G_ki G_kj, the k in increasing order in every entry, so that the matrix
/// is exactly symmetric. Only the columns in `columns`, when given, are
/// assembled. A sparse product would cost several times more time and a
/// transposed copy of G. The columns are independent: the whole matrix is
/// assembled in blocks of them on all cores and the blocks are appended in
/// order, so that it is the same on any number of threads
/// (`bench_extraction --benchmark_filter=BilaplacianAssembly`).
template <typename Diagonal, typename Off_diagonal>
Sparse ring_operator_normal_product(const Mesh_arrays& m, const Diagonal& diagonal, const Off_diagonal& off_diagonal,
                                    const std::vector<char>* columns = nullptr)
{
  const int n = static_cast<int>(m.number_of_vertices());
  // G_ki for i in the ring of k: at the slot of i there (the ring is sorted)
  auto at = [&](std::size_t k, std::size_t i) {
    if(i == k)
      return diagonal(k);
    const auto slot = std::lower_bound(m.ring.begin() + std::ptrdiff_t(m.ring_begin[k]),
                                       m.ring.begin() + std::ptrdiff_t(m.ring_begin[k + 1]), i);
    return off_diagonal(k, std::size_t(slot - m.ring.begin()));
  };
  // The whole matrix lives through the extraction: its storage is estimated
  // (3 valences and the diagonal per column, short on irregular meshes) and
  // trimmed at the end. A part of it is a system's temporary: its storage is
  // bounded by the rings that a column sums (every entry is written once, so
  // the bound costs address space, not memory) and nothing is moved.
  std::size_t estimate = 0;
  for(int i = 0; i < n; ++i)
  {
    const std::size_t ui = std::size_t(i);
    if(columns == nullptr)
      estimate += 3 * m.valence(ui) + 1;
    else if((*columns)[ui])
    {
      estimate += m.valence(ui) + 1;
      for(std::size_t r = m.ring_begin[ui]; r < m.ring_begin[ui + 1]; ++r)
        estimate += m.valence(m.ring[r]) + 1;
    }
  }
  Sparse A(n, n);
  A.reserve(Eigen::Index(estimate));

  // a thread's sums over the rows of one column, marked by the column they belong to
  struct Scratch
  {
    std::vector<double> sum;
    std::vector<int> seen, rows;
    std::vector<std::size_t> around;
  };
  const auto make_scratch = [n] {
    Scratch s;
    s.sum.assign(std::size_t(n), 0.);
    s.seen.assign(std::size_t(n), -1);
    return s;
  };
  // the rows of column i, sorted, in s.rows, and their entries in s.sum
  const auto sum_column = [&](int i, Scratch& s) {
    const std::size_t ui = std::size_t(i);
    // the k with G_ki != 0: i and its ring (the ring is sorted)
    s.around.clear();
    bool placed = false;
    for(std::size_t r = m.ring_begin[ui]; r < m.ring_begin[ui + 1]; ++r)
    {
      if(!placed && m.ring[r] > ui)
      {
        s.around.push_back(ui);
        placed = true;
      }
      s.around.push_back(m.ring[r]);
    }
    if(!placed)
      s.around.push_back(ui);
    s.rows.clear();
    for(std::size_t k : s.around)
    {
      if(m.valence(k) == 0)
        continue;
      const double cki = at(k, ui);
      auto add = [&](std::size_t j, double ckj) {
        if(s.seen[j] != i)
        {
          s.seen[j] = i;
          s.sum[j] = 0.;
          s.rows.push_back(int(j));
        }
        s.sum[j] += cki * ckj;
      };
      add(k, diagonal(k));
      for(std::size_t r = m.ring_begin[k]; r < m.ring_begin[k + 1]; ++r)
        add(m.ring[r], off_diagonal(k, r));
    }
    std::sort(s.rows.begin(), s.rows.end());
  };
  // A part of the matrix is assembled in place, on one thread: its columns are
  // few, and the blocks' fresh buffers cost about what the second core saves
  // (the refill's cotangent system at 15K: 1.5 to 1.8 ms in blocks, 1.4 ms in place).
  if(columns != nullptr)
  {
    Scratch s = make_scratch();
    for(int i = 0; i < n; ++i)
    {
      A.startVec(i);
      if(!(*columns)[std::size_t(i)])
        continue;
      sum_column(i, s);
      for(int j : s.rows)
        A.insertBack(j, i) = s.sum[std::size_t(j)];
    }
    A.finalize();
    return A;
  }
  // the entries of a block of columns: their counts, then their rows and values in order
  struct Block
  {
    std::vector<int> count, rows;
    std::vector<double> values;
  };
  // Windows of blocks bound the entries held beside the matrix; each block's
  // entries are copied to their place in its storage (counted by then) in parallel.
  constexpr int block_columns = 1024, window_blocks = 64;
  std::vector<Block> blocks(window_blocks);
  std::vector<Eigen::Index> block_start(window_blocks);
  Thread_scratch<Scratch> scratch(make_scratch);
  int* outer = A.outerIndexPtr();
  outer[0] = 0;
  Eigen::Index stored = 0;
  for(int window = 0; window < n; window += block_columns * window_blocks)
  {
    const int window_end = std::min(n, window + block_columns * window_blocks);
    const std::size_t count = std::size_t((window_end - window + block_columns - 1) / block_columns);
    const auto assemble_block = [&](std::size_t b) {
      Scratch& s = scratch.local();
      Block& out = blocks[b];
      out.count.clear();
      out.rows.clear();
      out.values.clear();
      const int first = window + int(b) * block_columns, last = std::min(window_end, first + block_columns);
      // a 2-ring holds 19 vertices where every valence is 6
      out.count.reserve(std::size_t(block_columns));
      out.rows.reserve(std::size_t(24 * (last - first)));
      out.values.reserve(std::size_t(24 * (last - first)));
      for(int i = first; i < last; ++i)
      {
        sum_column(i, s);
        out.count.push_back(int(s.rows.size()));
        for(int j : s.rows)
        {
          out.rows.push_back(j);
          out.values.push_back(s.sum[std::size_t(j)]);
        }
      }
    };
    for_each_index(count, assemble_block, 1);
    int i = window;
    for(std::size_t b = 0; b < count; ++b)
    {
      block_start[b] = stored;
      for(int c : blocks[b].count)
      {
        stored += c;
        outer[++i] = int(stored);
      }
    }
    if(A.data().allocatedSize() < stored)
    {
      // past a short estimate: room for the other columns as dense as these,
      // and 5% more (each move copies the whole storage)
      const double per_column = double(stored) / double(window_end);
      A.data().reserve(stored - A.data().size() + Eigen::Index(1.05 * per_column * double(n - window_end)));
    }
    A.data().resize(stored);
    const auto copy_block = [&](std::size_t b) {
      std::copy(blocks[b].rows.begin(), blocks[b].rows.end(), A.innerIndexPtr() + block_start[b]);
      std::copy(blocks[b].values.begin(), blocks[b].values.end(), A.valuePtr() + block_start[b]);
    };
    for_each_index(count, copy_block, 1);
  }
  // the whole matrix lives on: its storage is trimmed past 10% to spare
  if(A.data().allocatedSize() > A.data().size() + A.data().size() / 10)
    A.data().squeeze();
  return A;
}

/// L^T L for the uniform Laplacian above (only the columns in `columns`, when given).
inline Sparse bilaplacian(const Mesh_arrays& m, const std::vector<char>* columns = nullptr)
{
  return ring_operator_normal_product(
    m, [](std::size_t) { return 1.; }, [&](std::size_t k, std::size_t) { return -1. / double(m.valence(k)); },
    columns);
}

/// True when every connected set of free vertices touches a pinned one, i.e.
/// when a Laplacian-type system restricted to the free vertices is definite.
inline bool every_free_component_is_anchored(const Mesh_arrays& m, const std::vector<char>& pinned)
{
  const std::size_t n = m.number_of_vertices();
  std::vector<char> seen(n, 0);
  std::vector<std::size_t> stack;
  for(std::size_t s = 0; s < n; ++s)
  {
    if(pinned[s] || seen[s])
      continue;
    bool anchored = false;
    stack.assign(1, s);
    seen[s] = 1;
    while(!stack.empty())
    {
      const std::size_t i = stack.back();
      stack.pop_back();
      for(std::size_t k = m.ring_begin[i]; k < m.ring_begin[i + 1]; ++k)
      {
        const std::size_t j = m.ring[k];
        if(pinned[j])
          anchored = true;
        else if(!seen[j])
        {
          seen[j] = 1;
          stack.push_back(j);
        }
      }
    }
    if(!anchored)
      return false;
  }
  return true;
}

/// A matrix of an injected solver from an Eigen matrix: a copy when the
/// solver's matrix wraps Eigen's (CGAL::Eigen_sparse_matrix), coefficient by
/// coefficient for any other model of SparseLinearAlgebraTraits_d::Matrix.
template <typename Matrix>
Matrix make_solver_matrix(const Sparse& A)
{
  if constexpr(std::is_constructible<Matrix, const Sparse&>::value)
    return Matrix(A);
  else
  {
    // the square constructor: the rectangular one of CGAL 5.5 reads its
    // symmetry flag before setting it
    Matrix M(static_cast<std::size_t>(A.rows()), false);
    for(Eigen::Index c = 0; c < A.outerSize(); ++c)
      for(Sparse::InnerIterator it(A, c); it; ++it)
        M.set_coef(std::size_t(it.row()), std::size_t(c), it.value(), true);
    return M;
  }
}

/// Whether a solver reads only the lower triangle of the symmetric matrices it
/// factors: `solve_pinned` then stores only that half (half the memory of the
/// largest matrix held beside the factor). False for any solver not named here.
template <typename Solver>
struct Reads_lower_triangle : std::false_type
{};
#if defined(CGAL_RELIEF_USE_CHOLMOD)
template <>
struct Reads_lower_triangle<Cholmod_solver> : std::true_type
{};
#endif
template <typename EigenMatrix, typename Ordering>
struct Reads_lower_triangle<CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<EigenMatrix, Eigen::Lower, Ordering> > >
  : std::true_type
{};

/// Whether a solver can analyse a pattern ahead of its factorization
/// (`analyse()`, see analyse_pinned()). False for any solver not named here.
template <typename Solver>
struct Analyses_ahead : std::false_type
{};
#if defined(CGAL_RELIEF_USE_CHOLMOD)
template <>
struct Analyses_ahead<Cholmod_solver> : std::true_type
{};
#endif

struct Solve_status
{
  bool success = true;
  std::string reason;
};

/// The cotangent bilaplacian C M^-1 C of a triangle mesh whose edge vectors
/// are `edge(f, k)` (face f, from its corner k to corner k + 1), for the rows of
/// the vertices not `pinned` only: C is the cotangent stiffness, M the lumped masses
/// relative to their mean (so that the entries are of the order of those of
/// L^T L). Unlike the uniform Laplacian it is exact on linear functions whatever
/// the sampling. Only the faces within two rings of a free vertex are read.
template <typename Edge>
Sparse cotangent_bilaplacian(const Mesh_arrays& m, const std::vector<char>& pinned, const Edge& edge)
{
  const std::size_t n = m.number_of_vertices();
  // the rows of the free vertices read the stiffness and mass of their 1-rings
  std::vector<char> near(n, 0);
  for(std::size_t i = 0; i < n; ++i)
    if(!pinned[i])
    {
      near[i] = 1;
      for(std::size_t k = m.ring_begin[i]; k < m.ring_begin[i + 1]; ++k)
        near[m.ring[k]] = 1;
    }
  auto slot = [&](std::size_t a, std::size_t b) {
    return std::size_t(std::lower_bound(m.ring.begin() + std::ptrdiff_t(m.ring_begin[a]),
                                        m.ring.begin() + std::ptrdiff_t(m.ring_begin[a + 1]), b) -
                       m.ring.begin());
  };
  // the stiffness C at the ring slots and on the diagonal
  std::vector<double> stiffness(m.ring.size(), 0.), stiffness_diagonal(n, 0.), mass(n, 0.);
  for(std::size_t f = 0; f < m.faces.size(); ++f)
  {
    const auto& tri = m.faces[f];
    if(!near[tri[0]] && !near[tri[1]] && !near[tri[2]])
      continue;
    const Vec3 e[3] = {edge(f, 0), edge(f, 1), edge(f, 2)};
    for(std::size_t k = 0; k < 3; ++k)
    {
      // the angle opposite edge k lies at corner k + 2, between e[k + 2] and -e[k + 1]
      const Vec3 u = e[(k + 2) % 3], v = -e[(k + 1) % 3];
      const double sine = u.cross(v).norm(), cosine = u.dot(v);
      // a degenerate corner adds nothing rather than an infinite weight
      const double w = sine > 1e-12 * u.norm() * v.norm() ? 0.5 * cosine / sine : 0.;
      const std::size_t a = tri[k], b = tri[(k + 1) % 3];
      stiffness[slot(a, b)] -= w;
      stiffness[slot(b, a)] -= w;
      stiffness_diagonal[a] += w;
      stiffness_diagonal[b] += w;
    }
    const double third = e[0].cross(e[1]).norm() / 6.;
    for(std::size_t v : tri)
      mass[v] += third;
  }
  double mean_mass = 0.;
  std::size_t counted = 0;
  for(std::size_t i = 0; i < n; ++i)
    if(near[i] && mass[i] > 0.)
    {
      mean_mass += mass[i];
      ++counted;
    }
  mean_mass = counted > 0 ? mean_mass / double(counted) : 1.;
  // C M^-1 C = G^T G with row k of G the row k of C over the square root of its mass
  std::vector<double> row_scale(n, 0.);
  for(std::size_t i = 0; i < n; ++i)
    if(near[i] && mass[i] > 0.)
      row_scale[i] = std::sqrt(mean_mass / mass[i]);
  // the columns that meet a free row: within two rings of a free vertex
  const std::vector<char> columns = dilate(m, near, 1);
  return ring_operator_normal_product(
    m, [&](std::size_t k) { return row_scale[k] * stiffness_diagonal[k]; },
    [&](std::size_t k, std::size_t r) { return row_scale[k] * stiffness[r]; }, &columns);
}

/// The free block of A + diag(d) (the unknowns numbered by `slot`, -1 for a
/// pinned one), as `Solver` takes it.
template <typename Solver>
typename Solver::Matrix free_block_matrix(const Sparse& A, const std::vector<Eigen::Index>& slot, Eigen::Index nf,
                                          const std::vector<double>* diagonal)
{
  using Matrix = typename Solver::Matrix;
  // The free block, column by column: the free indices keep the order of the
  // vertices, so its entries come sorted and are appended in place (counted
  // first: a small region of a large mesh must not reserve the whole matrix).
  constexpr bool lower_only = Reads_lower_triangle<Solver>::value;
  Eigen::Index free_entries = 0;
  for(Eigen::Index c = 0; c < A.outerSize(); ++c)
    if(slot[std::size_t(c)] >= 0)
      for(Sparse::InnerIterator it(A, c); it; ++it)
        free_entries += slot[std::size_t(it.row())] >= (lower_only ? slot[std::size_t(c)] : 0);
  if(diagonal != nullptr)
    free_entries += nf; // at most one more entry per column, where A stores no diagonal
  Sparse free_block(nf, nf);
  free_block.reserve(free_entries);
  for(Eigen::Index c = 0; c < A.outerSize(); ++c)
  {
    const Eigen::Index sc = slot[std::size_t(c)];
    if(sc < 0)
      continue;
    const double d = diagonal != nullptr ? (*diagonal)[std::size_t(c)] : 0.;
    bool diagonal_placed = d == 0.;
    free_block.startVec(sc);
    for(Sparse::InnerIterator it(A, c); it; ++it)
    {
      const Eigen::Index sr = slot[std::size_t(it.row())];
      if(sr < 0)
        continue;
      if(lower_only && sr < sc)
        continue;
      if(!diagonal_placed && sr >= sc)
      {
        diagonal_placed = true;
        if(sr == sc)
        {
          free_block.insertBack(sr, sc) = it.value() + d;
          continue;
        }
        free_block.insertBack(sc, sc) = d;
      }
      free_block.insertBack(sr, sc) = it.value();
    }
    if(!diagonal_placed)
      free_block.insertBack(sc, sc) = d;
  }
  free_block.finalize();
  Matrix M = make_solver_matrix<Matrix>(free_block);
  Sparse().swap(free_block); // M holds its copy: one matrix less at the factorization's peak
  return M;
}

/// Factors the free block of A + diag(d) (see free_block_matrix()).
template <typename Solver>
bool factor_free_block(const Sparse& A, const std::vector<Eigen::Index>& slot, Eigen::Index nf, Solver& solver,
                       const std::vector<double>* diagonal)
{
  typename Solver::NT D;
  return solver.factor(free_block_matrix<Solver>(A, slot, nf, diagonal), D);
}

/// The unknowns that a solve pinned on `pinned` numbers (-1 for a pinned one),
/// in the order of the vertices; returns how many.
inline Eigen::Index free_slots(const std::vector<char>& pinned, std::vector<Eigen::Index>& slot)
{
  slot.assign(pinned.size(), -1);
  Eigen::Index nf = 0;
  for(std::size_t i = 0; i < pinned.size(); ++i)
    if(!pinned[i])
      slot[i] = nf++;
  return nf;
}

/// A solver that can analyse a pattern ahead of its factorization does so for
/// the free block of A pinned on `pinned` (see solve_pinned()); other solvers
/// analyse as they factor, and this does nothing for them.
template <typename Solver>
void analyse_pinned(const Sparse& A, const std::vector<char>& pinned, Solver& solver)
{
  if constexpr(Analyses_ahead<Solver>::value)
  {
    std::vector<Eigen::Index> slot;
    const Eigen::Index nf = free_slots(pinned, slot);
    if(nf > 0)
      solver.analyse(free_block_matrix<Solver>(A, slot, nf, nullptr));
  }
  else
  {
    (void)A;
    (void)pinned;
    (void)solver;
  }
}

/// Solves (A + diag(d)) X = B for the free rows of the n x 3 unknown X, the
/// pinned rows of X being given; `diagonal` (d, n values, none when null) is
/// added to the free block as it is built, so that a large A is not copied to
/// add it. A + diag(d) must be symmetric positive definite on the free unknowns.
/// With `factored`, `solver` already holds the factor of this free block (the
/// same A, pinned set and d): only the right-hand side is formed. An empty `B`
/// stands for zero (a fill's load, without a matrix of zeros over every vertex).
template <typename Solver>
Solve_status solve_pinned(const Sparse& A, const Eigen::MatrixXd& B, const std::vector<char>& pinned,
                          Eigen::MatrixXd& X, Solver& solver, const std::vector<double>* diagonal = nullptr,
                          bool factored = false)
{
  Solve_status status;
  const Eigen::Index n = A.rows();
  std::vector<Eigen::Index> slot;
  const Eigen::Index nf = free_slots(pinned, slot);
  if(nf == 0)
    return status;

  Eigen::MatrixXd rhs;
  if(B.size() == 0)
    rhs.setZero(nf, X.cols());
  else
  {
    rhs.resize(nf, B.cols());
    for(Eigen::Index i = 0; i < n; ++i)
      if(slot[std::size_t(i)] >= 0)
        rhs.row(slot[std::size_t(i)]) = B.row(i);
  }
  // the pinned columns go to the right-hand side
  for(Eigen::Index c = 0; c < A.outerSize(); ++c)
    if(slot[std::size_t(c)] < 0)
      for(Sparse::InnerIterator it(A, c); it; ++it)
        if(slot[std::size_t(it.row())] >= 0)
          rhs.row(slot[std::size_t(it.row())]) -= it.value() * X.row(c);
  if(!factored && !factor_free_block(A, slot, nf, solver, diagonal))
  {
    status.success = false;
    status.reason = "the sparse factorization failed (the system is singular or not positive definite)";
    return status;
  }
  Eigen::MatrixXd solution;
  if(!solve_columns(solver, rhs, solution))
  {
    status.success = false;
    status.reason = "the sparse solve failed";
    return status;
  }
  for(Eigen::Index i = 0; i < n; ++i)
    if(slot[std::size_t(i)] >= 0)
    {
      const auto row = solution.row(slot[std::size_t(i)]);
      if(!row.allFinite())
      {
        status.success = false;
        status.reason = "the linear system produced a value that is not finite (ill-conditioned system)";
        return status;
      }
      X.row(i) = row;
    }
  return status;
}

inline Eigen::MatrixXd to_matrix(const std::vector<Vec3>& v)
{
  Eigen::MatrixXd X(Eigen::Index(v.size()), 3);
  for(std::size_t i = 0; i < v.size(); ++i)
    X.row(Eigen::Index(i)) = v[i].transpose();
  return X;
}

inline std::vector<Vec3> to_points(const Eigen::MatrixXd& X)
{
  std::vector<Vec3> v(std::size_t(X.rows()));
  for(Eigen::Index i = 0; i < X.rows(); ++i)
    v[std::size_t(i)] = X.row(i).transpose();
  return v;
}

} // namespace internal
} // namespace Relief
} // namespace CGAL

#endif // CGAL_RELIEF_INTERNAL_LINEAR_SYSTEMS_H
