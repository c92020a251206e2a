/* ----------------------------------------------------------------------
   liggghts-flexnet: the few 3-vector operations the package's kernels and
   styles share (plain arrays, as LIGGGHTS stores x, v, omega, f, torque).
------------------------------------------------------------------------- */

#ifndef FLEXNET_VEC3_H
#define FLEXNET_VEC3_H

#include <cmath>

namespace flexnet {

inline double dot3(const double a[3], const double b[3])
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

inline void cross3(const double a[3], const double b[3], double c[3])
{
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

// Scales v to unit length; returns its former length (v is left alone when that is 0).
inline double normalise3(double v[3])
{
  const double len = std::sqrt(dot3(v, v));
  if (len > 0.0)
    for (int k = 0; k < 3; ++k) v[k] /= len;
  return len;
}

}  // namespace flexnet

#endif
