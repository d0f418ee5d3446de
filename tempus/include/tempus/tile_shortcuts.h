#pragma once
// The shortcuts of step (4) over tiles of a buffer box (docs/renderer.md, "Shadows: the paper's
// pseudo-code"): where a tile's cells all lie inside a convex shadow volume, or all outside it,
// the volume's faces need not be rasterized there, since they would give every cell of the tile
// the same levels. Each
// test works on the centres of the tile's corner pixels and on the range of its cells' inverse
// depths, and says "inside" or "outside" only when the faces would say so for every cell (a plane's
// extremes over a rectangle are at its corners; a cell on a face counts as outside).
#include <cstdint>
#include <vector>

#include <check/check.h>

#include "tempus/buffer_box.h"
#include "tempus/frame_geometry.h"
#include "tempus/lanes.h"
#include "tempus/raster.h"

namespace tempus {

// Tiles of TILE x TILE pixels, from the box's top left corner.
inline constexpr int TILE_SHIFT = 3;
inline constexpr int TILE = 1 << TILE_SHIFT;

// Whether every surface cell of the pixels `r` lies inside the convex volume (`wMin`..`wMax` the
// range of the cells' inverse depths): `r` lies within the outline of the volume's projection and
// every cell's depth between its front and back faces over `r`. Then every cell gets both levels,
// as the faces would give them (blockRect).
bool volumeHoldsRect(const VolumeOnScreen& vol, const PixelRect& r, double wMin, double wMax);

enum class TileClass { Inside, Outside, Boundary };

// Where the cells of tile `r` (inverse depths `wMin`..`wMax`) lie with respect to the convex
// volume: all inside it; all outside it (the tile lies beyond the outline of its projection, or
// every cell lies in front of every front face or behind every back face that reaches the tile, so
// no cell gets both levels); or neither, when only the faces can tell.
TileClass classifyTile(const VolumeOnScreen& vol, const PixelRect& r, double wMin, double wMax);

// classifyTile for the tiles of one box against one volume at a time, with the same answer for
// every tile. The parts of each outline line's value and of each face's depth that depend only on
// a tile's column of corners (l.x px; a px) or only on its row (l.y py; b py + c) are computed
// once per column or row; a tile's four corner centres are the four lanes of one vector, each
// lane the scalar's expression in the scalar's order, (l.x px + l.y py) + l.z and a px + (b py +
// c), so every value, and so every comparison, is the scalar's bit for bit. The faces whose
// bounds miss a tile are known per column and row of tiles, and so are the lines that have a
// whole row of tiles beyond them, or inside them (tile_shortcuts.cpp says why that settles each
// tile of the row as the tile's own corners would).
class TileClassifier {
 public:
  // Prepares the tests of `vol` over the tiles (tx, ty) of `box` with tx0 <= tx < tx1 and
  // ty0 <= ty < ty1 (the tiles of `tiles`).
  void prepare(const VolumeOnScreen& vol, const BufferBox& box, int tx0, int ty0, int tx1, int ty1);
  // classifyTile(vol, tile rect, wMin, wMax) for a prepared tile.
  TileClass classify(int tx, int ty, double wMin, double wMax) const;

 private:
  struct Face {
    int x0, x1, y0, y1;    // the tiles its bounds reach: x0 <= tx < x1, y0 <= ty < y1
    std::size_t col, row;  // its first column and row vectors
    bool front;
  };
  int m_tx0 = 0, m_ty0 = 0, m_across = 0, m_down = 0;
  std::size_t m_lines = 0;
  // Per line, then per face reaching a tile: a vector per column of tiles (left corners in lanes
  // 0 and 1, right in 2 and 3) and one per row (top in lanes 0 and 2, bottom in 1 and 3).
  std::vector<lanes::F64x4> m_col, m_row;
  std::vector<double> m_lineZ;
  std::vector<lanes::F64x4> m_cx, m_cy;  // the corner centres of the columns and rows of tiles
  // Per row of tiles: whether a line has the whole row beyond it, and the lines (bit i for line
  // i) that do not have the whole row inside them; only with 64 lines or fewer.
  bool m_strips = false;
  std::vector<std::uint8_t> m_rowFar;
  std::vector<std::uint64_t> m_rowMixed;
  std::vector<Face> m_faces;
};

// The depth ranges of the surface cells of a box and of each of its tiles.
struct TileStats {
  int across = 0, down = 0;
  std::vector<double> wMin, wMax;     // per tile; wMin > wMax: no surface cell in the tile
  double boxMin = 0.0, boxMax = 0.0;  // over the whole box
  std::vector<std::uint8_t> chosen;   // per tile: to be rasterized
  TileClassifier classifier;          // its storage reused from volume to volume

  // Tile (tx, ty), index ty * across + tx.
  std::size_t index(int tx, int ty) const {
    DCHECK_GE(tx, 0);
    DCHECK_LT(tx, across);
    DCHECK_GE(ty, 0);
    DCHECK_LT(ty, down);
    return std::size_t(ty * across + tx);
  }
  PixelRect rect(const BufferBox& box, int tx, int ty) const {
    DCHECK_LT(index(tx, ty), wMin.size());
    return PixelRect{box.rect.x0 + tx * TILE, box.rect.y0 + ty * TILE,
                     std::min(box.rect.x1, box.rect.x0 + (tx + 1) * TILE),
                     std::min(box.rect.y1, box.rect.y0 + (ty + 1) * TILE)};
  }
};

// The depth ranges of the box's surface cells, those of object `exclude` left out (the caster,
// which decides its own cells; -1 leaves none out). Nothing is chosen.
TileStats tileStats(const BufferBox& box, int exclude);

// The rows of tiles with a chosen tile, each from its first chosen tile to its last, top to bottom,
// into `bands` (its storage reused from call to call).
void chosenBands(const BufferBox& box, const TileStats& tiles, std::vector<PixelRect>& bands);

}  // namespace tempus
