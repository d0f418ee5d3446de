#pragma once
// A peer for the benchmark: the same frame's shadows found by a ray tracer, Intel's Embree, instead
// of shadow volumes. One primary ray through each pixel centre finds the visible face; from the
// point it hits, one shadow ray to each point source of each light says whether a caster blocks it.
// The number of blocked point sources is what TEMPUS's darkness level counts when every blocked
// point source counts once: under `option fusion union`, or with a single caster, where the Max
// rule and the union agree. compare() checks the two cell by cell.
//
// Used by the benchmark (bench/embree/embree_bench.cpp) and by the test that checks the counts
// (tests/embree/); both are built only when Debian's libembree-dev is found. Nothing of TEMPUS
// uses it. Embree traces in single precision; the tolerances below are why that does not change
// a count away from the shadow faces.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <tempus/box_sink.h>
#include <tempus/scene.h>

namespace bench::peer {

// A shadow ray starts this far (relative to the scene's size, at least 1) from the surface it
// leaves, on the point source's side of it, so that it does not meet the face it starts on. In
// Figure 15 (28 units across) that is 2.8e-6, some five times the single-precision rounding of a
// coordinate 10 units from the origin; the tests find no cell where the ray meets its own face.
inline constexpr double OFFSET_RELATIVE = 1e-7;
// A cell whose counts differ is set aside when its point lies within this distance (relative to
// the scene's size, at least 1) of a shadow volume's side face, by the independent answer in
// tests/support (shadow_planes.h): there a double-precision plane test and a single-precision ray
// may each decide the tie their own way. It is the band the renderer's oracle tests exclude.
inline constexpr double EXCLUSION_RELATIVE = 1e-6;

// One frame's visible faces, points and counts, whoever made them.
struct FrameCounts {
  int width = 0, height = 0, lights = 0;
  std::vector<int> object;      // per pixel (row by row from the top): the object seen, -1 for none
  std::vector<int> face;        // the face of it
  std::vector<tempus::Vec3> P;  // the point seen at the pixel centre
  std::vector<std::uint32_t> blocked;  // [light * pixels + pixel]: point sources blocked
  void resize(int w, int h, int l);
  std::size_t pixels() const { return std::size_t(width) * std::size_t(height); }
};

// Collects TEMPUS's records of a frame: the object, face and point of each cell and, per light,
// its darkness level (0 where no Sf record exists).
class RecordsSink : public tempus::BoxSink {
 public:
  explicit RecordsSink(FrameCounts& out) : m_out(out) {}
  void beginFrame(const tempus::Scene& scene, const std::vector<tempus::BoxPlace>& order) override;
  void deliver(const tempus::BoxPlace& place, const tempus::BufferBox& box) override;

 private:
  FrameCounts& m_out;
};

// How the shadow rays of a point are handed to Embree: one call per ray, or one per packet of up
// to 16 rays (the point's rays to 16 point sources of a light, which share their origin).
enum class Rays { Single, Packets };

// The scene's opaque drawn faces and its casters in one Embree scene (a ray mask tells them apart),
// on a device with `threads` threads for its own work, shadow rays given as `rays` says. Throws std::invalid_argument for what the
// peer does not trace: transparent objects, a light's casting shape, a face that is not convex,
// a scene rendered without shadows.
class EmbreeFrame {
 public:
  EmbreeFrame(const tempus::Scene& scene, int threads, Rays rays = Rays::Packets);
  ~EmbreeFrame();
  EmbreeFrame(const EmbreeFrame&) = delete;
  EmbreeFrame& operator=(const EmbreeFrame&) = delete;

  // Builds the scene's acceleration structure anew (as a frame of TEMPUS builds its volumes anew),
  // then traces every pixel on `threads` threads (the calling one and threads - 1 more), rows
  // handed out one at a time. The result does not depend on the thread count.
  void trace(FrameCounts& out, int threads);
  // Shadow rays traced by the last trace().
  std::uint64_t shadowRays() const { return m_shadowRays; }

 private:
  struct Impl;
  Impl* m_impl;
  std::uint64_t m_shadowRays = 0;
};

struct Comparison {
  std::int64_t cells = 0;            // cells TEMPUS covers
  std::int64_t seenDifferently = 0;  // the primary ray met another object or face, or nothing
  std::int64_t compared = 0;         // cells seen alike, whose counts were compared
  std::int64_t shadowed = 0;         // of them, with a count above 0 for some light
  std::int64_t onShadowFace = 0;     // counts differ within the band of a shadow face: set aside
  std::int64_t mismatches = 0;       // counts differ elsewhere: an error
  // The first few mismatches, for a message.
  struct Cell {
    int x = 0, y = 0, light = 0;
    std::uint32_t tempus = 0, peer = 0;
  };
  std::vector<Cell> first;
};

// TEMPUS's darkness levels against the peer's counts, cell by cell and light by light. Throws
// std::invalid_argument when the darkness levels do not count blocked point sources once each
// (the Max rule with several casters).
Comparison compare(const tempus::Scene& scene, const FrameCounts& tempus, const FrameCounts& peer);

}  // namespace bench::peer
