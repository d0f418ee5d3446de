#pragma once
// The box writer: the one TEMPUS component that turns a finished buffer box into GMR-27 command
// words (docs/architecture.md, "One render, end to end" step 5). It is a sink of the renderer and
// writes into a grinnell::protocol::WordSink: the device in process, a trace file, or a link.
//
// Models: the host's side of the frame buffer. Per frame a prologue (the colour maps, the video
// path, an erase of the image region); per box a box mark, then for each colour channel the
// channel select, write mode, update mode, element and line addresses, and one WID per pixel
// with an SLU per row, from the box's bottom device line up (docs/box-writer.md, "The words of one
// box"). The byte unpacker is an alternative encoding of the same pixels.
// Sources: the paper, "A Modified Depth-Buffer" ("When the intensity values of a buffer box have
// been computed, they are sent to the display"); docs/renderer.md, "Screen conventions" (Device,
// Colour); docs/gmr27.md, "Configurations"; docs/reference/gmr27-sources.md, "Box words" (writing
// a 64 x 64 box), "Image loading" (ULISP `make`), "Write mode" and "Update mode" (LWM, LUM, SLU),
// "Register loads" (line 0 at the bottom), "Lookup table", "Video control", "Independent
// cursors", "Zoom and pan" and "Byte unpacker".
// After the last box, when a zoomed view is asked for (options zoom, zoom-x, zoom-y), the zoom/pan
// card's words: the pan point, then the factor with the zoom on (gmr27-sources.md, "Zoom and
// pan").
// Not emulated: the DR11-B transfer and its word-count limits (the words go straight into the
// sink, one box at a time).
//
// Words per box (docs/box-writer.md): 3 (9 + h (w + 1)) in the default configuration, 12,507 for
// a 64 x 64 box; 9 + h (w + 1) in the Maryland configuration; with the byte unpacker
// 2 + 3 (9 + h (ceil(w / 2) + 2)) for a box no wider than 510; a false-colour view (index_coder.h)
// 9 + h (w + 1) in either configuration.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <check/check.h>
#include <grinnell/protocol/word.h>
#include <grinnell/protocol/word_sink.h>
#include <surfsup/symbol_table.h>

#include "tempus/box_sink.h"
#include "tempus/index_coder.h"

namespace tempus {

// The device configuration the words are written for (grinnell::device::Config::standard() and
// maryland()); the program builds the device from the same name.
enum class DeviceLayout {
  Default,   // three 8-bit channels R, G, B at LDC bits 0, 1, 2; overlay at bit 3; 3 x 256 maps
  Maryland,  // one 12-bit pixel, blue 11-8, green 7-4, red 3-0, at LDC 03; overlay at bit 2;
             // a 4096-entry table; 480 lines shown
};

// The colour maps the host loads at the start of a frame.
enum class ColourMapKind {
  Identity,  // entry i shows i (docs/renderer.md, "Screen conventions": Colour)
  Gamma,     // entry i shows (i / max)^(1 / gamma), for a monitor with that gamma
  Invert,    // entry i shows max - i
};

// How a box's pixels are sent.
enum class BoxEncoding {
  PerPixel,      // one WID word per pixel (the form of docs/box-writer.md)
  ByteUnpacker,  // two pixels per word through the byte unpacker (default configuration only)
};

// The names of the configurations and of the colour maps, by enumerator: the one table of each
// that the command line, the page, the trace header and the file metadata read.
inline constexpr std::array<std::string_view, 2> DEVICE_LAYOUT_NAMES{"default", "maryland"};
inline constexpr std::array<std::string_view, 3> COLOUR_MAP_NAMES{"identity", "gamma", "invert"};
bool parseDeviceLayout(const std::string& name, DeviceLayout& out);
bool parseColourMapKind(const std::string& name, ColourMapKind& out);
const char* deviceLayoutName(DeviceLayout layout);

// The view the zoom/pan card shows once the frame is in memory: the paper's "zoomed in" Figures 9
// and 14. Factor 1 is no zoom (the prologue's x1, off) and sends no words.
struct DisplayZoom {
  unsigned factor = 1;  // 1, 2, 4 or 8
  int x = 256;          // the image column at the centre of the view
  int y = 256;          // the image row, from the top, at the centre of the view
};

// The zoom a scene asks for with `option zoom`, `option zoom-x` and `option zoom-y` (values the
// option table has already checked; the point is checked against the image by boxWriterRefusal).
DisplayZoom displayZoom(const surfsup::SymbolTable& table);

struct BoxWriterOptions {
  DeviceLayout layout = DeviceLayout::Default;
  ColourMapKind colourMap = ColourMapKind::Identity;
  double gamma = 2.2;  // the monitor gamma the Gamma maps correct for
  BoxEncoding encoding = BoxEncoding::PerPixel;
  bool prologue = true;  // write the frame's prologue in beginFrame (tests may turn it off)
  DisplayZoom zoom;      // the view endFrame sets after the last box
  // A false-colour view (index_coder.h), or none: with one, each cell's index goes as WID data to
  // every image channel at once (one pass per box, 9 + h (w + 1) words) and the prologue loads the
  // coder's palette into the colour maps (the default unit: each map its component, 3 x 257
  // words). The coder must outlive the writer's frames.
  const IndexCoder* indexCoder = nullptr;
};

// The largest image side the device holds (gmr27-sources.md, "Pixel stores": 512 x 512 memory).
inline constexpr int DEVICE_SIDE = 512;
// The lines the Maryland unit shows (gmr27-sources.md, "Video control": "only the bottom 480
// rows").
inline constexpr int MARYLAND_LINES = 480;
// The byte unpacker takes at most 255 words (510 bytes) per LPR (gmr27-sources.md, "Byte
// unpacker").
inline constexpr int UNPACKER_MAX_PIXELS = 510;

// Why a width x height image cannot go through the device with these options, or nothing when
// it can. The program asks before rendering; beginFrame() refuses the same frames.
std::optional<std::string> boxWriterRefusal(int width, int height, const BoxWriterOptions& options);

// The codes encode8 gives the n cells' intensities from I on, each channel into its own run:
// red[k], green[k] and blue[k] for I[k]. The Word form writes each code as its WID word (data =
// code). Four cells at a time in vector lanes, the last n % 4 one by one; every code is the one
// encode8 gives (box_writer.cpp, "Codes four at a time", says why). The runs must not overlap I.
void encodeCells(const Vec3* I, std::size_t n, std::uint8_t* red, std::uint8_t* green,
                 std::uint8_t* blue);
void encodeCells(const Vec3* I, std::size_t n, grinnell::protocol::Word* red,
                 grinnell::protocol::Word* green, grinnell::protocol::Word* blue);

class BoxWriter : public BoxSink {
 public:
  explicit BoxWriter(grinnell::protocol::WordSink& sink, BoxWriterOptions options = {});

  // Checks the frame (boxWriterRefusal) and writes the prologue. A refused frame sets error()
  // and the writer sends nothing until the next frame.
  void beginFrame(const Scene& scene, const std::vector<BoxPlace>& order) override;
  void deliver(const BoxPlace& place, const BufferBox& box) override;
  // Writes the epilogue: the zoom/pan words of options().zoom, or nothing without a zoom.
  void endFrame() override;

  // The parts, for hosts and tests that drive the writer without the renderer. The image size
  // must have been accepted by boxWriterRefusal().
  void startFrame(int width, int height);
  void writePrologue();
  void writeBox(const BoxPlace& place, const BufferBox& box);
  void writeEpilogue();

  const BoxWriterOptions& options() const { return m_options; }
  bool ok() const { return m_error.empty(); }
  const std::string& error() const { return m_error; }
  std::uint64_t words() const { return m_words; }  // words written this frame
  int boxes() const { return m_boxes; }            // boxes written this frame

  // The number of words writeBox() sends for a w x h box, and writePrologue() for the frame.
  static std::size_t boxWords(int w, int h, const BoxWriterOptions& options);
  static std::size_t prologueWords(const BoxWriterOptions& options);
  // The words writeEpilogue() sends: 6 with a zoom (factor 2, 4 or 8), else 0.
  static std::size_t epilogueWords(const BoxWriterOptions& options);
  // The colour-map entries the prologue loads: 256 8-bit entries (default) or 4096 12-bit ones.
  static std::vector<unsigned> colourMapEntries(const BoxWriterOptions& options);

 private:
  // The words of one box (or of the prologue) are built in m_buffer, sized beforehand by
  // boxWords() or prologueWords(), then written to the sink in one piece.
  void reserve(std::size_t words);
  void emit(grinnell::protocol::Word w) {
    DCHECK_GT(room(), 0u);
    *m_out++ = w;
  }
  // The words m_buffer has left.
  std::size_t room() const { return m_buffer.size() - std::size_t(m_out - m_buffer.data()); }
  void flush();
  // The codes of r's cells into m_codes (the byte unpacker's and the Maryland unit's form).
  void codeBox(const PixelRect& r, const BufferBox& box);
  void boxSetUp(unsigned channels, int x0, int bottomLine);
  void perPixelBox(const PixelRect& r, const BufferBox& box);
  void unpackedBox(const PixelRect& r);
  void indexBox(const BoxPlace& place, const BufferBox& box);

  grinnell::protocol::WordSink& m_sink;
  BoxWriterOptions m_options;
  int m_width = 0, m_height = 0;
  std::string m_error;
  std::uint64_t m_words = 0;
  int m_boxes = 0;
  std::vector<grinnell::protocol::Word> m_buffer;  // the words of one box or of the prologue
  grinnell::protocol::Word* m_out = nullptr;       // the next word in m_buffer
  std::vector<std::uint8_t> m_codes;  // codeBox's codes of one box: a red, a green, a blue plane
  std::vector<unsigned> m_indices;    // one box's indices, for a false-colour view
};

}  // namespace tempus
