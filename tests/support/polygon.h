#pragma once
// Caster polygons for the independent shadow answers: planar polygons in world space as plain
// vertex loops, made from SurfsUp polyhedra with no renderer code in between.
//
// Sources: the paper, "A Modified Depth-Buffer" (objects are polyhedral surfaces whose faces are
// polygons); docs/renderer.md, "The shadow volume of one (object, point source)".
#include <vector>

#include <glm/vec3.hpp>

#include "surfsup/polyhedron.h"

namespace tests::support {

// A planar, simple polygon (convex or not, no self-intersections) in world space: its vertices in
// order around it, in either orientation. Consecutive duplicate vertices are allowed and ignored.
//
// `solid` is an id >= 0 shared by every face of one closed solid whose faces are wound
// consistently (SurfsUp's closed, outward polyhedra), or -1 for a polygon on its own. The ray
// caster uses it where a segment meets a solid only at edges or vertices, to tell whether the
// segment passes through the solid's interior (raycast.h).
struct Polygon {
  std::vector<glm::dvec3> v;
  int solid = -1;
};

// Whether every edge of `p` is used by exactly two faces walking it in opposite directions.
bool isClosedSurface(const surfsup::Polyhedron& p);

// Every face of `world` (a polyhedron already placed in world space) as a polygon, in face order.
// The faces of a closed surface share the solid id 0; an open surface's faces have -1.
std::vector<Polygon> facePolygons(const surfsup::Polyhedron& world);
// The faces of several polyhedra, one after another, in the order given; each closed one gets
// its own solid id, counting from 0.
std::vector<Polygon> facePolygons(const std::vector<surfsup::Polyhedron>& world);
// Appends the faces of `world` to `out`; a closed surface gets the solid id one above the largest
// already in `out`.
void appendFacePolygons(const surfsup::Polyhedron& world, std::vector<Polygon>& out);

}  // namespace tests::support
