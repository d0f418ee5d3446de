// Shadow-face planes of a convex closed caster: face classification by a plane test, silhouette
// edges from the edge list, one plane per silhouette edge, and distances to them.
#include "support/shadow_planes.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <glm/geometric.hpp>

namespace tests::support {
namespace {

double maxAbs(const glm::dvec3& p) {
  return std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)});
}

double distanceToSegment(const glm::dvec3& P, const glm::dvec3& a, const glm::dvec3& b) {
  const glm::dvec3 e = b - a;
  const double ee = glm::dot(e, e);
  const double t = ee > 0.0 ? std::clamp(glm::dot(P - a, e) / ee, 0.0, 1.0) : 0.0;
  return glm::length(P - (a + t * e));
}

double distanceToRay(const glm::dvec3& P, const glm::dvec3& a, const glm::dvec3& dir) {
  const double dd = glm::dot(dir, dir);
  const double t = dd > 0.0 ? std::max(0.0, glm::dot(P - a, dir) / dd) : 0.0;
  return glm::length(P - (a + t * dir));
}

// Solves r = s e1 + t e2 in the least-squares sense (exact when r lies in their plane).
bool solve2(const glm::dvec3& e1, const glm::dvec3& e2, const glm::dvec3& r, double& s, double& t) {
  const double a = glm::dot(e1, e1);
  const double b = glm::dot(e1, e2);
  const double c = glm::dot(e2, e2);
  const double det = a * c - b * b;
  if (!(det > 0.0)) return false;
  const double p = glm::dot(e1, r);
  const double q = glm::dot(e2, r);
  s = (c * p - b * q) / det;
  t = (a * q - b * p) / det;
  return true;
}

// The work shared by both kinds of source: `frontOf(f)` is the face's lit test, `planeOf(A, B)`
// the plane's normal before orientation.
template <class FrontOf, class PlaneThrough>
ShadowPlanes build(const surfsup::Polyhedron& caster, FrontOf&& frontOf,
                   PlaneThrough&& planeThrough) {
  ShadowPlanes out;
  out.lit.resize(caster.faces.size());
  bool anyLit = false;
  for (std::size_t f = 0; f < caster.faces.size(); ++f) {
    out.lit[f] = frontOf(f);
    anyLit = anyLit || out.lit[f];
  }
  if (!anyLit) {
    throw std::invalid_argument(
        "no face of the caster is lit: the source is inside the caster or on its surface");
  }
  glm::dvec3 inside{0.0};  // the vertex mean, inside a convex solid
  for (const glm::dvec3& v : caster.vertices) inside += v;
  inside /= double(caster.vertices.size());

  for (const surfsup::Edge& e : caster.edges()) {
    if (e.uses.size() != 2) {
      throw std::invalid_argument("edge " + std::to_string(e.a) + "-" + std::to_string(e.b) +
                                  " is used by " + std::to_string(e.uses.size()) +
                                  " faces: the caster is not closed");
    }
    const surfsup::EdgeUse& u0 = e.uses[0];
    const surfsup::EdgeUse& u1 = e.uses[1];
    const bool lit0 = out.lit[static_cast<std::size_t>(u0.face)];
    if (lit0 == out.lit[static_cast<std::size_t>(u1.face)]) continue;
    const surfsup::EdgeUse& litUse = lit0 ? u0 : u1;
    SilhouetteEdge s;
    s.litFace = litUse.face;
    s.darkFace = lit0 ? u1.face : u0.face;
    s.a = litUse.forward ? e.a : e.b;
    s.b = litUse.forward ? e.b : e.a;
    s.pa = caster.vertices[static_cast<std::size_t>(s.a)];
    s.pb = caster.vertices[static_cast<std::size_t>(s.b)];

    Plane p;
    glm::dvec3 n = planeThrough(s.pa, s.pb);
    const double len = glm::length(n);
    if (len > 0.0) {
      p.normal = n / len;
      p.offset = -glm::dot(p.normal, s.pa);
    } else {
      // The source is on the edge's line (possible only within the lit tolerance): the lit
      // face's plane then holds both.
      const auto [fn, fd] = caster.facePlane(static_cast<std::size_t>(s.litFace));
      p.normal = fn;
      p.offset = fd;
    }
    if (p.distance(inside) > 0.0) {
      p.normal = -p.normal;
      p.offset = -p.offset;
    }
    out.silhouette.push_back(s);
    out.planes.push_back(p);
  }
  return out;
}

}  // namespace

double Plane::distance(const glm::dvec3& x) const { return glm::dot(normal, x) + offset; }

ShadowPlanes shadowPlanes(const surfsup::Polyhedron& caster, const glm::dvec3& pointSource) {
  const surfsup::Bounds bounds = caster.bounds();
  const double scale =
      std::max({bounds.diagonal(), maxAbs(bounds.lo), maxAbs(bounds.hi), maxAbs(pointSource)});
  const double tol = LIT_REL * scale;
  ShadowPlanes out = build(
      caster,
      [&](std::size_t f) {
        const auto [n, d] = caster.facePlane(f);
        return glm::dot(n, pointSource) + d > tol;
      },
      [&](const glm::dvec3& a, const glm::dvec3& b) {
        return glm::cross(a - pointSource, b - pointSource);
      });
  // The planes go through the source exactly; the offset from the edge's first vertex differs
  // only by rounding, so take it from the source itself.
  for (Plane& p : out.planes) p.offset = -glm::dot(p.normal, pointSource);
  out.atInfinity = false;
  out.source = pointSource;
  return out;
}

ShadowPlanes shadowPlanesAtInfinity(const surfsup::Polyhedron& caster,
                                    const glm::dvec3& direction) {
  const double len = glm::length(direction);
  if (!(len > 0.0)) throw std::invalid_argument("a source at infinity needs a nonzero direction");
  const glm::dvec3 dir = direction / len;
  ShadowPlanes out = build(
      caster, [&](std::size_t f) { return glm::dot(caster.faceNormal(f), -dir) > LIT_REL; },
      [&](const glm::dvec3& a, const glm::dvec3& b) { return glm::cross(b - a, dir); });
  out.atInfinity = true;
  out.source = dir;
  return out;
}

double distanceToNearestPlane(const glm::dvec3& P, const std::vector<Plane>& planes) {
  double best = std::numeric_limits<double>::infinity();
  for (const Plane& p : planes) best = std::min(best, std::abs(p.distance(P)));
  return best;
}

double distanceToNearestSideFace(const glm::dvec3& P, const ShadowPlanes& shadow) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < shadow.silhouette.size(); ++i) {
    const glm::dvec3& A = shadow.silhouette[i].pa;
    const glm::dvec3& B = shadow.silhouette[i].pb;
    const Plane& plane = shadow.planes[i];
    const double h = plane.distance(P);
    const glm::dvec3 foot = P - h * plane.normal;
    // The face is {A + s (B - A) + t dir, 0 <= s <= 1, t >= 0} at infinity and
    // {p + s (A - p) + t (B - p), s, t >= 0, s + t >= 1} for a point source p.
    const glm::dvec3 rayA = shadow.atInfinity ? shadow.source : A - shadow.source;
    const glm::dvec3 rayB = shadow.atInfinity ? shadow.source : B - shadow.source;
    double s = 0.0;
    double t = 0.0;
    bool inside = false;
    if (shadow.atInfinity) {
      inside = solve2(B - A, rayA, foot - A, s, t) && s >= 0.0 && s <= 1.0 && t >= 0.0;
    } else {
      inside =
          solve2(rayA, rayB, foot - shadow.source, s, t) && s >= 0.0 && t >= 0.0 && s + t >= 1.0;
    }
    const double d = inside ? std::abs(h)
                            : std::min({distanceToSegment(P, A, B), distanceToRay(P, A, rayA),
                                        distanceToRay(P, B, rayB)});
    best = std::min(best, d);
  }
  return best;
}

}  // namespace tests::support
