// Unit tests of the own contact loop's contact law
// (src_plugin/pair_gran_contact_loop_kernel.h) against the closed forms it
// implements, without a LIGGGHTS run; and a batch of mixed contacts against the
// same contacts one at a time (the vector loop's body and its scalar
// remainder).
#include "pair_gran_contact_loop_kernel.h"
#include <cmath>
#include <cstring>
#include <vector>
#include <gtest/gtest.h>

namespace {

const double kY = 2.0e7, kG = 8.0e6, kBeta = -0.07, kMuS = 0.5, kMuR = 0.1, kDt = 2e-5;
const double kRi = 0.02, kRj = 0.03, kDelta = 1e-4, kMeff = 0.05;

flexnet::ContactSettings settings()
{
  flexnet::ContactSettings s;
  s.dt = kDt;
  s.nktv2p = 1.0;
  s.update_history = true;
  s.tangential_damping = true;
  s.limit_force = false;
  return s;
}

// One contact along z (i above j, overlap kDelta), i moving with v, no spin,
// spring sh.
void set_contact(flexnet::ContactBatch &b, int k, const double v[3], const double sh[3], const double wi[3])
{
  const double d = kRi + kRj - kDelta;
  b.dx[k] = 0.0;
  b.dy[k] = 0.0;
  b.dz[k] = d;
  b.rsq[k] = d * d;
  b.radi[k] = kRi;
  b.radj[k] = kRj;
  b.vrx[k] = v[0];
  b.vry[k] = v[1];
  b.vrz[k] = v[2];
  b.wix[k] = wi[0];
  b.wiy[k] = wi[1];
  b.wiz[k] = wi[2];
  b.wjx[k] = b.wjy[k] = b.wjz[k] = 0.0;
  b.meff[k] = kMeff;
  b.Yeff[k] = kY;
  b.Geff[k] = kG;
  b.betaeff[k] = kBeta;
  b.mu_s[k] = kMuS;
  b.mu_r[k] = kMuR;
  const double wmag = std::sqrt(wi[0] * wi[0] + wi[1] * wi[1] + wi[2] * wi[2]);
  b.aix[k] = wmag > 0 ? -wi[0] / wmag : 0.0;
  b.aiy[k] = wmag > 0 ? -wi[1] / wmag : 0.0;
  b.aiz[k] = wmag > 0 ? -wi[2] / wmag : 0.0;
  b.capi[k] = wmag > 0 ? HUGE_VAL : 0.0;
  b.ajx[k] = b.ajy[k] = b.ajz[k] = b.capj[k] = 0.0;
  b.shx[k] = sh[0];
  b.shy[k] = sh[1];
  b.shz[k] = sh[2];
}

const double kZero[3] = {0.0, 0.0, 0.0};
const double kReff = kRi * kRj / (kRi + kRj);
const double kKn = 4.0 / 3.0 * kY * std::sqrt(kReff * kDelta);
const double kKt = 8.0 * kG * std::sqrt(kReff * kDelta);

TEST(HertzHistoryBatch, StaticOverlapGivesTheHertzForce)
{
  flexnet::ContactBatch b;
  b.n = 1;
  set_contact(b, 0, kZero, kZero, kZero);
  flexnet::hertz_history_batch(b, settings());
  // F = 4/3 Y* sqrt(R*) delta^1.5, along the line of centres, pushing i away
  // from j
  EXPECT_NEAR(b.fz[0], 4.0 / 3.0 * kY * std::sqrt(kReff) * std::pow(kDelta, 1.5), 1e-12 * b.fz[0]);
  EXPECT_EQ(b.fx[0], 0.0);
  EXPECT_EQ(b.fy[0], 0.0);
  EXPECT_EQ(b.tix[0], 0.0);
}

TEST(HertzHistoryBatch, ApproachAddsTheViscousForce)
{
  flexnet::ContactBatch b;
  b.n = 1;
  const double v[3] = {0.0, 0.0, -0.3};  // i approaching j
  set_contact(b, 0, v, kZero, kZero);
  flexnet::hertz_history_batch(b, settings());
  const double sn = 2.0 * kY * std::sqrt(kReff * kDelta);
  const double damping = -2.0 * std::sqrt(5.0 / 6.0) * kBeta * std::sqrt(sn * kMeff) * 0.3;
  EXPECT_GT(damping, 0.0);
  EXPECT_NEAR(b.fz[0], kKn * kDelta + damping, 1e-12 * b.fz[0]);
}

TEST(HertzHistoryBatch, StretchedSpringSlipsToTheCoulombLimit)
{
  flexnet::ContactBatch b;
  b.n = 1;
  const double sh[3] = {1e-3, 0.0, 0.0};  // kt * 1 mm is far above mu_s * F_n
  set_contact(b, 0, kZero, sh, kZero);
  flexnet::hertz_history_batch(b, settings());
  const double fn = kKn * kDelta;
  EXPECT_NEAR(b.fx[0], -kMuS * fn, 1e-12 * kMuS * fn);
  EXPECT_NEAR(b.shx[0], kMuS * fn / kKt,
              1e-12 * kMuS * fn / kKt);  // the spring at the limit
  // the tangential force's torque on i: r_c e_n x F_t with r_c = r_i - delta/2
  // toward j
  EXPECT_NEAR(b.tiy[0], (kRi - 0.5 * kDelta) * kMuS * fn, 1e-12 * kRi * kMuS * fn);
}

TEST(HertzHistoryBatch, SmallSpringSticksWithItsDamping)
{
  flexnet::ContactBatch b;
  b.n = 1;
  const double sh[3] = {0.0, 1e-8, 0.0}, v[3] = {0.0, 0.01, 0.0};
  set_contact(b, 0, v, sh, kZero);
  flexnet::ContactSettings s = settings();
  flexnet::hertz_history_batch(b, s);
  const double spring = 1e-8 + 0.01 * kDt;  // advanced by the sliding velocity
  const double gammat = -2.0 * std::sqrt(5.0 / 6.0) * kBeta * std::sqrt(kKt * kMeff);
  EXPECT_NEAR(b.shy[0], spring, 1e-12 * spring);
  EXPECT_NEAR(b.fy[0], -kKt * spring + gammat * 0.01 * -1.0, 1e-10 * kKt * spring);
  s.update_history = false;  // the spring held: the force from the spring as it was
  set_contact(b, 0, v, sh, kZero);
  flexnet::hertz_history_batch(b, s);
  EXPECT_EQ(b.shy[0], 1e-8);
}

TEST(HertzHistoryBatch, SpinGivesTheRollingTorqueOfEq3)
{
  flexnet::ContactBatch b;
  b.n = 1;
  const double w[3] = {0.0, 0.0, 5.0};
  set_contact(b, 0, kZero, kZero, w);
  flexnet::hertz_history_batch(b, settings());
  // -mu_r F_n r_c omega/|omega| about z, r_c = r_i - delta/2 (no tangential
  // torque about z)
  EXPECT_NEAR(b.tiz[0], -kMuR * kKn * kDelta * (kRi - 0.5 * kDelta), 1e-12 * kMuR * kKn * kDelta * kRi);
  EXPECT_EQ(b.tjz[0], 0.0);  // j does not spin
}

TEST(HertzHistoryBatch, ABatchGivesEachContactsOwnBits)
{
  // 37 contacts of every kind (stick, slip, spin, approach, separation): a
  // vector body and a remainder; each must equal the same contact computed
  // alone
  flexnet::ContactBatch all, one;
  all.n = 37;
  for (int k = 0; k < all.n; ++k) {
    const double v[3] = {0.01 * (k % 5), -0.02 * (k % 3), 0.3 * ((k % 7) - 3)};
    const double sh[3] = {1e-6 * (k % 4) * (k % 2 ? 100.0 : 1.0), 2e-7 * k, 0.0};
    const double w[3] = {0.5 * (k % 3), 0.0, 2.0 * (k % 2)};
    set_contact(all, k, v, sh, w);
  }
  std::memcpy(&one, &all, sizeof(one));
  flexnet::hertz_history_batch(all, settings());
  for (int k = 0; k < all.n; ++k) {
    flexnet::ContactBatch single;
    std::memcpy(&single, &one, sizeof(single));
    single.n = 1;
    const double *src[] = {one.dx,  one.dy,  one.dz,  one.rsq, one.radi, one.radj, one.vrx, one.vry, one.vrz, one.wix,
                           one.wiy, one.wiz, one.shx, one.shy, one.shz,  one.aix,  one.aiy, one.aiz, one.capi};
    double *dst[] = {single.dx,  single.dy,  single.dz,  single.rsq, single.radi, single.radj, single.vrx,
                     single.vry, single.vrz, single.wix, single.wiy, single.wiz,  single.shx,  single.shy,
                     single.shz, single.aix, single.aiy, single.aiz, single.capi};
    for (size_t q = 0; q < sizeof(src) / sizeof(src[0]); ++q) dst[q][0] = src[q][k];
    flexnet::hertz_history_batch(single, settings());
    EXPECT_EQ(single.fx[0], all.fx[k]);
    EXPECT_EQ(single.fz[0], all.fz[k]);
    EXPECT_EQ(single.tiy[0], all.tiy[k]);
    EXPECT_EQ(single.tiz[0], all.tiz[k]);
    EXPECT_EQ(single.shx[0], all.shx[k]);
  }
}

// What 'coupling contact' takes of a contact (hertz_contact_state) is the law's: the elastic
// normal force c delta^(3/2) is the batch's static force, and the damping and the tangential
// stiffness are the derivatives of the batch's force (central differences in the relative
// velocity and the spring, the history held, so the spring is the one given); a spring beyond
// the Coulomb limit is reported slipping, with no tangential stiffness.
double force_of(const double v[3], const double sh[3], int axis)
{
  flexnet::ContactBatch b;
  b.n = 1;
  set_contact(b, 0, v, sh, kZero);
  flexnet::ContactSettings s = settings();
  s.update_history = false;
  flexnet::hertz_history_batch(b, s);
  return axis == 0 ? b.fx[0] : b.fz[0];
}

TEST(HertzHistoryBatch, ContactStateIsTheLaws)
{
  flexnet::HertzCoefficients c;
  c.Yeff = kY;
  c.Geff = kG;
  c.betaeff = kBeta;
  c.mu_s = kMuS;
  c.mu_r = kMuR;
  const double d = kRi + kRj - kDelta;
  const flexnet::ContactState st = flexnet::hertz_contact_state(d * d, kRi, kRj, c, kMeff, 1.0, false, true);
  EXPECT_NEAR(st.deltan, kDelta, 1e-12);
  EXPECT_NEAR(st.hertz * std::pow(st.deltan, 1.5), force_of(kZero, kZero, 2), 1e-12 * force_of(kZero, kZero, 2));
  const double u = 1e-3, s = 1e-7;
  const double up[3] = {0.0, 0.0, u}, down[3] = {0.0, 0.0, -u};
  const double cn = -(force_of(up, kZero, 2) - force_of(down, kZero, 2)) / (2 * u);
  EXPECT_NEAR(st.cn, cn, 1e-9 * cn);
  const double plus[3] = {s, 0.0, 0.0}, minus[3] = {-s, 0.0, 0.0};
  const double kt = -(force_of(kZero, plus, 0) - force_of(kZero, minus, 0)) / (2 * s);
  EXPECT_NEAR(st.kt, kt, 1e-9 * kt);
  const double right[3] = {u, 0.0, 0.0}, left[3] = {-u, 0.0, 0.0};
  const double ct = -(force_of(right, kZero, 0) - force_of(left, kZero, 0)) / (2 * u);
  EXPECT_NEAR(st.ct, ct, 1e-9 * ct);
  EXPECT_GT(st.cn, 0.0);

  // stuck below mu_s F_n, slipping above it
  flexnet::ContactBatch b;
  b.n = 2;
  const double small[3] = {s, 0.0, 0.0}, large[3] = {kMuS * kKn * kDelta / kKt * 2.0, 0.0, 0.0};
  set_contact(b, 0, kZero, small, kZero);
  set_contact(b, 1, kZero, large, kZero);
  flexnet::hertz_history_batch(b, settings());
  EXPECT_EQ(b.slip[0], 0.0);
  EXPECT_EQ(b.slip[1], 1.0);
  const flexnet::ContactState slipping = flexnet::hertz_contact_state(d * d, kRi, kRj, c, kMeff, 1.0, true, true);
  EXPECT_EQ(slipping.kt, 0.0);
  EXPECT_EQ(slipping.ct, 0.0);
  EXPECT_EQ(slipping.cn, st.cn);
  EXPECT_EQ(flexnet::hertz_contact_state(d * d, kRi, kRj, c, kMeff, 1.0, false, false).ct, 0.0);
}

}  // namespace

// The spheres: copies of LIGGGHTS's positions and radii, two to a cache line.
TEST(PackSpheres, SpheresCopyThePositionsAndRadii)
{
  const double x[6] = {0.1, 0.2, 0.3, -1.0, 2.0, 3.5};
  const double radius[2] = {0.02, 0.03};
  flexnet::Sphere s[2];
  flexnet::pack_spheres(2, x, radius, s);
  EXPECT_EQ(sizeof(flexnet::Sphere), 32u);
  for (int i = 0; i < 2; ++i) {
    for (int d = 0; d < 3; ++d) EXPECT_EQ(s[i].x[d], x[3 * i + d]);
    EXPECT_EQ(s[i].radius, radius[i]);
  }
}

namespace {

// 200 spheres in a 0.1 m cube, radii 10-30 mm, atom 1 exactly at contact distance from atom 0
// along x, and a neighbour list of atom 0 with LAMMPS's special-bond flags on every third entry
struct NeighbourScene {
  static const int kN = 200, kMaskBits = 0x3FFFFFFF;
  std::vector<flexnet::Sphere> spheres;
  std::vector<int> jlist;
  NeighbourScene() : spheres(kN)
  {
    unsigned seed = 12345u;
    auto uniform = [&seed]() {
      seed = seed * 1664525u + 1013904223u;
      return (seed >> 8) / 16777216.0;
    };
    for (int a = 0; a < kN; ++a) {
      for (int d = 0; d < 3; ++d) spheres[a].x[d] = 0.1 * uniform();
      spheres[a].radius = 0.01 + 0.02 * uniform();
    }
    spheres[1].x[0] = spheres[0].x[0] + (spheres[0].radius + spheres[1].radius);
    spheres[1].x[1] = spheres[0].x[1];
    spheres[1].x[2] = spheres[0].x[2];
    for (int j = 1; j < kN; ++j) jlist.push_back(j | (j % 3 == 0 ? 1 << 30 : 0));
  }
  // the plain test with a branch, LIGGGHTS's (pair_gran_base.h): rsq < reach_sq radsum radsum
  std::vector<int> expected(double reach_sq) const
  {
    std::vector<int> out;
    for (int jj = 0; jj < kN - 1; ++jj) {
      const flexnet::Sphere &sj = spheres[jlist[jj] & kMaskBits];
      const double dx = spheres[0].x[0] - sj.x[0], dy = spheres[0].x[1] - sj.x[1], dz = spheres[0].x[2] - sj.x[2];
      const double radsum = spheres[0].radius + sj.radius;
      if (dx * dx + dy * dy + dz * dz < reach_sq * radsum * radsum) out.push_back(jj);
    }
    return out;
  }
};

}  // namespace

// The overlap test without branches against the plain one: the same neighbours in the same
// order with their squared distances, a neighbour exactly at contact distance not touching,
// the neighbour list's high bits ignored; with a contact distance factor (reach 1.2^2), the
// pairs near enough for surfacesClose too, the touching ones among them.
TEST(NeighboursWithin, TheSameNeighboursAsThePlainTestInTheirOrder)
{
  const NeighbourScene scene;
  const int n = NeighbourScene::kN;
  std::vector<int> found(n);
  std::vector<double> found_rsq(n);
  const std::vector<int> touching = scene.expected(1.0), near = scene.expected(1.44);
  ASSERT_GT(touching.size(), 3u);
  ASSERT_GT(near.size(), touching.size());
  for (double reach_sq : {1.0, 1.44}) {
    const std::vector<int> &expected = reach_sq == 1.0 ? touching : near;
    const int count = flexnet::neighbours_within(scene.spheres[0], &scene.spheres[0], &scene.jlist[0], n - 1,
                                                 NeighbourScene::kMaskBits, reach_sq, &found[0], &found_rsq[0]);
    ASSERT_EQ(count, static_cast<int>(expected.size()));
    for (int t = 0; t < count; ++t) {
      EXPECT_EQ(found[t], expected[t]);
      const flexnet::Sphere &sj = scene.spheres[scene.jlist[found[t]] & NeighbourScene::kMaskBits];
      const double dx = scene.spheres[0].x[0] - sj.x[0], dy = scene.spheres[0].x[1] - sj.x[1],
                   dz = scene.spheres[0].x[2] - sj.x[2];
      EXPECT_EQ(found_rsq[t], dx * dx + dy * dy + dz * dz);
    }
  }
  EXPECT_NE(touching[0], 0);  // atom 1, at contact distance exactly, does not touch
  EXPECT_EQ(near[0], 0);      // but is near
}
