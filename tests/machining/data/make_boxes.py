#!/usr/bin/env python3
"""Writes the STL test meshes: a closed 10 x 20 x 5 mm box (1000 mm^3) and the same box without its
top face (open). Triangles are oriented outwards (counter-clockwise seen from outside)."""

def box(lo, hi):
    corners = [(x, y, z) for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])]
    centre = [(a + b) / 2 for a, b in zip(lo, hi)]
    triangles = []
    for axis in range(3):
        for side in (0, 1):
            face = [c for c in corners if c[axis] == (lo, hi)[side][axis]]
            a, b, d, c = face  # the four corners in lexicographic order: a b / d c around the quad
            for t in ((a, b, c), (a, c, d)):
                u = [t[1][k] - t[0][k] for k in range(3)]
                v = [t[2][k] - t[0][k] for k in range(3)]
                n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
                out = [t[0][k] - centre[k] for k in range(3)]
                if sum(n[k] * out[k] for k in range(3)) < 0:
                    t = (t[0], t[2], t[1])
                triangles.append(t)
    return triangles

def write(name, triangles):
    with open(name, "w") as f:
        f.write(f"solid {name}\n")
        for t in triangles:
            f.write(" facet normal 0 0 0\n  outer loop\n")
            for p in t:
                f.write("   vertex %g %g %g\n" % p)
            f.write("  endloop\n endfacet\n")
        f.write(f"endsolid {name}\n")

if __name__ == "__main__":
    closed = box((0, 0, 0), (10, 20, 5))
    write("box_10x20x5.stl", closed)
    write("open_box.stl", closed[:-2])  # drop the two triangles of the z = 5 face
