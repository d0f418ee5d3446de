#pragma once
// The paper's shadow algorithm, step by step, over one buffer box.
//
// Sources: the paper, "Mathematical Model Of The Penumbra Effect", its Pascal pseudo-code
// ("Rendering:"), and docs/renderer.md, "The shadow volume of one (object, point source)" steps 4
// and 5. The steps, with the paper's names:
//   for each object o (every caster, whether or not visible in the box or the frame)
//     (1) resetObjectLevels: "Reset object level of all Sf/Sb for all light sources"
//     for each light source i, for each point source ps in light source i
//       (2) resetPointSourceLevels: "Reset point source level of all Sf/Sb for light source i"
//       (3) the silhouette of o seen by ps and its shadow volume (shadow_volume.h, built once per
//           frame in frame_geometry.h)
//       (4) renderShadowFace, for each face in the shadow volume and every pixel it covers:
//           a front face nearer than the pixel (Z_sf < Z_pixel) sets the point source level of
//           Sf_i, a back face farther (Z_sb > Z_pixel) that of Sb_i, creating the record with
//           point source level 1, object level 0, darkness level 0 when there is none
//       (5) updateObjectLevels: where both point source levels are 1, increment the object level
//           of Sf_i
//     (6) updateDarknessLevels: "Darkness level of light source i = Max(Darkness level of light
//         source i, Object level of light source i)"
//
// Where the paper is silent (docs/renderer.md, "The shadow volume of one (object, point source)"):
// a cell lying on a shadow face, within a relative inverse-depth tolerance of
// SHADOW_DEPTH_TOLERANCE, counts as outside it; the caster's own cells are decided by their face's
// orientation to ps (dark faces in shadow, lit faces not), which is what exact arithmetic gives for
// a convex closed caster and avoids ties between its lit faces and the near cap lying on them;
// cells where nothing was tiled get no records.
//
// Work is kept to the cells a volume can reach: a point source level is the epoch of the point
// source that set it, so step (2) is one increment; the back faces, which come after the front
// faces, note the cells where both levels are 1, so step (5) visits only those; and the caster's
// own cells, whose levels depend only on their faces, take their object levels once per light
// (updateCasterCells) from the frame's count of the point sources each face is turned from.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "tempus/buffer_box.h"
#include "tempus/frame_geometry.h"
#include "tempus/scene.h"

namespace tempus {

// |w_face - w_cell| <= SHADOW_DEPTH_TOLERANCE * w_cell: the cell is on the face, so outside.
inline constexpr double SHADOW_DEPTH_TOLERANCE = 1e-9;

// Step (1), over the whole box, all lights.
void resetObjectLevels(BufferBox& box);
// Step (2) for light `light`: every cell's point source levels become 0. Under `volumes counting`
// the signed face counts over `area` are cleared too.
void resetPointSourceLevels(BufferBox& box, int light, const PixelRect& area);
// Step (4) for one face of the volume of (caster, point source) of `light`. Under `volumes
// counting` it counts the face instead where it lies behind the cell (shadow_surface.h).
// With `tiles`, only the chosen tiles of the box are visited; with `clip`, only the pixels of
// the box within it.
void renderShadowFace(BufferBox& box, int light, const VolumeFace& face, int caster,
                      VolumeMode mode = VolumeMode::Paper, const TileMask* tiles = nullptr,
                      const PixelRect* clip = nullptr);
// Steps (4) and (5) at once for the surface cells of `rect` (but the caster's) when the volume is
// known to hold them all (tile_shortcuts.h): both records, and the object level raised, as the
// faces and step (5) would leave them (under the union fusion, the point source's mark too).
void blockRect(BufferBox& box, const Scene& scene, int light, int caster, int point,
               const PixelRect& rect);
// Step (5) for every cell but the caster's own. Under the union fusion the point source's bit is
// also set where it is blocked, and with `transparent-shadows attenuate` its transmission is
// multiplied by the caster's transmittance.
void updateObjectLevels(BufferBox& box, const Scene& scene, int light, const PixelRect& area,
                        int caster, int pointIndex);
// Step (5) for the caster's own cells, once for all of the light's point sources.
void updateCasterCells(BufferBox& box, const Scene& scene, const FrameGeometry& geometry,
                       std::size_t casterIndex, int light, const std::vector<std::uint32_t>& cells);
// Step (5) for the caster's own cells under `terminator smooth`: a cell of a face with vertex
// normals is in shadow from the point sources its interpolated normal is turned from
// (smoothCellLit), every other cell as updateCasterCells decides.
void smoothTerminatorCells(BufferBox& box, const Scene& scene, const FrameGeometry& geometry,
                           std::size_t casterIndex, int light,
                           const std::vector<std::uint32_t>& cells);
// Whether the normal N at P faces point source `point` of the light (N . L > 0).
bool smoothCellLit(const Vec3& P, const Vec3& N, const SceneLight& light, int point);
// Step (6), over the whole box, all lights (union: darkness = number of blocked point sources).
void updateDarknessLevels(BufferBox& box, const Scene& scene);

// Observes each step for one cell (tempus inspect --trace); every hook is optional.
struct ShadowTrace {
  int x = -1, y = -1;  // the cell observed
  virtual ~ShadowTrace() = default;
  virtual void beginObject(int /*caster*/) {}
  virtual void shadowFace(int /*light*/, int /*point*/, const VolumeFace& /*face*/, bool /*setSf*/,
                          bool /*setSb*/) {}
  virtual void pointSourceDone(int /*light*/, int /*point*/, bool /*blocked*/) {}
  virtual void objectDone(int /*caster*/, const std::vector<std::uint32_t>& /*objectLevel*/,
                          const std::vector<std::uint32_t>& /*darkness*/) {}
};

// Steps (1) to (6) for every caster over the box (nothing when shadows are off).
void shadowBox(BufferBox& box, const Scene& scene, const FrameGeometry& geometry,
               ShadowTrace* trace = nullptr);

}  // namespace tempus
