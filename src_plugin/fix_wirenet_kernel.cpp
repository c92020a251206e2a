/* ----------------------------------------------------------------------
   liggghts-flexnet: rhombic wire-mesh topology (see fix_wirenet_kernel.h).
------------------------------------------------------------------------- */

#include "fix_wirenet_kernel.h"

#include <cmath>
#include <map>
#include <sstream>
#include <utility>

namespace flexnet {

namespace {
const double kPi = 3.14159265358979323846;

// Relative tolerance for "mesh is a multiple of spacing" and "on the border".
const double kTol = 1e-9;

// The most lattice points a net may span: the full-scale net spans about 1e4; 5e7 take a
// second to visit and would be millions of particles.
const double kMaxLatticePoints = 5e7;

int steps_per_mesh(const RhombicNetSpec &spec)
{
  return static_cast<int>(std::lround(spec.mesh / spec.spacing));
}
}  // namespace

std::string check_rhombic_net(const RhombicNetSpec &spec)
{
  std::ostringstream msg;
  if (!(spec.width > 0.0))
    msg << "width " << spec.width << " must be > 0";
  else if (!(spec.height > 0.0))
    msg << "height " << spec.height << " must be > 0";
  else if (!(spec.spacing > 0.0))
    msg << "spacing " << spec.spacing << " must be > 0";
  else if (!(spec.mesh > 0.0))
    msg << "mesh size " << spec.mesh << " must be > 0";
  else if (!(spec.alpha_deg > 0.0 && spec.alpha_deg < 90.0))
    msg << "wire angle " << spec.alpha_deg << " must be between 0 and 90 degrees";
  else {
    const int n = steps_per_mesh(spec);
    const double alpha = spec.alpha_deg * kPi / 180.0;
    // the lattice points build_rhombic_net visits: a bound that stops a net given in the wrong
    // units (a spacing in m for a net in mm) before it fills the memory
    const double points = (spec.width / (spec.spacing * std::cos(alpha)) + 1.0) *
                          (spec.height / (spec.spacing * std::sin(alpha)) + 1.0) * 0.5;
    if (n < 1 || std::fabs(n * spec.spacing - spec.mesh) > kTol * spec.mesh)
      msg << "mesh size " << spec.mesh << " is not a multiple of the particle spacing " << spec.spacing;
    else if (points > kMaxLatticePoints)
      msg << "spacing " << spec.spacing << " m in a net of width " << spec.width << " and height " << spec.height
          << " m gives " << points << " lattice points, more than " << kMaxLatticePoints << " (lengths are in m)";
  }
  return msg.str();
}

RhombicNet build_rhombic_net(const RhombicNetSpec &spec)
{
  const int n = steps_per_mesh(spec);
  const double alpha = spec.alpha_deg * kPi / 180.0;
  const double du = spec.spacing * std::cos(alpha);  // u = du (p + q)
  const double dv = spec.spacing * std::sin(alpha);  // v = dv (p - q)
  const double eps_u = kTol * spec.width, eps_v = kTol * spec.height;

  // p + q in [0, W/du], p - q in [0, H/dv]
  const int sum_max = static_cast<int>(std::floor(spec.width / du + kTol));
  const int diff_max = static_cast<int>(std::floor(spec.height / dv + kTol));

  RhombicNet net;
  std::map<std::pair<int, int>, int> index;
  for (int sum = 0; sum <= sum_max; ++sum) {
    for (int diff = 0; diff <= diff_max; ++diff) {
      if ((sum + diff) % 2 != 0) continue;  // p and q are integers
      const int p = (sum + diff) / 2, q = (sum - diff) / 2;
      const bool on_a = (q % n == 0), on_b = (p % n == 0);
      if (!on_a && !on_b) continue;
      const double u = du * sum, v = dv * diff;
      // The border row: closer to an edge than one lattice step, so a wire ends there.
      int edges = 0;
      if (u < du - eps_u) edges |= EDGE_LEFT;
      if (u > spec.width - du + eps_u) edges |= EDGE_RIGHT;
      if (v < dv - eps_v) edges |= EDGE_BOTTOM;
      if (v > spec.height - dv + eps_v) edges |= EDGE_TOP;
      index[std::make_pair(p, q)] = static_cast<int>(net.u.size());
      net.u.push_back(u);
      net.v.push_back(v);
      net.edges.push_back(edges);
      net.knot.push_back(on_a && on_b ? 1 : 0);
    }
  }

  // Neighbours along a wire: (p, q)-(p+1, q) on family a, (p, q)-(p, q+1) on family b.
  for (std::map<std::pair<int, int>, int>::const_iterator it = index.begin(); it != index.end(); ++it) {
    const int p = it->first.first, q = it->first.second;
    std::map<std::pair<int, int>, int>::const_iterator nb;
    if (q % n == 0 && (nb = index.find(std::make_pair(p + 1, q))) != index.end()) {
      net.bond_i.push_back(it->second);
      net.bond_j.push_back(nb->second);
    }
    if (p % n == 0 && (nb = index.find(std::make_pair(p, q + 1))) != index.end()) {
      net.bond_i.push_back(it->second);
      net.bond_j.push_back(nb->second);
    }
  }
  return net;
}

std::string check_built_net(const RhombicNetSpec &spec, const RhombicNet &net)
{
  std::ostringstream msg;
  int knots = 0;
  for (size_t i = 0; i < net.knot.size(); ++i) knots += net.knot[i];
  if (net.u.size() < 2 || net.bond_i.empty())
    msg << "a net of width " << spec.width << " and height " << spec.height << " m holds " << net.u.size()
        << " particle(s) and no wire segment at spacing " << spec.spacing << " m (lengths are in m)";
  else if (knots < 2)
    msg << "mesh size " << spec.mesh << " m does not fit in a net of width " << spec.width << " and height "
        << spec.height << " m: " << knots << " knot, no opening (lengths are in m)";
  return msg.str();
}

std::string check_wire_particles(const RhombicNetSpec &spec, double diameter, std::string &warning)
{
  std::ostringstream msg, warn;
  if (diameter >= spec.mesh)
    msg << "diameter " << diameter << " m is not smaller than the mesh size " << spec.mesh
        << " m: the particles close the openings";
  else if (spec.spacing < 0.5 * diameter)
    msg << "spacing " << spec.spacing << " m is below the particle radius " << 0.5 * diameter
        << " m: each particle's centre lies inside its neighbours";
  else if (diameter > spec.spacing)
    warn << "diameter " << diameter << " m exceeds the spacing " << spec.spacing
         << " m: neighbouring net particles overlap";
  else if (spec.spacing > 2.0 * diameter)
    warn << "spacing " << spec.spacing << " m is more than twice the diameter " << diameter
         << " m: grains can slip between the particles of a wire";
  warning = warn.str();
  return msg.str();
}

}  // namespace flexnet
