#!/usr/bin/env python3
"""Writes the open tube of the calibration tests as an ASCII STL: a cylinder's side surface of
the given radius and length standing on z = z0, as `segments` x `rings` quadrilaterals split in
two triangles (short triangles keep LIGGGHTS's mesh-neighbour search cheap)."""
import argparse
import math
import sys


def tube_triangles(radius, length, z0, segments, rings):
    """The triangles (three (x, y, z) points each) of the tube's side, normals pointing in."""
    tris = []
    for i in range(segments):
        a0, a1 = 2 * math.pi * i / segments, 2 * math.pi * (i + 1) / segments
        for k in range(rings):
            z_lo, z_hi = z0 + length * k / rings, z0 + length * (k + 1) / rings
            p00 = (radius * math.cos(a0), radius * math.sin(a0), z_lo)
            p10 = (radius * math.cos(a1), radius * math.sin(a1), z_lo)
            p01 = (radius * math.cos(a0), radius * math.sin(a0), z_hi)
            p11 = (radius * math.cos(a1), radius * math.sin(a1), z_hi)
            tris.append((p00, p01, p10))
            tris.append((p10, p01, p11))
    return tris


def stl_text(tris, name="tube"):
    lines = [f"solid {name}"]
    for a, b, c in tris:
        u = [b[k] - a[k] for k in range(3)]
        v = [c[k] - a[k] for k in range(3)]
        n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
        norm = math.sqrt(sum(x * x for x in n)) or 1.0
        lines.append("  facet normal {:.6e} {:.6e} {:.6e}".format(*(x / norm for x in n)))
        lines.append("    outer loop")
        for p in (a, b, c):
            lines.append("      vertex {:.9e} {:.9e} {:.9e}".format(*p))
        lines.append("    endloop")
        lines.append("  endfacet")
    lines.append(f"endsolid {name}")
    return "\n".join(lines) + "\n"


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("out", help="STL file to write")
    parser.add_argument("--radius", type=float, required=True, help="inner radius (m)")
    parser.add_argument("--length", type=float, required=True, help="length (m)")
    parser.add_argument("--z0", type=float, default=0.0, help="bottom edge height (m)")
    parser.add_argument("--segments", type=int, default=32)
    parser.add_argument("--rings", type=int, default=30)
    args = parser.parse_args(argv)
    tris = tube_triangles(args.radius, args.length, args.z0, args.segments, args.rings)
    with open(args.out, "w") as handle:
        handle.write(stl_text(tris))
    return 0


if __name__ == "__main__":
    sys.exit(main())
