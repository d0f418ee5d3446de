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
#include <cstddef>
#include <cstdint>
#include <vector>

#include <check/check.h>

#include "tempus/camera.h"
#include "tempus/raster.h"

namespace tempus {

// The flags byte of one cell and light.
enum RecordFlags : std::uint8_t {
  SF_EXISTS = 1,  // Sf_i <> NIL
  SB_EXISTS = 2,  // Sb_i <> NIL
};

// What marking one point source of one light blocked does to a cell under the union fusion: its
// bit in the cell's word, and its transmission multiplied by the caster's `pass`. The pointers are
// hoisted out of the loops over cells; an empty mark (no union fusion) does nothing.
struct BlockedMark {
  std::uint32_t* bits = nullptr;  // the point source's word of every cell, indexed by cell
  std::uint32_t bit = 0;
  float* transmission = nullptr;  // the point source's transmission of cell 0; cell i at i * n
  std::size_t n = 0;              // the light's point sources
  float pass = 0.0f;

  explicit operator bool() const { return bits != nullptr; }
  // The callers check that `cell` is one of the box's (UnionSets::mark checks the arrays hold
  // every cell).
  void operator()(std::size_t cell) const {
    bits[cell] |= bit;
    if (transmission) transmission[cell * n] *= pass;
  }
};

// The union fusion's sets of one box (docs/figures.md, "The Max rule against the union of blocked
// point sources"): for every cell and light the set of its blocked point sources, as 32-bit words
// (point source k is bit k % 32 of word k / 32), and, when shading per point source or attenuating
// through transparent casters, the fraction of each point source's light that reaches the cell (1
// unblocked, 0 blocked by an opaque caster, the product of transmittances through transparent
// ones).
//
// The words are stored word by word, not cell by cell: a light's word 0 of every cell of the box,
// then its word 1 of every cell, and so on, so that marking one point source over a run of cells
// writes consecutive words. The transmissions are stored cell by cell, a cell's n values side by
// side, as the shading reads them.
class UnionSets {
 public:
  // Sizes the sets for `cells` cells and lights of `points[l]` point sources, none blocked.
  void allocate(const std::vector<int>& points, std::size_t cells, bool withTransmission);
  void clear();
  bool empty() const { return m_words.empty(); }
  std::size_t cells() const { return m_cells; }
  bool hasTransmission() const { return !m_transmission.empty(); }

  // 32-bit words per cell for the light.
  int words(int light) const {
    DCHECK_GE(light, 0);
    DCHECK_LT(light, m_words.size());
    return m_words[std::size_t(light)];
  }
  // Word `word` of the light's blocked sets of every cell, indexed by cell; word w + 1 of a cell
  // lies `cells` words after its word w.
  std::uint32_t* plane(int light, int word) { return m_bits.data() + planeOffset(light, word); }
  const std::uint32_t* plane(int light, int word) const {
    return m_bits.data() + planeOffset(light, word);
  }
  // The light's transmissions, [cell * n + k]; nullptr without them.
  float* transmission(int light) {
    return hasTransmission() ? m_transmission.data() + transmissionOffset(light) : nullptr;
  }
  const float* transmission(int light) const {
    return hasTransmission() ? m_transmission.data() + transmissionOffset(light) : nullptr;
  }
  // The mark of point source `point` of `light`, of `n` point sources, through a caster passing
  // `pass` of its light.
  BlockedMark mark(int light, int point, std::size_t n, float pass) {
    // n point sources take the light's words, and its n transmissions per cell end at the next
    // light's.
    DCHECK_EQ(std::size_t(words(light)), (n + 31) / 32);
    DCHECK_GE(point, 0);
    DCHECK_LT(point, n);
    DCHECK(!hasTransmission() || transmissionOffset(light) + n * m_cells <=
                                     (std::size_t(light) + 1 < m_transmissionOffset.size()
                                          ? m_transmissionOffset[std::size_t(light) + 1]
                                          : m_transmission.size()));
    float* t = transmission(light);
    return BlockedMark{plane(light, point / 32), 1u << (unsigned(point) % 32),
                       t ? t + std::size_t(point) : nullptr, n, pass};
  }
  // The bytes held, for the bench's memory figures.
  std::size_t capacityBytes() const {
    return m_bits.capacity() * sizeof(std::uint32_t) + m_transmission.capacity() * sizeof(float);
  }

 private:
  // Word `word` of the light's sets: inside the light's words, whose last plane ends in m_bits.
  std::size_t planeOffset(int light, int word) const {
    DCHECK_GE(word, 0);
    DCHECK_LT(word, words(light));
    DCHECK_LE(m_bitOffset[std::size_t(light)] + (std::size_t(word) + 1) * m_cells, m_bits.size());
    return m_bitOffset[std::size_t(light)] + std::size_t(word) * m_cells;
  }
  std::size_t transmissionOffset(int light) const {
    DCHECK_GE(light, 0);
    DCHECK_LT(light, m_transmissionOffset.size());
    return m_transmissionOffset[std::size_t(light)];
  }

  std::size_t m_cells = 0;
  std::vector<std::uint32_t> m_bits;
  std::vector<int> m_words;              // per light: words per cell
  std::vector<std::size_t> m_bitOffset;  // per light: offset of its words
  std::vector<float> m_transmission;
  std::vector<std::size_t> m_transmissionOffset;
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
  std::vector<std::uint32_t> sfEpoch;     // the point source that last set Sf_i's level
  std::vector<std::uint32_t> sbEpoch;     // the point source that last set Sb_i's level
  std::vector<std::uint32_t> lightEpoch;  // per light: its current point source's epoch
  std::uint32_t epochCounter = 0;
  std::vector<std::uint32_t> blockedCells;  // cells where both levels are 1 for the current source

  bool sfLevel(int light, std::size_t cell) const {
    return sfEpoch[record(light, cell)] == lightEpoch[std::size_t(light)];
  }
  bool sbLevel(int light, std::size_t cell) const {
    return sbEpoch[record(light, cell)] == lightEpoch[std::size_t(light)];
  }
  // The union fusion's sets of blocked point sources and transmissions (empty under max).
  UnionSets unionSets;
  // Under `volumes counting`: the signed count of volume faces behind each cell for the current
  // (object, point source).
  std::vector<std::int32_t> faceCount;
  // Linear RGB after shading and transparency.
  std::vector<Vec3> intensity;

  int width() const { return rect.x1 - rect.x0; }
  int height() const { return rect.y1 - rect.y0; }
  std::size_t cells() const { return std::size_t(width()) * std::size_t(height()); }
  std::size_t index(int x, int y) const {
    DCHECK_GE(x, rect.x0);
    DCHECK_LT(x, rect.x1);
    DCHECK_GE(y, rect.y0);
    DCHECK_LT(y, rect.y1);
    return std::size_t(y - rect.y0) * std::size_t(width()) + std::size_t(x - rect.x0);
  }
  std::size_t record(int light, std::size_t cell) const {
    DCHECK_GE(light, 0);
    DCHECK_LT(light, lights);
    DCHECK_LT(cell, cells());
    return std::size_t(light) * cells() + cell;
  }
  bool covered(std::size_t cell) const { return object[cell] >= 0; }

  // Word `word` of the cell's blocked set for the light: point sources 32 * word to 32 * word + 31.
  std::uint32_t blockedWord(int light, std::size_t cell, int word) const {
    return unionSets.plane(light, word)[cell];
  }
  // Whether the union fusion found point source `point` of the light blocked at the cell.
  bool blocked(int light, std::size_t cell, int point) const {
    return (blockedWord(light, cell, point / 32) >> (unsigned(point) % 32)) & 1u;
  }

  // Sizes every array for the box and `lightCount` lights and clears it: no object, no records.
  // P, N and the intensity are sized only: resolveCells writes P and N of every cell and shadeBox
  // its intensity, before any stage reads them.
  void allocate(const PixelRect& r, int lightCount);
};

}  // namespace tempus
