// The box writer: finished buffer boxes as GMR-27 command words.
//
// Models: see box_writer.h; the exact words are listed in docs/box-writer.md.
// Sources: docs/box-writer.md, "The words of one box" and "Codes and the row flip";
// docs/renderer.md, "Screen conventions" (Device, Colour); docs/gmr27.md, "Configurations";
// docs/reference/gmr27-sources.md, "Box words", "Image loading", "Write mode", "Update mode",
// "Register loads", "Video control", "Lookup table", "Zoom and pan" and "Byte unpacker".
// Not emulated: the DR11-B's transfer limits.
#include "tempus/box_writer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <span>

#include <check/check.h>
#include <fpmath/fpmath.h>
#include <grinnell/protocol/encode.h>
#include <grinnell/protocol/mode_bits.h>

#include "tempus/encode8.h"
#include "tempus/lanes.h"

namespace tempus {

namespace enc = grinnell::protocol::encode;
namespace lum = grinnell::protocol::lum;
namespace lwm = grinnell::protocol::lwm;
namespace lut = grinnell::protocol::lut;
namespace spd = grinnell::protocol::spd;
namespace unpack = grinnell::protocol::unpack;
namespace zoom = grinnell::protocol::zoom;
using grinnell::protocol::Word;

namespace {

// LDC bits of the colour channels and of every channel (for the erase, which clears the overlay
// as well). Default: R, G, B at bits 0, 1, 2 and the overlay at bit 3; Maryland: the two image
// channels at bits 0 and 1 (LDC 03, "IMAGECH 3") and the overlay at bit 2 ("OVERLAY 4").
constexpr unsigned DEFAULT_ALL_CHANNELS = 017;
constexpr unsigned MARYLAND_IMAGE = 03;
constexpr unsigned MARYLAND_ALL_CHANNELS = 07;

// The write mode of every box and of the erase: Z on (pixel := data, or := LSM for the erase's
// rectangle), V off (EGW fills a rectangle), no cursor, normal size (gmr27-sources.md, "Image
// loading": gopen's default `LWM|ZERO`, 024040).
constexpr unsigned WRITE_MODE = lwm::Z;
// After each WID, Ea := Ea + Eb (LUM 026002); at the end of each row, La := La + Lb and
// Ea := Ec (SLU 034011), the ULISP pattern of gmr27-sources.md, "Image loading".
constexpr unsigned PIXEL_UPDATE = lum::EBA;
constexpr unsigned ROW_UPDATE = lum::LBA | lum::EC;

unsigned mapSize(DeviceLayout layout) { return layout == DeviceLayout::Default ? 256u : 4096u; }

// One displayed 8-bit level of the Default maps for code i.
unsigned level8(ColourMapKind kind, double gamma, unsigned i) {
  switch (kind) {
    case ColourMapKind::Identity: return i;
    case ColourMapKind::Invert: return 255u - i;
    case ColourMapKind::Gamma:
      // FIDELITY: the paper does not say what maps its host loaded; a gamma map is offered beyond
      // the identity default, coded by the one intensity-to-code function.
      return encode8(fpmath::pow(double(i) / 255.0, 1.0 / gamma));
  }
  return i;
}

// One displayed 4-bit level of the Maryland table for a 4-bit level n: the top four bits of the
// 8-bit level, as the box writer takes the top four bits of each code.
unsigned level4(ColourMapKind kind, double gamma, unsigned n) {
  switch (kind) {
    case ColourMapKind::Identity: return n;
    case ColourMapKind::Invert: return 15u - n;
    case ColourMapKind::Gamma:
      return unsigned(encode8(fpmath::pow(double(n) / 15.0, 1.0 / gamma))) >> 4;
  }
  return n;
}

// The zoom/pan card's factor field (bits 1-0) for a factor of 1, 2, 4 or 8; 0 for any other.
unsigned zoomCode(unsigned factor) {
  switch (factor) {
    case 2: return zoom::X2;
    case 4: return zoom::X4;
    case 8: return zoom::X8;
    default: return zoom::X1;
  }
}

bool zoomed(const BoxWriterOptions& o) { return o.zoom.factor != 1; }

// A false-colour view's map entries: in the default configuration each gun's map holds its
// component of the palette (component 0 red, 1 green, 2 blue), so the one index in all three
// channels shows the palette colour; in the Maryland one the single table holds each colour as
// 4:4:4, the top four bits of each component. Entries past the palette are black.
std::vector<unsigned> paletteEntries(const IndexCoder& coder, DeviceLayout layout,
                                     unsigned component) {
  const std::vector<PaletteColour>& palette = coder.palette();
  std::vector<unsigned> entries(mapSize(layout), 0u);
  for (std::size_t i = 0; i < palette.size() && i < entries.size(); ++i) {
    const PaletteColour& c = palette[i];
    if (layout == DeviceLayout::Default) {
      entries[i] = component == 0 ? c.r : component == 1 ? c.g : c.b;
    } else {
      entries[i] = (unsigned(c.b >> 4) << 8) | (unsigned(c.g >> 4) << 4) | unsigned(c.r >> 4);
    }
  }
  return entries;
}

// Codes four at a time. encode8(x) is 0 unless x > 0 (NaN included), 255 when x >= 1, and
// otherwise nearbyint(255 x). For 0 < x < 1, y = 255 x lies in [0, 255]; the IEEE addition
// y + 2^52 rounds y to an integer as the current rounding mode says, as nearbyint does (the
// doubles in [2^52, 2^53) are exactly the integers), and subtracting 2^52 again is exact, so
// (y + 2^52) - 2^52 is nearbyint(y). The comparisons pick 255 or 0 lane by lane as encode8's
// tests do, 255 x is the same product as x 255, and the integral double converts exactly. The
// vectors are tempus/lanes.h's (the GCC/Clang extension), so the same source builds for the
// page's wasm32 target.
using lanes::F64x4;
using lanes::I64x4;
typedef std::int32_t I32x4 __attribute__((vector_size(4 * sizeof(std::int32_t))));
typedef std::uint8_t U8x4 __attribute__((vector_size(4)));
typedef std::uint16_t U16x4 __attribute__((vector_size(4 * sizeof(std::uint16_t))));

static_assert(sizeof(Vec3) == 3 * sizeof(double), "a cell's intensity is three packed doubles");
static_assert(enc::WID(0377) == 0377, "a WID word is its data");

inline I32x4 codes4(F64x4 x) {
  const F64x4 big{0x1p52, 0x1p52, 0x1p52, 0x1p52};
  const F64x4 rounded = (x * F64x4{255.0, 255.0, 255.0, 255.0} + big) - big;
  const I64x4 positive = x > 0.0, saturated = x >= 1.0;  // all ones where true
  const F64x4 top{255.0, 255.0, 255.0, 255.0};
  const I64x4 bits = (((I64x4)top & saturated) | ((I64x4)rounded & ~saturated)) & positive;
  return __builtin_convertvector((F64x4)bits, I32x4);
}

template <typename V, typename T>
void encodeCellsAs(const Vec3* I, std::size_t n, T* red, T* green, T* blue) {
  std::size_t k = 0;
  for (; k + 4 <= n; k += 4) {
    // Four cells r g b r | g b r g | b r g b, split into the four reds, greens and blues.
    const double* const p = &I[k].x;
    F64x4 a, b, c;
    std::memcpy(&a, p, sizeof a);
    std::memcpy(&b, p + 4, sizeof b);
    std::memcpy(&c, p + 8, sizeof c);
    const F64x4 r =
        __builtin_shufflevector(__builtin_shufflevector(a, b, 0, 3, 6, 0), c, 0, 1, 2, 5);
    const F64x4 g =
        __builtin_shufflevector(__builtin_shufflevector(a, b, 1, 4, 7, 0), c, 0, 1, 2, 6);
    const F64x4 bl =
        __builtin_shufflevector(__builtin_shufflevector(a, b, 2, 5, 0, 0), c, 0, 1, 4, 7);
    const V cr = __builtin_convertvector(codes4(r), V);  // 0 to 255: every lane fits
    const V cg = __builtin_convertvector(codes4(g), V);
    const V cb = __builtin_convertvector(codes4(bl), V);
    std::memcpy(red + k, &cr, sizeof cr);
    std::memcpy(green + k, &cg, sizeof cg);
    std::memcpy(blue + k, &cb, sizeof cb);
  }
  for (; k < n; ++k) {
    red[k] = T(encode8(I[k].r));  // the one intensity-to-code function
    green[k] = T(encode8(I[k].g));
    blue[k] = T(encode8(I[k].b));
  }
}

}  // namespace

void encodeCells(const Vec3* I, std::size_t n, std::uint8_t* red, std::uint8_t* green,
                 std::uint8_t* blue) {
  encodeCellsAs<U8x4>(I, n, red, green, blue);
}

void encodeCells(const Vec3* I, std::size_t n, Word* red, Word* green, Word* blue) {
  encodeCellsAs<U16x4>(I, n, red, green, blue);
}

DisplayZoom displayZoom(const surfsup::SymbolTable& table) {
  DisplayZoom z;
  z.factor = unsigned(table.optionInteger("zoom"));
  z.x = int(table.optionInteger("zoom-x"));
  z.y = int(table.optionInteger("zoom-y"));
  return z;
}

namespace {

// The enumerator whose name in `names` is `name`; false when none is.
template <typename E, std::size_t N>
bool parseNamed(const std::array<std::string_view, N>& names, const std::string& name, E& out) {
  for (std::size_t i = 0; i < N; ++i) {
    if (names[i] == name) {
      out = E(i);
      return true;
    }
  }
  return false;
}

}  // namespace

bool parseDeviceLayout(const std::string& name, DeviceLayout& out) {
  return parseNamed(DEVICE_LAYOUT_NAMES, name, out);
}

bool parseColourMapKind(const std::string& name, ColourMapKind& out) {
  return parseNamed(COLOUR_MAP_NAMES, name, out);
}

const char* deviceLayoutName(DeviceLayout layout) {
  return DEVICE_LAYOUT_NAMES[std::size_t(layout)].data();
}

std::optional<std::string> boxWriterRefusal(int width, int height, const BoxWriterOptions& o) {
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  if (width < 1 || height < 1) return "a " + size + " image has no pixels";
  if (width > DEVICE_SIDE || height > DEVICE_SIDE) {
    return "a " + size + " image does not fit the device's 512 x 512 refresh memory";
  }
  if (o.layout == DeviceLayout::Maryland && height > MARYLAND_LINES) {
    return "the Maryland configuration shows only 480 lines; a " + size + " image is " +
           std::to_string(height) +
           " lines tall (use --size with a height of at most 480, or "
           "the default configuration)";
  }
  if (o.layout == DeviceLayout::Maryland && o.encoding == BoxEncoding::ByteUnpacker) {
    return "the byte unpacker sends 8-bit pixels and the Maryland configuration's pixels are 12 "
           "bits (use the default configuration, or no --unpacker)";
  }
  if (o.colourMap == ColourMapKind::Gamma && !(o.gamma > 0.0 && std::isfinite(o.gamma))) {
    return "the gamma of the colour maps must be a positive number";
  }
  if (o.indexCoder) {
    if (o.encoding == BoxEncoding::ByteUnpacker) {
      return "a false-colour view is sent one index per WID word (no --unpacker)";
    }
    if (o.colourMap != ColourMapKind::Identity) {
      return "a false-colour view loads its own palette into the colour maps (no --lut)";
    }
    if (o.indexCoder->palette().size() > mapSize(o.layout)) {
      return "the view's palette has " + std::to_string(o.indexCoder->palette().size()) +
             " entries and the colour maps " + std::to_string(mapSize(o.layout));
    }
  }
  if (zoomed(o)) {
    const unsigned f = o.zoom.factor;
    if (f != 2 && f != 4 && f != 8) {
      return "the zoom factor must be 1, 2, 4 or 8, found " + std::to_string(f);
    }
    if (o.layout == DeviceLayout::Maryland) {
      return "the Maryland configuration has no zoom/pan card (use the default configuration, or "
             "no zoom)";
    }
    if (o.zoom.x < 0 || o.zoom.x >= width || o.zoom.y < 0 || o.zoom.y >= height) {
      return "the zoom centre (" + std::to_string(o.zoom.x) + ", " + std::to_string(o.zoom.y) +
             ") lies outside the " + size + " image (zoom-x from 0 to " +
             std::to_string(width - 1) + ", zoom-y from 0 to " + std::to_string(height - 1) + ")";
    }
  }
  return std::nullopt;
}

BoxWriter::BoxWriter(grinnell::protocol::WordSink& sink, BoxWriterOptions options)
    : m_sink(sink), m_options(options) {}

std::size_t BoxWriter::boxWords(int w, int h, const BoxWriterOptions& o) {
  const std::size_t W = std::size_t(w), H = std::size_t(h);
  if (o.layout == DeviceLayout::Maryland || o.indexCoder) return 9 + H * (W + 1);
  if (o.encoding == BoxEncoding::PerPixel) return 3 * (9 + H * (W + 1));
  // Each row: one LPR and ceil(p / 2) data words per piece of at most 510 pixels, then the SLU.
  std::size_t row = 1;
  for (std::size_t left = W; left > 0;) {
    const std::size_t piece = std::min<std::size_t>(left, UNPACKER_MAX_PIXELS);
    row += 1 + (piece + 1) / 2;
    left -= piece;
  }
  return 2 + 3 * (9 + H * row);
}

std::size_t BoxWriter::prologueWords(const BoxWriterOptions& o) {
  // SPD, LPR, then LPA and the entries: once, or once per gun's map for a false-colour view on the
  // default unit.
  const std::size_t loads = o.indexCoder && o.layout == DeviceLayout::Default ? 3 : 1;
  const std::size_t maps = 2 + loads * (1 + mapSize(o.layout));
  const std::size_t video = o.layout == DeviceLayout::Default ? 6 : 4;  // video, cursors, zoom
  return maps + video + 2 + 8;                                          // SPD 0, SLU; the erase
}

std::size_t BoxWriter::epilogueWords(const BoxWriterOptions& o) {
  return zoomed(o) ? 6 : 0;  // SPD, LPA, two LPD, LPR, SPD 0
}

std::vector<unsigned> BoxWriter::colourMapEntries(const BoxWriterOptions& o) {
  std::vector<unsigned> entries(mapSize(o.layout));
  for (unsigned i = 0; i < entries.size(); ++i) {
    if (o.layout == DeviceLayout::Default) {
      entries[i] = level8(o.colourMap, o.gamma, i);
    } else {
      // "blue 11-8, green 7-4, red 3-0": each 4-bit level through the same curve.
      entries[i] = level4(o.colourMap, o.gamma, i & 017u) |
                   (level4(o.colourMap, o.gamma, (i >> 4) & 017u) << 4) |
                   (level4(o.colourMap, o.gamma, (i >> 8) & 017u) << 8);
    }
  }
  return entries;
}

void BoxWriter::reserve(std::size_t words) {
  m_buffer.resize(words);
  m_out = m_buffer.data();
}

void BoxWriter::flush() {
  const std::size_t n = std::size_t(m_out - m_buffer.data());
  // boxWords(), prologueWords() and epilogueWords() count exactly the words written.
  CHECK_EQ(n, m_buffer.size());
  m_sink.write(std::span<const Word>(m_buffer.data(), n));
  m_words += n;
  m_out = m_buffer.data();
}

void BoxWriter::startFrame(int width, int height) {
  m_width = width;
  m_height = height;
  m_words = 0;
  m_boxes = 0;
  m_error = boxWriterRefusal(width, height, m_options).value_or(std::string());
}

void BoxWriter::beginFrame(const Scene& scene, const std::vector<BoxPlace>&) {
  startFrame(scene.width, scene.height);
  if (ok() && m_options.prologue) writePrologue();
}

void BoxWriter::deliver(const BoxPlace& place, const BufferBox& box) {
  if (ok()) writeBox(place, box);
}

void BoxWriter::endFrame() { writeEpilogue(); }

void BoxWriter::writeEpilogue() {
  if (!ok() || !zoomed(m_options)) return;
  reserve(epilogueWords(m_options));
  // FIDELITY: the paper's Figures 9 and 14 are "zoomed in" views and it does not say how they were
  // made; here the host sets the Utah unit's zoom/pan card once every box is in memory, so the
  // refresh memory keeps the whole picture and only the video output is magnified.
  // UNVERIFIED: the pan point loaded by LPA 0, LPD x, LPD y is taken as the centre of the view (the
  // device's pan-origin switch, default centre); the sources leave its meaning open. The image
  // row is flipped to the device line as for the boxes.
  emit(enc::SPD(spd::ZOOM));
  emit(enc::LPA(0));
  emit(enc::LPD(unsigned(m_options.zoom.x)));
  emit(enc::LPD(unsigned(m_height - 1 - m_options.zoom.y)));
  // The pan point first and the factor last, so the view never shows a magnified picture round
  // the previous point. ZWRAP stays off: past the memory's edge the view is black.
  const unsigned control = zoom::ZOOMON | zoomCode(m_options.zoom.factor);
  emit(enc::LPR(0, control));
  emit(enc::SPD(0));
  flush();
}

void BoxWriter::writePrologue() {
  if (!ok()) return;
  const bool standard = m_options.layout == DeviceLayout::Default;
  reserve(prologueWords(m_options));
  // The colour maps: the table card selected, not bypassed, the address at entry 0 (of all three
  // maps at once in the default configuration, Utah's SelectWriteAll), then one LPD per entry
  // with the address stepping after each (gmr27-sources.md, "Lookup table").
  // UNVERIFIED: one LPA 06000 loads all three Utah maps together (Utah fb.h names the select
  // value; no source shows it used with a whole table).
  emit(enc::SPD(spd::LOOKUP));
  emit(enc::LPR(0, 0));
  if (m_options.indexCoder && standard) {
    // A false-colour view: each gun's map gets its component of the palette (LPA bits 11-10 select
    // the map, gmr27-sources.md, "Lookup table"), so one index in all three channels shows the
    // palette's colour.
    const unsigned maps[3] = {lut::RED, lut::GREEN, lut::BLUE};
    for (unsigned c = 0; c < 3; ++c) {
      emit(enc::LPA(maps[c]));
      for (unsigned v : paletteEntries(*m_options.indexCoder, m_options.layout, c))
        emit(enc::LPD(v));
    }
  } else {
    emit(enc::LPA(standard ? lut::ALL : 0u));
    const std::vector<unsigned> entries =
        m_options.indexCoder ? paletteEntries(*m_options.indexCoder, m_options.layout, 0)
                             : colourMapEntries(m_options);
    for (unsigned v : entries) emit(enc::LPD(v));
  }
  // The video path: colour (not grey) mode, the independent cursors hidden, the zoom card (the
  // default unit's) at x1 with its cross-hair off, and the scroll origin home, so the video
  // output shows the memory as it is whatever the device did before.
  // UNVERIFIED: the paper's host is not known to have reset the cursors, zoom and scroll; these
  // words make the picture independent of earlier state (a live device, a shared server).
  emit(enc::SPD(spd::VCNTRL));
  emit(enc::LPR(0, 0));
  emit(enc::SPD(spd::CURSOR));
  emit(enc::LPR(0, 0));
  if (standard) {
    emit(enc::SPD(spd::ZOOM));
    emit(enc::LPR(0, 0));
  }
  emit(enc::SPD(0));
  emit(enc::SLU(lum::SHOME));
  // The erase of the image region: a filled rectangle from device (0, 0) to (W-1, H-1) in every
  // channel with LSM 0 and Z on, so every bit is written 0 (gmr27-sources.md, "Write rules");
  // GWRITE on the last register load draws it (gmr27-sources.md, "The W bit").
  emit(enc::LDC(standard ? DEFAULT_ALL_CHANNELS : MARYLAND_ALL_CHANNELS));
  emit(enc::LSM(0));
  emit(enc::LWM(WRITE_MODE));
  emit(enc::LUM(0));
  emit(enc::LEA(0));
  emit(enc::LLA(0));
  emit(enc::LEB(unsigned(m_width - 1)));
  emit(enc::LLB(unsigned(m_height - 1), true));
  flush();
}

void BoxWriter::codeBox(const PixelRect& r, const BufferBox& box) {
  const std::size_t w = std::size_t(r.x1 - r.x0), cells = w * std::size_t(r.y1 - r.y0);
  m_codes.resize(cells * 3);
  // One plane per channel, image rows from the box's top, so each row of WID data is one run.
  std::uint8_t* red = m_codes.data();
  for (int y = r.y0; y < r.y1; ++y, red += w) {
    DCHECK_LE(box.index(r.x0, y) + w, box.intensity.size());
    encodeCells(box.intensity.data() + box.index(r.x0, y), w, red, red + cells, red + 2 * cells);
  }
}

// UNVERIFIED: the paper does not give the words its host sent; these are the ULISP/gxap image
// pattern (gmr27-sources.md, "Box words"; docs/box-writer.md, "The words of one box").
void BoxWriter::boxSetUp(unsigned channels, int x0, int bottomLine) {
  DCHECK_GE(x0, 0);
  DCHECK_LT(x0, m_width);
  DCHECK_GE(bottomLine, 0);
  DCHECK_LT(bottomLine, m_height);
  emit(enc::LDC(channels));
  emit(enc::LSM(07777));
  emit(enc::LWM(WRITE_MODE));
  emit(enc::LUM(PIXEL_UPDATE));
  emit(enc::LEB(1));
  emit(enc::LLB(1));
  emit(enc::LEC(unsigned(x0)));
  emit(enc::LEA(unsigned(x0)));
  emit(enc::LLA(unsigned(bottomLine)));
}

void BoxWriter::writeBox(const BoxPlace& place, const BufferBox& box) {
  if (!ok()) return;
  const PixelRect& r = place.rect;
  if (r.empty() || r.x0 < 0 || r.y0 < 0 || r.x1 > m_width || r.y1 > m_height) {
    m_error = "box " + std::to_string(place.index) + " lies outside the " +
              std::to_string(m_width) + "x" + std::to_string(m_height) + " image";
    return;
  }
  const PixelRect& have = box.rect;
  if (r.x0 < have.x0 || r.y0 < have.y0 || r.x1 > have.x1 || r.y1 > have.y1 ||
      box.intensity.size() != box.cells()) {
    m_error = "box " + std::to_string(place.index) + " has no intensities for all of its pixels";
    return;
  }
  // FIDELITY: the 1984 host sent only words. The mark is not a word and the device never sees it:
  // it tells a trace where this box's words begin.
  m_sink.mark({place.index, r.x0, r.y0, r.x1 - r.x0, r.y1 - r.y0});
  reserve(boxWords(r.x1 - r.x0, r.y1 - r.y0, m_options));
  if (m_options.indexCoder) {
    indexBox(place, box);
    flush();
    ++m_boxes;
    return;
  }
  if (m_options.encoding == BoxEncoding::ByteUnpacker) {
    codeBox(r, box);
    unpackedBox(r);
  } else {
    perPixelBox(r, box);
  }
  flush();
  ++m_boxes;
}

void BoxWriter::perPixelBox(const PixelRect& r, const BufferBox& box) {
  const int w = r.x1 - r.x0, h = r.y1 - r.y0;
  const std::size_t cells = std::size_t(w) * std::size_t(h);
  // Image row Y is device line H - 1 - Y (docs/renderer.md, "Screen conventions": Device): the
  // box's bottom row, image row y1 - 1, is device line H - y1, and the rows go up from there.
  const int bottom = m_height - r.y1;
  if (m_options.layout == DeviceLayout::Maryland) {
    codeBox(r, box);
    // One pass: blue 11-8, green 7-4, red 3-0, the top four bits of each code.
    boxSetUp(MARYLAND_IMAGE, r.x0, bottom);
    for (int k = 0; k < h; ++k) {
      const std::uint8_t* red = m_codes.data() + std::size_t(h - 1 - k) * std::size_t(w);
      const std::uint8_t* green = red + cells;
      const std::uint8_t* blue = green + cells;
      DCHECK_LE(std::size_t(w), room());
      for (int x = 0; x < w; ++x) {
        m_out[x] = enc::WID((unsigned(blue[x] >> 4) << 8) | (unsigned(green[x] >> 4) << 4) |
                            unsigned(red[x] >> 4));
      }
      m_out += w;
      emit(enc::SLU(ROW_UPDATE));
    }
    return;
  }
  // Three passes, red, green, blue (LDC bits 0, 1, 2), each its set-up words and then per row
  // from the bottom up one WID per pixel and an SLU (next line up, back to element x0). The set-up
  // and SLU words go first, leaving each row's WID words a gap that the codes then fill straight
  // from the box's intensities, all three channels of a row in one go.
  const std::size_t pass = 9 + std::size_t(h) * std::size_t(w + 1);
  DCHECK_GE(room(), 3 * pass);
  Word* const first = m_out;
  for (unsigned ch = 0; ch < 3; ++ch) {
    m_out = first + ch * pass;
    boxSetUp(1u << ch, r.x0, bottom);
    for (int k = 0; k < h; ++k) {
      m_out += w;
      emit(enc::SLU(ROW_UPDATE));
    }
  }
  for (int k = 0; k < h; ++k) {
    const int y = r.y1 - 1 - k;  // row k from the bottom
    DCHECK_LE(box.index(r.x0, y) + std::size_t(w), box.intensity.size());
    Word* const red = first + 9 + std::size_t(k) * std::size_t(w + 1);
    encodeCells(box.intensity.data() + box.index(r.x0, y), std::size_t(w), red, red + pass,
                red + 2 * pass);
  }
}

void BoxWriter::indexBox(const BoxPlace& place, const BufferBox& box) {
  const PixelRect& r = place.rect;
  const int w = r.x1 - r.x0, h = r.y1 - r.y0;
  m_indices.clear();
  m_options.indexCoder->indices(box, r, m_indices);
  // The coder gives one index per cell of the box.
  CHECK_EQ(m_indices.size(), std::size_t(w) * std::size_t(h));
  const unsigned top = mapSize(m_options.layout) - 1;
  // One pass into every image channel at once (LDC 07 on the default unit, 03 on the Maryland
  // one), rows from the bottom up as for the intensities.
  boxSetUp(m_options.layout == DeviceLayout::Default ? 07u : MARYLAND_IMAGE, r.x0, m_height - r.y1);
  for (int k = 0; k < h; ++k) {
    const unsigned* row = m_indices.data() + std::size_t(h - 1 - k) * std::size_t(w);
    DCHECK_LE(std::size_t(w), room());
    for (int x = 0; x < w; ++x) m_out[x] = enc::WID(std::min(row[x], top));
    m_out += w;
    emit(enc::SLU(ROW_UPDATE));
  }
}

void BoxWriter::unpackedBox(const PixelRect& r) {
  const int w = r.x1 - r.x0, h = r.y1 - r.y0;
  const std::size_t cells = std::size_t(w) * std::size_t(h);
  const int bottom = m_height - r.y1;
  DCHECK_EQ(m_codes.size(), 3 * cells);  // codeBox's three planes of the box's cells
  // UNVERIFIED: the byte-unpacker form of gmr27-sources.md, "Box words" (`SPD 0121000`, an
  // `LPR 0141040` per row, `SPD 0` at the end); the unpacker stays selected while the set-up words
  // run, as it1.c keeps it selected among LDC, LSM and LEA.
  emit(enc::SPD(spd::UNPACK));
  for (unsigned ch = 0; ch < 3; ++ch) {
    boxSetUp(1u << ch, r.x0, bottom);
    for (int k = 0; k < h; ++k) {
      const std::uint8_t* c = m_codes.data() + ch * cells + std::size_t(h - 1 - k) * std::size_t(w);
      for (int x = 0; x < w;) {
        const int piece = std::min(w - x, UNPACKER_MAX_PIXELS);
        const unsigned words = unsigned(piece + 1) / 2;
        // Image pixel pairs, low byte first (IBYTES has S set); ODDBYT drops the pad byte of an
        // odd piece.
        const unsigned operand = unpack::IBYTES | ((piece & 1) ? unpack::ODDBYT : 0u) | words;
        emit(enc::LPR(operand >> 9, operand & 0777u));
        for (int p = 0; p < piece; p += 2) {
          const unsigned lo = c[x + p];
          const unsigned hi = p + 1 < piece ? c[x + p + 1] : 0u;
          emit(Word(lo | (hi << 8)));
        }
        x += piece;
      }
      emit(enc::SLU(ROW_UPDATE));
    }
  }
  emit(enc::SPD(0));
}

}  // namespace tempus
