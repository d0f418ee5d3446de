#include "tempus/tile_shortcuts.h"

#include <algorithm>
#include <cmath>

#include "tempus/shadows.h"

namespace tempus {

bool volumeHoldsRect(const VolumeOnScreen& vol, const PixelRect& r, double wMin, double wMax) {
  const double cx[2] = {r.x0 + 0.5, r.x1 - 0.5}, cy[2] = {r.y0 + 0.5, r.y1 - 0.5};
  for (double px : cx)
    for (double py : cy)
      if (!vol.holds(px, py, 1e-6)) return false;
  for (const VolumeFace& f : vol.faces) {
    // Only a face that reaches `r` can be the one in front of or behind one of its cells.
    if (f.poly.bounds.intersect(r).empty()) continue;
    for (double px : cx) {
      for (double py : cy) {
        const double w = f.poly.depth.at(px, py);
        if (f.front ? !(w > wMax + SHADOW_DEPTH_TOLERANCE * wMax)
                    : !(w < wMin - SHADOW_DEPTH_TOLERANCE * wMin)) {
          return false;
        }
      }
    }
  }
  return true;
}

TileClass classifyTile(const VolumeOnScreen& vol, const PixelRect& r, double wMin, double wMax) {
  const double cx[2] = {r.x0 + 0.5, r.x1 - 0.5}, cy[2] = {r.y0 + 0.5, r.y1 - 0.5};
  bool inside = !vol.outline.empty();
  for (const glm::dvec3& l : vol.outline) {
    int in = 0;
    for (double px : cx)
      for (double py : cy) in += l.x * px + l.y * py + l.z > 1e-6;
    if (in == 0) {
      // Every corner centre beyond one line: check none is within the margin of it.
      bool far = true;
      for (double px : cx)
        for (double py : cy) far &= l.x * px + l.y * py + l.z < -1e-6;
      if (far) return TileClass::Outside;
    }
    inside &= in == 4;
  }
  double frontMax = 0.0, backMin = INFINITY;
  bool frontAllNearer = true, backAllFarther = true;
  for (const VolumeFace& f : vol.faces) {
    if (f.poly.bounds.intersect(r).empty()) continue;
    for (double px : cx) {
      for (double py : cy) {
        const double w = f.poly.depth.at(px, py);
        if (f.front) {
          frontMax = std::max(frontMax, w);
          frontAllNearer &= w > wMax + SHADOW_DEPTH_TOLERANCE * wMax;
        } else {
          backMin = std::min(backMin, w);
          backAllFarther &= w < wMin - SHADOW_DEPTH_TOLERANCE * wMin;
        }
      }
    }
  }
  if (inside && frontAllNearer && backAllFarther) return TileClass::Inside;
  // No front face nearer than any cell (no Sf level) or no back face farther (no Sb level).
  if (frontMax <= wMin + SHADOW_DEPTH_TOLERANCE * wMin) return TileClass::Outside;
  if (backMin >= wMax - SHADOW_DEPTH_TOLERANCE * wMax) return TileClass::Outside;
  return TileClass::Boundary;
}

TileStats tileStats(const BufferBox& box, int exclude) {
  TileStats t;
  t.across = (box.width() + TILE - 1) / TILE;
  t.down = (box.height() + TILE - 1) / TILE;
  t.wMin.assign(std::size_t(t.across * t.down), INFINITY);
  t.wMax.assign(std::size_t(t.across * t.down), 0.0);
  t.chosen.assign(std::size_t(t.across * t.down), 0);
  for (int y = box.rect.y0; y < box.rect.y1; ++y) {
    for (int x = box.rect.x0; x < box.rect.x1; ++x) {
      const std::size_t i = box.index(x, y);
      if (box.object[i] < 0 || box.object[i] == exclude) continue;
      const std::size_t k = std::size_t(((y - box.rect.y0) >> TILE_SHIFT) * t.across +
                                        ((x - box.rect.x0) >> TILE_SHIFT));
      DCHECK_LT(k, t.wMin.size());
      t.wMin[k] = std::min(t.wMin[k], box.w[i]);
      t.wMax[k] = std::max(t.wMax[k], box.w[i]);
    }
  }
  t.boxMin = INFINITY;
  t.boxMax = 0.0;
  for (std::size_t k = 0; k < t.wMin.size(); ++k) {
    t.boxMin = std::min(t.boxMin, t.wMin[k]);
    t.boxMax = std::max(t.boxMax, t.wMax[k]);
  }
  return t;
}

void chosenBands(const BufferBox& box, const TileStats& tiles, std::vector<PixelRect>& bands) {
  bands.clear();
  for (int ty = 0; ty < tiles.down; ++ty) {
    DCHECK_LT(tiles.index(tiles.across - 1, ty), tiles.chosen.size());
    const std::uint8_t* row = tiles.chosen.data() + std::size_t(ty * tiles.across);
    int first = 0, last = tiles.across - 1;
    while (first <= last && !row[first]) ++first;
    while (last >= first && !row[last]) --last;
    if (first > last) continue;
    const PixelRect a = tiles.rect(box, first, ty), b = tiles.rect(box, last, ty);
    bands.push_back(PixelRect{a.x0, a.y0, b.x1, b.y1});
  }
}

}  // namespace tempus
