#pragma once
// The Grinnell GMR-27 display generator: a pure state machine that executes 16-bit command words.
// No files, clocks, windows or images: hosts feed it words, read its readback words, and read its
// state and video output through the views below.
//
// Models: the display processor (registers, write and update modes, WID, WGD, WAC, vectors and
// rectangles, erase, scroll), the refresh memory, and the peripheral cards of the configuration
// (colour maps, video control, cursors, zoom/pan, memory readback, byte unpacker, interrupts,
// self-test), selected by SPD and driven by LPA, LPR, LPD and RPD.
// Sources: docs/reference/gmr27-sources.md, "Word format", "Write rules", "Peripheral map", "Host
// interface"; docs/gmr27.md, "Configurations".
// Not emulated: command timing (no figures survive), the TV digitizer (accepted, no effect), the
// DR11-B's quirks, internal tests 2 and 3, blinking.
//
// Any word stream is safe: every word does what the hardware plausibly did; words that a correct
// program would not send are counted as events (events.h) and passed to the event handler; in
// strict mode the first event halts the device, which then ignores further words.
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string_view>
#include <utility>
#include <vector>

#include <grinnell/device/byte_unpacker.h>
#include <grinnell/device/colour_maps.h>
#include <grinnell/device/config.h>
#include <grinnell/device/cursors.h>
#include <grinnell/device/events.h>
#include <grinnell/device/refresh_memory.h>
#include <grinnell/device/registers.h>
#include <grinnell/device/video.h>
#include <grinnell/device/zoom_pan.h>
#include <grinnell/protocol/word.h>

namespace grinnell::device {

using protocol::Word;

class Device {
 public:
  explicit Device(Config config = Config::standard());

  // Power-on state: registers 0 except LSM 07777, memory 0, identity colour maps, grey off,
  // overlay shown, cursors hidden at (0, 0), zoom off, unpacker idle. Counters and a halt are cleared too.
  void reset();

  void execute(Word w);
  // The fast path for streams: runs of WID words go straight into the refresh memory.
  void execute(std::span<const Word> words);

  // The host's DMA read after an RPD: fills `out` from the card the RPD selected and returns
  // out.size(). Without a pending RPD each word is 0 and an event is counted.
  std::size_t read(std::span<Word> out);

  // --- Host-side inputs (the operator's controls) ---
  void pressEnter();               // the ENTER button: sets the flag and raises an interrupt
  void trackball(int dx, int dy);  // moves cursor 1

  // --- Views ---
  const Config& config() const { return m_config; }
  const Registers& registers() const { return m_reg; }
  const RefreshMemory& memory() const { return m_memory; }
  const ColourMaps& colourMaps() const { return m_maps; }
  const Cursors& cursors() const { return m_cursors; }
  const ZoomPan& zoomPan() const { return m_zoom; }
  const ByteUnpacker& unpacker() const { return m_unpacker; }
  bool grey() const { return m_grey; }
  // The video control's overlay display switch (register 1 bit 0): the white overlay is shown.
  bool overlayShown() const { return m_overlayShown; }
  // An RPD selected a card whose words the host has not finished reading: any command word
  // ends it, so a host that injects words (an operator's key) waits while this holds.
  bool readbackPending() const { return m_source != Source::None; }
  bool interruptPending() const { return m_interrupt; }
  const Counters& counters() const { return m_counters; }
  int displayedLines() const { return m_config.displayedLines; }

  // The video output, written into `frame` (its storage is reused, so a live view can call this
  // after every box without allocating).
  void video(VideoFrame& frame) const;
  VideoFrame video() const;

  // --- Diagnostics ---
  void setStrict(bool strict) { m_strict = strict; }
  bool strict() const { return m_strict; }
  bool halted() const { return m_halt.has_value(); }
  const std::optional<Event>& haltEvent() const { return m_halt; }
  void setEventHandler(std::function<void(const Event&)> handler) {
    m_onEvent = std::move(handler);
  }
  // Called by read() with the words it produced.
  void setReadbackHandler(std::function<void(std::span<const Word>)> handler) {
    m_onReadback = std::move(handler);
  }

 private:
  enum class Source : std::uint8_t { None, Memory, ColourMaps, Cursors, Interrupts };

  // Dispatch.
  void executeCommand(Word w);
  void executeUnpacked(Word w);
  void widRun(const Word* words, std::size_t n);

  // The processor's commands, named after their mnemonics.
  void WID(unsigned data);
  void LSM(unsigned mask);
  void WGD(unsigned bits);
  void WAC(unsigned code);
  void LWM(unsigned bits);
  void LUM(unsigned bits);
  void ERS();
  void ERL();
  void SLU(unsigned bits);
  void EGW();
  void loadRegister(protocol::Opcode op, unsigned value, bool w);
  void LDC(unsigned mask);
  void SPD(unsigned mask);
  void LPA(unsigned v);
  void LPR(unsigned reg, unsigned data);
  void LPD(unsigned v);
  void RPD();

  // Helpers.
  void update(unsigned bits);  // the SS LL EE actions of LUM and SLU
  const WritePlan& widPlan();
  unsigned widOutsideBits();
  const WritePlan& graphicPlan();
  void drawVector(const WritePlan& plan, const std::uint8_t* bits, unsigned x0, unsigned y0,
                  unsigned x1, unsigned y1);
  Word readOne();
  Word readMemory();
  void selfTest(unsigned test);
  void report(EventKind kind, std::string_view what);
  void rebuildPackedVideo();
  void refreshPackedEntry(unsigned index);
  // The video output's steps (video.cpp): what a frame reads, resolved once; the picture through
  // zoom, scroll, maps and overlay; the cursors drawn over it.
  struct VideoSetup;
  VideoSetup videoSetup() const;
  void videoPicture(VideoFrame& frame, const VideoSetup& setup) const;
  void videoRowStraight(std::uint8_t* out, const VideoSetup& setup, std::size_t line) const;
  void videoCursors(VideoFrame& frame, const VideoSetup& setup) const;

  Config m_config;
  Registers m_reg;
  RefreshMemory m_memory;
  ColourMaps m_maps;
  Cursors m_cursors;
  ZoomPan m_zoom;
  ByteUnpacker m_unpacker;
  bool m_grey = false;
  bool m_overlayShown = true;
  bool m_interrupt = false;
  Source m_source = Source::None;
  Counters m_counters;
  Word m_word = 0;  // the command word being executed (for events)
  std::uint64_t m_wordOffset = 0;
  bool m_internal = false;  // executing the self-test's own words

  PlanCache m_widPlan;        // how WID writes under the current LDC, LSM and LWM
  PlanCache m_graphicPlan;    // how graphics and erase write
  unsigned m_widOutside = 0;  // WID data bits that cause a wid-data-range event

  // Maryland: the 4096 table entries as displayed RGB (rebuilt when the table, bypass or grey
  // mode change), so the video output costs one lookup per pixel.
  std::vector<std::array<std::uint8_t, 3>> m_packedRgb;

  bool m_strict = false;
  std::optional<Event> m_halt;
  std::function<void(const Event&)> m_onEvent;
  std::function<void(std::span<const Word>)> m_onReadback;
};

}  // namespace grinnell::device
