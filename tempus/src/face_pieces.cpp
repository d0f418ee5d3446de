#include "tempus/face_pieces.h"

#include <cmath>

#include <glm/geometric.hpp>

namespace tempus {

using Vec3 = glm::dvec3;

namespace {

// The face's vertices in its own plane, for convexity and triangulation.
std::vector<glm::dvec2> facePlane2d(const surfsup::Polyhedron& mesh, std::size_t f,
                                    const Vec3& normal) {
  const Vec3 a = std::abs(normal.x) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
  const Vec3 u = glm::normalize(glm::cross(a, normal));
  const Vec3 v = glm::cross(normal, u);
  std::vector<glm::dvec2> out;
  for (int i : mesh.faces[f].vertices) {
    const Vec3& p = mesh.vertices[std::size_t(i)];
    out.push_back({glm::dot(p, u), glm::dot(p, v)});
  }
  return out;
}

double cross2(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

}  // namespace

// The face as convex pieces of vertex indices: itself when convex, else ear-clipped triangles.
std::vector<std::vector<int>> convexPieces(const surfsup::Polyhedron& mesh, std::size_t f,
                                           const Vec3& normal) {
  const auto& idx = mesh.faces[f].vertices;
  const auto q = facePlane2d(mesh, f, normal);
  const std::size_t k = q.size();
  bool convex = true;
  for (std::size_t i = 0; i < k && convex; ++i) {
    convex = cross2(q[i], q[(i + 1) % k], q[(i + 2) % k]) >= 0.0;
  }
  if (convex) return {idx};
  // Ear clipping of a counter-clockwise simple polygon.
  std::vector<std::size_t> ring(k);
  for (std::size_t i = 0; i < k; ++i) ring[i] = i;
  std::vector<std::vector<int>> tris;
  std::size_t guard = 0;
  while (ring.size() > 3 && guard++ < 4 * k * k) {
    bool clipped = false;
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const std::size_t a = ring[(i + ring.size() - 1) % ring.size()], b = ring[i],
                        c = ring[(i + 1) % ring.size()];
      if (cross2(q[a], q[b], q[c]) <= 0.0) continue;
      bool empty = true;
      for (std::size_t j : ring) {
        if (j == a || j == b || j == c) continue;
        if (cross2(q[a], q[b], q[j]) >= 0.0 && cross2(q[b], q[c], q[j]) >= 0.0 &&
            cross2(q[c], q[a], q[j]) >= 0.0) {
          empty = false;
          break;
        }
      }
      if (!empty) continue;
      tris.push_back({idx[a], idx[b], idx[c]});
      ring.erase(ring.begin() + std::ptrdiff_t(i));
      clipped = true;
      break;
    }
    if (!clipped) break;
  }
  if (ring.size() == 3) tris.push_back({idx[ring[0]], idx[ring[1]], idx[ring[2]]});
  return tris;
}

}  // namespace tempus
