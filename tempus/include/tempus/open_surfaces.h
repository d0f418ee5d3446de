#pragma once
// Open surfaces that let light through, said out loud.
//
// The paper's shadow volumes are built from "convex, closed surfaces", so an open surface (a
// wall, a panel) casts no shadow unless its instance asks with `casts on`, and light from a point
// source passes through it to whatever lies behind. That is the default, and it stays; but when a
// ray from a point source to a visible cell of another object crosses such a surface, tempus
// render says so once per surface, naming it and the two ways to make it cast.
//
// The watch is a box sink: it reads each finished box and changes no cell, so no picture, record
// or word depends on it. It looks at a fixed sample of cells, chosen by their global position
// (every SAMPLE_STRIDE-th cell of every SAMPLE_STRIDE-th row), and at most SAMPLE_POINTS point
// sources of each light (evenly spaced in the set), so its verdict is the same for any box size,
// thread count and box order, and its cost is small beside the render's. A ray counts when the
// cell faces the source (N . L > 0, so the light would reach it) and it crosses the surface's
// interior, farther than a tolerance relative to the scene's size from its plane and edges, and
// farther from the cell than the width of the cell's pixel there: a surface nearer than that (a
// disc lying just above a floor) could shadow only slivers thinner than a pixel, and goes unsaid.
#include <cstddef>
#include <vector>

#include <surfsup/diagnostics.h>

#include "tempus/box_sink.h"
#include "tempus/scene.h"

namespace tempus {

class OpenSurfaceWatch : public BoxSink {
 public:
  static constexpr int SAMPLE_STRIDE = 2;
  static constexpr int SAMPLE_POINTS = 32;

  // Watches every open instance that does not cast and did not say `casts off`, when the scene
  // renders shadows.
  explicit OpenSurfaceWatch(const Scene& scene);
  bool active() const { return !m_surfaces.empty(); }
  void deliver(const BoxPlace& place, const BufferBox& box) override;
  // The objects light was seen to pass through, in scene order.
  std::vector<int> passedThrough() const;
  // One note per such surface, at its instance, naming it and the two ways to make it cast.
  void report(surfsup::Diagnostics& out) const;

 private:
  struct Piece {  // one convex piece of a face, in world space
    Vec3 normal{0.0};
    double d = 0.0;
    std::vector<Vec3> vertices;
    Vec3 centre{0.0};                // the vertices' mean,
    double radius2 = 0.0;            // and the square of the farthest vertex's distance from it
    std::vector<double> sourceSide;  // the plane's signed distance of each watched source
    bool sourceAbove = false, sourceBelow = false;  // any source beyond the tolerance on that side
  };
  struct Surface {
    int object = -1;
    std::vector<Piece> pieces;
    bool seen = false;
  };
  struct Source {  // one watched point source
    bool atInfinity = false;
    Vec3 position{0.0};  // a point source
    Vec3 toSource{0.0};  // at infinity: the unit direction towards it
  };
  bool crosses(const Piece& piece, std::size_t source, const Vec3& P, double sP,
               double pixel) const;
  bool lightPassesThrough(const Surface& surface, const Vec3& P, const Vec3& N) const;
  void watchCell(const Vec3& P, const Vec3& N, int object);

  const Scene* m_scene = nullptr;
  std::vector<Surface> m_surfaces;
  std::vector<Source> m_sources;
  double m_tolerance = 0.0;
};

}  // namespace tempus
