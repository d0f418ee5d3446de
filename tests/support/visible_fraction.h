#pragma once
// The exactly visible fraction of a planar convex polygonal light seen from a point P past convex
// casters: the share of the light's area whose segment to P meets no caster. It is the value
// 1 - dl/n tends to as the point-source set grows, so tests measure the renderer's penumbra
// against it.
//
// Models: the paper's penumbra, "that part which receives some light from the source, but not all
//   of it", and its superposition model, whose limit for many uniform points is this fraction.
// Sources: the paper, "Mathematical Model Of The Penumbra Effect" and "Shadow Computation By
//   Superposition".
// Not emulated: nothing of TEMPUS; no point sources are used.
//
// Method. Let h be the height above the light's plane, positive on P's side, hP = h(P). Only a
// caster's part in the slab 0 <= h <= hP can meet a segment from P to the light, and that part is
// convex: its vertices are the caster's vertices in the slab and the points where its edges cross
// h = 0 and h = hP. The light points it hides are the light polygon cut by the cone from P over
// that part. The cone is found without projecting onto the light plane (which would send points
// at P's height to infinity): a plane of the caster that separates it from P gives a direction m
// with m . (x - P) > 0 over the caster, the directions to the vertices are scaled to m . d = 1,
// their convex hull in that plane gives the cone's faces, and each face is a half-plane in the
// light's plane that clips the light. The hidden parts of several casters are united exactly by
// inclusion and exclusion (convex2d.h).
//
// Tolerance: eps = GRAZE_REL * scale (raycast.h), scale = the largest |coordinate| or diagonal of
// P, the light and the casters. A caster reaching no more than eps into the slab hides nothing
// (touching the light, or lying behind P); P within eps of the light's plane, or inside or within
// eps of a closed caster, is an error. The clipping itself takes no tolerance.
#include <vector>

#include <glm/vec3.hpp>

#include "support/convex2d.h"
#include "support/polygon.h"
#include "surfsup/polyhedron.h"

namespace tests::support {

struct Visibility {
  double fraction = 1.0;  // visible area / light area, in [0, 1]
  double lightArea = 0.0;
  double hiddenArea = 0.0;      // the area of the union of the casters' hidden parts
  int contributingCasters = 0;  // casters that hide a part of nonzero area
};

// The light: a planar convex polygon (either orientation), or a polyhedron with exactly one face
// (SurfsUp's rectangle, ngon, polygon), in world space; seen from either side. The casters:
// convex closed polyhedra in world space, or single-face polyhedra (flat convex casters, which
// hide nothing from a P in their plane). Throws std::invalid_argument for a light that is not a
// single planar convex polygon of nonzero area, or a caster that is not convex within SurfsUp's
// tolerance (1e-6 of its diagonal); std::domain_error when P lies in the light's plane, or inside
// or on a closed caster; std::invalid_argument when more than MAX_UNION_POLYGONS casters hide
// something.
Visibility visibility(const glm::dvec3& P, const Polygon& light,
                      const std::vector<surfsup::Polyhedron>& casters);
Visibility visibility(const glm::dvec3& P, const surfsup::Polyhedron& light,
                      const std::vector<surfsup::Polyhedron>& casters);
double visibleFraction(const glm::dvec3& P, const Polygon& light,
                       const std::vector<surfsup::Polyhedron>& casters);
double visibleFraction(const glm::dvec3& P, const surfsup::Polyhedron& light,
                       const std::vector<surfsup::Polyhedron>& casters);

// The light as a 2-D polygon in its own frame (origin the vertex mean, axes u and w), and the
// part of it one caster hides from P in the same frame, for tests that want the shapes.
struct LightFrame {
  glm::dvec3 origin{0.0};
  glm::dvec3 u{0.0};
  glm::dvec3 w{0.0};
  glm::dvec3 normal{0.0};  // u x w
  Polygon2 polygon;        // counter-clockwise in (u, w)
  double area = 0.0;
  double extent = 0.0;  // max(largest |vertex coordinate|, diagonal), for the tolerance
};
LightFrame lightFrame(const Polygon& light);
Polygon2 hiddenPart(const glm::dvec3& P, const LightFrame& light,
                    const surfsup::Polyhedron& caster);

}  // namespace tests::support
