#pragma once
// The shadow volume of one (object, point source).
//
// Models: Crow's shadow volume ("Shadow Algorithms for Computer Graphics", 1977) as the paper uses
// it: "the shadow surface is given by planes defined by the silhouette edges of the object and the
// light source position".
// Sources: the paper, "Shadow Computation By Superposition" ("each point source in the set 'sees'
// a different silhouette and a different shadow volume is generated from each silhouette");
// docs/renderer.md, "The shadow volume of one (object, point source)", steps 1 to 3 and 6.
//
// For a convex closed caster O and a point source p outside it the volume is the set of points x
// whose segment to p crosses O, beyond O's lit faces: the intersection of the half-spaces behind
// the planes through p and each silhouette edge (the extruded quads) and behind O's lit faces (the
// near cap), bounded by the scene's enlarged bounding box (the far cap) and then by the near plane
// (which adds a cap there). It is built by clipping the box by those planes, so it is convex,
// closed and outward by construction.
#include <utility>
#include <vector>

#include "tempus/convex_solid.h"
#include "tempus/scene.h"

namespace tempus {

// What made each face of a volume (ConvexSolid::Face::tag).
enum ShadowFaceKind : int {
  FACE_FAR_CAP = 0,  // the scene's enlarged bounding box
  FACE_NEAR_PLANE = 1,
  FACE_SIDE = 2,      // an extruded silhouette edge
  FACE_NEAR_CAP = 3,  // a lit face of the caster
};

// Where the point source is: a position, or a direction the rays travel (a source at infinity).
struct PointSource {
  Vec3 position{0.0};
  Vec3 direction{0.0};
  bool atInfinity = false;
};

// Step 1: O's faces classified by a plane test: lit when p is strictly in front of the face's
// plane (for a source at infinity, when the face's normal points against the rays); N.L = 0 counts
// as dark, the paper's "acute angle".
std::vector<bool> classifyLitFaces(const SceneObject& object, const PointSource& source);

// Step 2: the silhouette, the edges between lit and dark faces, each as (a, b) in the order the lit
// face walks it.
std::vector<std::pair<int, int>> silhouetteEdges(const SceneObject& object,
                                                 const std::vector<bool>& lit);

struct ShadowVolume {
  ConvexSolid solid;      // empty when nothing of it lies in front of the near plane
  std::vector<bool> lit;  // O's faces lit by this point source
  int silhouetteEdgeCount = 0;
};

// Step 3: the closed volume, clipped by `bounds` (the scene's enlarged bounding box) and by the
// camera's near plane. Tolerances are relative to the bounds' diagonal.
ShadowVolume buildShadowVolume(const SceneObject& object, const PointSource& source,
                               const surfsup::Bounds& bounds, const Camera& camera);

// The scene's bounding box enlarged a little, the far cap of every volume.
surfsup::Bounds volumeBounds(const Scene& scene);

}  // namespace tempus
