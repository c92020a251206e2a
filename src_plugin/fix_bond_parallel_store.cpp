/* ----------------------------------------------------------------------
   liggghts-flexnet: fix bond/parallel's per-atom store (see
   fix_bond_parallel_store.h).
------------------------------------------------------------------------- */

#include "fix_bond_parallel_store.h"

#include <algorithm>
#include <cmath>
#include "vec3.h"

namespace flexnet {

BondStore::BondStore(int maxbond) : maxbond_(maxbond) {}

void BondStore::grow(int nmax)
{
  nbond_.resize(nmax);
  partner_.resize(nmax, maxbond_);
  state_.resize(nmax, maxbond_);
  x0_.resize(nmax, 3);
  disp_.resize(nmax, kOutputColumns);
  bond_ft_.resize(nmax, kForceValues);
  held_ft_.resize(nmax, kForceValues);
  held_step_.resize(nmax);
}

void BondStore::clear(int i, const double x[3])
{
  nbond_[i] = 0;
  for (int k = 0; k < 3; ++k) x0_[i][k] = x[k];
  for (int k = 0; k < kOutputColumns; ++k) disp_[i][k] = 0.0;
  for (int k = 0; k < kForceValues; ++k) bond_ft_[i][k] = held_ft_[i][k] = 0.0;
  held_step_[i] = -1;
}

void BondStore::copy(int from, int to)
{
  nbond_[to] = nbond_[from];
  for (int b = 0; b < nbond_[from]; ++b) {
    partner_[to][b] = partner_[from][b];
    state_[to][b] = state_[from][b];
  }
  for (int k = 0; k < 3; ++k) x0_[to][k] = x0_[from][k];
  for (int k = 0; k < kOutputColumns; ++k) disp_[to][k] = disp_[from][k];
  for (int k = 0; k < kForceValues; ++k) {
    bond_ft_[to][k] = bond_ft_[from][k];
    held_ft_[to][k] = held_ft_[from][k];
  }
  held_step_[to] = held_step_[from];
}

int BondStore::find_slot(int i, int partner_tag) const
{
  for (int b = 0; b < nbond_[i]; ++b)
    if (partner_[i][b] == partner_tag) return b;
  return -1;
}

void BondStore::add(int i, int partner_tag, double length0)
{
  ParallelBondState &s = state_[i][nbond_[i]];
  s.length0 = length0;
  s.mt = 0.0;
  for (int k = 0; k < 3; ++k) s.fs[k] = s.mb[k] = s.n[k] = 0.0;
  partner_[i][nbond_[i]++] = partner_tag;
}

void BondStore::remove_slot(int i, int slot)
{
  const int last = --nbond_[i];
  partner_[i][slot] = partner_[i][last];
  state_[i][slot] = state_[i][last];
}

void BondStore::track_displacement(int i, const double x[3])
{
  double *d = disp_[i];
  const double *ref = x0_[i];
  for (int k = 0; k < 3; ++k) d[k] = x[k] - ref[k];
  d[3] = std::sqrt(dot3(d, d));
  for (int k = 0; k < 3; ++k) d[4 + k] = std::max(d[4 + k], std::fabs(d[k]));
  d[7] = std::max(d[7], d[3]);
}

int BondStore::record_length(int bonds)
{
  return 1 + 1 + bonds * (1 + kBondStateValues) + 3 + kPeakValues + kHeldValues;
}

int BondStore::pack(int i, double *buf) const
{
  int m = 0;
  buf[m++] = nbond_[i];
  for (int b = 0; b < nbond_[i]; ++b) {
    buf[m++] = partner_[i][b];
    bond_state_to_values(state_[i][b], &buf[m]);
    m += kBondStateValues;
  }
  for (int k = 0; k < 3; ++k) buf[m++] = x0_[i][k];
  for (int k = kDispColumns - kPeakValues; k < kDispColumns; ++k) buf[m++] = disp_[i][k];
  for (int k = 0; k < kForceValues; ++k) buf[m++] = held_ft_[i][k];
  buf[m++] = static_cast<double>(held_step_[i]);
  return m;
}

int BondStore::unpack(int i, const double *buf, bool with_peaks, bool with_held)
{
  int m = 0;
  nbond_[i] = static_cast<int>(buf[m++]);
  for (int b = 0; b < nbond_[i]; ++b) {
    partner_[i][b] = static_cast<int>(buf[m++]);
    bond_state_from_values(&buf[m], state_[i][b]);
    m += kBondStateValues;
  }
  for (int k = 0; k < 3; ++k) x0_[i][k] = buf[m++];
  // the current displacement is set in the step
  for (int k = 0; k < kDispColumns - kPeakValues; ++k) disp_[i][k] = 0.0;
  for (int k = kDispColumns; k < kOutputColumns; ++k) disp_[i][k] = 0.0;
  for (int k = kDispColumns - kPeakValues; k < kDispColumns; ++k) disp_[i][k] = with_peaks ? buf[m++] : 0.0;
  for (int k = 0; k < kForceValues; ++k) held_ft_[i][k] = with_held ? buf[m++] : 0.0;
  held_step_[i] = with_held ? static_cast<long long>(buf[m++]) : -1;
  return m;
}

void BondStore::restart_peaks(int i, const double x[3])
{
  double *d = disp_[i];
  for (int k = 0; k < 3; ++k) {
    d[4 + k] = std::fabs(x[k] - x0_[i][k]);
    d[7] = std::sqrt(d[7] * d[7] + d[4 + k] * d[4 + k]);
  }
}

size_t BondStore::bytes() const
{
  return nbond_.capacity() * sizeof(int) + partner_.bytes() + state_.bytes() + x0_.bytes() + disp_.bytes() +
         bond_ft_.bytes() + held_ft_.bytes() + held_step_.capacity() * sizeof(long long);
}

}  // namespace flexnet
