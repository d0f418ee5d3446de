#pragma once
// The boxes' arrival paced, as `tempus render --pace` and the browser page pace it: a fixed wait
// before each box, or the time the VAX-11/780 cost model (vax_model.h) gives each box, scaled.
//
// Models: the 1984 display filling box by box as the machine finished each one; the wait before
// box k of the order is the model's time for computing and sending it, and box 0 also waits for
// the frame's set-up and the box writer's prologue.
// Sources: docs/vax-pace.md (the model and its numbers); docs/teaching.md, "The buffer boxes in
// order" (--pace).
// Not emulated: the 1984 program paced nothing; it sent each box as soon as it was computed
// (FIDELITY: beyond 1984, for teaching).
#include <string>

#include "tempus/box_writer.h"
#include "tempus/frame_geometry.h"
#include "tempus/scene.h"
#include "tempus/teaching/box_stats.h"
#include "tempus/teaching/vax_model.h"

namespace tempus {

struct Pace {
  enum class Kind { None, Seconds, Vax };
  Kind kind = Kind::None;
  double seconds = 0.0;  // per box, for Seconds
  double scale = 1.0;    // the model's time times this, for Vax
};

// The longest wait before one box, in seconds (an hour, as gmr27's --pace).
inline constexpr double MAX_PACE_SECONDS = 3600.0;

// "0.25", "vax", "vax:0.01" (and "" or "0": no pace); false with `error` naming --pace.
bool parsePace(const std::string& text, Pace& out, std::string& error);

// The VAX-11/780 model's time of one frame as its boxes arrive, by stage.
class VaxFrameModel {
 public:
  // Starts a frame: the set-up's time (countFrameOperations) and the display time of the
  // writer's prologue words, both before box 0.
  void begin(const Scene& scene, const FrameGeometry& geometry, const BoxWriterOptions& writer);
  // The seconds the model gives a box whose counts are `stats` (its words to the display in
  // stats.words): its own time, and for the first box of the order also the frame's start.
  double seconds(const BoxStats& stats, bool first) const;
  // The same, with the box's time added to the frame's.
  double add(const BoxStats& stats, bool first);
  // The frame so far: the start, and every box added.
  const VaxTime& frame() const { return m_frame; }
  // The time before box 0 (the set-up, and the prologue's words as display time).
  const VaxTime& start() const { return m_start; }

 private:
  VaxTime m_start, m_frame;
};

}  // namespace tempus
