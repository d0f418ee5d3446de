#include "surfsup/polyhedron.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

namespace surfsup {

double Bounds::diagonal() const { return valid ? glm::length(hi - lo) : 0.0; }

void Bounds::extend(const Vec3& p) {
  if (!valid) {
    lo = hi = p;
    valid = true;
    return;
  }
  lo = glm::min(lo, p);
  hi = glm::max(hi, p);
}

void Bounds::extend(const Bounds& b) {
  if (!b.valid) return;
  extend(b.lo);
  extend(b.hi);
}

bool Polyhedron::hasVertexNormals() const {
  if (faces.empty()) return false;
  return std::all_of(faces.begin(), faces.end(), [](const Face& f) {
    return !f.normals.empty() && f.normals.size() == f.vertices.size();
  });
}

Vec3 Polyhedron::faceAreaVector(std::size_t f) const {
  // Newell's method: robust for any planar polygon, convex or not, and exact in direction for a
  // planar one.
  const auto& idx = faces[f].vertices;
  Vec3 n{0.0};
  const std::size_t k = idx.size();
  for (std::size_t i = 0; i < k; ++i) {
    const Vec3& a = vertices[idx[i]];
    const Vec3& b = vertices[idx[(i + 1) % k]];
    n.x += (a.y - b.y) * (a.z + b.z);
    n.y += (a.z - b.z) * (a.x + b.x);
    n.z += (a.x - b.x) * (a.y + b.y);
  }
  return n * 0.5;
}

Vec3 Polyhedron::faceNormal(std::size_t f) const {
  const Vec3 n = faceAreaVector(f);
  const double len = glm::length(n);
  return len > 0.0 ? n / len : Vec3{0.0};
}

double Polyhedron::faceArea(std::size_t f) const { return glm::length(faceAreaVector(f)); }

Vec3 Polyhedron::faceCentroid(std::size_t f) const {
  // Fan triangulation from the first vertex, each triangle weighted by its signed area along the
  // face normal (correct for non-convex planar faces too).
  const auto& idx = faces[f].vertices;
  const Vec3 n = faceNormal(f);
  Vec3 sum{0.0};
  double total = 0.0;
  const Vec3& o = vertices[idx[0]];
  for (std::size_t i = 1; i + 1 < idx.size(); ++i) {
    const Vec3& b = vertices[idx[i]];
    const Vec3& c = vertices[idx[i + 1]];
    const double a = 0.5 * glm::dot(glm::cross(b - o, c - o), n);
    sum += a * (o + b + c) / 3.0;
    total += a;
  }
  if (total == 0.0) {
    Vec3 mean{0.0};
    for (int i : idx) mean += vertices[i];
    return idx.empty() ? mean : mean / double(idx.size());
  }
  return sum / total;
}

std::pair<Vec3, double> Polyhedron::facePlane(std::size_t f) const {
  const Vec3 n = faceNormal(f);
  // The plane through the face's vertex mean, which for a slightly non-planar face is the
  // least-squares plane with Newell's normal.
  Vec3 mean{0.0};
  for (int i : faces[f].vertices) mean += vertices[i];
  mean /= double(faces[f].vertices.size());
  return {n, -glm::dot(n, mean)};
}

double Polyhedron::area() const {
  double a = 0.0;
  for (std::size_t f = 0; f < faces.size(); ++f) a += faceArea(f);
  return a;
}

double Polyhedron::volume() const {
  // Sum over faces of (centroid . area vector) / 3: the divergence theorem with F = x / 3.
  double v = 0.0;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    v += glm::dot(faceCentroid(f), faceAreaVector(f));
  }
  return v / 3.0;
}

Vec3 Polyhedron::centroid() const {
  const Bounds b = bounds();
  // Only a closed surface encloses a volume; the signed "volume" of an open one is that of the
  // cone from the origin, which says nothing about the surface. Closed here means every edge is
  // used by exactly two faces.
  const std::vector<Edge> all = edges();
  const bool closed = !faces.empty() && std::all_of(all.begin(), all.end(), [](const Edge& e) {
    return e.uses.size() == 2;
  });
  const double vol = closed ? volume() : 0.0;
  const double scale = b.valid ? b.diagonal() : 1.0;
  if (closed && std::abs(vol) > 1e-12 * scale * scale * scale) {
    // Tetrahedra from the origin to each fan triangle of each face.
    Vec3 sum{0.0};
    double total = 0.0;
    for (const Face& face : faces) {
      const Vec3& o = vertices[face.vertices[0]];
      for (std::size_t i = 1; i + 1 < face.vertices.size(); ++i) {
        const Vec3& p = vertices[face.vertices[i]];
        const Vec3& q = vertices[face.vertices[i + 1]];
        const double v6 = glm::dot(o, glm::cross(p, q));
        sum += v6 * (o + p + q) / 4.0;
        total += v6;
      }
    }
    return sum / total;
  }
  Vec3 sum{0.0};
  double total = 0.0;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const double a = faceArea(f);
    sum += a * faceCentroid(f);
    total += a;
  }
  return total > 0.0 ? sum / total : b.centre();
}

Bounds Polyhedron::bounds() const {
  Bounds b;
  for (const Vec3& v : vertices) b.extend(v);
  return b;
}

std::vector<Edge> Polyhedron::edges() const {
  // Every directed use as (low, high, face, forward), sorted by edge with the uses of one edge
  // in face order, then grouped: far cheaper than a map for large meshes.
  struct Use {
    int a, b, face;
    bool forward;
  };
  std::vector<Use> all;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const auto& idx = faces[f].vertices;
    for (std::size_t i = 0; i < idx.size(); ++i) {
      const int a = idx[i];
      const int b = idx[(i + 1) % idx.size()];
      if (a == b) continue;
      all.push_back({std::min(a, b), std::max(a, b), int(f), a < b});
    }
  }
  std::stable_sort(all.begin(), all.end(),
                   [](const Use& x, const Use& y) { return x.a != y.a ? x.a < y.a : x.b < y.b; });
  std::vector<Edge> out;
  for (const Use& u : all) {
    if (out.empty() || out.back().a != u.a || out.back().b != u.b) out.push_back({u.a, u.b, {}});
    out.back().uses.push_back({u.face, u.forward});
  }
  return out;
}

int Polyhedron::eulerCharacteristic() const {
  return int(vertices.size()) - int(edges().size()) + int(faces.size());
}

Polyhedron Polyhedron::transformed(const glm::dmat4& m) const {
  Polyhedron out = *this;
  for (Vec3& v : out.vertices) v = Vec3(m * glm::dvec4(v, 1.0));
  const glm::dmat3 linear(m);
  const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(linear));
  for (Vec3& n : out.normals) {
    const Vec3 t = normalMatrix * n;
    const double len = glm::length(t);
    n = len > 0.0 ? t / len : t;
  }
  if (glm::determinant(linear) < 0.0) {
    // A mirror turns counter-clockwise into clockwise: reverse every face so it stays outward.
    for (Face& f : out.faces) {
      std::reverse(f.vertices.begin(), f.vertices.end());
      std::reverse(f.normals.begin(), f.normals.end());
    }
  }
  return out;
}

}  // namespace surfsup
