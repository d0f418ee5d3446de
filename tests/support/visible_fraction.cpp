// The exactly visible fraction of a convex polygonal light: each caster's hidden part by
// clipping in the light's plane, united exactly. The method is described in visible_fraction.h.
#include "support/visible_fraction.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <glm/geometric.hpp>

#include "support/raycast.h"

namespace tests::support {
namespace {

// SurfsUp's convexity and planarity tolerance, relative to the diagonal.
constexpr double SHAPE_REL = 1e-6;

double maxAbs(const glm::dvec3& p) {
  return std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)});
}

// A right-handed orthonormal frame (u, w, n) around the unit vector n.
void frameAround(const glm::dvec3& n, glm::dvec3& u, glm::dvec3& w) {
  const glm::dvec3 an = glm::abs(n);
  const glm::dvec3 axis = an.x <= an.y && an.x <= an.z ? glm::dvec3(1, 0, 0)
                          : an.y <= an.z               ? glm::dvec3(0, 1, 0)
                                                       : glm::dvec3(0, 0, 1);
  u = glm::normalize(glm::cross(n, axis));
  w = glm::cross(n, u);
}

Polygon onlyFace(const surfsup::Polyhedron& light) {
  if (light.faces.size() != 1) {
    throw std::invalid_argument("the light must be one planar polygon, not " +
                                std::to_string(light.faces.size()) + " faces");
  }
  return facePolygons(light).front();
}

// The caster's points in the slab 0 <= h <= hP, h(x) = dot(n, x - o): its vertices there and
// the crossings of its edges with both bounding planes.
std::vector<glm::dvec3> slabPoints(const surfsup::Polyhedron& caster, const glm::dvec3& n,
                                   const glm::dvec3& o, double hP) {
  std::vector<double> h(caster.vertices.size());
  std::vector<glm::dvec3> out;
  for (std::size_t i = 0; i < caster.vertices.size(); ++i) {
    h[i] = glm::dot(n, caster.vertices[i] - o);
    if (h[i] >= 0.0 && h[i] <= hP) out.push_back(caster.vertices[i]);
  }
  for (const surfsup::Edge& e : caster.edges()) {
    const std::size_t a = static_cast<std::size_t>(e.a);
    const std::size_t b = static_cast<std::size_t>(e.b);
    for (const double level : {0.0, hP}) {
      const double da = h[a] - level;
      const double db = h[b] - level;
      if ((da < 0.0 && db > 0.0) || (da > 0.0 && db < 0.0)) {
        out.push_back(caster.vertices[a] +
                      (caster.vertices[b] - caster.vertices[a]) * (da / (da - db)));
      }
    }
  }
  return out;
}

}  // namespace

LightFrame lightFrame(const Polygon& light) {
  // The caster set's preparation gives the plane, the frame and a counter-clockwise loop, and
  // refuses a non-planar polygon; a light with no area is dropped there.
  const CasterSet prepared(std::vector<Polygon>{light});
  if (prepared.polygons().empty()) throw std::invalid_argument("the light has no area");
  const PreparedPolygon& p = prepared.polygons().front();
  if (!p.convex) throw std::invalid_argument("the light polygon is not convex");
  LightFrame out;
  out.origin = p.origin;
  out.u = p.u;
  out.w = p.w;
  out.normal = p.normal;
  out.polygon = p.loop;
  out.area = signedArea(out.polygon);
  out.extent = prepared.extent();
  return out;
}

Polygon2 hiddenPart(const glm::dvec3& P, const LightFrame& light,
                    const surfsup::Polyhedron& caster) {
  if (caster.faces.empty() || caster.vertices.empty()) return {};
  const surfsup::Bounds bounds = caster.bounds();
  const double diag = bounds.diagonal();
  const double scale =
      std::max({light.extent, maxAbs(P), maxAbs(bounds.lo), maxAbs(bounds.hi), diag});
  const double eps = GRAZE_REL * scale;

  // Heights above the light's plane, positive on P's side.
  double hP = glm::dot(light.normal, P - light.origin);
  const glm::dvec3 n = hP >= 0.0 ? light.normal : -light.normal;
  hP = std::abs(hP);
  if (!(hP > eps)) throw std::domain_error("the point lies in the light's plane");
  double hMin = INFINITY;
  double hMax = -INFINITY;
  for (const glm::dvec3& v : caster.vertices) {
    const double h = glm::dot(n, v - light.origin);
    hMin = std::min(hMin, h);
    hMax = std::max(hMax, h);
  }
  if (hMax <= eps || hMin >= hP - eps) return {};  // beyond the light or behind P

  // m: the direction from P into the caster's side of a separating plane.
  glm::dvec3 m{0.0};
  if (caster.faces.size() == 1) {
    const auto [fn, fd] = caster.facePlane(0);
    const double s = glm::dot(fn, P) + fd;
    if (std::abs(s) <= eps) return {};  // P in a flat caster's plane: it hides no area
    m = s > 0.0 ? -fn : fn;
  } else {
    double best = -INFINITY;
    for (std::size_t f = 0; f < caster.faces.size(); ++f) {
      const auto [fn, fd] = caster.facePlane(f);
      for (const glm::dvec3& v : caster.vertices) {
        if (glm::dot(fn, v) + fd > SHAPE_REL * diag) {
          throw std::invalid_argument("a caster is not convex: a vertex lies in front of face " +
                                      std::to_string(f));
        }
      }
      const double s = glm::dot(fn, P) + fd;
      if (s > best) {
        best = s;
        m = -fn;
      }
    }
    if (!(best > eps)) {
      throw std::domain_error("the point lies inside a caster or on its surface");
    }
  }

  // The cone over the slab part, as a convex hull of directions scaled to m . d = 1.
  glm::dvec3 mu;
  glm::dvec3 mw;
  frameAround(m, mu, mw);
  std::vector<glm::dvec2> dirs;
  for (const glm::dvec3& x : slabPoints(caster, n, light.origin, hP)) {
    const glm::dvec3 d = x - P;
    const double dm = glm::dot(m, d);
    if (!(dm > 0.0)) continue;  // only rounding could put a caster point there
    dirs.emplace_back(glm::dot(d, mu) / dm, glm::dot(d, mw) / dm);
  }
  const Polygon2 hull = convexHull(dirs);
  if (hull.size() < 3) return {};  // a flat cone hides no area

  // Each hull edge is a cone face through P; inside is where the rest of the hull is. In the
  // light's plane, x = origin + a u + b w, so the face is the half-plane
  // (N.u) a + (N.w) b + N.(origin - P) >= 0.
  Polygon2 part = light.polygon;
  for (std::size_t i = 0; i < hull.size() && part.size() >= 3; ++i) {
    const glm::dvec2& a = hull[i];
    const glm::dvec2& b = hull[(i + 1) % hull.size()];
    const glm::dvec3 ea = m + a.x * mu + a.y * mw;
    const glm::dvec3 eb = m + b.x * mu + b.y * mw;
    const glm::dvec3 N = glm::normalize(glm::cross(ea, eb));
    part = clipHalfPlane(part, glm::dvec2(glm::dot(N, light.u), glm::dot(N, light.w)),
                         glm::dot(N, light.origin - P));
  }
  if (part.size() < 3 || !(signedArea(part) > 0.0)) return {};
  return part;
}

Visibility visibility(const glm::dvec3& P, const Polygon& light,
                      const std::vector<surfsup::Polyhedron>& casters) {
  const LightFrame frame = lightFrame(light);
  // hiddenPart checks this too, but there may be no caster to ask it.
  const double eps = GRAZE_REL * std::max(frame.extent, maxAbs(P));
  if (!(std::abs(glm::dot(frame.normal, P - frame.origin)) > eps)) {
    throw std::domain_error("the point lies in the light's plane");
  }
  std::vector<Polygon2> parts;
  for (const surfsup::Polyhedron& c : casters) {
    Polygon2 part = hiddenPart(P, frame, c);
    if (!part.empty()) parts.push_back(std::move(part));
  }
  Visibility out;
  out.lightArea = frame.area;
  out.contributingCasters = static_cast<int>(parts.size());
  out.hiddenArea = std::min(unionArea(parts), frame.area);
  out.fraction = std::clamp(1.0 - out.hiddenArea / frame.area, 0.0, 1.0);
  return out;
}

Visibility visibility(const glm::dvec3& P, const surfsup::Polyhedron& light,
                      const std::vector<surfsup::Polyhedron>& casters) {
  return visibility(P, onlyFace(light), casters);
}

double visibleFraction(const glm::dvec3& P, const Polygon& light,
                       const std::vector<surfsup::Polyhedron>& casters) {
  return visibility(P, light, casters).fraction;
}

double visibleFraction(const glm::dvec3& P, const surfsup::Polyhedron& light,
                       const std::vector<surfsup::Polyhedron>& casters) {
  return visibility(P, light, casters).fraction;
}

}  // namespace tests::support
