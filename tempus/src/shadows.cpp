#include "tempus/shadows.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

#include <check/check.h>
#include <glm/geometric.hpp>

#include "tempus/lanes.h"
#include "tempus/tile_shortcuts.h"
#include "tempus/tiling.h"

namespace tempus {

namespace {

// Creates Sf_i with object level 0 and darkness level 0 if there is none. Both levels are 0
// already: a buffer starts with every level 0, step (1) clears the object levels, and neither level
// of a cell is ever raised before its Sf_i exists.
inline void createSf(BufferBox& box, std::size_t rec) { box.flags[rec] |= SF_EXISTS; }

// FIDELITY: with `transparent-shadows attenuate` (beyond 1984) a transparent caster passes its
// transmittance of the point source's light instead of blocking it.
inline float passOf(const Scene& scene, int caster) {
  return scene.attenuateTransparent
             ? float(scene.objects[std::size_t(caster)].material.transmittance)
             : 0.0f;
}

// The union fusion's mark of point source `point` of `light` through `caster` (empty under max).
BlockedMark markOf(BufferBox& box, const Scene& scene, int light, int point, int caster) {
  if (scene.fusion != Fusion::Union) return {};
  const std::size_t n = std::size_t(scene.lights[std::size_t(light)].n());
  return box.unionSets.mark(light, point, n, passOf(scene, caster));
}

// Whether `terminator smooth` decides the caster's own cells on `face` by their interpolated
// normal: a face with vertex normals, of a caster that is not the light's own shape.
bool byInterpolatedNormal(const Scene& scene, const SceneObject& object, int light,
                          std::size_t face) {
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
  // An area that misses the box has no cells to reset (and no index inside it to start from).
  const PixelRect r = area.intersect(box.rect);
  if (r.empty()) return;
  for (int y = r.y0; y < r.y1; ++y) {
    std::fill_n(box.faceCount.begin() + std::ptrdiff_t(box.index(r.x0, y)), r.x1 - r.x0, 0);
  }
}

namespace {

// The longest run of a row's cells the back faces take at once.
constexpr int SPAN_RUN = 64;

// Counting behind the cell: back faces +1, front faces -1; a front face on the cell counts as
// behind it and a back face on it does not, so a cell on a face is outside.
void countShadowFace(BufferBox& box, const VolumeFace& face) {
  const DepthPlane& plane = face.poly.depth;
  const int x0 = box.rect.x0;
  const std::size_t width = std::size_t(box.width());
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
}

// The face's spans within `area`, through the tile mask when there is one.
template <typename Spans>
void rasterizeFace(const VolumeFace& face, const PixelRect& area, const TileMask* tiles,
                   const Spans& spans) {
  if (tiles) {
    rasterizeTileSpans(face.poly, area, *tiles, spans);
  } else {
    rasterizeSpans(face.poly, area, spans);
  }
}

// Eight cells side by side, for blockRect's rows: GCC/Clang vector extensions, so the one source
// builds natively (AVX2) and for the browser page, where the compiler carries out the lanes one by
// one. Only integer operations, each on its own lane.
typedef std::int32_t I32x8 __attribute__((vector_size(8 * sizeof(std::int32_t))));
typedef std::uint32_t U32x8 __attribute__((vector_size(8 * sizeof(std::uint32_t))));
typedef std::uint8_t U8x8 __attribute__((vector_size(8)));
typedef std::uint8_t U8x32 __attribute__((vector_size(32)));

template <class V, class T>
inline V loadLanes(const T* p) {
  V v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
template <class V, class T>
inline void storeLanes(T* p, const V& v) {
  std::memcpy(p, &v, sizeof v);
}

// Both records, both point source levels 1 and one more on the object level of cells from to
// to - 1 of the light's arrays, and under the union fusion the point source's bit, for every cell
// with a surface that is not the caster's own. Eight cells at a time, without branches: a cell
// left out is written its own values.
template <bool Mark>
void blockRow(const int* objects, std::uint8_t* flags, std::uint32_t* levels, std::uint32_t* bits,
              std::uint32_t bit, int caster, std::size_t from, std::size_t to) {
  const I32x8 none = I32x8{} - 1, notCaster = I32x8{} + caster;
  const U32x8 records = U32x8{} + (SF_EXISTS | SB_EXISTS), bitLanes = U32x8{} + bit;
  std::size_t i = from;
  for (; i + 8 <= to; i += 8) {
    const I32x8 object = loadLanes<I32x8>(objects + i);
    // All ones where the cell counts, as unsigned lanes, which wrap.
    const U32x8 other = (U32x8)((object > none) & (object != notCaster));
    // The low byte of each lane (the lanes are little-endian on both targets).
    const U8x32 bytes = (U8x32)(other & records);
    storeLanes(flags + i, loadLanes<U8x8>(flags + i) |
                              __builtin_shufflevector(bytes, bytes, 0, 4, 8, 12, 16, 20, 24, 28));
    storeLanes(levels + i, loadLanes<U32x8>(levels + i) - other);  // minus all ones: one more
    if (Mark) storeLanes(bits + i, loadLanes<U32x8>(bits + i) | (other & bitLanes));
  }
  for (; i < to; ++i) {
    const int object = objects[i];
    const std::uint32_t other = std::uint32_t(object >= 0) & std::uint32_t(object != caster);
    flags[i] = std::uint8_t(flags[i] | other * (SF_EXISTS | SB_EXISTS));
    levels[i] += other;
    if (Mark) bits[i] |= bit & (0u - other);
  }
}

// Four cells side by side, for the faces' spans (lanes.h: each lane the scalar's operations in its
// order, so the same bits).
typedef std::int32_t I32x4 __attribute__((vector_size(4 * sizeof(std::int32_t))));
typedef std::uint32_t U32x4 __attribute__((vector_size(4 * sizeof(std::uint32_t))));
typedef std::uint8_t U8x4 __attribute__((vector_size(4)));
typedef std::uint8_t U8x16 __attribute__((vector_size(16)));

// What a face's spans read and write: the box's surface, and the light's records.
struct FaceCells {
  const int* objects;
  const double* depths;
  std::uint8_t* flags;
  std::uint32_t* sfEpoch;
  std::uint32_t* sbEpoch;
  std::uint32_t epoch;  // the light's current point source
  int caster;
  double a;  // the face's inverse depth per pixel along a row
};

// Step (4) for a face over cells `first` to `last` of a row (row: the index of its cell x0; the
// face's inverse depth at the row's pixel x is a * (x + 0.5) + rowDepth). Not where there is no
// surface, nor on the caster, which decides its own cells; there a front face nearer than the cell
// (Z_sf < Z_pixel) creates Sf_i and sets its point source level to 1, a back face farther than it
// (Z_sb > Z_pixel) does so for Sb_i, and then blocked[x - first] is 1 where both levels are 1, 0
// elsewhere; it returns how many are 1. Four cells at a time and without branches (a cell left
// out is written its own values), the last few one by one with the same operations.
template <bool Front>
std::uint32_t faceRun(const FaceCells c, double rowDepth, std::size_t row, int x0, int first,
                      int last, std::uint32_t* blocked) {
  std::uint32_t* const levels = Front ? c.sfEpoch : c.sbEpoch;
  const std::uint32_t flag = Front ? SF_EXISTS : SB_EXISTS;
  const lanes::F64x4 a = lanes::splat(c.a), along = lanes::splat(rowDepth);
  const lanes::F64x4 tolerance = lanes::splat(SHADOW_DEPTH_TOLERANCE);
  const I32x4 none = I32x4{} - 1, notCaster = I32x4{} + c.caster;
  const U32x4 epoch = U32x4{} + c.epoch, flagLanes = U32x4{} + flag;
  // The pixel centres x + 0.5 of the four lanes, stepped by 4: half-integers far below 2^52, so
  // each sum is exact and the same value as the scalar's x + 0.5.
  lanes::F64x4 px =
      __builtin_convertvector((I32x4{0, 1, 2, 3} + first), lanes::F64x4) + lanes::splat(0.5);
  const lanes::F64x4 four = lanes::splat(4.0);
  U32x4 count{};
  int x = first;
  for (; x + 3 <= last; x += 4, px += four) {
    const std::size_t i = row + std::size_t(x - x0);
    const I32x4 object = loadLanes<I32x4>(c.objects + i);
    const lanes::F64x4 wFace = a * px + along;  // from the face's plane
    const lanes::F64x4 wCell = loadLanes<lanes::F64x4>(c.depths + i);
    const lanes::F64x4 tol = tolerance * wCell;
    lanes::I64x4 depth;
    if constexpr (Front) {
      depth = wFace > wCell + tol;
    } else {
      depth = wFace < wCell - tol;
    }
    // Each 64-bit answer's low half (all ones or zeros), beside the objects' 32-bit lanes.
    const I32x8 halves = (I32x8)depth;
    const U32x4 set = (U32x4)((object > none) & (object != notCaster) &
                              __builtin_shufflevector(halves, halves, 0, 2, 4, 6));
    const U8x16 bytes = (U8x16)(set & flagLanes);  // each lane's low byte: little-endian lanes
    storeLanes(c.flags + i,
               loadLanes<U8x4>(c.flags + i) | __builtin_shufflevector(bytes, bytes, 0, 4, 8, 12));
    const U32x4 level = loadLanes<U32x4>(levels + i);
    storeLanes(levels + i, level ^ ((level ^ epoch) & set));
    if constexpr (!Front) {
      const U32x4 both = set & (U32x4)(loadLanes<U32x4>(c.sfEpoch + i) == epoch);
      storeLanes(blocked + (x - first), both & 1u);
      count += both & 1u;
    }
  }
  std::uint32_t n = count[0] + count[1] + count[2] + count[3];
  for (; x <= last; ++x) {
    const std::size_t i = row + std::size_t(x - x0);
    const int object = c.objects[i];
    const double wFace = c.a * (x + 0.5) + rowDepth;
    const double wCell = c.depths[i];
    const double tol = SHADOW_DEPTH_TOLERANCE * wCell;
    const bool depth = Front ? wFace > wCell + tol : wFace < wCell - tol;
    const std::uint32_t set =
        std::uint32_t(object >= 0) & std::uint32_t(object != c.caster) & std::uint32_t(depth);
    c.flags[i] = std::uint8_t(c.flags[i] | set * flag);
    levels[i] = levels[i] ^ ((levels[i] ^ c.epoch) & (0u - set));
    if constexpr (!Front) {
      blocked[x - first] = set & std::uint32_t(c.sfEpoch[i] == c.epoch);
      n += blocked[x - first];
    }
  }
  return n;
}

}  // namespace

void renderShadowFace(BufferBox& box, int light, const VolumeFace& face, int caster,
                      VolumeMode mode, const TileMask* tiles, const PixelRect* clip) {
  if (mode == VolumeMode::Counting) return countShadowFace(box, face);
  const DepthPlane& plane = face.poly.depth;
  const int x0 = box.rect.x0;
  const std::size_t width = std::size_t(box.width());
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
  const int y0 = box.rect.y0;
  const FaceCells cells{objects, depths, flags, sfEpoch, sbEpoch, epoch, caster, plane.a};
  const auto front = [&](int y, int xs, int xe) {
    faceRun<true>(cells, plane.row(y + 0.5), std::size_t(y - y0) * width, x0, xs, xe, nullptr);
  };
  // In runs of at most SPAN_RUN cells, each run's blocked cells appended in order: none, all, or
  // every index written and the count advanced by its answer.
  std::vector<std::uint32_t>& blockedCells = box.blockedCells;
  const auto back = [&](int y, int xs, int xe) {
    const double rowDepth = plane.row(y + 0.5);
    const std::size_t row = std::size_t(y - y0) * width;
    for (int start = xs; start <= xe; start += SPAN_RUN) {
      const int end = std::min(xe, start + SPAN_RUN - 1);
      std::uint32_t blocked[SPAN_RUN];
      const std::uint32_t count = faceRun<false>(cells, rowDepth, row, x0, start, end, blocked);
      if (count == 0) continue;
      std::uint32_t found[SPAN_RUN];
      std::size_t k = 0;
      if (count == std::uint32_t(end - start + 1)) {  // every cell of the run
        for (int x = start; x <= end; ++x) found[k++] = std::uint32_t(row + std::size_t(x - x0));
      } else {
        for (int x = start; x <= end; ++x) {
          found[k] = std::uint32_t(row + std::size_t(x - x0));
          k += blocked[x - start];
        }
      }
      blockedCells.insert(blockedCells.end(), found, found + k);
    }
  };
  // The polygon owns the same centres whatever the clip: a smaller one only leaves rows out.
  const PixelRect area = clip ? clip->intersect(box.rect) : box.rect;
  face.front ? rasterizeFace(face, area, tiles, front) : rasterizeFace(face, area, tiles, back);
}

void blockRect(BufferBox& box, const Scene& scene, int light, int caster, int point,
               const PixelRect& rect) {
  // The rows run from box.index(rect.x0, y) for rect's width: rect lies inside the box.
  DCHECK_GE(rect.x0, box.rect.x0);
  DCHECK_LE(rect.x1, box.rect.x1);
  const std::size_t base = box.record(light, 0);
  const int* objects = box.object.data();
  std::uint8_t* flags = box.flags.data() + base;
  std::uint32_t* levels = box.objectLevel.data() + base;
  const BlockedMark mark = markOf(box, scene, light, point, caster);
  if (rect.empty()) return;
  // The rows' extent in locals, which no store through the flags bytes can change.
  const std::size_t across = std::size_t(rect.x1 - rect.x0), width = std::size_t(box.width());
  const std::size_t first = box.index(rect.x0, rect.y0);
  const std::size_t end = first + std::size_t(rect.y1 - rect.y0) * width;
  if (!mark) {
    for (std::size_t row = first; row < end; row += width)
      blockRow<false>(objects, flags, levels, nullptr, 0, caster, row, row + across);
    return;
  }
  for (std::size_t row = first; row < end; row += width)
    blockRow<true>(objects, flags, levels, mark.bits, mark.bit, caster, row, row + across);
  if (!mark.transmission) return;
  for (std::size_t row = first; row < end; row += width) {
    for (std::size_t i = row; i < row + across; ++i) {
      const int object = objects[i];
      if (object >= 0 && object != caster) mark.transmission[i * mark.n] *= mark.pass;
    }
  }
}

void updateObjectLevels(BufferBox& box, const Scene& scene, int light, const PixelRect& area,
                        int caster, int pointIndex) {
  std::uint32_t* levels = box.objectLevel.data() + box.record(light, 0);
  const BlockedMark mark = markOf(box, scene, light, pointIndex, caster);
  if (scene.volumes == VolumeMode::Counting) {
    // FIDELITY: counted volumes (beyond 1984) decide every cell, the caster's own included, by
    // the number of times the cell is inside the volume.
    const PixelRect r = area.intersect(box.rect);
    for (int y = r.y0; y < r.y1; ++y) {
      for (int x = r.x0; x < r.x1; ++x) {
        const std::size_t i = box.index(x, y);
        if (box.faceCount[i] <= 0) continue;
        createSf(box, box.record(light, i));
        ++levels[i];  // increment object level of light source i
        if (mark) mark(i);
      }
    }
    return;
  }
  // (Sf_i <> NIL) AND (Sb_i <> NIL) AND both point source levels = 1: the cells the back faces
  // noted.
  if (!mark) {
    for (std::uint32_t i : box.blockedCells) {
      DCHECK_LT(i, box.cells());
      ++levels[i];
    }
    return;
  }
  for (std::uint32_t i : box.blockedCells) {
    DCHECK_LT(i, box.cells());
    ++levels[i];
    mark(i);
  }
}

void updateCasterCells(BufferBox& box, const Scene& scene, const FrameGeometry& geometry,
                       std::size_t casterIndex, int light,
                       const std::vector<std::uint32_t>& cells) {
  // The caster's own cell is in shadow from exactly the point sources its face is turned from.
  const CasterFaces& cf =
      geometry.casterFaces[casterIndex * scene.lights.size() + std::size_t(light)];
  const bool unite = scene.fusion == Fusion::Union;
  const int caster = geometry.casters[casterIndex];
  const float pass = passOf(scene, caster);
  const std::size_t base = box.record(light, 0);
  std::uint8_t* flags = box.flags.data() + base;
  std::uint32_t* levels = box.objectLevel.data() + base;
  // Word w of cell i at planes[w * cellCount + i]; its transmissions from transmission[i * n].
  std::uint32_t* planes = unite ? box.unionSets.plane(light, 0) : nullptr;
  const std::size_t cellCount = box.cells();
  const std::size_t n = std::size_t(scene.lights[std::size_t(light)].n());
  float* transmission = unite ? box.unionSets.transmission(light) : nullptr;
  // The face's words are the light's words of a cell, one bit for each of its n point sources.
  DCHECK(!unite || cf.words == box.unionSets.words(light));
  DCHECK_EQ(std::size_t(cf.words), (n + 31) / 32);
  for (std::uint32_t i : cells) {
    DCHECK_LT(i, cellCount);
    const std::size_t f = std::size_t(box.face[i]);
    DCHECK_LT(f, cf.darkCount.size());
    DCHECK_LE((f + 1) * std::size_t(cf.words), cf.darkBits.size());
    const std::uint32_t dark = cf.darkCount[f];
    if (dark == 0) continue;
    flags[i] |= SF_EXISTS | SB_EXISTS;  // createSf, and Sb_i
    levels[i] += dark;
    if (!unite) continue;
    // The mark of each point source the face is turned from: its word at once, and the
    // transmissions in the order of the point sources.
    const std::uint32_t* bits = cf.darkBits.data() + f * std::size_t(cf.words);
    for (std::size_t w = 0; w < std::size_t(cf.words); ++w) planes[w * cellCount + i] |= bits[w];
    if (!transmission) continue;
    float* t = transmission + std::size_t(i) * n;
    for (std::size_t w = 0; w < std::size_t(cf.words); ++w) {
      for (std::uint32_t word = bits[w]; word != 0; word &= word - 1) {
        DCHECK_LT(32 * w + std::size_t(std::countr_zero(word)), n);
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
                           std::size_t casterIndex, int light,
                           const std::vector<std::uint32_t>& cells) {
  // FIDELITY: `terminator smooth` (beyond 1984) decides a caster's own cell on a face with vertex
  // normals by the normal its shading uses, so no cell the shading would light from a point
  // source is left in shadow from it by its face's orientation. Flat faces, and a light's own
  // shape, keep their faces' orientation.
  const int caster = geometry.casters[casterIndex];
  const SceneObject& object = scene.objects[std::size_t(caster)];
  std::vector<std::uint32_t> byFace, byNormal;
  for (std::uint32_t i : cells) {
    (byInterpolatedNormal(scene, object, light, std::size_t(box.face[i])) ? byNormal : byFace)
        .push_back(i);
  }
  updateCasterCells(box, scene, geometry, casterIndex, light, byFace);
  const SceneLight& l = scene.lights[std::size_t(light)];
  const std::size_t base = box.record(light, 0);
  for (std::uint32_t i : byNormal) {
    DCHECK_LT(i, box.cells());
    for (int k = 0; k < l.n(); ++k) {
      if (smoothCellLit(box.P[i], box.N[i], l, k)) continue;
      box.flags[base + i] |= SF_EXISTS | SB_EXISTS;  // createSf, and Sb_i
      ++box.objectLevel[base + i];                   // increment object level of light source i
      if (const BlockedMark mark = markOf(box, scene, light, k, caster)) mark(i);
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
      const std::size_t words = std::size_t(box.unionSets.words(light));
      const std::uint32_t* planes = box.unionSets.plane(light, 0);
      DCHECK_EQ(box.unionSets.cells(), cells);  // word k of cell i at planes[k * cells + i]
      for (std::size_t i = 0; i < cells; ++i) {
        if (!(flags[i] & SF_EXISTS)) continue;  // If Sf <> NIL
        std::uint32_t count = 0;
        for (std::size_t k = 0; k < words; ++k)
          count += std::uint32_t(std::popcount(planes[k * cells + i]));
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

// Sizes the union fusion's sets for the box.
void allocateUnion(BufferBox& box, const Scene& scene) {
  std::vector<int> points;
  for (int l = 0; l < box.lights; ++l) points.push_back(scene.lights[std::size_t(l)].n());
  box.unionSets.allocate(points, box.cells(), scene.attenuateTransparent || scene.shadePerPoint);
}

// Whether the caster's own cell is in shadow from point source `point`: by its face's orientation,
// or under `terminator smooth` as smoothTerminatorCells decides it.
bool ownCellDark(const BufferBox& box, const Scene& scene, int caster, std::size_t cell, int light,
                 int point, const VolumeOnScreen& vol) {
  const std::size_t face = std::size_t(box.face[cell]);
  if (!byInterpolatedNormal(scene, scene.objects[std::size_t(caster)], light, face))
    return !vol.lit[face];
  return !smoothCellLit(box.P[cell], box.N[cell], scene.lights[std::size_t(light)], point);
}

// How step (4) is carried out over a box.
enum class Strategy {
  Exact,     // every face over the box: the records exactly as the paper's steps leave them
  Tiles,     // the tile shortcuts (tile_shortcuts.h): the same darkness levels, not every record
  Counting,  // `volumes counting`: every face counted over the box
};

// One (object, point source) of the loop: its volume and the pixels of the box it may reach.
struct VolumeStep {
  int caster, light, point;
  const VolumeOnScreen& vol;
  PixelRect area;
};

// The shadow pass over one box: the strategy and what it keeps from step to step.
struct Pass {
  BufferBox& box;
  const Scene& scene;
  const FrameGeometry& geometry;
  Strategy strategy;
  std::vector<std::vector<std::uint32_t>> own;  // each caster's own cells (not when counting)
  TileStats tiles;                              // Tiles: the current caster's depth ranges
  std::vector<PixelRect> bands;                 // Tiles: the rows of chosen tiles
};

// Each caster's own cells in the box, for updateCasterCells; none when counting, which decides
// them with the others.
std::vector<std::vector<std::uint32_t>> ownCells(const BufferBox& box, const Scene& scene,
                                                 const FrameGeometry& geometry, Strategy strategy) {
  std::vector<std::vector<std::uint32_t>> own(geometry.casters.size());
  if (strategy == Strategy::Counting) return own;
  std::vector<int> position(scene.objects.size(), -1);
  for (std::size_t c = 0; c < geometry.casters.size(); ++c)
    position[std::size_t(geometry.casters[c])] = int(c);
  for (std::size_t i = 0; i < box.cells(); ++i) {
    const int o = box.object[i];
    if (o >= 0 && position[std::size_t(o)] >= 0)
      own[std::size_t(position[std::size_t(o)])].push_back(std::uint32_t(i));
  }
  return own;
}

// The inspector's observer: at the step boundaries, what the steps did to the one traced cell.
// Without a trace, or with its cell outside the box, every call does nothing.
class StepObserver {
 public:
  StepObserver(const BufferBox& box, ShadowTrace* trace)
      : m_trace(trace && trace->x >= box.rect.x0 && trace->x < box.rect.x1 &&
                        trace->y >= box.rect.y0 && trace->y < box.rect.y1
                    ? trace
                    : nullptr),
        m_cell(m_trace ? box.index(trace->x, trace->y) : 0) {}
  bool active() const { return m_trace != nullptr; }

  void beginObject(int caster) const {
    if (m_trace) m_trace->beginObject(caster);
  }
  void beginLight(const BufferBox& box, int light) { m_record = box.record(light, m_cell); }
  // Before and after step (4) renders one face.
  void beforeFace(const BufferBox& box) {
    if (!m_trace) return;
    m_sf = box.sfEpoch[m_record];
    m_sb = box.sbEpoch[m_record];
    m_count = box.faceCount.empty() ? 0 : box.faceCount[m_cell];
  }
  void afterFace(const BufferBox& box, const VolumeStep& s, const VolumeFace& f) const {
    if (!m_trace) return;
    const bool counted = !box.faceCount.empty() && box.faceCount[m_cell] != m_count;
    const bool setSf = box.sfEpoch[m_record] != m_sf || (counted && f.front);
    const bool setSb = box.sbEpoch[m_record] != m_sb || (counted && !f.front);
    if (setSf || setSb) m_trace->shadowFace(s.light, s.point, f, setSf, setSb);
  }
  // After step (5) for the point source: whether it is blocked at the cell.
  void pointSourceDone(const BufferBox& box, const Scene& scene, const VolumeStep& s) const {
    if (!m_trace) return;
    const bool counting = scene.volumes == VolumeMode::Counting;
    const bool mine = !counting && box.object[m_cell] == s.caster;
    const bool blocked = mine ? ownCellDark(box, scene, s.caster, m_cell, s.light, s.point, s.vol)
                         : counting ? box.faceCount[m_cell] > 0
                                    : std::find(box.blockedCells.begin(), box.blockedCells.end(),
                                                std::uint32_t(m_cell)) != box.blockedCells.end();
    m_trace->pointSourceDone(s.light, s.point, blocked);
  }
  // After step (6) for the object: the cell's object and darkness levels, light by light.
  void objectDone(const BufferBox& box, int caster) const {
    if (!m_trace) return;
    std::vector<std::uint32_t> levels, dl;
    for (int light = 0; light < box.lights; ++light) {
      levels.push_back(box.objectLevel[box.record(light, m_cell)]);
      dl.push_back(box.darkness[box.record(light, m_cell)]);
    }
    m_trace->objectDone(caster, levels, dl);
  }

 private:
  ShadowTrace* m_trace;
  std::size_t m_cell;
  std::size_t m_record = 0;
  std::uint32_t m_sf = 0, m_sb = 0;
  int m_count = 0;
};

// The records exactly as the paper's steps leave them when a cell is traced or the box asks for
// them; otherwise the shortcuts that give the same darkness levels.
Strategy strategyFor(const BufferBox& box, const Scene& scene, const StepObserver& observer) {
  if (scene.volumes == VolumeMode::Counting) return Strategy::Counting;
  return observer.active() || box.exactRecords ? Strategy::Exact : Strategy::Tiles;
}

// Step (4) face by face over the box (Exact, Counting).
void renderEveryFace(Pass& p, const VolumeStep& s, StepObserver& observer) {
  for (const VolumeFace& f : s.vol.faces) {
    observer.beforeFace(p.box);
    renderShadowFace(p.box, s.light, f, s.caster, p.scene.volumes);
    observer.afterFace(p.box, s, f);
  }
}

// Marks the tiles only the faces can decide, and gives both levels and the object level at once
// to every tile wholly inside the volume; whether any tile was marked. Only the tiles that meet
// the volume's area are tested (the others are left, as outside). A run of tiles inside along a
// row of tiles takes its levels in one blockRect: each cell gets the same levels once either way,
// and no cell's levels depend on another's.
bool chooseTiles(Pass& p, const VolumeStep& s) {
  TileStats& t = p.tiles;
  std::fill(t.chosen.begin(), t.chosen.end(), std::uint8_t(0));
  // The tiles whose pixels meet the area, which lies within the box.
  DCHECK(!s.area.empty());
  DCHECK_GE(s.area.x0, p.box.rect.x0);
  DCHECK_GE(s.area.y0, p.box.rect.y0);
  DCHECK_LE(s.area.x1, p.box.rect.x1);
  DCHECK_LE(s.area.y1, p.box.rect.y1);
  const int tx0 = (s.area.x0 - p.box.rect.x0) >> TILE_SHIFT;
  const int ty0 = (s.area.y0 - p.box.rect.y0) >> TILE_SHIFT;
  const int tx1 = ((s.area.x1 - 1 - p.box.rect.x0) >> TILE_SHIFT) + 1;
  const int ty1 = ((s.area.y1 - 1 - p.box.rect.y0) >> TILE_SHIFT) + 1;
  t.classifier.prepare(s.vol, p.box, tx0, ty0, tx1, ty1);
  bool any = false;
  for (int ty = ty0; ty < ty1; ++ty) {
    int run = -1;  // the first tile of the run of tiles inside, if any
    const auto endRun = [&](int tx) {
      if (run < 0) return;
      const PixelRect a = t.rect(p.box, run, ty), b = t.rect(p.box, tx - 1, ty);
      // (4)+(5), the tiles
      blockRect(p.box, p.scene, s.light, s.caster, s.point, PixelRect{a.x0, a.y0, b.x1, b.y1});
      run = -1;
    };
    for (int tx = tx0; tx < tx1; ++tx) {
      const std::size_t k = t.index(tx, ty);
      const TileClass c = t.wMin[k] > t.wMax[k]
                              ? TileClass::Outside
                              : t.classifier.classify(tx, ty, t.wMin[k], t.wMax[k]);
      if (c == TileClass::Inside) {
        if (run < 0) run = tx;
        continue;
      }
      endRun(tx);
      if (c == TileClass::Boundary) {
        t.chosen[k] = 1;
        any = true;
      }
    }
    endRun(tx1);
  }
  return any;
}

// Step (4) by the tile shortcuts (Tiles): the whole box at once when the volume holds it all or
// leaves it all; otherwise tile by tile, the faces rasterized only over the tiles they decide.
void renderByTiles(Pass& p, const VolumeStep& s) {
  const TileStats& t = p.tiles;
  if (volumeHoldsRect(s.vol, p.box.rect, t.boxMin, t.boxMax)) {
    blockRect(p.box, p.scene, s.light, s.caster, s.point, p.box.rect);  // (4)+(5), the box
    return;
  }
  // The whole box as one tile, wholly outside: so is every tile in it, the same tests on corners
  // within its corners and depth ranges within its range.
  if (classifyTile(s.vol, p.box.rect, t.boxMin, t.boxMax) == TileClass::Outside) return;
  if (!chooseTiles(p, s)) return;
  // Each face over the rows of tiles with a chosen tile, each row from its first chosen tile to
  // its last; the faces in their order, each row by row as before. A row where the face's bounds
  // meet no chosen tile is passed over: the face would rasterize no cell there.
  const TileMask mask{p.box.rect.x0, p.box.rect.y0, TILE_SHIFT, t.across, t.chosen.data()};
  chosenBands(p.box, t, p.bands);
  for (const VolumeFace& f : s.vol.faces) {
    for (const PixelRect& band : p.bands) {
      // Within the box, so within the mask's rows of tiles.
      DCHECK_GE(band.y0, p.box.rect.y0);
      DCHECK_LE(band.y1, p.box.rect.y1);
      const PixelRect r = f.poly.bounds.intersect(band);
      if (r.empty()) continue;
      const std::uint8_t* row =
          t.chosen.data() + t.index(0, (band.y0 - p.box.rect.y0) >> TILE_SHIFT);
      const int last = (r.x1 - 1 - p.box.rect.x0) >> TILE_SHIFT;
      int tx = (r.x0 - p.box.rect.x0) >> TILE_SHIFT;
      while (tx <= last && !row[tx]) ++tx;
      if (tx > last) continue;
      renderShadowFace(p.box, s.light, f, s.caster, p.scene.volumes, &mask, &band);
    }
  }
}

// Step (5) for the caster's own cells, once per light.
void updateOwnCells(Pass& p, std::size_t c, int light) {
  if (p.scene.smoothTerminator) {
    smoothTerminatorCells(p.box, p.scene, p.geometry, c, light, p.own[c]);
  } else if (p.strategy != Strategy::Counting) {
    updateCasterCells(p.box, p.scene, p.geometry, c, light, p.own[c]);
  }
}

}  // namespace

void shadowBox(BufferBox& box, const Scene& scene, const FrameGeometry& geometry,
               ShadowTrace* trace) {
  if (!scene.shadows || geometry.casters.empty()) return;
  StepObserver observer(box, trace);
  const Strategy strategy = strategyFor(box, scene, observer);
  if (scene.fusion == Fusion::Union) allocateUnion(box, scene);
  if (strategy == Strategy::Counting) box.faceCount.assign(box.cells(), 0);
  Pass p{box, scene, geometry, strategy, ownCells(box, scene, geometry, strategy), {}, {}};
  for (std::size_t c = 0; c < geometry.casters.size(); ++c) {  // for each object
    const int caster = geometry.casters[c];
    observer.beginObject(caster);
    if (strategy == Strategy::Tiles) p.tiles = tileStats(box, p.own[c].empty() ? -1 : caster);
    resetObjectLevels(box);                             // (1)
    for (int light = 0; light < box.lights; ++light) {  // for each light source
      observer.beginLight(box, light);
      for (int ps = 0; ps < scene.lights[std::size_t(light)].n(); ++ps) {  // for each point source
        const VolumeOnScreen& vol = geometry.volumes[geometry.volumeIndex(c, light, ps)];  // (3)
        const VolumeStep s{caster, light, ps, vol, vol.bounds.intersect(box.rect)};
        resetPointSourceLevels(box, light, s.area);  // (2)
        if (!s.area.empty()) {  // a volume that cannot reach the box changes nothing in it
          if (strategy == Strategy::Tiles)
            renderByTiles(p, s);  // (4)
          else
            renderEveryFace(p, s, observer);                          // (4)
          updateObjectLevels(box, scene, light, s.area, caster, ps);  // (5)
        }
        observer.pointSourceDone(box, scene, s);
      }
      updateOwnCells(p, c, light);  // (5), own cells
    }
    // Under the union fusion step (6) counts the bits, which only grow from object to object: its
    // levels after the last object are the same whether or not it ran after the others, so it
    // runs only then, and after each object when a cell's steps are traced.
    if (scene.fusion != Fusion::Union || observer.active() || c + 1 == geometry.casters.size()) {
      updateDarknessLevels(box, scene);  // (6)
    }
    observer.objectDone(box, caster);
  }
}

}  // namespace tempus
