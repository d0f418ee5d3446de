#pragma once
// A polyhedral surface, as SurfsUp represents every object: vertices and planar polygonal faces
// (not only triangles), each wound counter-clockwise seen from outside, with optional per-vertex
// normals for interpolated shading.
//
// Sources: the paper, "A Modified Depth-Buffer" (SurfsUp represents objects as polyhedral
// surfaces) and "Light Source Model" (light shapes are polyhedral surfaces too).
#include <cstddef>
#include <utility>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace surfsup {

using Vec3 = glm::dvec3;

struct Face {
  std::vector<int> vertices;  // indices into Polyhedron::vertices, counter-clockwise from outside
  std::vector<int> normals;   // empty, or one index into Polyhedron::normals per vertex
};

struct Bounds {
  Vec3 lo{0.0};
  Vec3 hi{0.0};
  bool valid = false;  // false for an empty polyhedron
  Vec3 size() const { return hi - lo; }
  Vec3 centre() const { return (lo + hi) * 0.5; }
  double diagonal() const;
  void extend(const Vec3& p);
  void extend(const Bounds& b);
};

// One undirected edge and the faces that use it. `forward` says whether the face walks it a->b.
struct EdgeUse {
  int face = -1;
  bool forward = true;
};
struct Edge {
  int a = -1;  // a < b
  int b = -1;
  std::vector<EdgeUse> uses;
};

class Polyhedron {
 public:
  std::vector<Vec3> vertices;
  std::vector<Vec3> normals;  // per-vertex normals, referenced by Face::normals
  std::vector<Face> faces;

  std::size_t faceCount() const { return faces.size(); }
  bool hasVertexNormals() const;  // true when every face has per-vertex normals

  // Newell's method: the area vector of face f (its direction the outward normal, its length the
  // face's area).
  Vec3 faceAreaVector(std::size_t f) const;
  Vec3 faceNormal(std::size_t f) const;  // unit; (0,0,0) for a degenerate face
  double faceArea(std::size_t f) const;
  Vec3 faceCentroid(std::size_t f) const;  // area-weighted
  // The plane of face f as (unit normal, d) with normal . x + d = 0 for points on it.
  std::pair<Vec3, double> facePlane(std::size_t f) const;

  double area() const;
  // Signed volume by the divergence theorem; positive for a closed, outward surface.
  double volume() const;
  // The volume centroid of a closed surface (every edge used by two faces) with nonzero
  // volume; otherwise the area-weighted centroid of the faces.
  Vec3 centroid() const;
  Bounds bounds() const;
  // Every undirected edge, sorted by (a, b).
  std::vector<Edge> edges() const;
  // V - E + F (2 for a closed surface of genus 0).
  int eulerCharacteristic() const;

  // The surface under an affine transform: vertices by m, vertex normals by the inverse transpose
  // (renormalised), and every face's winding reversed when det(m) < 0 so the surface stays
  // outward.
  Polyhedron transformed(const glm::dmat4& m) const;
};

}  // namespace surfsup
