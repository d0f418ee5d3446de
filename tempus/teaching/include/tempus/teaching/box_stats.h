#pragma once
// The work the paper's algorithm does for one buffer box and for the frame, counted operation by
// operation, for the cost model of the 1984 machine (vax_model.h).
//
// Models: the per-box loop of the paper's "Mathematical Model Of The Penumbra Effect" as the
// pseudo-code states it, not as this re-creation runs it: every (polygon, pixel centre) the tiler
// tests, every (shadow face, pixel centre) the shadow pass tests, every Sf and Sb record created,
// every cell reset and scanned per point source, every cell shaded.
// Sources: the paper, "A Modified Depth-Buffer" and the pseudo-code ("Rendering:").
// Not emulated: this program's short cuts (spans settled at their ends, tiles wholly inside a
// volume, the caster's own cells from per-face counts) are not counted as savings: the counts
// are what the 1984 loops visit, computed from the frame's geometry with the same fill rule, so
// they do not depend on how the box was actually computed.
//
// The counts are functions of the scene, the box and the finished box's records only: the same
// for any thread count.
#include <cstdint>

#include "tempus/buffer_box.h"
#include "tempus/frame_geometry.h"
#include "tempus/raster.h"
#include "tempus/scene.h"

namespace tempus {

struct BoxStats {
  std::uint64_t cells = 0;             // the box's cells
  std::uint64_t visibleCells = 0;      // cells where a surface was tiled
  std::uint64_t polygons = 0;          // polygons (convex pieces) that cover a centre of the box
  std::uint64_t tiledFragments = 0;    // (polygon, pixel centre) depth tests while tiling
  std::uint64_t casters = 0;           // casters processed over the box (steps 1 and 6 each)
  std::uint64_t pointSources = 0;      // (caster, point source) pairs over all lights
  std::uint64_t volumes = 0;           // of those, the volumes that cover a centre of the box
  std::uint64_t shadowFaces = 0;       // their faces that cover a centre of the box
  std::uint64_t shadowFragments = 0;   // (shadow face, pixel centre) depth tests (step 4)
  std::uint64_t sfRecords = 0;         // Sf records created, at most one per cell and light
  std::uint64_t sbRecords = 0;         // Sb records created
  std::uint64_t lightTerms = 0;        // (shaded cell, light) terms of the shading sum
  std::uint64_t distanceTerms = 0;     // of those, from lights not at infinity (need d)
  std::uint64_t specularTerms = 0;     // of those, on materials with a specular term (W > 0)
  std::uint64_t transparentCells = 0;  // cells where a transparent object was composited
  std::uint64_t words = 0;             // the box's command words to the display (set by the host)
};

// The counts for one finished box. Its Sf and Sb records must be the paper's, as a render with
// RenderOptions::exactRecords leaves them (the default short cuts may leave out records that
// change no darkness level).
BoxStats countBoxOperations(const Scene& scene, const FrameGeometry& geometry,
                            const BufferBox& box);

// The number of pixel centres of `clip` the polygon owns: what rasterize() would visit.
std::uint64_t coveredCentres(const ScreenPolygon& poly, const PixelRect& clip);

// The work done once per frame before the first box: projecting the objects, classifying every
// caster's faces for every point source, and building and projecting every shadow volume.
struct FrameStats {
  std::uint64_t vertices = 0;     // drawn objects' vertices transformed and projected
  std::uint64_t polygons = 0;     // drawn faces' convex pieces set up for tiling
  std::uint64_t faceTests = 0;    // (caster face, point source) lit-or-dark plane tests
  std::uint64_t volumes = 0;      // shadow volumes built
  std::uint64_t volumeFaces = 0;  // their faces after clipping
  std::uint64_t volumeEdges = 0;  // the edges of those faces (each face's vertex count)
};

FrameStats countFrameOperations(const Scene& scene, const FrameGeometry& geometry);

}  // namespace tempus
