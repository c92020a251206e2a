/* ----------------------------------------------------------------------
   liggghts-flexnet: the bonds fix bond/parallel computes on this rank (see
   fix_bond_parallel_list.h).
------------------------------------------------------------------------- */

#include "fix_bond_parallel_list.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include "atom.h"
#include "domain.h"
#include "fix_bond_parallel_breaks.h"
#include "style_io.h"
#include "vec3.h"

namespace flexnet {

namespace {

// Bonds per block of the batch: a block's columns and the work area (about 24 kB) stay in the L1
// cache from the gathering of its inputs to the scattering of its forces; a multiple of the
// widest vector.
const int kBlock = kBondBlock;
const int kBlockValues = bond_column::COUNT * kBlock;
const int kWorkValues = work_column::COUNT * kBlock;

}  // namespace

BondList::BondList(LAMMPS_NS::LAMMPS *lmp, const BondParallelSettings &settings, BondStore &store)
    : Pointers(lmp), nmoving(0), settings_(settings), store_(store), states_stale_(false), rows_filled_(0)
{
  masks_.groupbit = masks_.substep_bit = masks_.hinge_bit = 0;
  masks_.substepping = false;
}

ParallelBondParams BondList::params(int e) const
{
  const BondRef &ref = bonds[e];
  const double *rmass = atom->rmass, *radius = atom->radius;
  const int *mask = atom->mask;
  return bond_params(settings_, store_.state(ref.owner, ref.slot).length0, rmass[ref.lo], rmass[ref.hi], radius[ref.lo],
                     radius[ref.hi], masks_.hinged(mask[ref.lo], mask[ref.hi]));
}

int BondList::partner_index(int i, int slot) const
{
  int j = atom->map(store_.partner(i, slot));
  if (j < 0)
    error_one(lmp, format("fix bond/parallel: atom %d is bonded to atom %d, which is neither on this rank nor a "
                          "ghost: the partner was lost (left the box) or the bond stretched beyond the ghost "
                          "cutoff (raise it: communicate single cutoff)",
                          atom->tag[i], store_.partner(i, slot)));
  if (domain->xperiodic || domain->yperiodic || domain->zperiodic) j = domain->closest_image(i, j);
  return j;
}

void BondList::build()
{
  const int nlocal = atom->nlocal;
  const int *tag = atom->tag, *mask = atom->mask;
  const int nall = nlocal + atom->nghost;
  bonds.clear();
  members.clear();
  for (int i = 0; i < nlocal; ++i)
    if (masks_.substepped(mask[i])) members.push_back(i);
  nmoving = static_cast<int>(members.size());
  for (int i = 0; i < nlocal; ++i)
    if (masks_.member(mask[i]) && !masks_.substepped(mask[i])) members.push_back(i);
  // the copy's places: the local members, then every ghost of the group (a ghost that no bond
  // here uses may still pass its values on to another rank in the forward communication)
  net_atom = members;
  for (int i = nlocal; i < nall; ++i)
    if (masks_.member(mask[i])) net_atom.push_back(i);
  net_place.assign(nall, -1);
  for (size_t p = 0; p < net_atom.size(); ++p) net_place[net_atom[p]] = static_cast<int>(p);
  for (int i = 0; i < nlocal; ++i)
    for (int b = 0; b < store_.count(i); ++b) {
      const int t = store_.partner(i, b);
      const int j = partner_index(i, b);
      if (j < nlocal && tag[i] > t) continue;  // listed from j's side
      BondRef ref;
      ref.lo = tag[i] < t ? i : j;
      ref.hi = tag[i] < t ? j : i;
      ref.owner = i;
      ref.slot = b;
      ref.partner = j;
      ref.partner_slot = j < nlocal ? store_.find_slot(j, tag[i]) : -1;
      ref.lo_net = net_place[ref.lo];
      ref.hi_net = net_place[ref.hi];
      // the fix's forces and sub-steps reach the group's atoms only
      if (ref.lo_net < 0 || ref.hi_net < 0)
        error_one(lmp, format("fix bond/parallel: bond %d-%d: atom %d is not in group %s", tag[i], t,
                              ref.lo_net < 0 ? tag[ref.lo] : tag[ref.hi], masks_.group.c_str()));
      bonds.push_back(ref);
    }
  // the batch, in blocks of kBlock bonds, each block a batch in columns of its own
  const int n = static_cast<int>(bonds.size());
  batch_.assign(static_cast<size_t>((n + kBlock - 1) / kBlock) * kBlockValues, 0.0);
  const double *radius = atom->radius;
  for (int e = 0; e < n; ++e) {
    const BondRef &ref = bonds[e];
    double *block = &batch_[static_cast<size_t>(e / kBlock) * kBlockValues];
    bond_batch_set_constants(block, kBlock, e % kBlock, params(e), radius[ref.lo], radius[ref.hi]);
    bond_batch_set_state(block, kBlock, e % kBlock, store_.state(ref.owner, ref.slot));
  }
  states_stale_ = false;

  // Where each block adds its bonds' action on their local ends while the results are in the
  // cache: each member's sum runs over its bonds in the list's order (which follows the local
  // atoms' order, so that sums on other numbers of ranks agree to round-off). The members'
  // places are also their places in the net's copy.
  end_member.assign(2 * static_cast<size_t>(n), -1);
  end_place.resize(2 * static_cast<size_t>(n));
  end_atom.resize(2 * static_cast<size_t>(n));
  for (int e = 0; e < n; ++e) {
    const BondRef &ref = bonds[e];
    if (ref.lo < nlocal) end_member[2 * e] = ref.lo_net;
    if (ref.hi < nlocal) end_member[2 * e + 1] = ref.hi_net;
    end_place[2 * e] = 3 * ref.lo_net;
    end_place[2 * e + 1] = 3 * ref.hi_net;
    end_atom[2 * e] = 3 * ref.lo;
    end_atom[2 * e + 1] = 3 * ref.hi;
  }
}

/* Both atoms' copies of a bond between two local atoms are written. The batch's atom indices
   are valid until the next re-neighbouring, and every path there passes through the fix's
   pre_exchange, which flushes. */
void BondList::flush_states()
{
  if (!states_stale_) return;
  for (size_t e = 0; e < bonds.size(); ++e) {
    const BondRef &ref = bonds[e];
    ParallelBondState &st = store_.state(ref.owner, ref.slot);
    bond_batch_get_state(&batch_[(e / kBlock) * kBlockValues], kBlock, e % kBlock, st);
    if (ref.partner_slot >= 0) store_.state(ref.partner, ref.partner_slot) = st;
  }
  states_stale_ = false;
}

/* Block by block: gather the inputs, advance the bonds (parallel_bond_batch), record breaks
   and output rows, and add each end's force and torque to its member's sum. The inputs come
   from the net's copy (its places) or from the atom arrays, which are contiguous (LIGGGHTS's
   memory->create), so they are indexed from their first row. */
void BondList::compute(const BondPass &pass, BondBreakLog &breaks)
{
  const bool breakable = settings_.breakable();
  const int n = static_cast<int>(bonds.size());
  if (pass.rows) {
    rows_filled_ = 0;
    if (n > rows_.count()) rows_.resize(n, kLocalColumns);
  }
  const double *xs = NULL, *vs = NULL, *ws = NULL;
  if (pass.substeps && !net_atom.empty()) {
    xs = &net_x[0];
    vs = &net_v[0];
    ws = &net_omega[0];
  } else if (!pass.substeps && n) {
    xs = atom->x[0];
    vs = atom->v[0];
    ws = atom->omega[0];
  }
  work_.resize(static_cast<size_t>(kWorkValues));
  gone_.resize(kBlock);
  // each member's bond forces and torques, summed block by block (from all-zero bits: +0.0)
  member_f.resize(3 * members.size());
  member_t.resize(3 * members.size());
  if (!member_f.empty()) {
    std::memset(&member_f[0], 0, member_f.size() * sizeof(double));
    std::memset(&member_t[0], 0, member_t.size() * sizeof(double));
  }
  std::vector<int> broken;  // (local atom, partner ID) pairs whose slots go
  for (int first = 0; first < n; first += kBlock) {
    const int count = std::min(kBlock, n - first);
    double *const block = &batch_[static_cast<size_t>(first / kBlock) * kBlockValues];
    gather(first, count, xs, vs, ws, pass.substeps);
    parallel_bond_batch(count, kBlock, block, &work_[0], pass.dt, breakable || pass.rows);
    states_stale_ = true;
    std::fill(gone_.begin(), gone_.end(), 0);
    if (pass.dt > 0.0 && breakable) record_breaks(first, count, xs, pass, breaks, broken);
    if (pass.rows) write_rows(first, count, block);
    sum_ends(first, count);
  }
  if (!pass.substeps) apply_to_atoms();
  if (!broken.empty()) remove_broken(broken, pass.substeps);
}

void BondList::gather(int first, int count, const double *xs, const double *vs, const double *ws, bool substeps)
{
  using namespace work_column;
  const int s = kBlock;
  double *const w = &work_[0];
  const int *in = &(substeps ? end_place : end_atom)[2 * static_cast<size_t>(first)];
  for (int e = 0; e < count; ++e) {
    const int lo = in[2 * e], hi = in[2 * e + 1];
    for (int k = 0; k < 3; ++k) {
      w[(DX + k) * s + e] = xs[hi + k] - xs[lo + k];
      w[(DV + k) * s + e] = vs[hi + k] - vs[lo + k];
      w[(WI + k) * s + e] = ws[lo + k];
      w[(WJ + k) * s + e] = ws[hi + k];
    }
  }
}

// A bond that breaks in this step exerts no force in it: it is gone.
void BondList::record_breaks(int first, int count, const double *xs, const BondPass &pass, BondBreakLog &breaks,
                             std::vector<int> &broken)
{
  using namespace work_column;
  const int s = kBlock;
  double *const w = &work_[0];
  const int nlocal = atom->nlocal;
  const int *tag = atom->tag;
  for (int e = 0; e < count; ++e) {
    gone_[e] = parallel_bond_breaks(settings_.sigma_c, settings_.tau_c, w[SIGMA * s + e], w[TAU * s + e]);
    if (!gone_[e]) continue;
    const BondRef &ref = bonds[first + e];
    if (ref.lo < nlocal) {
      const double *xlo = xs + 3 * (pass.substeps ? ref.lo_net : ref.lo);
      const double *xhi = xs + 3 * (pass.substeps ? ref.hi_net : ref.hi);
      const double centre[3] = {0.5 * (xlo[0] + xhi[0]), 0.5 * (xlo[1] + xhi[1]), 0.5 * (xlo[2] + xhi[2])};
      breaks.add(tag[ref.lo], tag[ref.hi], pass.time, centre, w[SIGMA * s + e], w[TAU * s + e]);
    }
    broken.push_back(ref.owner);
    broken.push_back(tag[ref.partner]);
    if (ref.partner_slot >= 0) {
      broken.push_back(ref.partner);
      broken.push_back(tag[ref.owner]);
    }
    for (int k = 0; k < 3; ++k) w[(FI + k) * s + e] = w[(TI + k) * s + e] = w[(TJ + k) * s + e] = 0.0;
  }
}

// One row per intact bond whose lower-ID atom is local: IDs, length, the forces, moments and
// stresses, and the stretch (m, N, N m, Pa).
void BondList::write_rows(int first, int count, const double *block)
{
  using namespace work_column;
  const int s = kBlock;
  const double *const w = &work_[0];
  const int nlocal = atom->nlocal;
  const int *tag = atom->tag;
  for (int e = 0; e < count; ++e) {
    const BondRef &ref = bonds[first + e];
    if (gone_[e] || ref.lo >= nlocal) continue;
    double *row = rows_[rows_filled_++];
    const double len = w[LENGTH * s + e];
    ParallelBondState st;
    bond_batch_get_state(block, s, e, st);
    row[0] = tag[ref.lo];
    row[1] = tag[ref.hi];
    row[2] = len;
    row[3] = w[FN * s + e];
    row[4] = std::sqrt(dot3(st.fs, st.fs));
    row[5] = st.mt;
    row[6] = std::sqrt(dot3(st.mb, st.mb));
    row[7] = w[SIGMA * s + e];
    row[8] = w[TAU * s + e];
    row[9] = len - st.length0;
  }
}

// what each end does to its member: i feels FI and TI, j -FI and TJ
void BondList::sum_ends(int first, int count)
{
  using namespace work_column;
  const int s = kBlock;
  const double *const w = &work_[0];
  double *const sum_f = member_f.empty() ? NULL : &member_f[0];
  double *const sum_t = member_t.empty() ? NULL : &member_t[0];
  const int *ends = &end_member[2 * static_cast<size_t>(first)];
  for (int e = 0; e < count; ++e) {
    if (ends[2 * e] >= 0) {
      double *sf = sum_f + 3 * ends[2 * e], *st = sum_t + 3 * ends[2 * e];
      for (int k = 0; k < 3; ++k) {
        sf[k] += w[(FI + k) * s + e];
        st[k] += w[(TI + k) * s + e];
      }
    }
    if (ends[2 * e + 1] >= 0) {
      double *sf = sum_f + 3 * ends[2 * e + 1], *st = sum_t + 3 * ends[2 * e + 1];
      for (int k = 0; k < 3; ++k) {
        sf[k] += -w[(FI + k) * s + e];
        st[k] += w[(TJ + k) * s + e];
      }
    }
  }
}

// Outside the sub-steps: the members' sums go to the atoms; the sub-steps take the bonds' share
// out of the atoms' forces, so with them it is kept too.
void BondList::apply_to_atoms()
{
  const bool keep = masks_.substepping;
  double **x = atom->x, **f = atom->f, **torque = atom->torque;
  for (size_t m = 0; m < members.size(); ++m) {
    const int i = members[m];
    const double *sf = &member_f[3 * m], *st = &member_t[3 * m];
    double *out = store_.output(i) + BondStore::kBondForceColumn;
    for (int k = 0; k < 3; ++k) out[k] = sf[k];
    if (keep) {
      double *kept = store_.bond_force(i);
      for (int k = 0; k < 3; ++k) {
        kept[k] = sf[k];
        kept[3 + k] = st[k];
      }
    }
    for (int k = 0; k < 3; ++k) {
      f[i][k] += sf[k];
      torque[i][k] += st[k];
    }
    // the step's positions are final here (the integrators' second half moves no atom)
    store_.track_displacement(i, x[i]);
  }
}

void BondList::remove_broken(const std::vector<int> &broken, bool substeps)
{
  flush_states();
  if (substeps) copy_net_out(true);  // the rebuilt list has new places
  for (size_t k = 0; k < broken.size(); k += 2)
    store_.remove_slot(broken[k], store_.find_slot(broken[k], broken[k + 1]));
  build();
  if (substeps) copy_net_in();
}

void BondList::copy_net_in()
{
  double **x = atom->x, **v = atom->v, **omega = atom->omega;
  const size_t places = net_atom.size(), nmembers = members.size();
  net_x.resize(3 * places);
  net_v.resize(3 * places);
  net_omega.resize(3 * places);
  for (size_t p = 0; p < places; ++p) {
    const int i = net_atom[p];
    for (int k = 0; k < 3; ++k) {
      net_x[3 * p + k] = x[i][k];
      net_v[3 * p + k] = v[i][k];
      net_omega[3 * p + k] = omega[i][k];
    }
  }
  member_f.resize(3 * nmembers);
  member_t.resize(3 * nmembers);
  for (size_t m = 0; m < nmembers; ++m) {
    const double *kept = store_.bond_force(members[m]);
    for (int k = 0; k < 3; ++k) {
      member_f[3 * m + k] = kept[k];
      member_t[3 * m + k] = kept[3 + k];
    }
  }
}

void BondList::copy_net_out(bool ghosts)
{
  double **x = atom->x, **v = atom->v, **omega = atom->omega;
  const size_t places = ghosts ? net_atom.size() : members.size();
  for (size_t p = 0; p < places; ++p) {
    const int i = net_atom[p];
    for (int k = 0; k < 3; ++k) {
      x[i][k] = net_x[3 * p + k];
      v[i][k] = net_v[3 * p + k];
      omega[i][k] = net_omega[3 * p + k];
    }
    // after the last sub-step the positions are the step's final ones
    if (!ghosts) store_.track_displacement(i, x[i]);
  }
  for (size_t m = 0; m < members.size(); ++m) {
    double *kept = store_.bond_force(members[m]);
    double *out = store_.output(members[m]) + BondStore::kBondForceColumn;
    for (int k = 0; k < 3; ++k) {
      kept[k] = member_f[3 * m + k];
      kept[3 + k] = member_t[3 * m + k];
      out[k] = member_f[3 * m + k];
    }
  }
}

size_t BondList::bytes() const
{
  return (batch_.capacity() + work_.capacity() + member_f.capacity() + member_t.capacity() + net_x.capacity() +
          net_v.capacity() + net_omega.capacity()) *
             sizeof(double) +
         (end_member.capacity() + end_place.capacity() + end_atom.capacity() + net_atom.capacity() +
          net_place.capacity()) *
             sizeof(int) +
         bonds.capacity() * sizeof(BondRef) + rows_.bytes();
}

}  // namespace flexnet
