/* ----------------------------------------------------------------------
   liggghts-flexnet: the contact law over a batch of contacts (see
   pair_gran_contact_loop_kernel.h), in a variant per instruction set with
   the same bits (vector_variants.h).
------------------------------------------------------------------------- */

#include "pair_gran_contact_loop_kernel.h"

#include <cmath>
#include "vector_variants.h"

namespace flexnet {

namespace {

const double kSqrtFiveOverSix = 0.91287092917527685576161630466800355658790782499663875;

// the law's viscous damping coefficient for the stiffness S of a direction (N s/m)
__attribute__((always_inline)) inline double damping_coefficient(double betaeff, double S, double meff)
{
  return -2. * kSqrtFiveOverSix * betaeff * std::sqrt(S * meff);
}

// The settings' flags as template parameters: the loop then holds no flag and no branch, and
// its only conditions are comparisons of doubles, which the compiler turns into vector masks;
// inlined into each instruction set's variant of hertz_history_batch, so vectorised for each.
template <bool UPDATE, bool DAMP_T, bool LIMIT>
__attribute__((always_inline)) inline void batch_loop(ContactBatch &b, double dt, double nktv2p)
{
  const int n = b.n;
#pragma GCC ivdep
  for (int k = 0; k < n; ++k) {
    const double r = std::sqrt(b.rsq[k]);
    const double rinv = 1.0 / r;
    const double enx = b.dx[k] * rinv;
    const double eny = b.dy[k] * rinv;
    const double enz = b.dz[k] * rinv;

    // relative velocity at the contact point (LIGGGHTS's default surface model)
    const double vr1 = b.vrx[k], vr2 = b.vry[k], vr3 = b.vrz[k];
    const double vn = vr1 * enx + vr2 * eny + vr3 * enz;
    const double vt1 = vr1 - vn * enx;
    const double vt2 = vr2 - vn * eny;
    const double vt3 = vr3 - vn * enz;
    const double radi = b.radi[k], radj = b.radj[k];
    const double deltan = (radi + radj) - r;
    const double cri = radi - 0.5 * deltan;
    const double crj = radj - 0.5 * deltan;
    const double wr1 = (cri * b.wix[k] + crj * b.wjx[k]) * rinv;
    const double wr2 = (cri * b.wiy[k] + crj * b.wjy[k]) * rinv;
    const double wr3 = (cri * b.wiz[k] + crj * b.wjz[k]) * rinv;
    const double vtr1 = vt1 - (b.dz[k] * wr2 - b.dy[k] * wr3);
    const double vtr2 = vt2 - (b.dx[k] * wr3 - b.dz[k] * wr1);
    const double vtr3 = vt3 - (b.dy[k] * wr1 - b.dx[k] * wr2);

    // normal force (NormalModel<HERTZ>)
    const double reff = radi * radj / (radi + radj);
    const double sqrtval = std::sqrt(reff * deltan);
    const double Sn = 2. * b.Yeff[k] * sqrtval;
    const double St = 8. * b.Geff[k] * sqrtval;
    const double kn = 4. / 3. * b.Yeff[k] * sqrtval / nktv2p;
    const double kt = St / nktv2p;
    const double meff = b.meff[k];
    const double gamman = damping_coefficient(b.betaeff[k], Sn, meff);
    const double gammat_on = damping_coefficient(b.betaeff[k], St, meff);
    const double gammat = DAMP_T ? gammat_on : 0.0;
    const double Fn_contact = kn * deltan;
    const double Fn_free = -gamman * vn + Fn_contact;
    const double Fn = (LIMIT && Fn_free < 0.0) ? 0.0 : Fn_free;

    // tangential spring (TangentialModel<TANGENTIAL_HISTORY>). Every operation is done and the
    // branch taken is selected, so that the loop has no branch (and the compiler need not
    // speculate a floating-point operation that might trap)
    const double a1 = b.shx[k] + vtr1 * dt;
    const double a2 = b.shy[k] + vtr2 * dt;
    const double a3 = b.shz[k] + vtr3 * dt;
    const double rsht = a1 * enx + a2 * eny + a3 * enz;
    const double p1 = a1 - rsht * enx;
    const double p2 = a2 - rsht * eny;
    const double p3 = a3 - rsht * enz;
    const double sh1 = UPDATE ? p1 : b.shx[k];
    const double sh2 = UPDATE ? p2 : b.shy[k];
    const double sh3 = UPDATE ? p3 : b.shz[k];
    const double shrmag = std::sqrt(sh1 * sh1 + sh2 * sh2 + sh3 * sh3);
    const double Fe1 = -(kt * sh1);
    const double Fe2 = -(kt * sh2);
    const double Fe3 = -(kt * sh3);
    const double Ft_shear = kt * shrmag;
    const double Ft_friction = b.mu_s[k] * std::fabs(Fn);
    // slipping (Ft_shear > Ft_friction): the spring back to the friction limit, or no force
    // where the spring has not moved (shrmag 0); the divisor 1 where the result is unused
    const double ratio = Ft_friction / (Ft_shear > Ft_friction ? Ft_shear : 1.0);
    const double r1 = Fe1 * ratio, r2 = Fe2 * ratio, r3 = Fe3 * ratio;
    const double Fs1 = shrmag != 0.0 ? r1 : 0.0;
    const double Fs2 = shrmag != 0.0 ? r2 : 0.0;
    const double Fs3 = shrmag != 0.0 ? r3 : 0.0;
    // sticking: the spring and the tangential damping
    const double d1 = Fe1 - gammat * vtr1, d2 = Fe2 - gammat * vtr2, d3 = Fe3 - gammat * vtr3;
    const double Ft1 = Ft_shear > Ft_friction ? Fs1 : d1;
    const double Ft2 = Ft_shear > Ft_friction ? Fs2 : d2;
    const double Ft3 = Ft_shear > Ft_friction ? Fs3 : d3;
    // a slipping spring that has moved is set back to the limit
    const double q1 = -Fs1 / kt, q2 = -Fs2 / kt, q3 = -Fs3 / kt;
    const double n1 = shrmag != 0.0 ? q1 : sh1, n2 = shrmag != 0.0 ? q2 : sh2, n3 = shrmag != 0.0 ? q3 : sh3;
    b.shx[k] = (UPDATE && Ft_shear > Ft_friction) ? n1 : sh1;
    b.shy[k] = (UPDATE && Ft_shear > Ft_friction) ? n2 : sh2;
    b.shz[k] = (UPDATE && Ft_shear > Ft_friction) ? n3 : sh3;
    b.slip[k] = Ft_shear > Ft_friction ? 1.0 : 0.0;

    // forces and torques; each particle's rolling torque at its lever (Eq. (3) of the paper)
    const double tor1 = eny * Ft3 - enz * Ft2;
    const double tor2 = enz * Ft1 - enx * Ft3;
    const double tor3 = enx * Ft2 - eny * Ft1;
    b.fx[k] = Fn * enx + Ft1;
    b.fy[k] = Fn * eny + Ft2;
    b.fz[k] = Fn * enz + Ft3;
    const double mu_r = b.mu_r[k];
    double mi = mu_r * Fn_contact * cri;
    mi = mi > 0.0 ? mi : 0.0;
    mi = mi < b.capi[k] ? mi : b.capi[k];
    double mj = mu_r * Fn_contact * crj;
    mj = mj > 0.0 ? mj : 0.0;
    mj = mj < b.capj[k] ? mj : b.capj[k];
    b.tix[k] = -cri * tor1 + mi * b.aix[k];
    b.tiy[k] = -cri * tor2 + mi * b.aiy[k];
    b.tiz[k] = -cri * tor3 + mi * b.aiz[k];
    b.tjx[k] = -crj * tor1 + mj * b.ajx[k];
    b.tjy[k] = -crj * tor2 + mj * b.ajy[k];
    b.tjz[k] = -crj * tor3 + mj * b.ajz[k];
  }
}

}  // namespace

FLEXNET_VECTOR_VARIANTS
void hertz_history_batch(ContactBatch &b, const ContactSettings &s)
{
  const int flags = (s.update_history ? 4 : 0) | (s.tangential_damping ? 2 : 0) | (s.limit_force ? 1 : 0);
  switch (flags) {
  case 0:
    batch_loop<false, false, false>(b, s.dt, s.nktv2p);
    break;
  case 1:
    batch_loop<false, false, true>(b, s.dt, s.nktv2p);
    break;
  case 2:
    batch_loop<false, true, false>(b, s.dt, s.nktv2p);
    break;
  case 3:
    batch_loop<false, true, true>(b, s.dt, s.nktv2p);
    break;
  case 4:
    batch_loop<true, false, false>(b, s.dt, s.nktv2p);
    break;
  case 5:
    batch_loop<true, false, true>(b, s.dt, s.nktv2p);
    break;
  case 6:
    batch_loop<true, true, false>(b, s.dt, s.nktv2p);
    break;
  default:
    batch_loop<true, true, true>(b, s.dt, s.nktv2p);
    break;
  }
}

void pack_spheres(int n, const double *x, const double *radius, Sphere *out)
{
  for (int i = 0; i < n; ++i) {
    Sphere &s = out[i];
    s.x[0] = x[3 * i];
    s.x[1] = x[3 * i + 1];
    s.x[2] = x[3 * i + 2];
    s.radius = radius[i];
  }
}

int neighbours_within(const Sphere &sphere_i, const Sphere *spheres, const int *jlist, int jnum, int neighmask,
                      double reach_sq, int *found, double *found_rsq)
{
  const double xi = sphere_i.x[0], yi = sphere_i.x[1], zi = sphere_i.x[2], radi = sphere_i.radius;
  int n = 0;
  for (int jj = 0; jj < jnum; ++jj) {
    const Sphere &sj = spheres[jlist[jj] & neighmask];
    const double dx = xi - sj.x[0], dy = yi - sj.x[1], dz = zi - sj.x[2];
    const double rsq = dx * dx + dy * dy + dz * dz;
    const double radsum = radi + sj.radius;
    // kept only if within reach: the count moves on past it
    found[n] = jj;
    found_rsq[n] = rsq;
    n += rsq < reach_sq * radsum * radsum ? 1 : 0;
  }
  return n;
}

ContactState hertz_contact_state(double rsq, double radi, double radj, const HertzCoefficients &c, double meff,
                                 double nktv2p, bool slipping, bool tangential_damping)
{
  const double reff = radi * radj / (radi + radj);
  const double deltan = (radi + radj) - std::sqrt(rsq);
  const double sqrtval = std::sqrt(reff * deltan);
  const double Sn = 2. * c.Yeff * sqrtval;
  const double St = 8. * c.Geff * sqrtval;
  const bool stick = !slipping;
  ContactState state;
  state.deltan = deltan;
  state.hertz = 4. / 3. * c.Yeff * std::sqrt(reff) / nktv2p;
  state.cn = damping_coefficient(c.betaeff, Sn, meff);
  state.kt = stick ? St / nktv2p : 0.0;
  state.ct = stick && tangential_damping ? damping_coefficient(c.betaeff, St, meff) : 0.0;
  return state;
}

}  // namespace flexnet
