#include "support/solid_interior.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

namespace tests::support {

double distanceToPolygon(const PreparedPolygon& poly, const glm::dvec3& x) {
  const double h = glm::dot(poly.normal, x) + poly.offset;
  const glm::dvec3 d = x - poly.origin;
  const glm::dvec2 p(glm::dot(d, poly.u), glm::dot(d, poly.w));
  const std::size_t k = poly.loop.size();
  bool inside = false;
  double edge = INFINITY;
  for (std::size_t i = 0; i < k; ++i) {
    const glm::dvec2& a = poly.loop[i];
    const glm::dvec2& b = poly.loop[(i + 1) % k];
    const glm::dvec2 e(poly.edgeInward[i].y, -poly.edgeInward[i].x);
    const double along = std::clamp(glm::dot(p - a, e), 0.0, poly.edgeLength[i]);
    edge = std::min(edge, glm::length(p - (a + along * e)));
    if ((a.y > p.y) != (b.y > p.y)) {
      const double xs = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
      if (p.x < xs) inside = !inside;
    }
  }
  return inside ? std::abs(h) : std::sqrt(h * h + edge * edge);
}

double solidAngle(const PreparedPolygon& poly, const glm::dvec3& x) {
  // A fan from the first vertex: for a planar polygon the triangles' signed solid angles add up
  // to the polygon's, convex or not.
  double sum = 0.0;
  const glm::dvec3 a = poly.vertices[0] - x;
  const double la = glm::length(a);
  for (std::size_t i = 1; i + 1 < poly.vertices.size(); ++i) {
    const glm::dvec3 b = poly.vertices[i] - x;
    const glm::dvec3 c = poly.vertices[i + 1] - x;
    const double lb = glm::length(b);
    const double lc = glm::length(c);
    const double num = glm::dot(a, glm::cross(b, c));
    const double den =
        la * lb * lc + glm::dot(a, b) * lc + glm::dot(a, c) * lb + glm::dot(b, c) * la;
    sum += 2.0 * std::atan2(num, den);
  }
  return sum;
}

bool insideSolid(const CasterSet& casters, int solid, const glm::dvec3& x, double eps) {
  const std::vector<std::size_t>& faces = casters.solids()[static_cast<std::size_t>(solid)];
  double total = 0.0;
  for (std::size_t f : faces) {
    const PreparedPolygon& poly = casters.polygons()[f];
    if (distanceToPolygon(poly, x) <= eps) return false;  // on the surface: touching
    total += solidAngle(poly, x);
  }
  return std::abs(total) > 2.0 * std::numbers::pi;  // winding number beyond 1/2
}

}  // namespace tests::support
