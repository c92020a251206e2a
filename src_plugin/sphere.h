/* ----------------------------------------------------------------------
   liggghts-flexnet: the one fact about the particles that every style of
   the package uses: they are solid spheres, whose moment of inertia is
   I = 2/5 m r^2, the value fix nve/sphere integrates their spin with.
------------------------------------------------------------------------- */

#ifndef FLEXNET_SPHERE_H
#define FLEXNET_SPHERE_H

namespace flexnet {

const double kSphereInertia = 0.4;  // I / (m r^2) of a solid sphere

inline double sphere_inertia(double mass, double radius)
{
  return kSphereInertia * mass * radius * radius;
}

}  // namespace flexnet

#endif
