/* ----------------------------------------------------------------------
   liggghts-flexnet: topology of a rhombic wire mesh, as a pure function
   (no LIGGGHTS dependency) that a net generator fix will feed to the
   parallel-bond fix. Section 2.1 (a) of the paper.

   Geometry, in the net's own plane (u to the right, v up, origin at the
   bottom-left corner of a width x height rectangle): two wire families
   along a = (cos alpha, sin alpha) and b = (cos alpha, -sin alpha).
   A particle sits at p*s*a + q*s*b for integers p, q with p or q a
   multiple of n = mesh/s: q = k*n is a wire of family a, p = k*n a wire
   of family b, and p = i*n, q = j*n a knot shared by both wires.
   The mesh size is the knot-to-knot distance along a wire (n spacings);
   D_rm = d_m/d90 of Eq. (5) uses it.
------------------------------------------------------------------------- */

#ifndef FLEXNET_FIX_WIRENET_KERNEL_H
#define FLEXNET_FIX_WIRENET_KERNEL_H

#include <string>
#include <vector>

namespace flexnet {

struct RhombicNetSpec {
  double width;      // rectangle width (m)
  double height;     // rectangle height (m)
  double mesh;       // knot-to-knot distance along a wire (m)
  double spacing;    // particle centre-to-centre distance along a wire (m)
  double alpha_deg;  // angle of the wires to the horizontal edge (degrees), 45: square openings on a corner
};

enum NetEdge { EDGE_LEFT = 1, EDGE_RIGHT = 2, EDGE_BOTTOM = 4, EDGE_TOP = 8 };

struct RhombicNet {
  std::vector<double> u, v;         // particle positions in the net plane (m)
  std::vector<int> edges;           // bit set of NetEdge: particles less than one lattice step
                                    // (spacing*cos(alpha) across, spacing*sin(alpha) up) from an edge
  std::vector<int> knot;            // 1 where both wires cross
  std::vector<int> bond_i, bond_j;  // bonded pairs (indices into u, v), each listed once
};

// Checks the spec; returns an empty string when it is valid, else a message naming the bad
// argument and value (the caller prefixes the style name).
std::string check_rhombic_net(const RhombicNetSpec &spec);

// Builds the mesh. Precondition: check_rhombic_net(spec) is empty.
RhombicNet build_rhombic_net(const RhombicNetSpec &spec);

// A built net that cannot be a wire mesh: fewer than two particles, no wire segment, or fewer
// than two knots (the mesh does not fit in the rectangle, so there is no opening). Returns an
// empty string or a message naming the arguments (lengths are in m, so a net given in mm is
// caught here or by the box).
std::string check_built_net(const RhombicNetSpec &spec, const RhombicNet &net);

// The wire particles' diameter D against the spacing s and the mesh: an error (returned) when
// D >= mesh (the particles close the openings) or s < D/2 (each particle's centre inside its
// neighbours); a warning (in `warning`) when D > s (neighbours overlap: their contacts push
// along the wire) or s > 2 D (grains can slip between the particles of a wire).
std::string check_wire_particles(const RhombicNetSpec &spec, double diameter, std::string &warning);

}  // namespace flexnet

#endif
