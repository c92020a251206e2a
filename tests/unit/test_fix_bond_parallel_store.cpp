// Unit tests of fix bond/parallel's per-atom store (src_plugin/fix_bond_parallel_store.h):
// a record packed for migration or a restart file unpacks to the same bonds, states, peaks
// and held forces, and an older record without the held forces leaves none; removing a bond moves the last one into its slot; the displacement's peaks only grow.
#include <gtest/gtest.h>
#include <cmath>
#include <vector>
#include "fix_bond_parallel_store.h"

namespace {

flexnet::ParallelBondState some_state(double seed)
{
  flexnet::ParallelBondState s;
  s.length0 = 0.015 * seed;
  s.mt = -0.5 * seed;
  for (int k = 0; k < 3; ++k) {
    s.fs[k] = seed + k;
    s.mb[k] = -seed * (k + 1);
    s.n[k] = 0.1 * (k + seed);
  }
  return s;
}

bool same(const flexnet::ParallelBondState &a, const flexnet::ParallelBondState &b)
{
  double va[flexnet::kBondStateValues], vb[flexnet::kBondStateValues];
  flexnet::bond_state_to_values(a, va);
  flexnet::bond_state_to_values(b, vb);
  for (int v = 0; v < flexnet::kBondStateValues; ++v)
    if (va[v] != vb[v]) return false;
  return true;
}

// A store for `atoms` atoms, all at x without bonds.
flexnet::BondStore store_at(int maxbond, int atoms, const double x[3])
{
  flexnet::BondStore store(maxbond);
  store.grow(atoms);
  for (int i = 0; i < atoms; ++i) store.clear(i, x);
  return store;
}

const double kOrigin[3] = {0.0, 0.0, 0.0};

TEST(BondStore, RecordRoundTrip)
{
  const double x[3] = {1.0, 2.0, 3.0};
  flexnet::BondStore store = store_at(4, 3, x);
  store.add(0, 17, 0.015);
  store.add(0, 23, 0.021);
  store.state(0, 1) = some_state(2.0);
  const double moved[3] = {1.0, 2.5, 2.0};
  store.track_displacement(0, moved);
  for (int k = 0; k < flexnet::BondStore::kForceValues; ++k) store.held_force(0)[k] = 0.25 * (k + 1);
  store.held_step(0) = 123456789012LL;
  std::vector<double> buf(flexnet::BondStore::record_length(4));
  const int m = store.pack(0, &buf[0]);
  EXPECT_EQ(m + 1, flexnet::BondStore::record_length(2));  // the restart record adds its length
  EXPECT_EQ(store.unpack(2, &buf[0]), m);
  ASSERT_EQ(store.count(2), 2);
  EXPECT_EQ(store.partner(2, 0), 17);
  EXPECT_EQ(store.partner(2, 1), 23);
  EXPECT_TRUE(same(store.state(2, 1), some_state(2.0)));
  EXPECT_EQ(store.state(2, 0).length0, 0.015);
  double **disp = store.disp_rows();
  EXPECT_EQ(disp[2][5], 0.5);  // the peak |y|
  EXPECT_EQ(disp[2][6], 1.0);  // the peak |z|
  EXPECT_EQ(disp[2][1], 0.0);  // the current displacement is set in the next step
  for (int k = 0; k < flexnet::BondStore::kForceValues; ++k) EXPECT_EQ(store.held_force(2)[k], 0.25 * (k + 1));
  EXPECT_EQ(store.held_step(2), 123456789012LL);
  // the record of a restart file written before the held forces were kept
  EXPECT_EQ(store.unpack(1, &buf[0], true, false), m - flexnet::BondStore::kHeldValues);
  EXPECT_EQ(store.count(1), 2);
  EXPECT_EQ(disp[1][6], 1.0);
  EXPECT_EQ(store.held_step(1), -1);
  EXPECT_EQ(store.held_force(1)[0], 0.0);
}

TEST(BondStore, RemoveMovesTheLastSlot)
{
  flexnet::BondStore store = store_at(4, 1, kOrigin);
  for (int t = 1; t <= 4; ++t) store.add(0, 10 * t, 0.01 * t);
  EXPECT_TRUE(store.full(0));
  store.remove_slot(0, store.find_slot(0, 20));
  ASSERT_EQ(store.count(0), 3);
  EXPECT_EQ(store.partner(0, 1), 40);
  EXPECT_EQ(store.state(0, 1).length0, 0.04);
  EXPECT_EQ(store.find_slot(0, 20), -1);
}

TEST(BondStore, PeaksOnlyGrow)
{
  flexnet::BondStore store = store_at(1, 1, kOrigin);
  const double out[3] = {0.3, -0.4, 0.0}, back[3] = {0.0, 0.1, 0.0};
  store.track_displacement(0, out);
  store.track_displacement(0, back);
  double **disp = store.disp_rows();
  EXPECT_EQ(disp[0][1], 0.1);
  EXPECT_DOUBLE_EQ(disp[0][3], 0.1);
  EXPECT_EQ(disp[0][4], 0.3);
  EXPECT_EQ(disp[0][5], 0.4);
  EXPECT_DOUBLE_EQ(disp[0][7], 0.5);
}

// The rows survive growing the table (LIGGGHTS grows per-atom arrays as atoms arrive).
TEST(BondStore, GrowKeepsTheAtoms)
{
  const double x[3] = {4.0, 5.0, 6.0};
  flexnet::BondStore store = store_at(2, 2, x);
  store.add(1, 7, 0.02);
  store.grow(1000);
  EXPECT_EQ(store.count(1), 1);
  EXPECT_EQ(store.partner(1, 0), 7);
  EXPECT_EQ(store.x0(1)[2], 6.0);
}

}  // namespace
