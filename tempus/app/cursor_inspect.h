#pragma once
// The cell inspector on the device: the operator moves cursor 1 over the picture and presses
// ENTER; the host, waiting for the cursor interrupt, reads the cursor's position back through the
// cursor card and prints the cell record there (tempus render --window --inspect).
//
// Models: a 1984 host's interactive pick: wait for the interrupt word after ENTER (SPD 02000,
// RPD: `000004`), then read cursor 1's element and line words (SPD 04, LPA 2, RPD, two words:
// `0 00F 0CL AAA AAA AAA`; reading the line word resets the ENTER flag).
// Sources: docs/reference/gmr27-sources.md, "Readback" (cursor readback), "Interrupt reads" (the
// interrupt wait) and "Independent cursors" (the trackball moves a cursor);
// the paper, "A Modified Depth-Buffer" (the record).
// Not emulated: the blocking DMA read: the host looks at the device's interrupt flag before it
// reads, so a read never stalls (FIDELITY).
#include <iosfwd>
#include <optional>

#include <grinnell/device/device.h>
#include <grinnell/protocol/word_sink.h>
#include <tempus/frame_geometry.h>
#include <tempus/scene.h>

namespace tempus::app {

// Where cursor 1 stands, read through the words: image pixel (x, y), y from the top.
struct CursorPick {
  int x = 0, y = 0;
  bool inside = false;  // within the image
};

// When ENTER has been pressed: reads the interrupt word and cursor 1's position through `words`
// (whose first sink answers the reads) and returns the pixel; nothing when no ENTER is pending.
std::optional<CursorPick> readCursorPick(grinnell::protocol::WordSink& words,
                                         const grinnell::device::Device& device, int width,
                                         int height);

// Prints the record of the picked cell (and, with `trace`, every step of the shadow algorithm
// for it), as tempus inspect does; a pick off the image says so.
void printPick(std::ostream& out, const CursorPick& pick, const Scene& scene,
               const FrameGeometry& geometry, bool trace);

}  // namespace tempus::app
