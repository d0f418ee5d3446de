#pragma once
// Closed-form answers for the renderer's tests, written independently of tempus: whether a segment
// crosses an axis-aligned box (the slab method), and the interval of a ray inside a convex solid.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace tempus::testing {

struct Aabb {
  glm::dvec3 lo, hi;
};

// Whether the segment from p to q passes through the interior of the box (the slab method; a
// segment that only touches the box's boundary does not count).
inline bool segmentCrossesBox(const glm::dvec3& p, const glm::dvec3& q, const Aabb& b) {
  double t0 = 0.0, t1 = 1.0;
  for (int k = 0; k < 3; ++k) {
    const double d = q[k] - p[k];
    if (d == 0.0) {
      if (!(p[k] > b.lo[k] && p[k] < b.hi[k])) return false;
      continue;
    }
    double ta = (b.lo[k] - p[k]) / d, tb = (b.hi[k] - p[k]) / d;
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t0 < t1;
}

// Whether point p lies inside a 2-D convex polygon given counter-clockwise or clockwise.
inline bool insideConvex2d(const std::vector<glm::dvec2>& poly, glm::dvec2 p) {
  int sign = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const glm::dvec2 a = poly[i], b = poly[(i + 1) % poly.size()];
    const double c = (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
    const int s = c > 0 ? 1 : c < 0 ? -1 : 0;
    if (s == 0) continue;
    if (sign == 0) sign = s;
    if (s != sign) return false;
  }
  return true;
}

// Andrew's monotone chain.
inline std::vector<glm::dvec2> hull2d(std::vector<glm::dvec2> pts) {
  std::sort(pts.begin(), pts.end(),
            [](auto a, auto b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  std::vector<glm::dvec2> h(2 * pts.size());
  std::size_t k = 0;
  const auto cross = [](glm::dvec2 o, glm::dvec2 a, glm::dvec2 b) {
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
  };
  for (std::size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], pts[i - 1]) <= 0) --k;
    h[k++] = pts[i - 1];
  }
  h.resize(k - 1);
  return h;
}

// The hard shadow of an axis-aligned box on the plane z = 0 from a point light above it.
inline std::vector<glm::dvec2> boxShadowOnFloor(const Aabb& b, const glm::dvec3& light) {
  std::vector<glm::dvec2> pts;
  for (int i = 0; i < 8; ++i) {
    const glm::dvec3 v{i & 1 ? b.hi.x : b.lo.x, i & 2 ? b.hi.y : b.lo.y, i & 4 ? b.hi.z : b.lo.z};
    const double t = light.z / (light.z - v.z);
    pts.push_back({light.x + (v.x - light.x) * t, light.y + (v.y - light.y) * t});
  }
  return hull2d(pts);
}

}  // namespace tempus::testing
