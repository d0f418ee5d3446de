#include "tempus/shadow_volume.h"

#include <algorithm>
#include <cstddef>
#include <map>

#include <glm/geometric.hpp>

namespace tempus {

std::vector<bool> classifyLitFaces(const SceneObject& object, const PointSource& source) {
  std::vector<bool> lit(object.planes.size(), false);
  for (std::size_t f = 0; f < object.planes.size(); ++f) {
    const Plane& pl = object.planes[f];
    lit[f] = source.atInfinity ? glm::dot(pl.normal, source.direction) < 0.0
                               : pl.distance(source.position) > 0.0;
  }
  return lit;
}

std::vector<std::pair<int, int>> silhouetteEdges(const SceneObject& object,
                                                 const std::vector<bool>& lit) {
  // Each directed edge of a lit face whose twin belongs to a dark face.
  std::map<std::pair<int, int>, int> owner;  // directed edge -> face
  const auto& faces = object.mesh.faces;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const auto& v = faces[f].vertices;
    for (std::size_t i = 0; i < v.size(); ++i) owner[{v[i], v[(i + 1) % v.size()]}] = int(f);
  }
  std::vector<std::pair<int, int>> edges;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    if (!lit[f]) continue;
    const auto& v = faces[f].vertices;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const int a = v[i], b = v[(i + 1) % v.size()];
      const auto twin = owner.find({b, a});
      if (twin != owner.end() && !lit[std::size_t(twin->second)]) edges.push_back({a, b});
    }
  }
  return edges;
}

surfsup::Bounds volumeBounds(const Scene& scene) {
  surfsup::Bounds b = scene.bounds;
  if (!b.valid) b.extend(Vec3(0.0));
  const double grow = 0.01 * b.diagonal() + 1e-6;
  b.lo -= Vec3(grow);
  b.hi += Vec3(grow);
  return b;
}

ShadowVolume buildShadowVolume(const SceneObject& object, const PointSource& source,
                               const surfsup::Bounds& bounds, const Camera& camera) {
  ShadowVolume vol;
  vol.lit = classifyLitFaces(object, source);
  const auto edges = silhouetteEdges(object, vol.lit);
  vol.silhouetteEdgeCount = int(edges.size());
  // No face lit (a flat caster seen edge-on from the source): nothing is shadowed.
  if (std::find(vol.lit.begin(), vol.lit.end(), true) == vol.lit.end()) return vol;
  const double epsilon = 1e-12 * bounds.diagonal();
  vol.solid = ConvexSolid::box(bounds.lo, bounds.hi, FACE_FAR_CAP);
  // The extruded silhouette: the plane through p and edge (a, b), its normal pointing out of the
  // volume (away from the lit face that walks a -> b).
  for (const auto& [a, b] : edges) {
    const Vec3& va = object.mesh.vertices[std::size_t(a)];
    const Vec3& vb = object.mesh.vertices[std::size_t(b)];
    const Vec3 toLight = source.atInfinity ? -source.direction : source.position - va;
    const Vec3 n = glm::cross(vb - va, toLight);
    const double len = glm::length(n);
    if (!(len > 0.0)) continue;
    const Vec3 unit = n / len;
    vol.solid.clip(Plane{unit, -glm::dot(unit, va)}, FACE_SIDE, epsilon);
  }
  // The near cap: behind every lit face.
  for (std::size_t f = 0; f < object.planes.size(); ++f) {
    if (vol.lit[f]) vol.solid.clip(object.planes[f], FACE_NEAR_CAP, epsilon);
  }
  // The near plane, as a solid: keep view depth >= near.
  const Vec3 fwd = camera.forward();
  vol.solid.clip(Plane{-fwd, glm::dot(fwd, camera.eye()) + camera.nearPlane()}, FACE_NEAR_PLANE,
                 epsilon);
  vol.solid.compact();
  return vol;
}

}  // namespace tempus
