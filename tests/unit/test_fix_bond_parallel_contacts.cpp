// Unit tests of the net's recorded contacts (src_plugin/fix_bond_parallel_contacts.h): records
// in the order added, each naming its atom, gone at the next evaluation, and none for a step
// other than the evaluation's.
#include <gtest/gtest.h>
#include "bond_parallel_substep_kernel.h"
#include "fix_bond_parallel_contacts.h"

namespace {

TEST(NetContactRecords, RecordsLastOneEvaluation)
{
  flexnet::NetContactRecords net;
  EXPECT_EQ(net.count(0), 0);
  net.begin(100);
  double *r = net.add(3);
  for (int k = 0; k < flexnet::kContactValues; ++k) EXPECT_EQ(r[k], 0.0);
  r[0] = 5.0;
  net.add(7)[1] = 2.0;  // a second record may move the first
  net.add(3)[2] = 4.0;  // an atom with two contacts
  ASSERT_EQ(net.count(100), 3);
  EXPECT_EQ(net.count(99), 0);  // not this evaluation's step
  EXPECT_EQ(net.atom(0), 3);
  EXPECT_EQ(net.atom(1), 7);
  EXPECT_EQ(net.atom(2), 3);
  EXPECT_EQ(net.record(0)[0], 5.0);
  EXPECT_EQ(net.record(1)[1], 2.0);
  EXPECT_EQ(net.record(2)[2], 4.0);
  net.begin(101);
  EXPECT_EQ(net.count(101), 0);
  EXPECT_EQ(net.count(100), 0);
  EXPECT_EQ(net.add(9)[0], 0.0);
  EXPECT_EQ(net.count(101), 1);
}

}  // namespace
