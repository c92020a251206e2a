/* ----------------------------------------------------------------------
   liggghts-flexnet: fix bond/parallel's per-atom store, with no LIGGGHTS
   dependency (tests/unit/): what each atom carries with it when it migrates
   and into restart files.

   Every bonded atom holds the list of its partners (atom IDs) and, for each,
   a copy of the bond's state (the bond between two atoms is stored twice,
   identically); its position when the bonds were made (x0) and its
   displacement from there with the peaks reached so far (the fix's per-atom
   output); the bonds' force and torque on it at their last evaluation; and,
   for the sub-steps' linear coupling, its other forces and torques at the
   start of the last step it was sub-stepped in, with that step's number.
------------------------------------------------------------------------- */

#ifndef FLEXNET_FIX_BOND_PARALLEL_STORE_H
#define FLEXNET_FIX_BOND_PARALLEL_STORE_H

#include <vector>
#include "bond_parallel_kernel.h"

namespace flexnet {

/* Rows of equal length in one block of memory, reachable as T ** (how LIGGGHTS hands out
   per-atom arrays, array_atom); resizing keeps the rows' contents. */
template <class T>
class RowTable {
public:
  RowTable() : cols_(0) {}
  // a copy's rows point into its own block
  RowTable(const RowTable &other) : cols_(other.cols_), data_(other.data_) { point(other.count()); }
  RowTable &operator=(const RowTable &other)
  {
    cols_ = other.cols_;
    data_ = other.data_;
    point(other.count());
    return *this;
  }
  void resize(int rows, int cols)
  {
    cols_ = cols;
    data_.resize(static_cast<size_t>(rows) * cols);
    point(rows);
  }
  T *operator[](int r) { return pointers_[r]; }
  const T *operator[](int r) const { return pointers_[r]; }
  T **rows() { return pointers_.empty() ? NULL : &pointers_[0]; }
  int count() const { return static_cast<int>(pointers_.size()); }
  size_t bytes() const { return data_.capacity() * sizeof(T) + pointers_.capacity() * sizeof(T *); }

private:
  void point(int rows)
  {
    pointers_.resize(rows);
    for (int r = 0; r < rows; ++r) pointers_[r] = &data_[static_cast<size_t>(r) * cols_];
  }
  int cols_;
  std::vector<T> data_;
  std::vector<T *> pointers_;
};

class BondStore {
public:
  // the per-atom output: displacement from x0 (x, y, z, length), then the largest |x|, |y|,
  // |z| and length it has reached (columns 4-7, carried by exchange and restart), then the
  // bonds' force on the atom (8-10) and, for an atom the sub-steps move, the other forces
  // they held it under in the step (contacts, walls, gravity; 11-13), all in N, both set in
  // every step and carried by nothing
  static const int kDispColumns = 8;
  static const int kPeakValues = 4;
  static const int kBondForceColumn = 8, kOtherForceColumn = 11;
  static const int kOutputColumns = 14;
  static const int kForceValues = 6;                // bond force and torque (N, N m)
  static const int kHeldValues = kForceValues + 1;  // the held forces and their step, in a record

  explicit BondStore(int maxbond);
  int maxbond() const { return maxbond_; }
  void grow(int nmax);
  // atom i without bonds, at x, with no displacement
  void clear(int i, const double x[3]);
  void copy(int from, int to);

  int count(int i) const { return nbond_[i]; }
  int partner(int i, int slot) const { return partner_[i][slot]; }
  ParallelBondState &state(int i, int slot) { return state_[i][slot]; }
  const ParallelBondState &state(int i, int slot) const { return state_[i][slot]; }
  int find_slot(int i, int partner_tag) const;  // -1: no such bond
  bool full(int i) const { return nbond_[i] == maxbond_; }
  // a new bond of atom i to partner_tag, of reference length length0 (m), unloaded; not full(i)
  void add(int i, int partner_tag, double length0);
  void remove_slot(int i, int slot);  // the last slot takes its place

  double *x0(int i) { return x0_[i]; }
  double **disp_rows() { return disp_.rows(); }
  double *output(int i) { return disp_[i]; }
  double *bond_force(int i) { return bond_ft_[i]; }  // force, then torque
  // the other forces and torques held over the sub-steps of step held_step(i) (-1: none yet)
  double *held_force(int i) { return held_ft_[i]; }
  long long &held_step(int i) { return held_step_[i]; }
  /* The displacement of atom i, now at x, from x0 (columns 0-2, its length in 3) and the peaks
     of their magnitudes so far (4-7). Peaks over every step: a net's largest deflection lasts
     a few milliseconds, shorter than a time series' output interval, so sampling the current
     value would miss it. */
  void track_displacement(int i, const double x[3]);

  /* An atom's record for atom migration and restart files: nbond, (partner, state) per bond,
     x0, the displacement's peaks, the held forces and their step. record_length counts it with
     its own length field (as restart files store it); records written before the held forces
     were kept are kHeldValues shorter (their atoms hold at the first step), and those written
     before the peaks were kept a further kPeakValues. */
  static int record_length(int bonds);
  int pack(int i, double *buf) const;
  int unpack(int i, const double *buf, bool with_peaks = true, bool with_held = true);
  // for a record without peaks: the peaks start from atom i's displacement at x
  void restart_peaks(int i, const double x[3]);

  size_t bytes() const;

private:
  int maxbond_;
  std::vector<int> nbond_;             // number of intact bonds
  RowTable<int> partner_;              // partner atom IDs
  RowTable<ParallelBondState> state_;  // one state per bond
  RowTable<double> x0_;                // position at bonding (m)
  RowTable<double> disp_;              // kOutputColumns (m, N)
  RowTable<double> bond_ft_;           // kForceValues
  RowTable<double> held_ft_;           // kForceValues
  std::vector<long long> held_step_;   // the step held_ft_ was held in
};

}  // namespace flexnet

#endif
