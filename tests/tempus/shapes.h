#pragma once
// Closed non-convex solids for the tests of the options beyond 1984.
#include <cmath>
#include <numbers>

#include <surfsup/polyhedron.h>

namespace tempus::testing {

// An L-shaped prism of height h over the outline (0,0) (2,0) (2,1) (1,1) (1,2) (0,2), scaled by s.
inline surfsup::Polyhedron lShape(double s = 1.0, double h = 1.0) {
  surfsup::Polyhedron ell;
  const double xy[6][2] = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  for (double z : {0.0, h})
    for (const auto& p : xy) ell.vertices.push_back({s * p[0], s * p[1], z});
  ell.faces = {{{5, 4, 3, 2, 1, 0}, {}}, {{6, 7, 8, 9, 10, 11}, {}}};
  for (int i = 0; i < 6; ++i) ell.faces.push_back({{i, (i + 1) % 6, 6 + (i + 1) % 6, 6 + i}, {}});
  return ell;
}

// A torus about the z axis: major radius R, minor r, nu x nv planar quadrilaterals (isosceles
// trapezoids), wound outward.
inline surfsup::Polyhedron torus(double R, double r, int nu, int nv) {
  surfsup::Polyhedron t;
  const double pi = std::numbers::pi;
  for (int i = 0; i < nu; ++i) {
    for (int j = 0; j < nv; ++j) {
      const double u = 2 * pi * i / nu, v = 2 * pi * j / nv;
      t.vertices.push_back({(R + r * std::cos(v)) * std::cos(u),
                            (R + r * std::cos(v)) * std::sin(u), r * std::sin(v)});
    }
  }
  const auto at = [&](int i, int j) { return ((i % nu) * nv) + (j % nv); };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j)
      t.faces.push_back({{at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)}, {}});
  return t;
}

}  // namespace tempus::testing
