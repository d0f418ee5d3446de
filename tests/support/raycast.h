#pragma once
// An independent ray caster: whether the open segment from a cell's point P to a point source
// crosses the interior of a caster polygon or runs through a closed caster. It is the reference
// the renderer's shadow volumes are checked against, so it shares no code with the renderer and
// makes no use of silhouettes, volumes or depth buffers: one segment against the polygons.
//
// Models: the paper's definition of a point in shadow, "the number of shadow volumes that
//   surround a pixel ... tells how many points in the point source set ... do not illuminate the
//   visible pixel": a point source illuminates P when the straight segment between them meets no
//   opaque polygon.
// Sources: the paper, "Shadow Computation By Superposition"; docs/renderer.md, "The shadow volume
//   of one (object, point source)" (touching a surface counts as outside).
// Not emulated: nothing of TEMPUS itself; this is the answer its output is compared with.
//
// Tolerance. Every query uses one distance eps = GRAZE_REL * scale, with
//   scale = max(extent of the caster set, max |coordinate| of P, max |coordinate| of Q)
// and the caster set's extent the larger of its largest absolute vertex coordinate and its
// bounding-box diagonal. With GRAZE_REL = 1e-9 the band is far below a pixel's footprint in any
// scene the tests render and far above the rounding of a renderer's cell positions.
//
// The rule. The segment PQ is blocked when
//   (1) it crosses a polygon properly: P and Q are both farther than eps from the polygon's
//       plane, on opposite sides, and the crossing point lies inside the polygon farther than eps
//       from every edge and vertex; or
//   (2) it only touches a closed solid's faces (a crossing within eps of an edge or vertex) and
//       still passes through the solid's interior: between two consecutive contacts with the
//       solid (or P, or Q) there is a piece of the segment whose midpoint is inside the solid by
//       winding number and farther than eps from every face. That catches a segment that enters
//       and leaves a solid only through edges or vertices, or crosses a face exactly on the
//       diagonal between two coplanar triangles, which (1) alone would miss.
// Everything else is touching and does not block: an endpoint within eps of a plane (so a point
// P on a caster's own face is not blocked by that face, and a point source on a plane is not
// blocked by polygons in it), a grazing crossing, a segment lying in a plane, and a segment that
// runs through a solid no deeper than eps. A polygon on its own (solid -1) never blocks by
// touching: a segment through the shared edge of two coplanar open polygons is not blocked.
//
// Where the renderer decides otherwise by design: a cell on a caster's face whose plane holds the
// source (N.L = 0) is dark there (docs/renderer.md, the shadow volume's step 1 and the caster's own
// cells) and unblocked here, the segment running along the face. Such a cell lies on a shadow-face
// plane (the face's own plane holds the source and the face's silhouette edges), so tests that
// exclude cells near those planes (shadow_planes.h) set it aside.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "support/polygon.h"

namespace tests::support {

inline constexpr double GRAZE_REL = 1e-9;
// A polygon whose vertices stray farther than this fraction of its own bounding-box diagonal
// from its plane is refused (SurfsUp's planarity tolerance is the same fraction).
inline constexpr double PLANARITY_REL = 1e-6;

// One caster polygon prepared for fast tests. The layout is public so the tests of this library
// can look at it; nothing else needs it.
struct PreparedPolygon {
  std::vector<glm::dvec3> vertices;  // in the given order, repeated vertices merged
  int solid = -1;                    // index into CasterSet::solids(), or -1
  glm::dvec3 normal{0.0};            // unit, by Newell's method
  double offset = 0.0;               // normal . x + offset = 0 on the plane
  glm::dvec3 origin{0.0};            // the vertex mean, a point of the plane
  glm::dvec3 u{0.0};                 // (u, w, normal) is a right-handed orthonormal frame
  glm::dvec3 w{0.0};
  std::vector<glm::dvec2> loop;        // vertices in (u, w) coordinates, counter-clockwise
  std::vector<glm::dvec2> edgeInward;  // per edge loop[i] -> loop[i+1]: unit inward normal
  std::vector<double> edgeOffset;      // inward . x - edgeOffset = distance inside that edge
  std::vector<double> edgeLength;
  glm::dvec3 lo{0.0};  // world-space bounding box of the vertices
  glm::dvec3 hi{0.0};
  bool convex = true;
};

// The casters of one scene, prepared once and shared by every query.
class CasterSet {
 public:
  CasterSet() = default;
  // Prepares every polygon. Polygons with fewer than three distinct vertices or no area (no
  // interior, so they block nothing) are dropped and counted; a polygon that is not planar
  // within PLANARITY_REL throws std::invalid_argument naming its index.
  explicit CasterSet(const std::vector<Polygon>& polygons);

  const std::vector<PreparedPolygon>& polygons() const { return m_polygons; }
  // For each closed solid (the distinct Polygon::solid ids >= 0, in increasing order), the
  // indices of its polygons in polygons().
  const std::vector<std::vector<std::size_t>>& solids() const { return m_solids; }
  std::size_t droppedCount() const { return m_dropped; }
  // The scale's floor for every query: max(largest |vertex coordinate|, bounding-box diagonal).
  double extent() const { return m_extent; }

 private:
  std::vector<PreparedPolygon> m_polygons;
  std::vector<std::vector<std::size_t>> m_solids;
  std::size_t m_dropped = 0;
  double m_extent = 0.0;
};

// Whether the open segment from P to the point source Q is blocked by the casters, by the rule at
// the top of this file.
bool segmentBlocked(const glm::dvec3& P, const glm::dvec3& Q, const CasterSet& casters);
// For a source at infinity whose rays travel along `direction` (any length but zero): whether
// the ray from P along -direction is blocked, by the same rule (the scale omits Q).
bool rayBlocked(const glm::dvec3& P, const glm::dvec3& direction, const CasterSet& casters);

// How many of the point sources are blocked from P; always equal to counting segmentBlocked over
// them, only faster (polygons that cannot separate P from any source are set aside once per P).
int blockedCount(const glm::dvec3& P, const std::vector<glm::dvec3>& pointSources,
                 const CasterSet& casters);
// The blocked point sources as bits in the layout of the renderer's records: point source
// 32 k + b is bit b of word k; ceil(n / 32) words.
std::vector<std::uint32_t> blockedBits(const glm::dvec3& P,
                                       const std::vector<glm::dvec3>& pointSources,
                                       const CasterSet& casters);

// Conveniences that prepare the polygons on every call; loops should build a CasterSet once.
bool segmentBlocked(const glm::dvec3& P, const glm::dvec3& Q, const std::vector<Polygon>& casters);
bool rayBlocked(const glm::dvec3& P, const glm::dvec3& direction,
                const std::vector<Polygon>& casters);
int blockedCount(const glm::dvec3& P, const std::vector<glm::dvec3>& pointSources,
                 const std::vector<Polygon>& casters);

}  // namespace tests::support
