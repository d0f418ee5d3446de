#pragma once
// A convex polyhedron held as a closed mesh with shared vertices, cut down by half-spaces. Shadow
// volumes are built this way (docs/renderer.md, "The shadow volume of one (object, point source)",
// step 3): the scene's enlarged bounding box is clipped by the volume's side planes, the caster's
// lit faces and the near plane. Every cut shares its new vertices between the faces that meet
// there and closes the solid with a cap in the cutting plane, so the result stays convex, closed
// and outward, with no T-junctions for the rasterizer to crack along.
#include <vector>

#include <surfsup/polyhedron.h>

#include "tempus/scene.h"

namespace tempus {

class ConvexSolid {
 public:
  struct Face {
    std::vector<int> v;  // counter-clockwise seen from outside
    Plane plane;         // outward
    int tag = 0;         // what made the face (see ShadowFaceKind)
  };

  // The axis-aligned box lo..hi; its six faces carry `tag`.
  static ConvexSolid box(const Vec3& lo, const Vec3& hi, int tag);

  // Keeps the part where plane.distance(x) <= 0; the cut, if any, adds a face in the plane with
  // the given tag. Vertices within `epsilon` of the plane count as on it.
  void clip(const Plane& plane, int tag, double epsilon);

  bool empty() const { return m_faces.size() < 4; }
  const std::vector<Vec3>& vertices() const { return m_vertices; }
  const std::vector<Face>& faces() const { return m_faces; }
  // Drops vertices no face uses.
  void compact();
  // As a SurfsUp surface, for validation.
  surfsup::Polyhedron toPolyhedron() const;

 private:
  std::vector<Vec3> m_vertices;
  std::vector<Face> m_faces;
};

}  // namespace tempus
