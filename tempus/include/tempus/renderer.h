#pragma once
// The box pipeline: for each buffer box in display order, tiling, shadows, shading and
// transparency, then the finished box to the sink (the paper: "The rendering, shadowing, and
// shading algorithms are repeated for each of the buffer boxes").
//
// Boxes may be computed on several threads; they are delivered in display order, one at a time,
// from the calling thread, so sinks need no locking and traces are the same for any thread count.
// Every cell depends only on its global pixel position, so image and record bytes are the same for
// any box size and thread count.
#include <array>
#include <cstddef>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "tempus/box_sink.h"
#include "tempus/frame_geometry.h"
#include "tempus/scene.h"
#include "tempus/shadows.h"

namespace tempus {

// The order boxes are computed and delivered in. Box indices always count from 0 at the top-left,
// row by row; the order only changes when each arrives.
enum class BoxOrder {
  RowMajor,     // top row first, left to right (the default)
  BottomUp,     // bottom row first, left to right: the device's line order
  Serpentine,   // rows top to bottom, alternating direction
  ColumnMajor,  // left column first, top to bottom
  CentreOut,    // nearest the image centre first
};
// The orders' names, by enumerator: the one table the command lines and the page read.
inline constexpr std::array<std::string_view, 5> BOX_ORDER_NAMES{"rows", "bottom-up", "serpentine",
                                                                 "columns", "centre-out"};
bool parseBoxOrder(const std::string& name, BoxOrder& out);

std::vector<BoxPlace> boxOrder(const Scene& scene, BoxOrder order);

// Buffer boxes kept between frames, so that a program rendering frame after frame (the window,
// tempus reproduce, the benchmarks) reuses their arrays instead of allocating them again: with two
// threads, fresh arrays cost a page fault per page on first touch, and the kernel serialises
// them. Only the arrays' capacity is kept; renderBox sets every cell of a box it is given. Safe
// to share between threads.
class BoxPool {
 public:
  std::unique_ptr<BufferBox> take();  // a kept box, or a new one
  void give(std::unique_ptr<BufferBox> box);
  std::size_t kept() const;

 private:
  mutable std::mutex m_mutex;
  std::vector<std::unique_ptr<BufferBox>> m_boxes;
};

struct RenderOptions {
  int threads = 1;
  BoxOrder order = BoxOrder::RowMajor;
  // Keep every box's Sf/Sb records exactly as the paper's steps leave them (BufferBox::exactRecords);
  // darkness levels, images and record files are the same either way.
  bool exactRecords = false;
  // Where the frame's boxes come from and go back to; none: a pool of this frame only.
  BoxPool* pool = nullptr;
  // Called from the delivering thread after each box.
  std::function<void(int delivered, int total)> progress;
  // Called from the delivering thread before each box is delivered, with the number delivered so
  // far; it may wait there (a paused run: the threads stop when the boxes in flight are done).
  // False ends the frame at once: no further box is delivered or started, and the sink's
  // endFrame is not called. None: every box goes.
  std::function<bool(int delivered, int total)> proceed;
};

// Renders one box of the frame into `box` (allocated here).
void renderBox(const Scene& scene, const FrameGeometry& geometry, const PixelRect& rect,
               BufferBox& box, ShadowTrace* trace = nullptr);

// True when every box was delivered; false when options.proceed ended the frame.
bool renderFrame(const Scene& scene, const FrameGeometry& geometry, BoxSink& sink,
                 const RenderOptions& options);

}  // namespace tempus
