// The video output: refresh memory -> zoom/pan -> colour maps -> colour or grey -> overlay ->
// cursors, as an RGB image with row 0 the top displayed line.
//
// Models: the video path: UMD's 4096 x 12-bit table with colour mode "blue 11-8, green 7-4, red
// 3-0" or grey mode "bits 11-4", Utah's three 8-bit channels through three maps, then the white
// overlay and the cursors; zoom x1-x8 with pan and cross-hair; the displayed window of lines from
// the scroll origin.
// Sources: docs/reference/gmr27-sources.md, "Lookup table", "Video control", "Pixel stores", "Zoom
// and pan", "Independent cursors" and "Update mode" (scrolling).
// Not emulated: interlace, the monitor, blinking.
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <vector>

#include <grinnell/device/device.h>
#include <grinnell/device/font.h>
#include <grinnell/protocol/mode_bits.h>

namespace grinnell::device {
namespace {

int channelOf(const Config& c, ChannelRole role) {
  for (std::size_t i = 0; i < c.channels.size(); ++i) {
    if (c.channels[i].role == role) return int(i);
  }
  return -1;
}

int floorDiv(int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

// Screen coordinates of the zoom card's view: screen offset s (column, or displayed line) shows
// memory coordinate m = origin + s / factor, centred on `half` when the pan point is the centre.
// UNVERIFIED: the pan origin (switch pan-origin), and that without ZWRAP the view shows black off
// the memory: returns -1 for such a coordinate.
int zoomed(int s, int half, unsigned origin, unsigned factor, bool centre, bool wrap) {
  const int f = int(factor);
  const int m = int(origin) + (centre ? floorDiv(s - half, f) : s / f);
  if (wrap) return m & 0777;
  return (m < 0 || m >= MEMORY_SIZE) ? -1 : m;
}

// The inverse, for cursors: the screen offset where memory coordinate m is shown (the middle of
// its magnified pixel), or a value off the screen.
int unzoomed(int m, int half, unsigned origin, unsigned factor, bool centre, bool wrap) {
  const int f = int(factor);
  int d = m - int(origin);
  if (wrap) d = centre ? ((d + 256) & 0777) - 256 : d & 0777;
  return (centre ? half : 0) + d * f + f / 2;
}

void put(VideoFrame& f, int col, int row, const std::array<std::uint8_t, 3>& c) {
  if (col < 0 || col >= f.width || row < 0 || row >= f.height) return;
  std::uint8_t* p = f.rgb.data() + 3 * (std::size_t(row) * std::size_t(f.width) + std::size_t(col));
  p[0] = c[0];
  p[1] = c[1];
  p[2] = c[2];
}

// A '+' with arms of `arm` pixels round (col, row).
void cross(VideoFrame& f, int col, int row, int arm, const std::array<std::uint8_t, 3>& c) {
  for (int d = -arm; d <= arm; ++d) {
    put(f, col + d, row, c);
    put(f, col, row + d, c);
  }
}

typedef std::uint8_t U8x16 __attribute__((vector_size(16)));

// Three planes of n bytes as n RGB triples r[k], g[k], b[k]: sixteen pixels (48 bytes) at a time by
// constant byte shuffles of the GCC/Clang vector extension (so the page's wasm32 build compiles
// the same source), the rest one by one. Output byte 3p + c is pixel p's channel c.
void interleave(const std::uint8_t* r, const std::uint8_t* g, const std::uint8_t* b,
                std::uint8_t* out, int n) {
  int c = 0;
  for (; c + 16 <= n; c += 16, out += 48) {
    U8x16 vr, vg, vb;
    std::memcpy(&vr, r + c, sizeof vr);
    std::memcpy(&vg, g + c, sizeof vg);
    std::memcpy(&vb, b + c, sizeof vb);
    // Red and green in place first (index 16 + p is green's pixel p), then blue (16 + p again).
    const U8x16 o0 = __builtin_shufflevector(
        __builtin_shufflevector(vr, vg, 0, 16, 0, 1, 17, 0, 2, 18, 0, 3, 19, 0, 4, 20, 0, 5), vb, 0,
        1, 16, 3, 4, 17, 6, 7, 18, 9, 10, 19, 12, 13, 20, 15);
    const U8x16 o1 = __builtin_shufflevector(
        __builtin_shufflevector(vr, vg, 21, 0, 6, 22, 0, 7, 23, 0, 8, 24, 0, 9, 25, 0, 10, 26), vb,
        0, 21, 2, 3, 22, 5, 6, 23, 8, 9, 24, 11, 12, 25, 14, 15);
    const U8x16 o2 = __builtin_shufflevector(
        __builtin_shufflevector(vr, vg, 0, 11, 27, 0, 12, 28, 0, 13, 29, 0, 14, 30, 0, 15, 31, 0),
        vb, 26, 1, 2, 27, 4, 5, 28, 7, 8, 29, 10, 11, 30, 13, 14, 31);
    std::memcpy(out, &o0, sizeof o0);
    std::memcpy(out + 16, &o1, sizeof o1);
    std::memcpy(out + 32, &o2, sizeof o2);
  }
  for (; c < n; ++c, out += 3) {
    out[0] = r[c];
    out[1] = g[c];
    out[2] = b[c];
  }
}

// The white overlay over one row of n pixels: white wherever ov is set. Eight overlay bytes are
// tested at once, so a row with no overlay costs n / 8 tests.
void whiteOverlay(std::uint8_t* out, const std::uint8_t* ov, int n) {
  int c = 0;
  for (; c + 8 <= n; c += 8) {
    std::uint64_t eight;
    std::memcpy(&eight, ov + c, sizeof eight);
    if (eight == 0) continue;
    for (int k = c; k < c + 8; ++k) {
      if (ov[k]) out[3 * k] = out[3 * k + 1] = out[3 * k + 2] = 255;
    }
  }
  for (; c < n; ++c) {
    if (ov[c]) out[3 * c] = out[3 * c + 1] = out[3 * c + 2] = 255;
  }
}

constexpr std::array<std::uint8_t, 3> WHITE{255, 255, 255};
constexpr std::array<std::uint8_t, 3> BLACK{0, 0, 0};

}  // namespace

void Device::rebuildPackedVideo() {
  for (unsigned i = 0; i < m_packedRgb.size(); ++i) refreshPackedEntry(i);
}

void Device::refreshPackedEntry(unsigned index) {
  if (index >= m_packedRgb.size()) return;
  const unsigned t = m_maps.bypass() ? index : m_maps.entry(0, index);
  std::array<std::uint8_t, 3>& out = m_packedRgb[index];
  if (m_grey) {
    const std::uint8_t g = std::uint8_t((t >> 4) & 0377u);  // "greyscale (bits 11-4)"
    out = {g, g, g};
  } else {
    // "blue 11-8, green 7-4, red 3-0". FIDELITY: the monitor's 16 analog levels are written as the
    // 8-bit codes 17 n (0, 17, ..., 255), so a file shows the full range.
    out = {std::uint8_t((t & 017u) * 17u), std::uint8_t(((t >> 4) & 017u) * 17u),
           std::uint8_t(((t >> 8) & 017u) * 17u)};
  }
}

VideoFrame Device::video() const {
  VideoFrame f;
  video(f);
  return f;
}

// What one frame reads, resolved before its first pixel: the planes shown, the maps as byte
// tables, and for each screen column the memory column it shows (-1 for black).
struct Device::VideoSetup {
  int width = MEMORY_SIZE;
  int height = 0;
  bool packed = false;
  const std::uint8_t* p0 = nullptr;  // red, or Maryland's low byte
  const std::uint8_t* p1 = nullptr;  // green, or Maryland's high byte
  const std::uint8_t* g1 = nullptr;  // what the green gun shows through its map
  const std::uint8_t* g2 = nullptr;  // what the blue gun shows through its map
  const std::uint8_t* ov = nullptr;  // the overlay when it is shown
  std::array<std::array<std::uint8_t, 256>, 3> maps{};
  bool identityMaps = false;  // every map shows entry i as i (the planes go straight to the guns)
  bool zoom = false;
  unsigned factor = 1;
  bool centre = false, wrap = false;
  std::array<int, MEMORY_SIZE> xs{};
};

Device::VideoSetup Device::videoSetup() const {
  VideoSetup s;
  s.height = m_config.displayedLines;
  static const std::array<std::uint8_t, RefreshMemory::PLANE_SIZE> ZERO{};
  auto planeOf = [&](ChannelRole role) -> const std::uint8_t* {
    const int ch = channelOf(m_config, role);
    return ch >= 0 ? m_memory.plane(ch).data() : ZERO.data();
  };
  s.packed = m_config.video == VideoPath::Packed444;
  s.p0 = planeOf(s.packed ? ChannelRole::ImageLow : ChannelRole::Red);
  s.p1 = planeOf(s.packed ? ChannelRole::ImageHigh : ChannelRole::Green);
  const std::uint8_t* p2 = s.packed ? ZERO.data() : planeOf(ChannelRole::Blue);
  const int overlayCh = channelOf(m_config, ChannelRole::Overlay);
  s.ov = overlayCh >= 0 && m_overlayShown ? m_memory.plane(overlayCh).data() : nullptr;

  // The three maps as byte tables for this frame (identity when bypassed). In grey mode every
  // gun shows the red channel through the red map. UNVERIFIED: the default unit's grey mode.
  if (!s.packed) {
    for (int m = 0; m < 3; ++m) {
      const int src = m_grey ? 0 : m;
      for (unsigned i = 0; i < 256; ++i) {
        s.maps[std::size_t(m)][i] = std::uint8_t(m_maps.bypass() ? i : m_maps.entry(src, i));
      }
    }
  }
  s.identityMaps = !s.packed;
  for (int m = 0; m < 3 && s.identityMaps; ++m) {
    for (unsigned i = 0; i < 256; ++i) s.identityMaps &= s.maps[std::size_t(m)][i] == i;
  }
  s.g1 = m_grey ? s.p0 : s.p1;
  s.g2 = m_grey ? s.p0 : p2;

  s.zoom = m_config.peripheralBit(Peripheral::ZoomPan) >= 0 && m_zoom.enabled();
  s.factor = m_zoom.factor();
  s.centre = m_config.panCentre;
  s.wrap = m_zoom.wrap();
  for (int c = 0; c < s.width; ++c) {
    s.xs[std::size_t(c)] =
        s.zoom ? zoomed(c, s.width / 2, m_zoom.x(), s.factor, s.centre, s.wrap) : c;
  }
  return s;
}

// An unzoomed row: screen column c shows memory column c of `line`, the row's colours, then its
// overlay pixels.
void Device::videoRowStraight(std::uint8_t* out, const VideoSetup& s, std::size_t line) const {
  const int width = s.width;
  const std::uint8_t *const p0 = s.p0, *const p1 = s.p1;
  const std::array<std::uint8_t, 3>* const packedRgb = m_packedRgb.data();
  const auto& maps = s.maps;
  if (s.packed) {
    for (int c = 0; c < width; ++c) {
      const std::array<std::uint8_t, 3>& rgb =
          packedRgb[(unsigned(p1[line + std::size_t(c)]) << 8) | p0[line + std::size_t(c)]];
      out[3 * c] = rgb[0];
      out[3 * c + 1] = rgb[1];
      out[3 * c + 2] = rgb[2];
    }
  } else {
    const std::uint8_t *const r = p0 + line, *const g = s.g1 + line, *const b = s.g2 + line;
    if (s.identityMaps) {
      interleave(r, g, b, out, width);
    } else {
      for (int c = 0; c < width; ++c) {
        out[3 * c] = maps[0][r[c]];
        out[3 * c + 1] = maps[1][g[c]];
        out[3 * c + 2] = maps[2][b[c]];
      }
    }
  }
  if (s.ov) whiteOverlay(out, s.ov + line, width);
}

void Device::videoPicture(VideoFrame& f, const VideoSetup& s) const {
  // Locals, so that the stores to the frame (bytes, which may alias anything) do not make the
  // loop read them again for every pixel.
  const int width = s.width, height = s.height;
  const bool packed = s.packed;
  const std::uint8_t *const p0 = s.p0, *const p1 = s.p1, *const g1 = s.g1, *const g2 = s.g2;
  const std::uint8_t* const ov = s.ov;
  const std::array<std::uint8_t, 3>* const packedRgb = m_packedRgb.data();
  const auto& maps = s.maps;
  for (int row = 0; row < height; ++row) {
    const int shown = height - 1 - row;  // displayed line, 0 at the bottom
    const int my =
        s.zoom ? zoomed(shown, height / 2, m_zoom.y(), s.factor, s.centre, s.wrap) : shown;
    std::uint8_t* out = f.rgb.data() + std::size_t(row) * std::size_t(width) * 3;
    if (my < 0) {
      std::fill(out, out + std::size_t(width) * 3, std::uint8_t(0));
      continue;
    }
    const std::size_t line = std::size_t((unsigned(my) + m_reg.scroll) & 0777u) * MEMORY_SIZE;
    if (!s.zoom) {
      videoRowStraight(out, s, line);
      continue;
    }
    for (int c = 0; c < width; ++c, out += 3) {
      const int x = s.xs[std::size_t(c)];
      if (x < 0) {
        out[0] = out[1] = out[2] = 0;
        continue;
      }
      const std::size_t i = line + std::size_t(x);
      if (packed) {
        const std::array<std::uint8_t, 3>& rgb = packedRgb[(unsigned(p1[i]) << 8) | p0[i]];
        out[0] = rgb[0];
        out[1] = rgb[1];
        out[2] = rgb[2];
      } else {
        out[0] = maps[0][p0[i]];
        out[1] = maps[1][g1[i]];
        out[2] = maps[2][g2[i]];
      }
      if (ov && ov[i]) out[0] = out[1] = out[2] = 255;  // the white overlay
    }
  }
}

// Cursors, drawn over the picture at the screen position of their memory point.
void Device::videoCursors(VideoFrame& f, const VideoSetup& s) const {
  const int width = s.width, height = s.height;
  auto screenOf = [&](unsigned mx, unsigned myMem, int& col, int& row) {
    const int shownLine = int((myMem - m_reg.scroll) & 0777u);
    if (s.zoom) {
      col = unzoomed(int(mx), width / 2, m_zoom.x(), s.factor, s.centre, s.wrap);
      row = height - 1 - unzoomed(shownLine, height / 2, m_zoom.y(), s.factor, s.centre, s.wrap);
    } else {
      col = int(mx);
      row = height - 1 - shownLine;
    }
  };
  int col = 0, row = 0;
  if (m_reg.LWM & protocol::lwm::VCURSOR) {
    // UNVERIFIED: the write cursor's shape; here a white bar under the 7-wide character cell.
    const bool sum = (m_reg.LWM & protocol::lwm::CURPOS) != 0;
    const unsigned cx = sum ? (m_reg.Ea + m_reg.Eb) & 0777u : m_reg.Ea;
    const unsigned cy = sum ? (m_reg.La + m_reg.Lb) & 0777u : m_reg.La;
    screenOf(cx, cy, col, row);
    const int scale = s.zoom ? int(s.factor) : 1;
    for (int d = 0; d < CELL_WIDTH * scale; ++d) put(f, col - scale / 2 + d, row, WHITE);
  }
  if (m_config.peripheralBit(Peripheral::Cursors) >= 0) {
    for (int i = 0; i < Cursors::COUNT; ++i) {
      const Cursor& c = m_cursors.cursor(i);
      if (!c.visible) continue;
      // UNVERIFIED: the independent cursors' shape; here an 11 x 11 cross.
      screenOf(c.x, c.y, col, row);
      cross(f, col, row, 5, c.white ? WHITE : BLACK);
    }
  }
  if (m_config.peripheralBit(Peripheral::ZoomPan) >= 0 && m_zoom.cursorOn()) {
    // PGPLOT: "a white cross-hair". UNVERIFIED: its size; here 17 x 17.
    screenOf(m_zoom.x(), m_zoom.y(), col, row);
    cross(f, col, row, 8, WHITE);
  }
}

void Device::video(VideoFrame& f) const {
  const VideoSetup setup = videoSetup();
  f.width = setup.width;
  f.height = setup.height;
  f.rgb.resize(std::size_t(f.width) * std::size_t(f.height) * 3);
  videoPicture(f, setup);
  videoCursors(f, setup);
}

}  // namespace grinnell::device
