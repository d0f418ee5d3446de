#include "tempus/convex_solid.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <map>
#include <utility>

#include <glm/geometric.hpp>

namespace tempus {

ConvexSolid ConvexSolid::box(const Vec3& lo, const Vec3& hi, int tag) {
  ConvexSolid s;
  for (int i = 0; i < 8; ++i) {
    s.m_vertices.push_back({i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z});
  }
  const auto face = [&](std::vector<int> v, Vec3 n, double d) {
    s.m_faces.push_back({std::move(v), Plane{n, d}, tag});
  };
  face({0, 2, 3, 1}, {0, 0, -1}, lo.z);
  face({4, 5, 7, 6}, {0, 0, 1}, -hi.z);
  face({0, 1, 5, 4}, {0, -1, 0}, lo.y);
  face({2, 6, 7, 3}, {0, 1, 0}, -hi.y);
  face({0, 4, 6, 2}, {-1, 0, 0}, lo.x);
  face({1, 3, 7, 5}, {1, 0, 0}, -hi.x);
  return s;
}

namespace {

// Each vertex's distance from the plane, 0 within `epsilon` of it.
std::vector<double> signedDistances(const std::vector<Vec3>& vertices, const Plane& plane,
                                    double epsilon) {
  std::vector<double> s(vertices.size(), 0.0);
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    double d = plane.distance(vertices[i]);
    if (std::abs(d) <= epsilon) d = 0.0;
    s[i] = d;
  }
  return s;
}

// The cap's vertices in `cap`, walking the cap edges from the smallest vertex; false unless they
// close one loop through every edge (at least three).
bool closeCap(const std::map<int, int>& capNext, std::vector<int>& cap) {
  if (capNext.size() < 3) return false;
  const int start = capNext.begin()->first;
  int cur = start;
  for (std::size_t guard = 0; guard <= capNext.size(); ++guard) {
    cap.push_back(cur);
    const auto it = capNext.find(cur);
    if (it == capNext.end()) break;
    cur = it->second;
    if (cur == start) break;
  }
  return cur == start && cap.size() == capNext.size();
}

}  // namespace

void ConvexSolid::clip(const Plane& plane, int tag, double epsilon) {
  if (m_faces.empty()) return;
  std::vector<double> s = signedDistances(m_vertices, plane, epsilon);
  bool anyOut = false, anyIn = false;
  for (const Face& f : m_faces) {
    for (int i : f.v) {
      anyOut |= s[std::size_t(i)] > 0.0;
      anyIn |= s[std::size_t(i)] < 0.0;
    }
  }
  if (!anyOut) return;  // entirely inside (or touching): nothing to cut
  if (!anyIn) {         // entirely outside (or touching): nothing left
    m_faces.clear();
    m_vertices.clear();
    return;
  }
  // One new vertex per cut edge, computed from the edge's lower-numbered end so every face that
  // shares the edge gets the same bits.
  std::map<std::pair<int, int>, int> cuts;
  const auto cutVertex = [&](int a, int b) {
    const int lo = std::min(a, b), hi = std::max(a, b);
    const auto [it, inserted] = cuts.try_emplace({lo, hi}, int(m_vertices.size()));
    if (inserted) {
      const double sl = s[std::size_t(lo)], sh = s[std::size_t(hi)];
      const double t = sl / (sl - sh);
      const Vec3 p = m_vertices[std::size_t(lo)] +
                     t * (m_vertices[std::size_t(hi)] - m_vertices[std::size_t(lo)]);
      m_vertices.push_back(p);
      s.push_back(0.0);
    }
    return it->second;
  };
  std::vector<Face> kept;
  std::map<int, int>
      capNext;  // cap edges, each from the end of a face's on-plane edge to its start
  for (const Face& f : m_faces) {
    Face out{{}, f.plane, f.tag};
    const std::size_t k = f.v.size();
    for (std::size_t i = 0; i < k; ++i) {
      const int a = f.v[i], b = f.v[(i + 1) % k];
      const double sa = s[std::size_t(a)], sb = s[std::size_t(b)];
      if (sa <= 0.0) out.v.push_back(a);
      if ((sa < 0.0 && sb > 0.0) || (sa > 0.0 && sb < 0.0)) out.v.push_back(cutVertex(a, b));
    }
    if (out.v.size() < 3) continue;
    // The face's edges that lie in the cutting plane: the cap walks each the other way.
    const std::size_t m = out.v.size();
    for (std::size_t i = 0; i < m; ++i) {
      const int a = out.v[i], b = out.v[(i + 1) % m];
      if (s[std::size_t(a)] == 0.0 && s[std::size_t(b)] == 0.0) capNext[b] = a;
    }
    kept.push_back(std::move(out));
  }
  m_faces = std::move(kept);
  Face cap{{}, plane, tag};
  if (closeCap(capNext, cap.v)) m_faces.push_back(std::move(cap));
  if (m_faces.size() < 4) {
    m_faces.clear();
    m_vertices.clear();
  }
}

void ConvexSolid::compact() {
  std::vector<int> remap(m_vertices.size(), -1);
  std::vector<Vec3> used;
  for (Face& f : m_faces) {
    for (int& i : f.v) {
      if (remap[std::size_t(i)] < 0) {
        remap[std::size_t(i)] = int(used.size());
        used.push_back(m_vertices[std::size_t(i)]);
      }
      i = remap[std::size_t(i)];
    }
  }
  m_vertices = std::move(used);
}

surfsup::Polyhedron ConvexSolid::toPolyhedron() const {
  surfsup::Polyhedron p;
  p.vertices = m_vertices;
  for (const Face& f : m_faces) p.faces.push_back({f.v, {}});
  return p;
}

}  // namespace tempus
