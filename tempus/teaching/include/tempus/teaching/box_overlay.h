#pragma once
// Drawings on the GMR-27's overlay plane, as command words: each buffer box's outline and number
// (written after the box's own words), line segments such as a shadow volume's wireframe, text,
// and a view's legend (whose swatches go to the image channels). It uses the protocol's encoders
// only. docs/architecture.md, "Who writes words", lists every component that makes words.
//
// Models: a host drawing with the display's own graphics: vectors by EGW through the GWRITE bit
// of a register load (PGPLOT's four-word line), a chained outline under LUM EBA|LBA (it1.c's
// border), characters by WAC in 7 x 9 cells advanced by LEB 7 (gwstr), all into the overlay
// channel selected by LDC.
// Sources: docs/reference/gmr27-sources.md, "Write mode" (LWM V, Z), "Update mode", "The W bit",
// "Channels and subchannels" (LDC, LSM as the drawn colour), "Vectors and rectangles" (end (Ea+Eb,
// La+Lb) mod 512), "Characters" and "Pixel stores" (the overlay: LDC bit 3 on the default unit,
// bit 2 on the Maryland one); docs/renderer.md, "Screen conventions" (Device).
// Not emulated: nothing; the 1984 program is not known to have drawn on the overlay
// (FIDELITY: beyond 1984, for teaching).
#include <string>
#include <vector>

#include <grinnell/protocol/word.h>

#include "tempus/box_sink.h"
#include "tempus/box_writer.h"
#include "tempus/index_coder.h"

namespace tempus {

// A segment in device coordinates (element, line; line 0 at the bottom), both ends drawn.
struct DeviceSegment {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool operator==(const DeviceSegment&) const = default;
};

// The LDC bit of the overlay: 010 on the default unit, 04 on the Maryland one.
unsigned overlayChannel(DeviceLayout layout);

// The outline of the box's pixels (its outermost rows and columns) as four chained vectors, then
// its index in decimal in the box's top-left corner when the digits fit inside the box (2 pixels
// from its left edge, 2 below its top; 7 x 9 cells). `imageHeight` places image rows on device
// lines (line H - 1 - Y). 14 words, plus 5 and one per digit for the number.
std::vector<grinnell::protocol::Word> boxOutlineWords(const BoxPlace& place, int imageHeight,
                                                      DeviceLayout layout);
// Whether the number of box `index` fits inside a w x h box.
bool boxNumberFits(int index, int w, int h);

// The segments as vectors: 4 words of set-up, then 4 per segment (LEA, LLA, LEB, LLB with GWRITE).
std::vector<grinnell::protocol::Word> segmentWords(const std::vector<DeviceSegment>& segments,
                                                   DeviceLayout layout);

// A text line in the overlay, its first 7 x 9 cell's lower-left corner at device (x, y).
// Characters outside the device's set (040-0137) are sent as they are and fold on the device.
std::vector<grinnell::protocol::Word> textWords(const std::string& text, int x, int y,
                                                unsigned channels);

// A view's legend in the picture's top-left corner: a backing rectangle of the background's index
// and a 9 x 9 swatch of each entry's index in the image channels (so the colour maps colour them
// as they colour the view), the overlay cleared over the backing (the box outlines and numbers
// drawn before do not cross the legend), and each label beside its swatch on the overlay in the
// device's characters. Entry k's swatch covers elements 5-13 and lines top - 10 - 11k to top - 2 - 11k,
// top = imageHeight - 3; the label starts at element 18. The last entry (the background) is
// the backing's index.
std::vector<grinnell::protocol::Word> legendWords(const std::vector<LegendEntry>& entries,
                                                  int imageWidth, int imageHeight,
                                                  DeviceLayout layout);
// The legend's rectangle in image pixels (x0, y0 from the top; x1, y1 past the end).
PixelRect legendRect(const std::vector<LegendEntry>& entries, int imageWidth, int imageHeight);

}  // namespace tempus
