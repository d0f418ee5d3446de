#pragma once
// Named bits of the mode words and of the default configuration's peripheral map.
//
// Sources: docs/reference/gmr27-sources.md, "Write mode" (LWM bits, UMD grdefs.c names), "Update
// mode" (LUM and SLU fields), "Peripheral map" (SPD bits: UMD and Utah agree on 020, 040, 0400,
// 01000, 04000), "Lookup table", "Independent cursors", "Zoom and pan" and "Byte unpacker"
// (register words).
namespace grinnell::protocol {

// LWM operand bits 7-0: B A Z V H W C C.
namespace lwm {
inline constexpr unsigned R = 0200;  // reverse (light) background; UMD LIGHT
inline constexpr unsigned LIGHT = R;
inline constexpr unsigned A = 0100;        // additive characters and graphic data; UMD ADDITV
inline constexpr unsigned Z = 0040;        // zero write; UMD ZEROW
inline constexpr unsigned V = 0020;        // EGW draws a vector (else fills a rectangle)
inline constexpr unsigned H = 0010;        // double height; UMD DHGHT
inline constexpr unsigned W = 0004;        // double width; UMD DWDTH
inline constexpr unsigned CURPOS = 0002;   // write cursor shown at (Ea+Eb, La+Lb)
inline constexpr unsigned VCURSOR = 0001;  // write cursor visible
}  // namespace lwm

// LUM operand bits 5-0 (SS LL EE), also SLU's bits 5-0; SLU adds bit 6 (I).
namespace lum {
inline constexpr unsigned EC = 001;       // Ea := Ec
inline constexpr unsigned EBA = 002;      // Ea := Ea + Eb
inline constexpr unsigned ECA = 003;      // Ea := Ea + Ec
inline constexpr unsigned LC = 004;       // La := Lc
inline constexpr unsigned LBA = 010;      // La := La + Lb
inline constexpr unsigned LCA = 014;      // La := La + Lc
inline constexpr unsigned SHOME = 020;    // scroll home
inline constexpr unsigned SDOWN = 040;    // scroll down one line
inline constexpr unsigned SUP = 060;      // scroll up one line
inline constexpr unsigned SINHBT = 0100;  // SLU only: inhibit scroll timing
}  // namespace lum

// SPD bits of the default configuration's peripheral map (the Maryland configuration has the
// digitizer at 02 and no zoom/pan card; see grinnell/device/config.h).
namespace spd {
inline constexpr unsigned DIGITIZER = 01;  // Utah fb.h Digitizer (UMD DIGITZ is 02)
inline constexpr unsigned CURSOR = 04;     // independent cursors
inline constexpr unsigned VCNTRL = 020;    // video control (grey or colour)
inline constexpr unsigned LOOKUP = 040;    // colour maps (video lookup table)
inline constexpr unsigned ZOOM = 0200;     // zoom and pan card
inline constexpr unsigned MEMORY = 0400;   // memory readback
inline constexpr unsigned UNPACK = 01000;  // byte unpacker
inline constexpr unsigned INTRP = 02000;   // cursor interrupts
inline constexpr unsigned ITESTS = 04000;  // internal self-test
}  // namespace spd

// LPA operand for the colour maps of the default configuration: bits 11-10 choose the map.
namespace lut {
inline constexpr unsigned RED = 0;
inline constexpr unsigned GREEN = 02000;
inline constexpr unsigned BLUE = 04000;
inline constexpr unsigned ALL = 06000;  // LPD writes all three maps
inline constexpr unsigned BYPASS = 1;   // LPR register 0 data: bypass the maps
}  // namespace lut

// Cursor card: LPR register 4 is the colour register (UMD CWHITE 144000); LPD bit 11 moves
// absolutely (ABSMOV); LPA = 2 * cursor + (0 element, 1 line).
namespace cursor {
inline constexpr unsigned COLOUR_REGISTER = 4;
inline constexpr unsigned ABSMOV = 04000;
}  // namespace cursor

// Zoom/pan card LPR register 0 bits (Utah fb.h).
namespace zoom {
inline constexpr unsigned X1 = 0, X2 = 1, X4 = 2, X8 = 3;  // factor, bits 1-0
inline constexpr unsigned ZWRAP = 004;
inline constexpr unsigned ZOOMON = 010;
inline constexpr unsigned ZCBLINK = 020;
inline constexpr unsigned ZCURSON = 040;
}  // namespace zoom

// Byte unpacker LPR operand bits 11-0: TT S Y and the word count (UMD IBYTES 141000 and so on,
// here without the LPR opcode).
namespace unpack {
inline constexpr unsigned IBYTES = 01000;  // image pixel pairs (bits 11-10 = 0x), S set
inline constexpr unsigned GBYTES = 05000;  // graphic-data bytes (10), S set
inline constexpr unsigned ABYTES = 07000;  // alphanumeric pairs (11), S set
inline constexpr unsigned SWTBYT = 01000;  // low byte first
inline constexpr unsigned ODDBYT = 00400;  // ignore the last byte of the last word
}  // namespace unpack

}  // namespace grinnell::protocol
