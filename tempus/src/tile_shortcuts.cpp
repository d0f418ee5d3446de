#include "tempus/tile_shortcuts.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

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

namespace {

using lanes::F64x4;
using lanes::I64x4;
typedef std::int32_t I32x4 __attribute__((vector_size(4 * sizeof(std::int32_t))));

// Whether every lane of a comparison's mask is set.
bool allLanes(I64x4 m) {
#if defined(__AVX__)
  return __builtin_ia32_movmskpd256(F64x4(m)) == 0xf;
#else
  return (m[0] & m[1] & m[2] & m[3]) != 0;
#endif
}

// std::max(m, w) and std::min(m, w) lane by lane: w only where it compares greater (less), so a
// NaN is passed over as the scalar passes it over.
F64x4 maxOf(F64x4 m, F64x4 w) { return lanes::select(m < w, w, m); }
F64x4 minOf(F64x4 m, F64x4 w) { return lanes::select(w < m, w, m); }

// The corner centres of the tiles' columns (rows) t0 <= t < t1, one vector per column (row):
// the first (left or top) centre in lanes 0 and 1 and the last in 2 and 3 for a column, in lanes
// 0 and 2 and in 1 and 3 for a row, the lanes of TileClassifier's column and row vectors.
void tileCorners(int origin, int end, int t0, int t1, bool column, std::vector<F64x4>& out) {
  out.clear();
  for (int t = t0; t < t1; ++t) {
    const double first = origin + t * TILE + 0.5;
    const double last = std::min(end, origin + (t + 1) * TILE) - 0.5;
    out.push_back(column ? F64x4{first, first, last, last} : F64x4{first, last, first, last});
  }
}

// The first and one past the last of the tiles t0 <= t < t1 whose extent along one axis,
// [origin + t TILE, min(end, origin + (t + 1) TILE)) as in TileStats::rect, meets [b0, b1):
// origin + t TILE < b1, that is t <= floor((b1 - origin - 1) / TILE), and b0 < origin + (t + 1)
// TILE, that is t >= floor((b0 - origin) / TILE), and b0 < end (every tile starts before end).
void reach(int b0, int b1, int origin, int end, int t0, int t1, int& r0, int& r1) {
  r0 = r1 = t0;
  if (b0 >= b1 || b0 >= end) return;
  const std::int64_t first = (std::int64_t(b0) - origin) >> TILE_SHIFT;
  const std::int64_t last = (std::int64_t(b1) - origin - 1) >> TILE_SHIFT;
  r0 = int(std::max<std::int64_t>(t0, first));
  r1 = int(std::min<std::int64_t>(t1, last + 1));
  if (r1 < r0) r1 = r0;
}

}  // namespace

void TileClassifier::prepare(const VolumeOnScreen& vol, const BufferBox& box, int tx0, int ty0,
                             int tx1, int ty1) {
  DCHECK_LE(tx0, tx1);
  DCHECK_LE(ty0, ty1);
  m_tx0 = tx0;
  m_ty0 = ty0;
  m_across = tx1 - tx0;
  m_down = ty1 - ty0;
  m_lines = vol.outline.size();
  tileCorners(box.rect.x0, box.rect.x1, tx0, tx1, true, m_cx);
  tileCorners(box.rect.y0, box.rect.y1, ty0, ty1, false, m_cy);
  const F64x4* cx = m_cx.data();
  const F64x4* cy = m_cy.data();
  const std::size_t across = std::size_t(m_across), down = std::size_t(m_down);
  m_col.resize((m_lines + vol.faces.size()) * across);
  m_row.resize((m_lines + vol.faces.size()) * down);
  m_lineZ.resize(m_lines);
  for (std::size_t i = 0; i < m_lines; ++i) {
    const glm::dvec3& l = vol.outline[i];
    const F64x4 lx = lanes::splat(l.x), ly = lanes::splat(l.y);
    for (std::size_t t = 0; t < across; ++t) m_col[i * across + t] = lx * cx[t];
    for (std::size_t t = 0; t < down; ++t) m_row[i * down + t] = ly * cy[t];
    m_lineZ[i] = l.z;
  }
  // Each line against each row of tiles as one strip, by the strip's corner centres: the value
  // at a centre is monotonic in px and in py (each product, sum and rounding is), so every tile
  // corner of the strip, lying between the strip's corners, has a value between the least and the
  // greatest of theirs. Beyond the margin at all four: so is every tile corner of the strip, and
  // its tiles are outside; inside it at all four: so is every tile corner, and the line need not
  // be tested for its tiles. (Columns as strips too cost more to prepare than they saved.)
  m_strips = m_lines <= 64 && m_across > 0;
  m_rowFar.assign(down, 0);
  m_rowMixed.assign(down, 0);
  for (std::size_t i = 0; m_strips && i < m_lines; ++i) {
    const F64x4 z = lanes::splat(m_lineZ[i]);
    const double left = m_col[i * across][0], right = m_col[i * across + across - 1][2];
    for (std::size_t t = 0; t < down; ++t) {
      const F64x4 v = (F64x4{left, left, right, right} + m_row[i * down + t]) + z;
      m_rowFar[t] |= allLanes(v < -1e-6);
      if (!allLanes(v > 1e-6)) m_rowMixed[t] |= std::uint64_t(1) << i;
    }
  }
  m_faces.clear();
  std::size_t planes = m_lines;
  for (const VolumeFace& f : vol.faces) {
    Face face{};
    reach(f.poly.bounds.x0, f.poly.bounds.x1, box.rect.x0, box.rect.x1, tx0, tx1, face.x0, face.x1);
    reach(f.poly.bounds.y0, f.poly.bounds.y1, box.rect.y0, box.rect.y1, ty0, ty1, face.y0, face.y1);
    if (face.x0 >= face.x1 || face.y0 >= face.y1) continue;  // it reaches none of the tiles
    face.col = planes * across;
    face.row = planes * down;
    face.front = f.front;
    const DepthPlane& d = f.poly.depth;
    const F64x4 a = lanes::splat(d.a), b = lanes::splat(d.b), c = lanes::splat(d.c);
    for (std::size_t t = 0; t < across; ++t) m_col[face.col + t] = a * cx[t];
    for (std::size_t t = 0; t < down; ++t) m_row[face.row + t] = b * cy[t] + c;  // DepthPlane::row
    m_faces.push_back(face);
    ++planes;
  }
}

TileClass TileClassifier::classify(int tx, int ty, double wMin, double wMax) const {
  DCHECK_GE(tx, m_tx0);
  DCHECK_LT(tx, m_tx0 + m_across);
  DCHECK_GE(ty, m_ty0);
  DCHECK_LT(ty, m_ty0 + m_down);
  const std::size_t across = std::size_t(m_across), down = std::size_t(m_down);
  const std::size_t c = std::size_t(tx - m_tx0), r = std::size_t(ty - m_ty0);
  // The outline first: beyond one of its lines is the common answer far from the shadow. Every
  // corner centre more than the margin beyond a line (so none within it): outside.
  bool inside = m_lines > 0;
  const auto line = [&](std::size_t i) {
    const F64x4 v = (m_col[i * across + c] + m_row[i * down + r]) + lanes::splat(m_lineZ[i]);
    if (allLanes(v < -1e-6)) return false;
    inside = inside && allLanes(v > 1e-6);
    return true;
  };
  if (m_strips) {
    // Only the lines its row of tiles crosses.
    if (m_rowFar[r]) return TileClass::Outside;
    for (std::uint64_t crossing = m_rowMixed[r]; crossing != 0; crossing &= crossing - 1) {
      if (!line(std::size_t(std::countr_zero(crossing)))) return TileClass::Outside;
    }
  } else {
    for (std::size_t i = 0; i < m_lines; ++i) {
      if (!line(i)) return TileClass::Outside;
    }
  }
  const double nearer = wMax + SHADOW_DEPTH_TOLERANCE * wMax;
  const double farther = wMin - SHADOW_DEPTH_TOLERANCE * wMin;
  F64x4 frontMax = lanes::splat(0.0), backMin = lanes::splat(INFINITY);
  I64x4 frontAllNearer = I64x4{} - 1, backAllFarther = I64x4{} - 1;
  for (const Face& f : m_faces) {
    if (tx < f.x0 || tx >= f.x1 || ty < f.y0 || ty >= f.y1) continue;
    const F64x4 w = m_col[f.col + c] + m_row[f.row + r];
    if (f.front) {
      frontMax = maxOf(frontMax, w);
      frontAllNearer &= w > nearer;
    } else {
      backMin = minOf(backMin, w);
      backAllFarther &= w < farther;
    }
  }
  if (inside && allLanes(frontAllNearer) && allLanes(backAllFarther)) return TileClass::Inside;
  // The lanes' extremes: the values the scalar's one running maximum (minimum) reaches, whatever
  // the order, since each is one of the values and compares >= (<=) every other (at most a zero
  // of the other sign, which compares the same).
  const double fm =
      std::max(std::max(frontMax[0], frontMax[1]), std::max(frontMax[2], frontMax[3]));
  const double bm = std::min(std::min(backMin[0], backMin[1]), std::min(backMin[2], backMin[3]));
  if (fm <= wMin + SHADOW_DEPTH_TOLERANCE * wMin) return TileClass::Outside;
  if (bm >= wMax - SHADOW_DEPTH_TOLERANCE * wMax) return TileClass::Outside;
  return TileClass::Boundary;
}

TileStats tileStats(const BufferBox& box, int exclude) {
  TileStats t;
  t.across = (box.width() + TILE - 1) / TILE;
  t.down = (box.height() + TILE - 1) / TILE;
  t.wMin.assign(std::size_t(t.across * t.down), INFINITY);
  t.wMax.assign(std::size_t(t.across * t.down), 0.0);
  t.chosen.assign(std::size_t(t.across * t.down), 0);
  // Four cells side by side, tile by tile: a group of four from a tile's left edge never
  // straddles two tiles. A tile keeps a running minimum and maximum per lane over its rows, and
  // then the extremes of its lanes and of the cells past its last whole group: the same values as
  // one running minimum (maximum) over the cells in any order, each being one of the values and
  // comparing <= (>=) every other (a NaN is passed over in both; at most a zero may take the other
  // sign, which compares the same, and a surface cell's inverse depth is never zero).
  const int width = box.width();
  const std::size_t across = std::size_t(t.across);
  const I32x4 excluded = I32x4{} + exclude;
  const auto group = [&](const int* objects, const double* depths, F64x4& lo, F64x4& hi) {
    I32x4 o;
    F64x4 w;
    std::memcpy(&o, objects, sizeof o);
    std::memcpy(&w, depths, sizeof w);
    const I64x4 surface = __builtin_convertvector((o >= 0) & (o != excluded), I64x4);
    lo = lanes::select(surface & (w < lo), w, lo);
    hi = lanes::select(surface & (hi < w), w, hi);
  };
  for (int ty = 0; ty < t.down; ++ty) {
    const int y0 = box.rect.y0 + ty * TILE, y1 = std::min(box.rect.y1, y0 + TILE);
    for (std::size_t k = 0; k < across; ++k) {
      const int x0 = int(k) * TILE, cells = std::min(TILE, width - x0);
      const int groups = cells / lanes::WIDTH;
      F64x4 lo0 = lanes::splat(INFINITY), lo1 = lo0, hi0 = lanes::splat(0.0), hi1 = hi0;
      double& tileMin = t.wMin[std::size_t(ty) * across + k];
      double& tileMax = t.wMax[std::size_t(ty) * across + k];
      for (int y = y0; y < y1; ++y) {
        const std::size_t row = box.index(box.rect.x0 + x0, y);
        const int* objects = box.object.data() + row;
        const double* depths = box.w.data() + row;
        if (groups > 0) group(objects, depths, lo0, hi0);
        if (groups > 1) group(objects + lanes::WIDTH, depths + lanes::WIDTH, lo1, hi1);
        for (int x = groups * lanes::WIDTH; x < cells; ++x) {
          if (objects[x] < 0 || objects[x] == exclude) continue;
          tileMin = std::min(tileMin, depths[x]);
          tileMax = std::max(tileMax, depths[x]);
        }
      }
      for (int lane = 0; lane < lanes::WIDTH; ++lane) {
        tileMin = std::min(std::min(tileMin, lo0[lane]), lo1[lane]);
        tileMax = std::max(std::max(tileMax, hi0[lane]), hi1[lane]);
      }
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
