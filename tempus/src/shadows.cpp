#include "tempus/shadows.h"

#include <algorithm>
#include <bit>
#include <cmath>

#include <glm/geometric.hpp>

#include "tempus/tiling.h"

namespace tempus {

namespace {

// Creates Sf_i with object level 0 and darkness level 0 if there is none. Both levels are 0
// already: a buffer starts with every level 0, step (1) clears the object levels, and neither level
// of a cell is ever raised before its Sf_i exists.
inline void createSf(BufferBox& box, std::size_t rec) { box.flags[rec] |= SF_EXISTS; }

// The union fusion's bookkeeping for one blocked (cell, point source): its bit, and its
// transmission through the caster.
inline void markBlocked(BufferBox& box, const Scene& scene, int light, std::size_t cell, int point,
                        float pass) {
  box.blockedPlane(light, point / 32)[cell] |= 1u << (unsigned(point) % 32);
  if (!box.transmission.empty()) {
    const std::size_t n = std::size_t(scene.lights[std::size_t(light)].n());
    box.transmission[box.transmissionOffset[std::size_t(light)] + cell * n + std::size_t(point)] *= pass;
  }
}

// FIDELITY: with `transparent-shadows attenuate` (beyond 1984) a transparent caster passes its
// transmittance of the point source's light instead of blocking it.
inline float passOf(const Scene& scene, int caster) {
  return scene.attenuateTransparent ? float(scene.objects[std::size_t(caster)].material.transmittance)
                                    : 0.0f;
}

// Whether `terminator smooth` decides the caster's own cells on `face` by their interpolated
// normal: a face with vertex normals, of a caster that is not the light's own shape.
bool byInterpolatedNormal(const Scene& scene, const SceneObject& object, int light, std::size_t face) {
  return scene.smoothTerminator && object.lightIndex != light && !flatFace(object.mesh.faces[face]);
}

}  // namespace

void resetObjectLevels(BufferBox& box) {
  std::fill(box.objectLevel.begin(), box.objectLevel.end(), 0u);
}

void resetPointSourceLevels(BufferBox& box, int light, const PixelRect& area) {
  // Every level set so far belongs to an older epoch: a new one resets them all.
  box.lightEpoch[std::size_t(light)] = ++box.epochCounter;
  box.blockedCells.clear();
  if (box.faceCount.empty()) return;
  const PixelRect r = area.intersect(box.rect);
  for (int y = r.y0; y < r.y1; ++y) {
    std::fill_n(box.faceCount.begin() + std::ptrdiff_t(box.index(r.x0, y)), r.x1 - r.x0, 0);
  }
}

void renderShadowFace(BufferBox& box, int light, const VolumeFace& face, int caster,
                      VolumeMode mode, const TileMask* tiles, const PixelRect* clip) {
  const DepthPlane& plane = face.poly.depth;
  const int x0 = box.rect.x0;
  const std::size_t width = std::size_t(box.width());
  if (mode == VolumeMode::Counting) {
    // Counting behind the cell: back faces +1, front faces -1; a front face on the cell counts as
    // behind it and a back face on it does not, so a cell on a face is outside.
    rasterizeSpans(face.poly, box.rect, [&](int y, int xs, int xe) {
      const double rowDepth = plane.row(y + 0.5);
      const std::size_t row = std::size_t(y - box.rect.y0) * width;
      for (int x = xs; x <= xe; ++x) {
        const std::size_t i = row + std::size_t(x - x0);
        if (box.object[i] < 0) continue;
        const double wFace = plane.a * (x + 0.5) + rowDepth;
        const double wCell = box.w[i];
        const double tol = SHADOW_DEPTH_TOLERANCE * wCell;
        if (face.front) {
          if (wFace < wCell + tol) --box.faceCount[i];
        } else if (wFace < wCell - tol) {
          ++box.faceCount[i];
        }
      }
    });
    return;
  }
  // The arrays are reached through local pointers, with the record arrays offset to the light:
  // a store through the flags bytes may alias anything, so members read in the loop would be read
  // again after every store.
  const std::uint32_t epoch = box.lightEpoch[std::size_t(light)];
  const std::size_t base = box.record(light, 0);
  const int* objects = box.object.data();
  const double* depths = box.w.data();
  std::uint8_t* flags = box.flags.data() + base;
  std::uint32_t* sfEpoch = box.sfEpoch.data() + base;
  std::uint32_t* sbEpoch = box.sbEpoch.data() + base;
  const double a = plane.a;
  const int y0 = box.rect.y0;
  // Without branches (a cell the face leaves is written its own values) and with its own copies of
  // the pointers, the loop can run a vector of cells at a time.
  const auto front = [=](int y, int xs, int xe) {
    const double rowDepth = plane.row(y + 0.5);
    const std::size_t row = std::size_t(y - y0) * width;
    for (int x = xs; x <= xe; ++x) {
      const std::size_t i = row + std::size_t(x - x0);
      const int object = objects[i];
      const double wFace = a * (x + 0.5) + rowDepth;  // from the face's plane
      const double wCell = depths[i];
      const double tol = SHADOW_DEPTH_TOLERANCE * wCell;
      // Not where there is no surface, nor on the caster, which decides its own cells; there
      // Z_sf < Z_pixel: the front face is nearer than the cell.
      const std::uint32_t nearer = std::uint32_t(object >= 0) & std::uint32_t(object != caster) &
                                   std::uint32_t(wFace > wCell + tol);
      flags[i] = std::uint8_t(flags[i] | nearer * SF_EXISTS);              // create Sf_i if there is none
      sfEpoch[i] = sfEpoch[i] ^ ((sfEpoch[i] ^ epoch) & (0u - nearer));  // point source level of Sf_i = 1
    }
  };
  std::vector<std::uint32_t>& blockedCells = box.blockedCells;
  const auto back = [&](int y, int xs, int xe) {
    const double rowDepth = plane.row(y + 0.5);
    const std::size_t row = std::size_t(y - y0) * width;
    for (int x = xs; x <= xe; ++x) {
      const std::size_t i = row + std::size_t(x - x0);
      const int object = objects[i];
      if (object < 0 || object == caster) continue;  // no surface here; the caster decides its own
      const double wFace = a * (x + 0.5) + rowDepth;  // from the face's plane
      const double wCell = depths[i];
      const double tol = SHADOW_DEPTH_TOLERANCE * wCell;
      if (wFace < wCell - tol) {  // Z_sb > Z_pixel: the back face is farther than the cell
        flags[i] |= SB_EXISTS;  // create Sb_i if there is none
        sbEpoch[i] = epoch;     // point source level of Sb_i = 1
        // The front faces came first, so both levels are now known for this cell; each centre is
        // covered by exactly one back face of a closed convex volume.
        if (sfEpoch[i] == epoch) blockedCells.push_back(std::uint32_t(i));
      }
    }
  };
  // The polygon owns the same centres whatever the clip: a smaller one only leaves rows out.
  const PixelRect area = clip ? clip->intersect(box.rect) : box.rect;
  if (face.front) {
    if (tiles) {
      rasterizeTileSpans(face.poly, area, *tiles, front);
    } else {
      rasterizeSpans(face.poly, area, front);
    }
  } else if (tiles) {
    rasterizeTileSpans(face.poly, area, *tiles, back);
  } else {
    rasterizeSpans(face.poly, area, back);
  }
}

// Whether every surface cell of `r` lies inside the convex volume: `r` lies inside the outline of
// its projection, and every cell's depth lies between the planes of the front and back faces that
// reach `r` (a plane's extremes over `r` are at its corners).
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

void shadowWholeRect(BufferBox& box, int light, int caster, const PixelRect& rect) {
  const std::uint32_t epoch = box.lightEpoch[std::size_t(light)];
  const std::size_t base = box.record(light, 0);
  for (int y = rect.y0; y < rect.y1; ++y) {
    const std::size_t row = box.index(rect.x0, y);
    for (int x = rect.x0; x < rect.x1; ++x) {
      const std::size_t i = row + std::size_t(x - rect.x0);
      const int object = box.object[i];
      if (object < 0 || object == caster) continue;
      const std::size_t r = base + i;
      createSf(box, r);
      box.flags[r] |= SB_EXISTS;
      box.sfEpoch[r] = epoch;
      box.sbEpoch[r] = epoch;
      box.blockedCells.push_back(std::uint32_t(i));
    }
  }
}

void blockRect(BufferBox& box, const Scene& scene, int light, int caster, int point,
               const PixelRect& rect) {
  const std::size_t base = box.record(light, 0);
  const bool unite = scene.fusion == Fusion::Union;
  const int* objects = box.object.data();
  std::uint8_t* flags = box.flags.data() + base;
  std::uint32_t* levels = box.objectLevel.data() + base;
  // Under the union fusion the point source's word of every cell, side by side.
  std::uint32_t* bits = unite ? box.blockedPlane(light, point / 32) : nullptr;
  const std::uint32_t bit = 1u << (unsigned(point) % 32);
  const std::size_t n = std::size_t(scene.lights[std::size_t(light)].n());
  float* transmission = unite && !box.transmission.empty()
                            ? box.transmission.data() + box.transmissionOffset[std::size_t(light)] + std::size_t(point)
                            : nullptr;
  const float pass = passOf(scene, caster);
  const std::size_t across = std::size_t(rect.x1 - rect.x0);
  for (int y = rect.y0; y < rect.y1; ++y) {
    const std::size_t row = box.index(rect.x0, y);
    if (!bits) {
      for (std::size_t i = row; i < row + across; ++i) {
        const int object = objects[i];
        if (object < 0 || object == caster) continue;
        flags[i] |= SF_EXISTS | SB_EXISTS;  // both records, both point source levels 1
        ++levels[i];                        // increment object level of light source i
      }
      continue;
    }
    for (std::size_t i = row; i < row + across; ++i) {
      const int object = objects[i];
      if (object < 0 || object == caster) continue;
      flags[i] |= SF_EXISTS | SB_EXISTS;
      ++levels[i];
      bits[i] |= bit;
      if (transmission) transmission[i * n] *= pass;
    }
  }
}

namespace {

// The depth range of the surface cells of each TILE x TILE tile of a box.
constexpr int TILE_SHIFT = 3;
constexpr int TILE = 1 << TILE_SHIFT;

struct TileStats {
  int across = 0, down = 0;
  std::vector<double> wMin, wMax;  // wMin > wMax: no surface cell in the tile
  std::vector<std::uint8_t> chosen;
  PixelRect rect(const BufferBox& box, int tx, int ty) const {
    return PixelRect{box.rect.x0 + tx * TILE, box.rect.y0 + ty * TILE,
                     std::min(box.rect.x1, box.rect.x0 + (tx + 1) * TILE),
                     std::min(box.rect.y1, box.rect.y0 + (ty + 1) * TILE)};
  }
};

// `exclude`: an object whose cells are left out (the caster, which decides its own cells).
enum class TileClass { Inside, Outside, Boundary };

// Where the cells of tile `r` lie with respect to the convex volume: all inside it; all outside it
// (the tile lies beyond the outline of its projection, or every cell lies in front of every front
// face or behind every back face that reaches the tile, so no cell gets both levels); or neither.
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
      const std::size_t k = std::size_t(((y - box.rect.y0) >> TILE_SHIFT) * t.across + ((x - box.rect.x0) >> TILE_SHIFT));
      t.wMin[k] = std::min(t.wMin[k], box.w[i]);
      t.wMax[k] = std::max(t.wMax[k], box.w[i]);
    }
  }
  return t;
}

}  // namespace

void updateObjectLevels(BufferBox& box, const Scene& scene, int light, const PixelRect& area,
                        int caster, int pointIndex) {
  const bool unite = scene.fusion == Fusion::Union;
  const float pass = passOf(scene, caster);
  std::uint32_t* levels = box.objectLevel.data() + box.record(light, 0);
  const auto blocked = [&](std::size_t i) {
    ++levels[i];  // increment object level of light source i
    if (unite) markBlocked(box, scene, light, i, pointIndex, pass);
  };
  if (scene.volumes == VolumeMode::Counting) {
    // FIDELITY: counted volumes (beyond 1984) decide every cell, the caster's own included, by
    // the number of times the cell is inside the volume.
    const PixelRect r = area.intersect(box.rect);
    for (int y = r.y0; y < r.y1; ++y) {
      for (int x = r.x0; x < r.x1; ++x) {
        const std::size_t i = box.index(x, y);
        if (box.faceCount[i] <= 0) continue;
        createSf(box, box.record(light, i));
        blocked(i);
      }
    }
    return;
  }
  // (Sf_i <> NIL) AND (Sb_i <> NIL) AND both point source levels = 1: the cells the back faces
  // noted.
  if (!unite) {
    for (std::uint32_t i : box.blockedCells) ++levels[i];
    return;
  }
  std::uint32_t* bits = box.blockedPlane(light, pointIndex / 32);
  const std::uint32_t bit = 1u << (unsigned(pointIndex) % 32);
  float* transmission = box.transmission.empty() ? nullptr
                                                 : box.transmission.data() + box.transmissionOffset[std::size_t(light)] +
                                                       std::size_t(pointIndex);
  const std::size_t n = std::size_t(scene.lights[std::size_t(light)].n());
  for (std::uint32_t i : box.blockedCells) {
    ++levels[i];
    bits[i] |= bit;  // markBlocked
    if (transmission) transmission[std::size_t(i) * n] *= pass;
  }
}

void updateCasterCells(BufferBox& box, const Scene& scene, const FrameGeometry& geometry,
                       std::size_t casterIndex, int light, const std::vector<std::uint32_t>& cells) {
  // The caster's own cell is in shadow from exactly the point sources its face is turned from.
  const CasterFaces& cf = geometry.casterFaces[casterIndex * scene.lights.size() + std::size_t(light)];
  const bool unite = scene.fusion == Fusion::Union;
  const int caster = geometry.casters[casterIndex];
  const float pass = passOf(scene, caster);
  const std::size_t base = box.record(light, 0);
  std::uint8_t* flags = box.flags.data() + base;
  std::uint32_t* levels = box.objectLevel.data() + base;
  std::uint32_t* planes = unite ? box.blockedPlane(light, 0) : nullptr;
  const std::size_t cellCount = box.cells();
  const std::size_t n = std::size_t(scene.lights[std::size_t(light)].n());
  float* transmission = unite && !box.transmission.empty()
                            ? box.transmission.data() + box.transmissionOffset[std::size_t(light)]
                            : nullptr;
  for (std::uint32_t i : cells) {
    const std::size_t f = std::size_t(box.face[i]);
    const std::uint32_t dark = cf.darkCount[f];
    if (dark == 0) continue;
    flags[i] |= SF_EXISTS | SB_EXISTS;  // createSf, and Sb_i
    levels[i] += dark;
    if (!unite) continue;
    // markBlocked for each point source the face is turned from: its word at once, and the
    // transmissions in the order of the point sources.
    const std::uint32_t* bits = cf.darkBits.data() + f * std::size_t(cf.words);
    for (std::size_t w = 0; w < std::size_t(cf.words); ++w) planes[w * cellCount + i] |= bits[w];
    if (!transmission) continue;
    float* t = transmission + std::size_t(i) * n;
    for (std::size_t w = 0; w < std::size_t(cf.words); ++w) {
      for (std::uint32_t word = bits[w]; word != 0; word &= word - 1) {
        t[32 * w + std::size_t(std::countr_zero(word))] *= pass;
      }
    }
  }
}

bool smoothCellLit(const Vec3& P, const Vec3& N, const SceneLight& light, int point) {
  const Vec3 L = light.atInfinity() ? -light.direction : light.points[std::size_t(point)] - P;
  return glm::dot(L, N) > 0.0;
}

void smoothTerminatorCells(BufferBox& box, const Scene& scene, const FrameGeometry& geometry,
                           std::size_t casterIndex, int light, const std::vector<std::uint32_t>& cells) {
  // FIDELITY: `terminator smooth` (beyond 1984) decides a caster's own cell on a face with vertex
  // normals by the normal its shading uses, so no cell the shading would light from a point
  // source is left in shadow from it by its face's orientation. Flat faces, and a light's own
  // shape, keep their faces' orientation.
  const int caster = geometry.casters[casterIndex];
  const SceneObject& object = scene.objects[std::size_t(caster)];
  std::vector<std::uint32_t> byFace, byNormal;
  for (std::uint32_t i : cells) {
    (byInterpolatedNormal(scene, object, light, std::size_t(box.face[i])) ? byNormal : byFace).push_back(i);
  }
  updateCasterCells(box, scene, geometry, casterIndex, light, byFace);
  const SceneLight& l = scene.lights[std::size_t(light)];
  const bool unite = scene.fusion == Fusion::Union;
  const float pass = passOf(scene, caster);
  const std::size_t base = box.record(light, 0);
  for (std::uint32_t i : byNormal) {
    for (int k = 0; k < l.n(); ++k) {
      if (smoothCellLit(box.P[i], box.N[i], l, k)) continue;
      box.flags[base + i] |= SF_EXISTS | SB_EXISTS;  // createSf, and Sb_i
      ++box.objectLevel[base + i];                   // increment object level of light source i
      if (unite) markBlocked(box, scene, light, i, k, pass);
    }
  }
}

void updateDarknessLevels(BufferBox& box, const Scene& scene) {
  const std::size_t cells = box.cells();
  for (int light = 0; light < box.lights; ++light) {
    std::uint32_t* darkness = box.darkness.data() + box.record(light, 0);
    const std::uint8_t* flags = box.flags.data() + box.record(light, 0);
    if (scene.fusion == Fusion::Union) {
      // FIDELITY: the union fusion (beyond 1984) counts every blocked point source once,
      // whichever objects block it; the paper's Max under-counts when different objects block
      // different point sources.
      const std::size_t words = std::size_t(box.bitWords[std::size_t(light)]);
      const std::uint32_t* planes = box.blockedPlane(light, 0);
      for (std::size_t i = 0; i < cells; ++i) {
        if (!(flags[i] & SF_EXISTS)) continue;  // If Sf <> NIL
        std::uint32_t count = 0;
        for (std::size_t k = 0; k < words; ++k) count += std::uint32_t(std::popcount(planes[k * cells + i]));
        darkness[i] = count;
      }
      continue;
    }
    const std::uint32_t* levels = box.objectLevel.data() + box.record(light, 0);
    for (std::size_t i = 0; i < cells; ++i) {
      if (!(flags[i] & SF_EXISTS)) continue;           // If Sf <> NIL
      darkness[i] = std::max(darkness[i], levels[i]);  // Max(dl, object level)
    }
  }
}

namespace {

// Sizes the union fusion's arrays for the box.
void allocateUnion(BufferBox& box, const Scene& scene) {
  std::size_t total = 0;
  for (int l = 0; l < box.lights; ++l) {
    const int words = (scene.lights[std::size_t(l)].n() + 31) / 32;
    box.bitWords.push_back(words);
    box.bitOffset.push_back(total);
    total += std::size_t(words) * box.cells();
  }
  box.blockedBits.assign(total, 0u);
  if (scene.attenuateTransparent || scene.shadePerPoint) {
    std::size_t offset = 0;
    for (int l = 0; l < box.lights; ++l) {
      box.transmissionOffset.push_back(offset);
      offset += std::size_t(scene.lights[std::size_t(l)].n()) * box.cells();
    }
    box.transmission.assign(offset, 1.0f);
  }
}

// Whether the caster's own cell is in shadow from point source `point`: by its face's orientation,
// or under `terminator smooth` as smoothTerminatorCells decides it.
bool ownCellDark(const BufferBox& box, const Scene& scene, int caster, std::size_t cell, int light,
                 int point, const VolumeOnScreen& vol) {
  const std::size_t face = std::size_t(box.face[cell]);
  if (!byInterpolatedNormal(scene, scene.objects[std::size_t(caster)], light, face)) return !vol.lit[face];
  return !smoothCellLit(box.P[cell], box.N[cell], scene.lights[std::size_t(light)], point);
}

// What one face did to the traced cell.
struct CellWatch {
  bool active = false;
  std::size_t record = 0;
  std::size_t cell = 0;
  std::uint32_t sf = 0, sb = 0;
  int count = 0;
  void before(const BufferBox& box) {
    if (!active) return;
    sf = box.sfEpoch[record];
    sb = box.sbEpoch[record];
    count = box.faceCount.empty() ? 0 : box.faceCount[cell];
  }
  void after(const BufferBox& box, ShadowTrace* trace, int light, int point, const VolumeFace& f) {
    if (!active) return;
    const bool counted = !box.faceCount.empty() && box.faceCount[cell] != count;
    const bool setSf = box.sfEpoch[record] != sf || (counted && f.front);
    const bool setSb = box.sbEpoch[record] != sb || (counted && !f.front);
    if (setSf || setSb) trace->shadowFace(light, point, f, setSf, setSb);
  }
};

}  // namespace

void shadowBox(BufferBox& box, const Scene& scene, const FrameGeometry& geometry,
               ShadowTrace* trace) {
  if (!scene.shadows || geometry.casters.empty()) return;
  const bool traced = trace && trace->x >= box.rect.x0 && trace->x < box.rect.x1 &&
                      trace->y >= box.rect.y0 && trace->y < box.rect.y1;
  if (scene.fusion == Fusion::Union) allocateUnion(box, scene);
  const bool counting = scene.volumes == VolumeMode::Counting;
  // The records exactly as the paper's steps leave them (the inspector); otherwise the shortcuts
  // that give the same darkness levels.
  const bool exact = traced || box.exactRecords;
  if (counting) box.faceCount.assign(box.cells(), 0);
  // Each caster's own cells in the box, for updateCasterCells.
  std::vector<std::vector<std::uint32_t>> own(geometry.casters.size());
  if (!counting) {
    std::vector<int> position(scene.objects.size(), -1);
    for (std::size_t c = 0; c < geometry.casters.size(); ++c) position[std::size_t(geometry.casters[c])] = int(c);
    for (std::size_t i = 0; i < box.cells(); ++i) {
      const int o = box.object[i];
      if (o >= 0 && position[std::size_t(o)] >= 0) own[std::size_t(position[std::size_t(o)])].push_back(std::uint32_t(i));
    }
  }
  // The depth range of the box's surfaces (the caster's own left out), for volumeHoldsRect.
  double wMin = INFINITY, wMax = 0.0;
  TileStats tiles;
  std::vector<PixelRect> bands;  // the rows of tiles to rasterize
  CellWatch watch;
  for (std::size_t c = 0; c < geometry.casters.size(); ++c) {
    const int caster = geometry.casters[c];
    if (traced) trace->beginObject(caster);
    // The depth ranges of the box and its tiles without the caster's own cells.
    tiles = tileStats(box, own[c].empty() ? -1 : caster);
    wMin = INFINITY;
    wMax = 0.0;
    for (std::size_t k = 0; k < tiles.wMin.size(); ++k) {
      wMin = std::min(wMin, tiles.wMin[k]);
      wMax = std::max(wMax, tiles.wMax[k]);
    }
    resetObjectLevels(box);                                                           // (1)
    for (int light = 0; light < box.lights; ++light) {
      const int n = scene.lights[std::size_t(light)].n();
      if (traced) {
        watch.active = true;
        watch.cell = box.index(trace->x, trace->y);
        watch.record = box.record(light, watch.cell);
      }
      for (int ps = 0; ps < n; ++ps) {
        const VolumeOnScreen& vol = geometry.volumes[geometry.volumeIndex(c, light, ps)];
        const PixelRect area = vol.bounds.intersect(box.rect);
        resetPointSourceLevels(box, light, area);                                     // (2)
        if (!area.empty()) {  // a volume that cannot reach the box changes nothing in it
          if (!counting && !exact && volumeHoldsRect(vol, box.rect, wMin, wMax)) {
            blockRect(box, scene, light, caster, ps, box.rect);                       // (4)+(5), all
          } else if (!counting && !exact && classifyTile(vol, box.rect, wMin, wMax) == TileClass::Outside) {
            // The whole box as one tile, wholly outside: so is every tile in it, the same tests
            // on corners within its corners and depth ranges within its range.
          } else if (!counting && !exact) {
            // Tile by tile: a tile wholly inside the volume takes both levels and its object
            // levels at once; a tile wholly outside its outline, or whose cells all lie in front of
            // or behind it, is left; only the others are rasterized.
            bool any = false;
            for (int ty = 0; ty < tiles.down; ++ty) {
              for (int tx = 0; tx < tiles.across; ++tx) {
                const std::size_t k = std::size_t(ty * tiles.across + tx);
                const PixelRect tr = tiles.rect(box, tx, ty);
                tiles.chosen[k] = 0;
                if (tiles.wMin[k] > tiles.wMax[k] || tr.intersect(area).empty()) continue;
                switch (classifyTile(vol, tr, tiles.wMin[k], tiles.wMax[k])) {
                  case TileClass::Inside:
                    blockRect(box, scene, light, caster, ps, tr);
                    break;
                  case TileClass::Outside:
                    break;
                  case TileClass::Boundary:
                    tiles.chosen[k] = 1;
                    any = true;
                    break;
                }
              }
            }
            if (any) {
              // Each face is rasterized over the rows of tiles with a chosen tile, each row from its
              // first chosen tile to its last; the faces in their order, each row by row as before.
              const TileMask mask{box.rect.x0, box.rect.y0, TILE_SHIFT, tiles.across, tiles.chosen.data()};
              bands.clear();
              for (int ty = 0; ty < tiles.down; ++ty) {
                const std::uint8_t* row = tiles.chosen.data() + std::size_t(ty * tiles.across);
                int first = 0, last = tiles.across - 1;
                while (first <= last && !row[first]) ++first;
                while (last >= first && !row[last]) --last;
                if (first > last) continue;
                const PixelRect a = tiles.rect(box, first, ty), b = tiles.rect(box, last, ty);
                bands.push_back(PixelRect{a.x0, a.y0, b.x1, b.y1});
              }
              for (const VolumeFace& f : vol.faces) {
                for (const PixelRect& band : bands) renderShadowFace(box, light, f, caster, scene.volumes, &mask, &band);
              }
            }
          } else {
            for (const VolumeFace& f : vol.faces) {                                   // (3), (4)
              watch.before(box);
              renderShadowFace(box, light, f, caster, scene.volumes);
              if (traced) watch.after(box, trace, light, ps, f);
            }
          }
          updateObjectLevels(box, scene, light, area, caster, ps);                    // (5)
        }
        if (traced) {
          const bool mine = !counting && box.object[watch.cell] == caster;
          const bool blocked =
              mine ? ownCellDark(box, scene, caster, watch.cell, light, ps, vol)
                   : counting ? box.faceCount[watch.cell] > 0
                              : std::find(box.blockedCells.begin(), box.blockedCells.end(),
                                          std::uint32_t(watch.cell)) != box.blockedCells.end();
          trace->pointSourceDone(light, ps, blocked);
        }
      }
      if (scene.smoothTerminator) {
        smoothTerminatorCells(box, scene, geometry, c, light, own[c]);              // (5), own
      } else if (!counting) {
        updateCasterCells(box, scene, geometry, c, light, own[c]);                  // (5), own
      }
    }
    // Under the union fusion step (6) counts the bits, which only grow from object to object: its
    // levels after the last object are the same whether or not it ran after the others, so it
    // runs only then, and after each object when a cell's steps are traced.
    if (scene.fusion != Fusion::Union || traced || c + 1 == geometry.casters.size()) {
      updateDarknessLevels(box, scene);                                               // (6)
    }
    if (traced) {
      std::vector<std::uint32_t> levels, dl;
      const std::size_t cell = box.index(trace->x, trace->y);
      for (int light = 0; light < box.lights; ++light) {
        levels.push_back(box.objectLevel[box.record(light, cell)]);
        dl.push_back(box.darkness[box.record(light, cell)]);
      }
      trace->objectDone(caster, levels, dl);
    }
  }
}

}  // namespace tempus
