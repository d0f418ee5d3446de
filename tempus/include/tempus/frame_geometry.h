#pragma once
// Everything a frame computes once before its boxes: the scene's polygons projected to the screen
// for tiling, and the shadow volume of every (caster, light, point source), built in world space,
// clipped as solids, projected and bounded on the screen (docs/architecture.md, "One render, end to
// end", step 3). Boxes only read it, so they can be rendered in any order and on any thread.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <check/check.h>

#include "tempus/raster.h"
#include "tempus/scene.h"
#include "tempus/shadow_volume.h"

namespace tempus {

// One convex piece of a visible face (non-convex faces are split into triangles).
struct TilePolygon {
  ScreenPolygon poly;
  int object = -1;
  int face = -1;
};

// One face of a shadow volume on the screen.
struct VolumeFace {
  ScreenPolygon poly;
  bool front = false;  // its outward normal points toward the eye
  int kind = 0;        // ShadowFaceKind
};

struct VolumeOnScreen {
  int object = -1, light = -1, point = -1;
  std::vector<VolumeFace> faces;
  PixelRect bounds;       // the pixels its faces may cover
  std::vector<bool> lit;  // the caster's faces lit from this point source
  // The outline of its projection (convex), as lines a x + b y + c, positive inside and scaled to
  // pixels: a point more than a small margin inside every line is inside the projection.
  std::vector<glm::dvec3> outline;
  bool holds(double px, double py, double margin) const {
    if (outline.empty()) return false;
    for (const glm::dvec3& l : outline) {
      if (!(l.x * px + l.y * py + l.z > margin)) return false;
    }
    return true;
  }
};

// For one caster and light: how many of the light's point sources each of the caster's faces is
// turned from, and (for the union fusion) which, as 32-bit words per face.
struct CasterFaces {
  std::vector<std::uint32_t> darkCount;
  std::vector<std::uint32_t> darkBits;  // face * words + k
  int words = 0;
};

struct FrameGeometry {
  std::vector<TilePolygon> opaque;  // every opaque drawn object's visible faces, in scene order
  // The transparent objects, farthest first, each with its visible faces.
  std::vector<int> transparentOrder;
  std::vector<std::vector<TilePolygon>> transparent;
  std::vector<PixelRect> objectBounds;  // per object: the pixels its drawn faces may cover
  // The casters, in scene order, and for each caster, light and point source its volume:
  // volumes[volumeIndex(c, light, point)].
  std::vector<int> casters;
  std::vector<std::size_t> lightOffset;  // per light: offset of its first point in a caster's run
  std::size_t pointsPerCaster = 0;       // the total number of point sources over all lights
  std::vector<VolumeOnScreen> volumes;   // each with its front faces first
  std::vector<CasterFaces> casterFaces;  // [caster * lights + light]
  std::vector<ShadowVolume> solids;      // the world-space volumes, kept when asked (inspection)

  std::size_t volumeIndex(std::size_t caster, int light, int point) const {
    DCHECK_LT(caster, casters.size());
    DCHECK_GE(light, 0);
    DCHECK_LT(light, lightOffset.size());
    DCHECK_GE(point, 0);
    DCHECK_LT(lightOffset[std::size_t(light)] + std::size_t(point), pointsPerCaster);
    return caster * pointsPerCaster + lightOffset[std::size_t(light)] + std::size_t(point);
  }
};

struct FrameOptions {
  bool keepSolids = false;
};

FrameGeometry prepareFrame(const Scene& scene, const FrameOptions& options = {});

}  // namespace tempus
