// Unit tests of the Lanczos iteration for the largest eigenvalue (src_plugin/lanczos.h)
// against closed-form spectra.
#include <gtest/gtest.h>
#include <cmath>
#include <vector>
#include "lanczos.h"

namespace {

const double kPi = 3.14159265358979323846;

// The n x n matrix tridiag(-1, 2, -1) (a fixed-fixed chain of unit springs and masses): its
// largest eigenvalue is 2 + 2 cos(pi / (n + 1)).
double chain_largest(int n)
{
  return 2.0 + 2.0 * std::cos(kPi / (n + 1));
}

TEST(Lanczos, TridiagonalLargestEigenvalueOfTheChain)
{
  for (int n : {1, 2, 7, 100}) {
    std::vector<double> alpha(n, 2.0), beta(n > 0 ? n - 1 : 0, -1.0);
    EXPECT_NEAR(flexnet::tridiagonal_largest_eigenvalue(alpha, beta), chain_largest(n), 1e-13) << n;
  }
}

TEST(Lanczos, LargestEigenvalueOfTheChainOperator)
{
  const int n = 400;
  const auto apply = [&](const double *q, double *y) {
    for (int i = 0; i < n; ++i) y[i] = 2.0 * q[i] - (i > 0 ? q[i - 1] : 0.0) - (i < n - 1 ? q[i + 1] : 0.0);
  };
  const auto sum = [](double s) { return s; };
  std::vector<double> start(n);
  for (int i = 0; i < n; ++i) start[i] = flexnet::lanczos_start_entry(i);
  const flexnet::LanczosResult r = flexnet::lanczos_largest(n, &start[0], apply, sum, 1000, 1e-12);
  EXPECT_TRUE(r.converged);
  EXPECT_LE(r.value, chain_largest(n) * (1.0 + 1e-14));  // a Ritz value is a lower bound
  EXPECT_NEAR(r.value, chain_largest(n), 1e-9);
}

TEST(Lanczos, DiagonalOperatorEndsOnAnInvariantSpace)
{
  // n distinct eigenvalues: the Krylov space is the whole space after n iterations at most
  const int n = 50;
  std::vector<double> d(n), start(n);
  for (int i = 0; i < n; ++i) {
    d[i] = 1.0 + i * i;
    start[i] = flexnet::lanczos_start_entry(7 * i + 3);
  }
  const auto whole = flexnet::lanczos_largest(
      n, &start[0],
      [&](const double *q, double *y) {
        for (int i = 0; i < n; ++i) y[i] = d[i] * q[i];
      },
      [](double s) { return s; }, 200, 1e-13);
  EXPECT_TRUE(whole.converged);
  EXPECT_NEAR(whole.value, d[n - 1], 1e-9 * d[n - 1]);
  EXPECT_LE(whole.iterations, n + 1);  // an invariant Krylov space ends the iteration
}

TEST(Lanczos, NoDegreeOfFreedomGivesZero)
{
  const flexnet::LanczosResult r = flexnet::lanczos_largest(
      0, nullptr, [](const double *, double *) {}, [](double s) { return s; }, 100, 1e-10);
  EXPECT_EQ(r.value, 0.0);
  EXPECT_EQ(r.iterations, 0);
}

TEST(Lanczos, StartEntriesAreDeterministicAndSpread)
{
  EXPECT_EQ(flexnet::lanczos_start_entry(12345), flexnet::lanczos_start_entry(12345));
  double mean = 0.0, lo = 1.0, hi = -1.0;
  for (int k = 0; k < 10000; ++k) {
    const double e = flexnet::lanczos_start_entry(k);
    mean += e / 10000;
    lo = std::min(lo, e);
    hi = std::max(hi, e);
  }
  EXPECT_GE(lo, -1.0);
  EXPECT_LT(hi, 1.0);
  EXPECT_NEAR(mean, 0.0, 0.03);
  EXPECT_LT(lo, -0.99);
  EXPECT_GT(hi, 0.99);
}

}  // namespace
