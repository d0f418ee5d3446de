#pragma once
// The modified depth buffer of one buffer box.
//
// Sources: the paper, "A Modified Depth-Buffer": "Each cell in the two-dimensional array represents
// a visible point that is described by a record. In addition to the standard z value, the
// following information is included in the record: an object pointer, the calculated normal, and
// two pointers (Sf, Sb) for shadows", with "at most one record per light source maintained in each
// Sf or Sb list"; Sb records hold a point source level, Sf records also an object level and a
// darkness level. The screen "is divided into multiple buffer boxes (e.g. ... 64x64)" to overcome
// memory limits, so a buffer is allocated per box in flight, never per frame.
//
// The records are stored as arrays per box and per light (docs/renderer.md, "The modified depth
// buffer"): a flags byte says whether the cell's Sf_i and Sb_i records exist; the Sf_i object and
// darkness levels are counters beside it. A point source level is held as the number (the epoch) of
// the point source that last set it: the level is 1 exactly when that is the light's current point
// source, so resetting every cell's level for a new point source is one increment.
#include <cstdint>
#include <vector>

#include "tempus/camera.h"
#include "tempus/raster.h"

namespace tempus {

// The flags byte of one cell and light.
enum RecordFlags : std::uint8_t {
  SF_EXISTS = 1,  // Sf_i <> NIL
  SB_EXISTS = 2,  // Sb_i <> NIL
};

struct BufferBox {
  PixelRect rect;  // the box on the screen, in global pixel coordinates
  int lights = 0;
  // Keep the records exactly as the paper's steps leave them (point source levels, Sf/Sb
  // existence everywhere), for the inspector; otherwise the shadow pass may take shortcuts that
  // give the same darkness levels but not every point source level.
  bool exactRecords = false;

  // Written while tiling: the inverse depth (0 where nothing was tiled), the object and its face.
  std::vector<double> w;
  std::vector<int> object;
  std::vector<int> face;
  // Resolved after tiling: the world point at the pixel centre and the (interpolated) normal.
  std::vector<Vec3> P;
  std::vector<Vec3> N;
  // Shadow records, [light * cells + cell].
  std::vector<std::uint8_t> flags;
  std::vector<std::uint32_t> objectLevel;
  std::vector<std::uint32_t> darkness;
  std::vector<std::uint32_t> sfEpoch;  // the point source that last set Sf_i's level
  std::vector<std::uint32_t> sbEpoch;  // the point source that last set Sb_i's level
  std::vector<std::uint32_t> lightEpoch;  // per light: its current point source's epoch
  std::uint32_t epochCounter = 0;
  std::vector<std::uint32_t> blockedCells;  // cells where both levels are 1 for the current source

  bool sfLevel(int light, std::size_t cell) const {
    return sfEpoch[record(light, cell)] == lightEpoch[std::size_t(light)];
  }
  bool sbLevel(int light, std::size_t cell) const {
    return sbEpoch[record(light, cell)] == lightEpoch[std::size_t(light)];
  }
  // Blocked point sources under the union fusion: point source k of a light is bit k % 32 of the
  // cell's word k / 32. The words are stored word by word, not cell by cell: a light's word 0 of
  // every cell of the box, then its word 1 of every cell, and so on,
  // [bitOffset[light] + word * cells + cell], so that marking one point source over a run of cells
  // writes consecutive words. Read them through blocked(), blockedWord() and blockedPlane().
  std::vector<std::uint32_t> blockedBits;
  std::vector<int> bitWords;  // per light: 32-bit words per cell
  std::vector<std::size_t> bitOffset;  // per light: offset of its words
  // Per point source, the fraction of its light that reaches the cell (1 unblocked, 0 blocked by an
  // opaque caster, the product of transmittances through transparent ones), kept under the union
  // fusion when shading per point source or attenuating through transparent casters:
  // [transmissionOffset[light] + cell * n + k].
  std::vector<float> transmission;
  std::vector<std::size_t> transmissionOffset;
  // Under `volumes counting`: the signed count of volume faces behind each cell for the current
  // (object, point source).
  std::vector<std::int32_t> faceCount;
  // Linear RGB after shading and transparency.
  std::vector<Vec3> intensity;

  int width() const { return rect.x1 - rect.x0; }
  int height() const { return rect.y1 - rect.y0; }
  std::size_t cells() const { return std::size_t(width()) * std::size_t(height()); }
  std::size_t index(int x, int y) const {
    return std::size_t(y - rect.y0) * std::size_t(width()) + std::size_t(x - rect.x0);
  }
  std::size_t record(int light, std::size_t cell) const { return std::size_t(light) * cells() + cell; }
  bool covered(std::size_t cell) const { return object[cell] >= 0; }

  // Word `word` of the light's blocked sets of every cell of the box, indexed by cell.
  std::uint32_t* blockedPlane(int light, int word) {
    return blockedBits.data() + bitOffset[std::size_t(light)] + std::size_t(word) * cells();
  }
  const std::uint32_t* blockedPlane(int light, int word) const {
    return blockedBits.data() + bitOffset[std::size_t(light)] + std::size_t(word) * cells();
  }
  // Word `word` of the cell's blocked set for the light: point sources 32 * word to 32 * word + 31.
  std::uint32_t blockedWord(int light, std::size_t cell, int word) const { return blockedPlane(light, word)[cell]; }
  // Whether the union fusion found point source `point` of the light blocked at the cell.
  bool blocked(int light, std::size_t cell, int point) const {
    return (blockedWord(light, cell, point / 32) >> (unsigned(point) % 32)) & 1u;
  }

  // Sizes every array for the box and `lightCount` lights and clears it: no object, no records.
  void allocate(const PixelRect& r, int lightCount);
};

}  // namespace tempus
