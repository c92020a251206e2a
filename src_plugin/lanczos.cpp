/* ----------------------------------------------------------------------
   liggghts-flexnet: Lanczos iteration for the largest eigenvalue (see
   lanczos.h).
------------------------------------------------------------------------- */

#include "lanczos.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace flexnet {

namespace {

// Eigenvalues of the tridiagonal matrix below x (the negative pivots of T - x I, Sturm).
int count_below(const std::vector<double> &alpha, const std::vector<double> &beta, double x)
{
  int count = 0;
  double d = 1.0;
  for (size_t i = 0; i < alpha.size(); ++i) {
    const double b2 = i > 0 ? beta[i - 1] * beta[i - 1] : 0.0;
    d = alpha[i] - x - (i > 0 ? b2 / d : 0.0);
    if (d == 0.0) d = -1e-300;  // x is an eigenvalue of the leading block: count it below
    if (d < 0.0) ++count;
  }
  return count;
}

}  // namespace

double tridiagonal_largest_eigenvalue(const std::vector<double> &alpha, const std::vector<double> &beta)
{
  const int n = static_cast<int>(alpha.size());
  if (n == 0) return 0.0;
  // Gershgorin's interval holds every eigenvalue
  double lo = HUGE_VAL, hi = -HUGE_VAL;
  for (int i = 0; i < n; ++i) {
    const double r = (i > 0 ? std::fabs(beta[i - 1]) : 0.0) + (i < n - 1 ? std::fabs(beta[i]) : 0.0);
    lo = std::min(lo, alpha[i] - r);
    hi = std::max(hi, alpha[i] + r);
  }
  for (int it = 0; it < 200 && hi - lo > 1e-15 * std::max(std::fabs(lo), std::fabs(hi)); ++it) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    if (count_below(alpha, beta, mid) == n)
      hi = mid;  // all below: the largest is below mid
    else
      lo = mid;
  }
  return hi;
}

LanczosResult lanczos_largest(int n, const double *start, const std::function<void(const double *, double *)> &apply,
                              const std::function<double(double)> &global_sum, int max_iterations, double tolerance)
{
  LanczosResult result = {0.0, 0, true};
  std::vector<double> q(start, start + n), q_prev(n, 0.0), w(n);
  double local = 0.0;
  for (int e = 0; e < n; ++e) local += q[e] * q[e];
  const double norm = std::sqrt(global_sum(local));
  if (!(norm > 0.0)) return result;  // nothing to iterate on: no degree of freedom anywhere
  for (int e = 0; e < n; ++e) q[e] /= norm;

  std::vector<double> alpha, beta;
  double beta_prev = 0.0, checked = -HUGE_VAL;
  result.converged = false;
  for (int it = 1; it <= max_iterations; ++it) {
    apply(n ? &q[0] : NULL, n ? &w[0] : NULL);
    result.iterations = it;
    for (int e = 0; e < n; ++e) w[e] -= beta_prev * q_prev[e];
    local = 0.0;
    for (int e = 0; e < n; ++e) local += q[e] * w[e];
    const double a = global_sum(local);
    for (int e = 0; e < n; ++e) w[e] -= a * q[e];
    local = 0.0;
    for (int e = 0; e < n; ++e) local += w[e] * w[e];
    const double b = std::sqrt(global_sum(local));
    alpha.push_back(a);
    const bool invariant = !(b > 1e-12 * std::fabs(a));
    if (invariant || it % 10 == 0 || it == max_iterations) {
      result.value = tridiagonal_largest_eigenvalue(alpha, beta);
      if (invariant || std::fabs(result.value - checked) <= tolerance * std::fabs(result.value)) {
        result.converged = true;
        return result;
      }
      checked = result.value;
    }
    beta.push_back(b);
    for (int e = 0; e < n; ++e) {
      q_prev[e] = q[e];
      q[e] = w[e] / b;
    }
    beta_prev = b;
  }
  return result;
}

double lanczos_start_entry(long long key)
{
  // splitmix64 (Steele, Lea & Flood 2014) of the key, its top 53 bits scaled to [-1, 1)
  uint64_t z = static_cast<uint64_t>(key) + 0x9E3779B97F4A7C15ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * (2.0 / 9007199254740992.0) - 1.0;
}

}  // namespace flexnet
