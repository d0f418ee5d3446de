// Step (4)'s loops over cells against a cell-by-cell statement of what they do: the faces' spans
// (with and without a tile mask and a clip) and blockRect, on boxes whose widths are not multiples
// of the vector widths, with cells that have no surface, cells of the caster, cells exactly on a
// face's plane and levels about to wrap.
#include <cstdint>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include <tempus/buffer_box.h>
#include <tempus/frame_geometry.h>
#include <tempus/scene.h>
#include <tempus/shadows.h>

namespace tempus {
namespace {

constexpr int CASTER = 1;

// A box of 21 x 11 cells at (3, 5) with two lights: objects -1 (no surface), 0, CASTER and 2,
// depths that are often exactly a face's, and records left by earlier steps.
BufferBox randomBox(std::mt19937& rng, const DepthPlane& plane) {
  BufferBox box;
  box.allocate(PixelRect{3, 5, 24, 16}, 2);
  std::uniform_int_distribution<int> object(-1, 2), pick(0, 3);
  std::uniform_real_distribution<double> w(0.5, 2.5);
  for (int y = box.rect.y0; y < box.rect.y1; ++y) {
    for (int x = box.rect.x0; x < box.rect.x1; ++x) {
      const std::size_t i = box.index(x, y);
      box.object[i] = object(rng);
      const double onPlane = plane.a * (x + 0.5) + plane.row(y + 0.5);
      // On the face, within its tolerance either side, or anywhere.
      const int k = pick(rng);
      box.w[i] = k == 0   ? onPlane
                 : k == 1 ? onPlane * (1.0 + 0.5 * SHADOW_DEPTH_TOLERANCE)
                 : k == 2 ? onPlane * (1.0 - 2.0 * SHADOW_DEPTH_TOLERANCE)
                          : w(rng);
    }
  }
  std::uniform_int_distribution<int> byte(0, 3);
  std::uniform_int_distribution<std::uint32_t> level(0, 5);
  for (std::size_t r = 0; r < box.flags.size(); ++r) {
    box.flags[r] = std::uint8_t(byte(rng));
    box.objectLevel[r] = r % 7 == 0 ? 0xffffffffu : level(rng);  // one more wraps to 0
  }
  return box;
}

// Sets the Sf level of about half the light's cells to its current point source.
void setSomeSfLevels(std::mt19937& rng, BufferBox& box, int light) {
  std::bernoulli_distribution half(0.5);
  const std::uint32_t epoch = box.lightEpoch[std::size_t(light)];
  for (std::size_t i = 0; i < box.cells(); ++i)
    box.sfEpoch[box.record(light, i)] = half(rng) ? epoch : epoch - 1;
}

// A random convex polygon over the box (often past its sides) with a depth plane that crosses the
// cells' depths.
VolumeFace randomFace(std::mt19937& rng, bool front) {
  std::uniform_real_distribution<double> u(-4.0, 30.0), slope(-0.05, 0.05), c(0.8, 2.2);
  VolumeFace f;
  f.front = front;
  for (;;) {
    const glm::dvec2 a{u(rng), u(rng)}, b{u(rng), u(rng)}, d{u(rng), u(rng)};
    // A triangle, or on every third face a quad with a vertex on a pixel centre.
    std::vector<glm::dvec2> v{a, b, d};
    if (rng() % 3 == 0) v = {{std::floor(a.x) + 0.5, std::floor(a.y) + 0.5}, b, d};
    if (makeScreenPolygon(v, DepthPlane{slope(rng), slope(rng), c(rng)}, f.poly)) return f;
  }
}

struct Chosen {
  std::vector<std::uint8_t> flags;  // per tile of 4 x 4, 6 across and 3 down
  TileMask mask;
};

Chosen randomTiles(std::mt19937& rng, const BufferBox& box) {
  Chosen c;
  c.flags.resize(6 * 3);
  for (auto& f : c.flags) f = std::uint8_t(rng() % 2);
  c.mask = TileMask{box.rect.x0, box.rect.y0, 2, 6, c.flags.data()};
  return c;
}

TEST(ShadowFaces, SpansSetTheLevelsAndNoteTheBlockedCellsOfEveryOwnedCell) {
  std::mt19937 rng(31);
  int blocked = 0, front = 0;
  for (int trial = 0; trial < 600; ++trial) {
    const int light = int(rng() % 2);
    const VolumeFace face = randomFace(rng, trial % 2 == 0);
    BufferBox box = randomBox(rng, face.poly.depth);
    resetPointSourceLevels(box, light, box.rect);
    setSomeSfLevels(rng, box, light);
    box.blockedCells = {7};  // what earlier faces noted stays first
    const BufferBox before = box;
    // Every box, then a clip of some rows, then chosen tiles within the clip.
    const PixelRect clip{0, 7 + int(rng() % 4), 100, 12 + int(rng() % 4)};
    const Chosen tiles = randomTiles(rng, box);
    const int variant = trial % 3;
    renderShadowFace(box, light, face, CASTER, VolumeMode::Paper,
                     variant == 2 ? &tiles.mask : nullptr, variant >= 1 ? &clip : nullptr);

    const std::uint32_t epoch = box.lightEpoch[std::size_t(light)];
    std::vector<std::uint32_t> cells{7};
    for (int y = box.rect.y0; y < box.rect.y1; ++y) {
      for (int x = box.rect.x0; x < box.rect.x1; ++x) {
        const std::size_t i = box.index(x, y), r = box.record(light, i);
        bool visited = ownsCentre(face.poly, x + 0.5, y + 0.5);
        if (variant >= 1) visited = visited && y >= clip.y0 && y < clip.y1;
        if (variant == 2)
          visited = visited && tiles.flags[std::size_t(((y - 5) >> 2) * 6 + ((x - 3) >> 2))];
        const int object = box.object[i];
        const double wFace = face.poly.depth.a * (x + 0.5) + face.poly.depth.row(y + 0.5);
        const double tol = SHADOW_DEPTH_TOLERANCE * box.w[i];
        const bool surface = object >= 0 && object != CASTER;
        const bool sets =
            visited && surface && (face.front ? wFace > box.w[i] + tol : wFace < box.w[i] - tol);
        std::uint8_t flags = before.flags[r];
        std::uint32_t sf = before.sfEpoch[r], sb = before.sbEpoch[r];
        if (sets && face.front) {
          flags |= SF_EXISTS;
          sf = epoch;
          ++front;
        }
        if (sets && !face.front) {
          flags |= SB_EXISTS;
          sb = epoch;
          if (sf == epoch) cells.push_back(std::uint32_t(i));
        }
        ASSERT_EQ(box.flags[r], flags) << "trial " << trial << " cell " << x << "," << y;
        ASSERT_EQ(box.sfEpoch[r], sf) << "trial " << trial << " cell " << x << "," << y;
        ASSERT_EQ(box.sbEpoch[r], sb) << "trial " << trial << " cell " << x << "," << y;
      }
    }
    // In the order of the rows, each from left to right.
    ASSERT_EQ(box.blockedCells, cells) << "trial " << trial;
    blocked += int(cells.size()) - 1;
    // The other light's records are untouched.
    for (std::size_t i = 0; i < box.cells(); ++i) {
      const std::size_t r = box.record(1 - light, i);
      ASSERT_EQ(box.flags[r], before.flags[r]);
      ASSERT_EQ(box.sfEpoch[r], before.sfEpoch[r]);
      ASSERT_EQ(box.sbEpoch[r], before.sbEpoch[r]);
    }
  }
  // Both kinds of face did something, so the agreement is not empty.
  EXPECT_GT(blocked, 100);
  EXPECT_GT(front, 100);
}

// Every cell of `rect` with a surface that is not the caster's: both records, one more on the
// object level, and under the union the point source's bit and its transmission times `pass`.
BufferBox blockedByHand(const BufferBox& before, const Scene& scene, int light, int point,
                        const PixelRect& rect) {
  BufferBox box = before;
  const std::size_t n = std::size_t(scene.lights[std::size_t(light)].n());
  const float pass =
      scene.attenuateTransparent ? float(scene.objects[CASTER].material.transmittance) : 0.0f;
  for (int y = rect.y0; y < rect.y1; ++y) {
    for (int x = rect.x0; x < rect.x1; ++x) {
      const std::size_t i = box.index(x, y), r = box.record(light, i);
      if (box.object[i] < 0 || box.object[i] == CASTER) continue;
      box.flags[r] |= SF_EXISTS | SB_EXISTS;
      ++box.objectLevel[r];
      if (scene.fusion != Fusion::Union) continue;
      box.unionSets.plane(light, point / 32)[i] |= 1u << (point % 32);
      if (float* t = box.unionSets.transmission(light)) t[i * n + std::size_t(point)] *= pass;
    }
  }
  return box;
}

void expectSameRecords(const BufferBox& got, const BufferBox& want, const std::vector<int>& points,
                       const std::string& where) {
  ASSERT_EQ(got.flags, want.flags) << where;
  ASSERT_EQ(got.objectLevel, want.objectLevel) << where;
  if (got.unionSets.empty()) return;
  for (int light = 0; light < 2; ++light) {
    const std::size_t words = std::size_t(got.unionSets.words(light));
    for (std::size_t w = 0; w < words; ++w) {
      for (std::size_t i = 0; i < got.cells(); ++i)
        ASSERT_EQ(got.unionSets.plane(light, int(w))[i], want.unionSets.plane(light, int(w))[i])
            << where << " light " << light << " word " << w << " cell " << i;
    }
    const float* a = got.unionSets.transmission(light);
    const float* b = want.unionSets.transmission(light);
    ASSERT_EQ(a == nullptr, b == nullptr);
    for (std::size_t k = 0; a && k < got.cells() * std::size_t(points[std::size_t(light)]); ++k)
      ASSERT_EQ(a[k], b[k]) << where << " light " << light << " value " << k;
  }
}

TEST(ShadowFaces, BlockRectRaisesEveryCellButTheCastersAndTheEmpty) {
  std::mt19937 rng(37);
  const std::vector<int> points{40, 3};
  for (int trial = 0; trial < 300; ++trial) {
    Scene scene;
    scene.lights.resize(2);
    for (int l = 0; l < 2; ++l) scene.lights[std::size_t(l)].points.resize(std::size_t(points[l]));
    scene.objects.resize(3);
    scene.objects[CASTER].material.transmittance = 0.375;
    const int kind = trial % 3;  // max, union, union with transmissions
    scene.fusion = kind == 0 ? Fusion::Max : Fusion::Union;
    scene.attenuateTransparent = kind == 2;
    BufferBox box = randomBox(rng, DepthPlane{0, 0, 1});
    if (kind > 0) {
      box.unionSets.allocate(points, box.cells(), kind == 2);
      for (int l = 0; l < 2; ++l) {
        for (int w = 0; w < box.unionSets.words(l); ++w) {
          for (std::size_t i = 0; i < box.cells(); ++i)
            box.unionSets.plane(l, w)[i] = std::uint32_t(rng());
        }
        float* t = box.unionSets.transmission(l);
        for (std::size_t k = 0; t && k < box.cells() * std::size_t(points[std::size_t(l)]); ++k)
          t[k] = float(rng() % 9) / 8.0f;
      }
    }
    const int light = int(rng() % 2);
    const int point = int(rng() % std::uint32_t(points[std::size_t(light)]));
    // Any rectangle of the box: 1 to 21 cells wide, the whole box among them.
    const int x0 = 3 + int(rng() % 21), y0 = 5 + int(rng() % 11);
    const PixelRect rect = trial % 10 == 0 ? box.rect
                                           : PixelRect{x0, y0, x0 + 1 + int(rng() % (24 - x0)),
                                                       y0 + 1 + int(rng() % (16 - y0))};
    const BufferBox want = blockedByHand(box, scene, light, point, rect);
    blockRect(box, scene, light, CASTER, point, rect);
    expectSameRecords(box, want, points, "trial " + std::to_string(trial));
  }
}

}  // namespace
}  // namespace tempus
