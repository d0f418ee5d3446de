#pragma once
// The character generator: 64 upper-case characters (ASCII 040-0137) in 7 x 9 cells, a font of
// the project's own design (no GMR-27 glyph bitmap survives).
//
// Sources: docs/reference/gmr27-sources.md, "Characters" (WAC "7-bit ASCII upper case only", a
// 64-character set, 7 x 9 cells; no glyphs survive, so the project supplies its own 5 x 7 font).
#include <cstdint>

namespace grinnell::device {

inline constexpr int CELL_WIDTH = 7;
inline constexpr int CELL_HEIGHT = 9;

// The cell index (0-63) of a 7-bit code. Codes outside 040-0137 fold into the set by dropping
// bit 5 of the code's upper pair (lower case to upper case, control codes to 040-077), as a
// 64-character ROM addressed by bits 6 and 4-0 would. `inSet` says whether the code was in it.
unsigned characterCell(unsigned code7, bool& inSet);

// Whether the glyph of `cell` lights column `col` (0-6, from the left) of row `row` (0-8, from
// the bottom). The glyphs are 5 x 7 in columns 1-5, rows 1-7.
bool glyphPixel(unsigned cell, int col, int row);

// The 7 x 9 bitmap of a cell: one byte per row from the bottom (row 0) up, bit 6 = column 0.
const std::uint8_t* glyphRows(unsigned cell);

}  // namespace grinnell::device
