// The ray caster's queries: one segment or ray against every prepared caster polygon, with the
// touching rule and tolerance documented in raycast.h.
#include "support/raycast.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <glm/geometric.hpp>

#include "support/solid_interior.h"

namespace tests::support {
namespace {

double maxAbs(const glm::dvec3& p) {
  return std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)});
}

enum class Contact { None, Touch, Cross };

// How a point X of the polygon's plane relates to the polygon: inside farther than eps from its
// boundary (Cross), about within eps of the boundary (Touch), or outside. Touch errs on the
// generous side near vertices; an extra touch only splits a segment into more pieces to test.
Contact contactAt(const PreparedPolygon& poly, const glm::dvec3& X, double eps) {
  if (X.x < poly.lo.x - eps || X.x > poly.hi.x + eps || X.y < poly.lo.y - eps ||
      X.y > poly.hi.y + eps || X.z < poly.lo.z - eps || X.z > poly.hi.z + eps) {
    return Contact::None;  // farther than eps from the box, so from the polygon
  }
  const glm::dvec3 d = X - poly.origin;
  const glm::dvec2 x(glm::dot(d, poly.u), glm::dot(d, poly.w));
  const std::size_t k = poly.loop.size();
  if (poly.convex) {
    double least = INFINITY;
    for (std::size_t i = 0; i < k; ++i) {
      least = std::min(least, glm::dot(poly.edgeInward[i], x) - poly.edgeOffset[i]);
      if (least < -eps) return Contact::None;
    }
    return least > eps ? Contact::Cross : Contact::Touch;
  }
  // A non-convex polygon: the distance to every edge segment, then the even-odd crossing number
  // along +u.
  bool inside = false;
  for (std::size_t i = 0; i < k; ++i) {
    const glm::dvec2& a = poly.loop[i];
    const glm::dvec2& b = poly.loop[(i + 1) % k];
    const glm::dvec2 e(poly.edgeInward[i].y, -poly.edgeInward[i].x);  // unit, along the edge
    const double along = std::clamp(glm::dot(x - a, e), 0.0, poly.edgeLength[i]);
    if (glm::length(x - (a + along * e)) <= eps) return Contact::Touch;
    if ((a.y > x.y) != (b.y > x.y)) {
      const double xs = a.x + (x.y - a.y) * (b.x - a.x) / (b.y - a.y);
      if (x.x < xs) inside = !inside;
    }
  }
  return inside ? Contact::Cross : Contact::None;
}

// The segment from P (signed distance sP from the plane, |sP| > eps) to Q against one polygon;
// t is where it crosses the plane.
Contact segmentContact(const PreparedPolygon& poly, const glm::dvec3& P, double sP,
                       const glm::dvec3& Q, double eps, double& t) {
  const double sQ = glm::dot(poly.normal, Q) + poly.offset;
  if (sP > 0.0 ? !(sQ < -eps) : !(sQ > eps)) return Contact::None;  // same side, or Q on it
  t = sP / (sP - sQ);
  return contactAt(poly, P + t * (Q - P), eps);
}

// The contacts with closed solids found along one segment or ray, by solid.
class Touches {
 public:
  void clear() { m_list.clear(); }
  void add(int solid, double t) { m_list.emplace_back(solid, t); }
  bool empty() const { return m_list.empty(); }
  // Rule (2) of raycast.h: whether a piece between consecutive contacts with one solid runs
  // through its interior. `end` is 1 for a segment (the piece up to Q counts) and infinity for a
  // ray (past the last contact a ray leaves a bounded solid for good).
  bool throughInterior(const CasterSet& casters, const glm::dvec3& P, const glm::dvec3& along,
                       double end, double eps) {
    std::sort(m_list.begin(), m_list.end());
    const double len = glm::length(along);
    for (std::size_t first = 0; first < m_list.size();) {
      const int solid = m_list[first].first;
      std::size_t last = first;
      while (last < m_list.size() && m_list[last].first == solid) ++last;
      double from = 0.0;
      for (std::size_t i = first; i <= last; ++i) {
        const double to = i < last ? m_list[i].second : end;
        if (std::isfinite(to) && (to - from) * len > 2.0 * eps &&
            insideSolid(casters, solid, P + (0.5 * (from + to)) * along, eps)) {
          return true;
        }
        from = std::max(from, to);
      }
      first = last;
    }
    return false;
  }

 private:
  std::vector<std::pair<int, double>> m_list;
};

struct Candidate {
  const PreparedPolygon* poly;
  double sP;
};

// A central projection from P: a point x at depth dot(x - P, axis) > 0 maps to
// (dot(x - P, e1), dot(x - P, e2)) / depth. Every point of a segment from P maps where its far
// end does, so a polygon whose image misses the image of the sources can block none of them.
struct ConeFrame {
  glm::dvec3 P{0.0};
  glm::dvec3 axis{0.0};
  glm::dvec3 e1{0.0};
  glm::dvec3 e2{0.0};
  double depth(const glm::dvec3& x) const { return glm::dot(x - P, axis); }
  glm::dvec2 image(const glm::dvec3& x, double d) const {
    return glm::dvec2(glm::dot(x - P, e1), glm::dot(x - P, e2)) / d;
  }
};

struct Box2 {
  glm::dvec2 lo{INFINITY};
  glm::dvec2 hi{-INFINITY};
  void extend(const glm::dvec2& p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
};

// The polygons that could block P from at least one of the sources: P is not on the plane (by
// the smallest tolerance any of the queries uses), some corner of the sources' bounding box is
// beyond the plane, the polygon's box meets the box of P and the sources widened by the largest
// tolerance, and its image from P meets the sources' image, widened by what eps can move a point
// there. The test per source repeats every check, so this only sets aside polygons that could
// neither cross nor touch any of the segments.
std::vector<Candidate> candidates(const glm::dvec3& P, const std::vector<glm::dvec3>& sources,
                                  const CasterSet& casters) {
  std::vector<Candidate> out;
  if (sources.empty()) return out;
  glm::dvec3 lo = sources[0];
  glm::dvec3 hi = sources[0];
  double sourceScale = 0.0;
  for (const glm::dvec3& q : sources) {
    lo = glm::min(lo, q);
    hi = glm::max(hi, q);
    sourceScale = std::max(sourceScale, maxAbs(q));
  }
  const glm::dvec3 centre = 0.5 * (lo + hi);
  const glm::dvec3 half = 0.5 * (hi - lo);
  const double eps0 = GRAZE_REL * std::max(casters.extent(), maxAbs(P));
  const double epsMax = GRAZE_REL * std::max({casters.extent(), maxAbs(P), sourceScale});
  const glm::dvec3 allLo = glm::min(lo, P) - epsMax;
  const glm::dvec3 allHi = glm::max(hi, P) + epsMax;

  // The sources' image, when all of their box lies ahead of P.
  ConeFrame cone;
  cone.P = P;
  Box2 sourceImage;
  bool useCone = glm::length(centre - P) > 0.0;
  if (useCone) {
    cone.axis = glm::normalize(centre - P);
    const glm::dvec3 an = glm::abs(cone.axis);
    const glm::dvec3 other = an.x <= an.y && an.x <= an.z ? glm::dvec3(1, 0, 0)
                             : an.y <= an.z               ? glm::dvec3(0, 1, 0)
                                                          : glm::dvec3(0, 0, 1);
    cone.e1 = glm::normalize(glm::cross(cone.axis, other));
    cone.e2 = glm::cross(cone.axis, cone.e1);
    for (int c = 0; c < 8 && useCone; ++c) {
      const glm::dvec3 x(c & 1 ? hi.x : lo.x, c & 2 ? hi.y : lo.y, c & 4 ? hi.z : lo.z);
      const double d = cone.depth(x);
      if (!(d > 0.0))
        useCone = false;
      else
        sourceImage.extend(cone.image(x, d));
    }
  }

  out.reserve(casters.polygons().size());
  for (const PreparedPolygon& poly : casters.polygons()) {
    const double sP = glm::dot(poly.normal, P) + poly.offset;
    if (std::abs(sP) <= eps0) continue;
    const double sC = glm::dot(poly.normal, centre) + poly.offset;
    const double r = glm::dot(glm::abs(poly.normal), half);
    // No source beyond the plane. Half of eps0 leaves room for the rounding of sC - r against
    // the per-source sQ.
    if (sP > 0.0 ? sC - r >= -0.5 * eps0 : sC + r <= 0.5 * eps0) continue;
    if (poly.hi.x < allLo.x || poly.lo.x > allHi.x || poly.hi.y < allLo.y || poly.lo.y > allHi.y ||
        poly.hi.z < allLo.z || poly.lo.z > allHi.z) {
      continue;
    }
    if (useCone) {
      Box2 image;
      double nearest = INFINITY;
      for (const glm::dvec3& v : poly.vertices) {
        const double d = cone.depth(v);
        nearest = std::min(nearest, d);
        if (!(d > 2.0 * epsMax)) break;
        image.extend(cone.image(v, d));
      }
      if (nearest > 2.0 * epsMax) {
        // A point within eps of the polygon at depth >= nearest - eps maps within
        // eps (1 + |image|) / (nearest - eps) of the polygon's image; rounding adds a little.
        const double reach = std::max({std::abs(image.lo.x), std::abs(image.lo.y),
                                       std::abs(image.hi.x), std::abs(image.hi.y)});
        const double margin = (2.0 * epsMax / (nearest - epsMax) + 1e-12) * (1.0 + reach);
        if (image.hi.x + margin < sourceImage.lo.x || image.lo.x - margin > sourceImage.hi.x ||
            image.hi.y + margin < sourceImage.lo.y || image.lo.y - margin > sourceImage.hi.y) {
          continue;
        }
      }
    }
    out.push_back({&poly, sP});
  }
  return out;
}

// Calls onBlocked(i) for every blocked source i, in order.
template <class OnBlocked>
void forEachBlocked(const glm::dvec3& P, const std::vector<glm::dvec3>& sources,
                    const CasterSet& casters, OnBlocked&& onBlocked) {
  const std::vector<Candidate> cand = candidates(P, sources, casters);
  if (cand.empty()) return;
  const double scaleP = std::max(casters.extent(), maxAbs(P));
  Touches touches;
  std::size_t last = 0;  // the polygon that blocked the previous source is tried first
  for (std::size_t i = 0; i < sources.size(); ++i) {
    const glm::dvec3& Q = sources[i];
    const double eps = GRAZE_REL * std::max(scaleP, maxAbs(Q));
    touches.clear();
    bool blocked = false;
    for (std::size_t n = 0; !blocked && n < cand.size(); ++n) {
      const std::size_t j = n == 0 ? last : (n == last ? 0 : n);
      const Candidate& c = cand[j];
      if (!(std::abs(c.sP) > eps)) continue;
      double t = 0.0;
      const Contact contact = segmentContact(*c.poly, P, c.sP, Q, eps, t);
      if (contact == Contact::Cross) {
        blocked = true;
        last = j;
      } else if (contact == Contact::Touch && c.poly->solid >= 0) {
        touches.add(c.poly->solid, t);
      }
    }
    if (!blocked && !touches.empty())
      blocked = touches.throughInterior(casters, P, Q - P, 1.0, eps);
    if (blocked) onBlocked(i);
  }
}

}  // namespace

bool segmentBlocked(const glm::dvec3& P, const glm::dvec3& Q, const CasterSet& casters) {
  const double eps = GRAZE_REL * std::max({casters.extent(), maxAbs(P), maxAbs(Q)});
  Touches touches;
  for (const PreparedPolygon& poly : casters.polygons()) {
    const double sP = glm::dot(poly.normal, P) + poly.offset;
    if (!(std::abs(sP) > eps)) continue;  // P on the plane: touching
    double t = 0.0;
    const Contact contact = segmentContact(poly, P, sP, Q, eps, t);
    if (contact == Contact::Cross) return true;
    if (contact == Contact::Touch && poly.solid >= 0) touches.add(poly.solid, t);
  }
  return !touches.empty() && touches.throughInterior(casters, P, Q - P, 1.0, eps);
}

bool rayBlocked(const glm::dvec3& P, const glm::dvec3& direction, const CasterSet& casters) {
  const double len = glm::length(direction);
  if (!(len > 0.0)) return false;
  const glm::dvec3 toward = -direction / len;
  const double eps = GRAZE_REL * std::max(casters.extent(), maxAbs(P));
  Touches touches;
  for (const PreparedPolygon& poly : casters.polygons()) {
    const double sP = glm::dot(poly.normal, P) + poly.offset;
    if (!(std::abs(sP) > eps)) continue;  // P on the plane: touching
    const double rate = glm::dot(poly.normal, toward);
    if (sP > 0.0 ? !(rate < 0.0) : !(rate > 0.0)) continue;  // parallel or moving away
    const double t = -sP / rate;
    const Contact contact = contactAt(poly, P + t * toward, eps);
    if (contact == Contact::Cross) return true;
    if (contact == Contact::Touch && poly.solid >= 0) touches.add(poly.solid, t);
  }
  return !touches.empty() && touches.throughInterior(casters, P, toward, INFINITY, eps);
}

int blockedCount(const glm::dvec3& P, const std::vector<glm::dvec3>& pointSources,
                 const CasterSet& casters) {
  int count = 0;
  forEachBlocked(P, pointSources, casters, [&](std::size_t) { ++count; });
  return count;
}

std::vector<std::uint32_t> blockedBits(const glm::dvec3& P,
                                       const std::vector<glm::dvec3>& pointSources,
                                       const CasterSet& casters) {
  std::vector<std::uint32_t> bits((pointSources.size() + 31) / 32, 0u);
  forEachBlocked(P, pointSources, casters,
                 [&](std::size_t i) { bits[i / 32] |= std::uint32_t{1} << (i % 32); });
  return bits;
}

bool segmentBlocked(const glm::dvec3& P, const glm::dvec3& Q, const std::vector<Polygon>& casters) {
  return segmentBlocked(P, Q, CasterSet(casters));
}

bool rayBlocked(const glm::dvec3& P, const glm::dvec3& direction,
                const std::vector<Polygon>& casters) {
  return rayBlocked(P, direction, CasterSet(casters));
}

int blockedCount(const glm::dvec3& P, const std::vector<glm::dvec3>& pointSources,
                 const std::vector<Polygon>& casters) {
  return blockedCount(P, pointSources, CasterSet(casters));
}

}  // namespace tests::support
