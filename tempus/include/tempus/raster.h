#pragma once
// Scan conversion of convex screen polygons, shared by the tiler and the shadow-volume renderer so
// that both use one gap-free fill rule (docs/renderer.md, "Screen conventions": rasterize shadow
// faces with the same gap-free fill rule as the tiler, or T-cracks leave lit lines through an
// umbra").
//
// The fill rule: a pixel centre belongs to a polygon when it is strictly inside every edge, or lies
// exactly on an edge whose inward direction points to +x (or, for a horizontal edge, to +y): the
// centre nudged by (e, e^2) is inside. Each edge function is evaluated from the edge's
// lexicographically first end, so two polygons sharing an edge compute exactly opposite values and
// every centre on the edge goes to exactly one of them: no overlaps, no gaps. Every value is a
// function of the global pixel position only, never of where a box or span starts.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <check/check.h>
#include <glm/vec2.hpp>

#include "tempus/camera.h"

namespace tempus {

// A rectangle of pixels, x0 <= X < x1, y0 <= Y < y1.
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return x1 <= x0 || y1 <= y0; }
  PixelRect intersect(const PixelRect& o) const {
    return {std::max(x0, o.x0), std::max(y0, o.y0), std::min(x1, o.x1), std::min(y1, o.y1)};
  }
  PixelRect unite(const PixelRect& o) const {
    if (empty()) return o;
    if (o.empty()) return *this;
    return {std::min(x0, o.x0), std::min(y0, o.y0), std::max(x1, o.x1), std::max(y1, o.y1)};
  }
};

// One edge function e(p) = A (py - uy) - B (px - ux) with the sign that makes the inside positive.
struct EdgeFunction {
  double ux = 0, uy = 0;   // the edge's lexicographically first end
  double A = 0, B = 0;     // its direction (vx - ux, vy - uy)
  double sign = 1.0;       // +1 or -1
  bool tieInside = false;  // whether a centre exactly on the edge is inside
  // Along a row py the edge is 0 at px = ux + slope (py - uy), slope = A / B (0 when B is 0, an
  // edge parallel to the rows); the inside lies right of that point when `bindsLeft`, else left.
  double slope = 0;
  bool bindsLeft = false;
  double at(double px, double py) const { return sign * (A * (py - uy) - B * (px - ux)); }
  bool inside(double px, double py) const {
    const double e = at(px, py);
    return e > 0.0 || (e == 0.0 && tieInside);
  }
};

// A convex polygon on the screen with its inverse-depth plane.
struct ScreenPolygon {
  std::vector<EdgeFunction> edges;
  DepthPlane depth;
  PixelRect bounds;  // the pixels whose centres may be inside
  // Whether every vertex lies within SPAN_ESTIMATE_RANGE pixels of the origin and every edge's
  // slope is finite, so that a row's span estimated from the slopes is within SPAN_MARGIN of the
  // exact one.
  bool moderate = false;
};

// Vertices beyond this many pixels from the origin make a span estimate too coarse to trust:
// the estimate's error is about 1e-16 times the coordinates involved.
inline constexpr double SPAN_ESTIMATE_RANGE = 1e11;
// How far (in pixels) a centre must lie inside an estimated span end for the estimate to decide
// it without the exact test.
inline constexpr double SPAN_MARGIN = 1e-3;

// Builds the polygon from screen vertices in order (either winding). Returns false for a polygon
// with no area.
bool makeScreenPolygon(const std::vector<glm::dvec2>& v, const DepthPlane& depth,
                       ScreenPolygon& out);

// Whether the polygon owns the pixel centre (px, py): the exact test every pixel obeys.
inline bool ownsCentre(const ScreenPolygon& poly, double px, double py) {
  for (const EdgeFunction& e : poly.edges) {
    if (!e.inside(px, py)) return false;
  }
  return true;
}

// The pixels of row y (within r) whose centres the polygon owns: [xs, xe], or false when none.
//
// The span is estimated from the edge equations; a centre farther than SPAN_MARGIN inside both
// estimated ends is owned, and the exact test settles only the centres near an end (or every end
// when the polygon's coordinates are too large for the estimate). A convex polygon owns an
// interval of every row, so the result is the same set as testing every pixel.
//
// A moderate polygon's estimate takes one multiplication per edge, no division: ux + slope (py -
// uy) is within about 4e-16 (|ux| + |px - ux|) of the point px where the edge is 0, some 1e-4
// pixels for the largest coordinates that matter (vertices within SPAN_ESTIMATE_RANGE, a crossing
// within the row's pixels), far inside SPAN_MARGIN; a crossing farther off is beyond the row's
// pixels, and clamped, on the same side as the true one. Since the span is the exact test's set
// whichever estimate within the margin is used, the spans are those the divided estimate gives.
// Other polygons divide, as -c0 / c1 below, and walk every end with the exact test.
inline bool rowSpan(const ScreenPolygon& poly, const PixelRect& r, int y, int& xs, int& xe) {
  const double lowest = r.x0 - 2.0, highest = r.x1 + 1.0;
  const double py = y + 0.5;
  double left = lowest, right = highest;
  if (poly.moderate) {
    for (const EdgeFunction& e : poly.edges) {
      if (e.B == 0.0) {
        if (!e.inside(r.x0 + 0.5, py)) return false;  // parallel to the row: the same all along
        continue;
      }
      const double cross = e.ux + e.slope * (py - e.uy);
      left = e.bindsLeft ? std::max(left, cross) : left;
      right = e.bindsLeft ? right : std::min(right, cross);
    }
  } else {
    // Each edge is c0 + c1 px >= 0 along the row: a bound on px.
    for (const EdgeFunction& e : poly.edges) {
      const double c1 = -e.sign * e.B;
      const double c0 = e.sign * (e.A * (py - e.uy) + e.B * e.ux);
      if (c1 > 0.0) {
        left = std::max(left, -c0 / c1);
      } else if (c1 < 0.0) {
        right = std::min(right, -c0 / c1);
      } else if (!e.inside(r.x0 + 0.5, py)) {
        return false;  // an edge parallel to the row: the same answer all along it
      }
    }
  }
  if (!(left <= right + 2.0)) return false;
  if (poly.moderate) {
    // The first centre past left + margin and the last before right - margin are owned; only a
    // centre within the margin of an end needs the exact test.
    xs = int(std::clamp(std::ceil(left + SPAN_MARGIN - 0.5), lowest, highest));
    xe = int(std::clamp(std::floor(right - SPAN_MARGIN - 0.5), lowest, highest));
    xs = std::max(xs, r.x0);
    xe = std::min(xe, r.x1 - 1);
    if (xs - 1 >= r.x0 && xs - 0.5 > left - SPAN_MARGIN && ownsCentre(poly, xs - 0.5, py)) --xs;
    if (xe + 1 < r.x1 && xe + 1.5 < right + SPAN_MARGIN && ownsCentre(poly, xe + 1.5, py)) ++xe;
    if (xs <= xe) return true;
    // A span too short for the margins: settle it exactly.
    xs = std::max(r.x0, int(std::floor(left - 0.5)));
    xe = std::min(r.x1 - 1, int(std::ceil(right - 0.5)));
    while (xs <= xe && !ownsCentre(poly, xs + 0.5, py)) ++xs;
    while (xe >= xs && !ownsCentre(poly, xe + 0.5, py)) --xe;
    return xs <= xe;
  }
  // From centre coordinates to pixel indices, two pixels wide of the estimate, then settled.
  xs = int(std::clamp(std::floor(left - 0.5) - 1.0, lowest, highest));
  xe = int(std::clamp(std::ceil(right - 0.5) + 1.0, lowest, highest));
  xs = std::max(xs, r.x0);
  xe = std::min(xe, r.x1 - 1);
  while (xs > r.x0 && ownsCentre(poly, xs - 0.5, py)) --xs;
  while (xs <= xe && !ownsCentre(poly, xs + 0.5, py)) ++xs;
  if (xs > xe) return false;
  while (xe < r.x1 - 1 && ownsCentre(poly, xe + 1.5, py)) ++xe;
  while (xe > xs && !ownsCentre(poly, xe + 0.5, py)) --xe;
  return true;
}

// Calls span(y, xs, xe) for every row of `clip` where the polygon owns the centres of pixels xs to
// xe; the inverse depth at pixel x of the row is poly.depth.a * (x + 0.5) + poly.depth.row(y +
// 0.5).
template <class Span>
void rasterizeSpans(const ScreenPolygon& poly, const PixelRect& clip, Span&& span) {
  const PixelRect r = poly.bounds.intersect(clip);
  if (r.empty()) return;
  for (int y = r.y0; y < r.y1; ++y) {
    int xs, xe;
    if (rowSpan(poly, r, y, xs, xe)) {
      // The callers index their arrays by the span: it lies inside the clip.
      DCHECK_GE(xs, r.x0);
      DCHECK_LE(xs, xe);
      DCHECK_LT(xe, r.x1);
      span(y, xs, xe);
    }
  }
}

// Calls visit(X, Y, w) for every pixel of `clip` whose centre the polygon owns, w its inverse depth
// there, in row-major order.
template <class Visit>
void rasterize(const ScreenPolygon& poly, const PixelRect& clip, Visit&& visit) {
  rasterizeSpans(poly, clip, [&](int y, int xs, int xe) {
    const double rowDepth = poly.depth.row(y + 0.5);
    for (int x = xs; x <= xe; ++x)
      visit(x, y, poly.depth.a * (x + 0.5) + rowDepth);  // w: the plane
  });
}

// Square tiles of a box, some of them chosen: a flag per tile, row by row from the box's corner.
struct TileMask {
  int x0 = 0, y0 = 0;                    // the box's corner
  int shift = 3;                         // tiles of 2^shift pixels
  int across = 0;                        // tiles per row
  const std::uint8_t* chosen = nullptr;  // the caller's clip keeps to its rows
};

// As rasterizeSpans, but cut to the chosen tiles: span(y, xs, xe) for each run of a row inside
// chosen tiles side by side.
template <class Span>
void rasterizeTileSpans(const ScreenPolygon& poly, const PixelRect& clip, const TileMask& mask,
                        Span&& span) {
  const int size = 1 << mask.shift;
  rasterizeSpans(poly, clip, [&](int y, int xs, int xe) {
    DCHECK_GE(y, mask.y0);
    DCHECK_GE(xs, mask.x0);
    DCHECK_LT((xe - mask.x0) >> mask.shift, mask.across);
    const std::uint8_t* row =
        mask.chosen + std::size_t(((y - mask.y0) >> mask.shift) * mask.across);
    // Chosen tiles side by side make one run.
    for (int t = (xs - mask.x0) >> mask.shift, last = (xe - mask.x0) >> mask.shift; t <= last;
         ++t) {
      if (!row[t]) continue;
      const int first = t;
      while (t < last && row[t + 1]) ++t;
      span(y, std::max(xs, mask.x0 + first * size), std::min(xe, mask.x0 + t * size + size - 1));
    }
  });
}

}  // namespace tempus
