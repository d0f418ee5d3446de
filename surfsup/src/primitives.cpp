#include "surfsup/primitives.h"

#include <cmath>
#include <cstddef>
#include <numbers>
#include <utility>

#include <fpmath/fpmath.h>
#include <glm/geometric.hpp>

namespace surfsup::primitives {

namespace {

// The ring of a regular n-gon of circumradius r at height z, counter-clockwise seen from +z,
// its first vertex on the +x axis.
void addRing(Polyhedron& p, int n, double r, double z) {
  for (int k = 0; k < n; ++k) {
    const double a = 2.0 * std::numbers::pi * k / n;
    p.vertices.push_back({r * fpmath::cos(a), r * fpmath::sin(a), z});
  }
}

Face face(std::initializer_list<int> v) { return Face{std::vector<int>(v), {}}; }

}  // namespace

Polyhedron box(double sx, double sy, double sz) {
  Polyhedron p;
  // Vertex i has x = +sx/2 when bit 0 is set, y = +sy/2 for bit 1, z = +sz/2 for bit 2.
  for (int i = 0; i < 8; ++i) {
    p.vertices.push_back(
        {(i & 1 ? 0.5 : -0.5) * sx, (i & 2 ? 0.5 : -0.5) * sy, (i & 4 ? 0.5 : -0.5) * sz});
  }
  p.faces = {face({0, 2, 3, 1}), face({4, 5, 7, 6}),   // -z, +z
             face({0, 1, 5, 4}), face({2, 6, 7, 3}),   // -y, +y
             face({0, 4, 6, 2}), face({1, 3, 7, 5})};  // -x, +x
  return p;
}

Polyhedron polygon(const std::vector<Vec3>& points) {
  Polyhedron p;
  p.vertices = points;
  Face f;
  for (int i = 0; i < int(points.size()); ++i) f.vertices.push_back(i);
  p.faces.push_back(std::move(f));
  return p;
}

Polyhedron rectangle(double w, double h) {
  return polygon({{-0.5 * w, -0.5 * h, 0.0},
                  {0.5 * w, -0.5 * h, 0.0},
                  {0.5 * w, 0.5 * h, 0.0},
                  {-0.5 * w, 0.5 * h, 0.0}});
}

Polyhedron ngon(int n, double r) {
  Polyhedron p;
  addRing(p, n, r, 0.0);
  Face f;
  for (int k = 0; k < n; ++k) f.vertices.push_back(k);
  p.faces.push_back(std::move(f));
  return p;
}

Polyhedron prism(int n, double r, double h) {
  Polyhedron p;
  addRing(p, n, r, -0.5 * h);  // 0 .. n-1
  addRing(p, n, r, 0.5 * h);   // n .. 2n-1
  Face bottom, top;
  for (int k = 0; k < n; ++k) {
    bottom.vertices.push_back(n - 1 - k);
    top.vertices.push_back(n + k);
  }
  p.faces.push_back(std::move(bottom));
  p.faces.push_back(std::move(top));
  for (int k = 0; k < n; ++k) {
    const int k1 = (k + 1) % n;
    p.faces.push_back(face({k, k1, n + k1, n + k}));
  }
  return p;
}

Polyhedron cylinder(int n, double r, double h) {
  Polyhedron p = prism(n, r, h);
  // Radial normals 0 .. n-1 for the sides; n points down, n + 1 up, for the caps.
  for (int k = 0; k < n; ++k) {
    const double a = 2.0 * std::numbers::pi * k / n;
    p.normals.push_back({fpmath::cos(a), fpmath::sin(a), 0.0});
  }
  p.normals.push_back({0.0, 0.0, -1.0});
  p.normals.push_back({0.0, 0.0, 1.0});
  p.faces[0].normals.assign(std::size_t(n), n);
  p.faces[1].normals.assign(std::size_t(n), n + 1);
  for (int k = 0; k < n; ++k) {
    const int k1 = (k + 1) % n;
    p.faces[std::size_t(2 + k)].normals = {k, k1, k1, k};
  }
  return p;
}

Polyhedron pyramid(int n, double r, double h) {
  Polyhedron p;
  addRing(p, n, r, 0.0);
  p.vertices.push_back({0.0, 0.0, h});  // the apex, index n
  Face base;
  for (int k = 0; k < n; ++k) base.vertices.push_back(n - 1 - k);
  p.faces.push_back(std::move(base));
  for (int k = 0; k < n; ++k) p.faces.push_back(face({k, (k + 1) % n, n}));
  return p;
}

Polyhedron sphere(int rings, int segments, double r) {
  Polyhedron p;
  const double pi = std::numbers::pi;
  p.vertices.push_back({0.0, 0.0, r});  // the north pole, index 0
  for (int i = 1; i < rings; ++i) {
    const double theta = pi * i / rings;
    for (int j = 0; j < segments; ++j) {
      const double phi = 2.0 * pi * j / segments;
      p.vertices.push_back({r * fpmath::sin(theta) * fpmath::cos(phi),
                            r * fpmath::sin(theta) * fpmath::sin(phi), r * fpmath::cos(theta)});
    }
  }
  const int south = int(p.vertices.size());
  p.vertices.push_back({0.0, 0.0, -r});
  for (const Vec3& v : p.vertices) p.normals.push_back(glm::normalize(v));

  auto ring = [&](int i, int j) { return 1 + (i - 1) * segments + (j % segments); };
  // Each face runs upper[j], lower[j], lower[j+1], upper[j+1]: down, then eastward, which is
  // counter-clockwise seen from outside. At the poles the collapsed side is dropped, leaving a
  // triangle, so no face is degenerate.
  for (int j = 0; j < segments; ++j) {
    p.faces.push_back(face({0, ring(1, j), ring(1, j + 1)}));
  }
  for (int i = 1; i + 1 < rings; ++i) {
    for (int j = 0; j < segments; ++j) {
      p.faces.push_back(face({ring(i, j), ring(i + 1, j), ring(i + 1, j + 1), ring(i, j + 1)}));
    }
  }
  for (int j = 0; j < segments; ++j) {
    p.faces.push_back(face({ring(rings - 1, j), south, ring(rings - 1, j + 1)}));
  }
  for (Face& f : p.faces) f.normals = f.vertices;
  return p;
}

}  // namespace surfsup::primitives
