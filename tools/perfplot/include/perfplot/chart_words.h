#pragma once
// A laid-out chart as GMR-27 command words for the default configuration, drawn with the
// display's own graphics as a host of the time would have drawn it.
//
// Models: the colour maps loaded as a palette (LPA selects each gun's map, LPD steps through its
// 256 entries), the video path reset to colour with the overlay shown, the memory erased (ERS);
// grid, series lines and markers in the three image channels with the colour index as LSM and
// Z set, vectors and filled rectangles by the GWRITE bit of the last register load, a polyline
// chained by LUM EBA|LBA; frame, ticks and text in the white overlay, characters by WAC in
// 7 x 9 cells advanced by LEB 7 under LUM EBA, additive (A) so a cell's background leaves what
// is beneath, the title at double size (H and W).
// Sources: docs/reference/gmr27-sources.md, "Write mode" (LWM R A Z V H W), "Update mode", "The W
// bit", "Channels and subchannels" (LDC, LSM as the drawn colour), "Vectors and rectangles",
// "Characters", "Pixel stores" (the default unit's channels: LDC 01 red, 02 green, 04 blue, 010
// overlay), "Lookup table", "Video control", "Independent cursors" and "Zoom and pan";
// docs/renderer.md, "Screen conventions" (Device).
// Not emulated: nothing of 1984; TEMPUS drew no charts (FIDELITY: a tool of this project).
#include <vector>

#include <grinnell/protocol/word.h>

#include "perfplot/chart_layout.h"
#include "perfplot/series.h"

namespace perfplot {

// Every word of the chart, from the palette and the erase to the last character. The series
// must be those the layout was made for.
std::vector<grinnell::protocol::Word> chartWords(const ChartLayout& layout,
                                                 const std::vector<Series>& series);

}  // namespace perfplot
