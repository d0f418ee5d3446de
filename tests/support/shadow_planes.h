#pragma once
// The planes of a convex caster's shadow-volume side faces, found independently of the renderer:
// which faces a point source lights, the silhouette edges between lit and dark faces, and the
// plane through the source and each silhouette edge. Tests use the planes to set aside the cells
// that lie too close to a shadow face for a depth comparison to be decisive, and count them.
//
// Models: the paper's silhouette, "edges of the object which separate front faces (in which the
//   outward normal to the face forms an acute angle with the vector to the light) from back
//   faces", and Crow's shadow surface, "planes defined by the silhouette edges of the object and
//   the light source position".
// Sources: the paper, "Introduction" and "Shadow Computation By Superposition"; docs/renderer.md,
// "The
//   shadow volume of one (object, point source)", steps 1, 2 and 6.
// Not emulated: the volume's caps and its clipping; only the side planes matter for exclusion.
//
// Tolerance. A face is lit when the source is in front of its plane by more than
// LIT_REL * scale (scale = max(the caster's bounding-box diagonal, its largest |coordinate|, the
// source's largest |coordinate|)); for a source at infinity, when n . (-direction) > LIT_REL with
// both unit. A face whose plane holds the source within that band is dark (docs/renderer.md: N.L =
// 0 counts as dark). At such a tie either choice gives the same set of planes: the plane through
// the source and any edge of a face whose plane holds the source is that face's plane.
#include <limits>
#include <vector>

#include <glm/vec3.hpp>

#include "surfsup/polyhedron.h"

namespace tests::support {

inline constexpr double LIT_REL = 1e-12;

// An oriented plane: normal . x + offset is the signed distance of x (normal unit).
struct Plane {
  glm::dvec3 normal{0.0};
  double offset = 0.0;
  double distance(const glm::dvec3& x) const;
};

struct SilhouetteEdge {
  int a = -1;  // vertex indices into the caster, in the order its lit face walks the edge
  int b = -1;
  int litFace = -1;
  int darkFace = -1;
  glm::dvec3 pa{0.0};  // the two vertices' positions
  glm::dvec3 pb{0.0};
};

struct ShadowPlanes {
  bool atInfinity = false;
  glm::dvec3 source{0.0};  // the point source, or the unit direction the rays travel
  std::vector<bool> lit;   // per caster face
  std::vector<SilhouetteEdge> silhouette;  // in the order of Polyhedron::edges()
  // planes[i] holds the source (or, at infinity, the ray direction) and silhouette[i]; its normal
  // points out of the shadow volume, so the caster's interior is at negative distance.
  std::vector<Plane> planes;
};

// For a convex closed caster in world space and a point source outside it. Throws
// std::invalid_argument when an edge is not shared by exactly two faces (not closed) or when no
// face is lit (the source is inside the caster or on its surface).
ShadowPlanes shadowPlanes(const surfsup::Polyhedron& caster, const glm::dvec3& pointSource);
// The same for a source at infinity whose rays travel along `direction` (any length but zero).
ShadowPlanes shadowPlanesAtInfinity(const surfsup::Polyhedron& caster, const glm::dvec3& direction);

// The smallest |distance| from P to any of the planes; +infinity for none. The planes are
// unbounded, so this is conservative: it also counts cells near a plane's extension beyond the
// side face it carries.
double distanceToNearestPlane(const glm::dvec3& P, const std::vector<Plane>& planes);
// The distance from P to the nearest side face proper: for silhouette edge AB, the part of its
// plane beyond AB swept by the rays from the source through AB (for a source at infinity, by the
// rays along the direction). At most distanceToNearestPlane; +infinity for no silhouette. The
// renderer's faces are these, cut by its clipping box, so this is still conservative.
double distanceToNearestSideFace(const glm::dvec3& P, const ShadowPlanes& shadow);

}  // namespace tests::support
