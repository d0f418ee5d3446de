#include "tempus/shadow_surface.h"

#include "tempus/face_pieces.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec4.hpp>

namespace tempus {

namespace {

using Vec4 = glm::dvec4;

// A polygon of homogeneous view-space vertices, each with the index it has in the surface (for
// canonical cuts) and the plane it lies in.
struct HPolygon {
  std::vector<int> v;
  bool atInfinity = false;
  Plane plane;  // for finite faces
  int kind = FACE_SIDE;
};

// The clip planes in view space as (a, b, c, d) with a x + b y + c z + d w >= 0 inside: the near
// plane and four guard-band planes around the image, far outside it.
std::vector<Vec4> clipPlanes(const Camera& camera) {
  const double F = camera.focal();
  const double guard = 4.0 * std::max(camera.width(), camera.height());
  // Screen x - cx = F x / z within +-G: G z + F x >= 0 and G z - F x >= 0, likewise y. The band
  // keeps every projected point finite (no point with z = 0 survives) and is far outside the image.
  return {Vec4{0, 0, 1, -camera.nearPlane()}, Vec4{F, 0, guard, 0}, Vec4{-F, 0, guard, 0},
          Vec4{0, F, guard, 0}, Vec4{0, -F, guard, 0}};
}

// Homogeneous view-space vertices: 0..V-1 the object's, V..2V-1 their extrusions to infinity
// (the direction from p through the vertex; for a source at infinity, the rays' direction).
std::vector<Vec4> homogeneousVertices(const SceneObject& object, const PointSource& source,
                                      const Camera& camera) {
  const std::size_t V = object.mesh.vertices.size();
  std::vector<Vec4> hv(2 * V);
  const auto toViewDir = [&](const Vec3& d) {
    return Vec4{glm::dot(d, camera.right()), glm::dot(d, camera.up()),
                glm::dot(d, camera.forward()), 0.0};
  };
  for (std::size_t i = 0; i < V; ++i) {
    const Vec3& p = object.mesh.vertices[i];
    hv[i] = Vec4(camera.toView(p), 1.0);
    hv[V + i] = toViewDir(source.atInfinity ? source.direction : p - source.position);
  }
  return hv;
}

// The caps: each lit face itself (the near cap), each dark face at infinity (the far cap, none for
// a source at infinity).
void addCaps(const SceneObject& object, const PointSource& source, const std::vector<bool>& lit,
             std::vector<HPolygon>& faces) {
  const int V = int(object.mesh.vertices.size());
  for (std::size_t f = 0; f < object.mesh.faceCount(); ++f) {
    for (const auto& piece : convexPieces(object.mesh, f, object.planes[f].normal)) {
      HPolygon h;
      if (lit[f]) {  // the near cap: the lit face itself
        h.v = piece;
        h.plane = object.planes[f];
        h.kind = FACE_NEAR_CAP;
      } else {                         // the far cap: the dark face at infinity
        if (source.atInfinity) break;  // every extruded vertex is the same point at infinity
        for (int i : piece) h.v.push_back(V + i);
        h.atInfinity = true;
        h.kind = FACE_FAR_CAP;
      }
      faces.push_back(std::move(h));
    }
  }
}

// The sides: one quad (a triangle for a source at infinity) per silhouette edge.
void addSides(const SceneObject& object, const PointSource& source, const std::vector<bool>& lit,
              std::vector<HPolygon>& faces) {
  const int V = int(object.mesh.vertices.size());
  for (const auto& [a, b] : silhouetteEdges(object, lit)) {
    // Outward: the plane through p and (a, b) with normal cross(b - a, p - a) points out, and the
    // quad walks b, a, a', b' to face that way.
    const Vec3& va = object.mesh.vertices[std::size_t(a)];
    const Vec3& vb = object.mesh.vertices[std::size_t(b)];
    const Vec3 toLight = source.atInfinity ? -source.direction : source.position - va;
    const Vec3 n = glm::cross(vb - va, toLight);
    const double len = glm::length(n);
    if (!(len > 0.0)) continue;
    HPolygon h;
    h.plane = Plane{n / len, -glm::dot(n / len, va)};
    if (source.atInfinity) {
      h.v = {b, a, V + a};  // both extrusions are the one point at infinity
    } else {
      h.v = {b, a, V + a, V + b};
    }
    faces.push_back(std::move(h));
  }
}

// A clipped polygon's point, keyed so that the same point has the same key in every face.
struct KeyedPoint {
  Vec4 x;
  unsigned long long key;
};

// Clips the face against every plane; each cut point is computed from its edge's lower-numbered
// end so faces sharing the edge get the same bits. New points get fresh keys.
std::vector<KeyedPoint> clipFace(const HPolygon& h, const std::vector<Vec4>& hv,
                                 const std::vector<Vec4>& planes) {
  std::vector<KeyedPoint> poly;
  for (int i : h.v) poly.push_back({hv[std::size_t(i)], static_cast<unsigned long long>(i)});
  for (std::size_t k = 0; k < planes.size() && poly.size() >= 3; ++k) {
    const Vec4& pl = planes[k];
    std::vector<KeyedPoint> next;
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const KeyedPoint& a = poly[i];
      const KeyedPoint& b = poly[(i + 1) % poly.size()];
      const double da = glm::dot(pl, a.x), db = glm::dot(pl, b.x);
      if (da >= 0.0) next.push_back(a);
      if ((da >= 0.0) != (db >= 0.0)) {
        const bool aFirst = a.key < b.key;
        const KeyedPoint& lo = aFirst ? a : b;
        const KeyedPoint& hi = aFirst ? b : a;
        const double dl = aFirst ? da : db, dh = aFirst ? db : da;
        const double t = dl / (dl - dh);
        const unsigned long long key = (lo.key * 0x9E3779B97F4A7C15ull) ^
                                       (hi.key + 0x632BE59BD9B4E019ull + (std::uint64_t(k) << 56));
        next.push_back({lo.x + t * (hi.x - lo.x), key | (1ull << 63)});
      }
    }
    poly = std::move(next);
  }
  return poly;
}

// The clipped face projected to the screen, its facing from the screen winding; false when it
// has no area or no depth plane.
bool screenFace(const HPolygon& h, const std::vector<KeyedPoint>& poly, const Camera& camera,
                VolumeFace& vf) {
  const double F = camera.focal(), cx = 0.5 * camera.width(), cy = 0.5 * camera.height();
  std::vector<glm::dvec2> screen;
  for (const KeyedPoint& p : poly) {
    screen.push_back({cx + F * p.x.x / p.x.z, cy - F * p.x.y / p.x.z});
  }
  // Facing from the screen winding: a face seen from outside runs clockwise on a y-down screen.
  double area2 = 0.0;
  for (std::size_t i = 0; i < screen.size(); ++i) {
    const glm::dvec2 a = screen[i], b = screen[(i + 1) % screen.size()];
    area2 += a.x * b.y - a.y * b.x;
  }
  if (!(area2 != 0.0)) return false;
  DepthPlane depth{0.0, 0.0, 0.0};  // a face at infinity: inverse depth 0
  if (!h.atInfinity) {
    const auto dp = camera.depthPlane(h.plane.normal, h.plane.d);
    if (!dp) return false;
    depth = *dp;
  }
  vf.front = area2 < 0.0;
  vf.kind = h.kind;
  return makeScreenPolygon(screen, depth, vf.poly);
}

}  // namespace

VolumeOnScreen buildCountedVolume(const SceneObject& object, const PointSource& source,
                                  const Camera& camera) {
  VolumeOnScreen out;
  out.lit = classifyLitFaces(object, source);
  if (std::find(out.lit.begin(), out.lit.end(), true) == out.lit.end()) return out;
  const std::vector<Vec4> hv = homogeneousVertices(object, source, camera);
  std::vector<HPolygon> faces;
  addCaps(object, source, out.lit, faces);
  addSides(object, source, out.lit, faces);
  const std::vector<Vec4> planes = clipPlanes(camera);
  for (const HPolygon& h : faces) {
    const std::vector<KeyedPoint> poly = clipFace(h, hv, planes);
    if (poly.size() < 3) continue;
    VolumeFace vf;
    if (!screenFace(h, poly, camera, vf)) continue;
    out.bounds = out.bounds.unite(vf.poly.bounds);
    out.faces.push_back(std::move(vf));
  }
  return out;
}

}  // namespace tempus
