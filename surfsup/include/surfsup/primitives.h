#pragma once
// SurfsUp's primitive shapes. Each passes every validation check that applies to it: the solids
// are closed, outward and convex; the planar shapes are open, planar and convex. Every shape is
// centred on the origin but the pyramid, whose base lies in z = 0.
#include <vector>

#include "surfsup/polyhedron.h"

namespace surfsup::primitives {

// A rectangular parallelepiped of size (sx, sy, sz) centred on the origin, six quadrilaterals.
Polyhedron box(double sx, double sy, double sz);
// One planar polygon through the given points (counter-clockwise seen from the side its normal
// points to); an open surface with one face.
Polyhedron polygon(const std::vector<Vec3>& points);
// A w x h rectangle in the z = 0 plane centred on the origin, normal +z.
Polyhedron rectangle(double w, double h);
// A regular n-gon of circumradius r in the z = 0 plane centred on the origin, normal +z.
Polyhedron ngon(int n, double r);
// A prism with a regular n-gon base of circumradius r, axis z, from z = -h/2 to h/2: n sides,
// two caps. With flat faces.
Polyhedron prism(int n, double r, double h);
// As prism, but with per-vertex normals on the sides for smooth (interpolated) shading.
Polyhedron cylinder(int n, double r, double h);
// A pyramid with a regular n-gon base of circumradius r at z = 0 and its apex at (0, 0, h).
Polyhedron pyramid(int n, double r, double h);
// A sphere of radius r approximated by `rings` bands of latitude and `segments` of longitude,
// with per-vertex normals. The bands next to the poles are triangle fans, so there are no
// degenerate faces at the poles; every other band is quadrilaterals. Every vertex lies on the
// sphere; rings >= 2, segments >= 3.
Polyhedron sphere(int rings, int segments, double r);

}  // namespace surfsup::primitives
