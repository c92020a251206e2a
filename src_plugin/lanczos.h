/* ----------------------------------------------------------------------
   liggghts-flexnet: the largest eigenvalue of a symmetric positive
   semi-definite operator by Lanczos iteration (Golub & Van Loan, Matrix
   Computations, 4th ed., Section 10.1), for the bonds' critical time step
   (fix bond/parallel). Pure functions: the operator and the global sum over
   MPI ranks come in as callbacks, so that each rank holds only its part of
   every vector.
------------------------------------------------------------------------- */

#ifndef FLEXNET_LANCZOS_H
#define FLEXNET_LANCZOS_H

#include <functional>
#include <vector>

namespace flexnet {

/* Largest eigenvalue of the symmetric tridiagonal matrix with diagonal alpha (n values) and
   off-diagonal beta (n - 1 values), by bisection on the Sturm sequence's sign count, to
   about 1e-15 relative. */
double tridiagonal_largest_eigenvalue(const std::vector<double> &alpha, const std::vector<double> &beta);

struct LanczosResult {
  double value;    // largest Ritz value: a lower bound of the largest eigenvalue, converged
  int iterations;  // operator applications
  bool converged;  // value changed by at most tolerance (relative) over the last 10 iterations,
                   // or the Krylov space was invariant (then value is an eigenvalue)
};

/* Largest eigenvalue of A from the start vector start (this rank's n entries): apply(q, y)
   sets y = A q for this rank's entries, global_sum(s) returns the sum of s over the ranks.
   Every rank takes the same decisions, since they depend only on global sums. */
LanczosResult lanczos_largest(int n, const double *start, const std::function<void(const double *, double *)> &apply,
                              const std::function<double(double)> &global_sum, int max_iterations, double tolerance);

// A deterministic start entry in [-1, 1) for a key (an atom ID and a component), so that the
// iteration does not depend on how the atoms are spread over ranks.
double lanczos_start_entry(long long key);

}  // namespace flexnet

#endif
