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

#include <string>
#include <vector>

namespace CGAL {
namespace Relief {
namespace internal {

using Sparse = Eigen::SparseMatrix<double>;
using Default_solver =
  CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<CGAL::Eigen_sparse_matrix<double>::EigenType> >;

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

struct Solve_status
{
  bool success = true;
  std::string reason;
};

/// Solves A X = B for the free rows of the n x 3 unknown X, the pinned rows of X
/// being given. A must be symmetric positive definite on the free unknowns.
template <typename Solver>
Solve_status solve_pinned(const Sparse& A, const Eigen::MatrixXd& B, const std::vector<char>& pinned,
                          Eigen::MatrixXd& X, Solver& solver)
{
  Solve_status status;
  const Eigen::Index n = A.rows();
  std::vector<Eigen::Index> slot(std::size_t(n), -1);
  Eigen::Index nf = 0;
  for(Eigen::Index i = 0; i < n; ++i)
    if(!pinned[std::size_t(i)])
      slot[std::size_t(i)] = nf++;
  if(nf == 0)
    return status;

  using Matrix = typename Solver::Matrix;
  using Vector = typename Solver::Vector;
  // the square constructor: the rectangular one of CGAL 5.5 reads its
  // symmetry flag before setting it
  Matrix M(static_cast<std::size_t>(nf), false);
  Eigen::MatrixXd rhs(nf, B.cols());
  for(Eigen::Index i = 0; i < n; ++i)
    if(slot[std::size_t(i)] >= 0)
      rhs.row(slot[std::size_t(i)]) = B.row(i);
  for(Eigen::Index c = 0; c < A.outerSize(); ++c)
    for(Sparse::InnerIterator it(A, c); it; ++it)
    {
      const Eigen::Index r = it.row();
      const Eigen::Index sr = slot[std::size_t(r)], sc = slot[std::size_t(c)];
      if(sr < 0)
        continue;
      if(sc >= 0)
        M.set_coef(std::size_t(sr), std::size_t(sc), it.value(), true);
      else
        rhs.row(sr) -= it.value() * X.row(c);
    }

  typename Solver::NT D;
  if(!solver.factor(M, D))
  {
    status.success = false;
    status.reason = "the sparse factorization failed (the system is singular or not positive definite)";
    return status;
  }
  for(Eigen::Index col = 0; col < B.cols(); ++col)
  {
    Vector b(static_cast<std::size_t>(nf)), x(static_cast<std::size_t>(nf));
    for(Eigen::Index i = 0; i < nf; ++i)
      b.set(std::size_t(i), rhs(i, col));
    if(!solver.linear_solver(b, x))
    {
      status.success = false;
      status.reason = "the sparse solve failed";
      return status;
    }
    for(Eigen::Index i = 0; i < n; ++i)
      if(slot[std::size_t(i)] >= 0)
      {
        const double v = x(std::size_t(slot[std::size_t(i)]));
        if(!std::isfinite(v))
        {
          status.success = false;
          status.reason = "the linear system produced a value that is not finite (ill-conditioned system)";
          return status;
        }
        X(i, col) = v;
      }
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
