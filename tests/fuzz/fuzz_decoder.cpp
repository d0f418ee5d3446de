// libFuzzer target: random word streams into the GMR-27 device, in strict and lax modes, both
// configurations, with host reads between. Checks the device's invariants: it never crashes,
// registers stay 9 bits, pixels stay within their channel's width, the span fast path does
// exactly what word-by-word execution does, a strict device stops at its first error (a note never
// stops it).
//
// Input: byte 0 chooses the configuration (bit 0), strict mode (bit 1), whether reads happen
// (bit 2) and whether the video output is made (bit 3); the rest are little-endian words. A word 0xE000-0xEFFF (RPD) is followed by a read of
// (its low 4 bits + 1) words.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <algorithm>
#include <vector>

#include <grinnell/device/device.h>

namespace {

using grinnell::device::Config;
using grinnell::device::Device;
using grinnell::protocol::Word;

void require(bool ok) {
  if (!ok) std::abort();
}

void checkInvariants(const Device& d) {
  const auto& r = d.registers();
  require(r.Ea < 512 && r.Eb < 512 && r.Ec < 512 && r.La < 512 && r.Lb < 512 && r.Lc < 512);
  require(r.scroll < 512 && r.LWM < 0400 && r.LUM < 0100 && r.LDC < 010000 && r.LSM < 010000);
  for (int ch = 0; ch < d.memory().channelCount(); ++ch) {
    const unsigned limit = 1u << d.config().channels[std::size_t(ch)].bits;
    const auto plane = d.memory().plane(ch);
    require(*std::max_element(plane.begin(), plane.end()) < limit);
  }
  require(d.zoomPan().x() < 512 && d.zoomPan().y() < 512);
  for (int i = 0; i < 4; ++i)
    require(d.cursors().cursor(i).x < 512 && d.cursors().cursor(i).y < 512);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const bool maryland = data[0] & 1, strict = data[0] & 2, reads = data[0] & 4;
  std::vector<Word> words((size - 1) / 2);
  for (std::size_t i = 0; i < words.size(); ++i) {
    words[i] = Word(data[1 + 2 * i] | (data[2 + 2 * i] << 8));
  }
  // Two devices per configuration, made once and reset for each input (a device is 1-2 MB).
  static Device standardPair[2] = {Device(Config::standard()), Device(Config::standard())};
  static Device marylandPair[2] = {Device(Config::maryland()), Device(Config::maryland())};
  Device& fast = maryland ? marylandPair[0] : standardPair[0];
  Device& slow = maryland ? marylandPair[1] : standardPair[1];
  fast.reset();
  slow.reset();
  const Config& config = fast.config();
  fast.setStrict(strict);
  slow.setStrict(strict);

  // Execute in pieces that end after each RPD, so reads can come between.
  std::size_t start = 0;
  std::vector<Word> fastOut, slowOut;
  for (std::size_t i = 0; i <= words.size(); ++i) {
    const bool rpd = i < words.size() && (words[i] >> 12) == 016;
    if (i < words.size() && !rpd) continue;
    const std::size_t end = i < words.size() ? i + 1 : i;
    fast.execute(std::span<const Word>(words).subspan(start, end - start));
    for (std::size_t k = start; k < end; ++k) slow.execute(words[k]);
    start = end;
    if (rpd && reads) {
      std::vector<Word> a((words[i] & 017u) + 1), b(a.size());
      fast.read(a);
      slow.read(b);
      fastOut.insert(fastOut.end(), a.begin(), a.end());
      slowOut.insert(slowOut.end(), b.begin(), b.end());
    }
  }
  require(fastOut == slowOut);
  require(fast.counters().words == slow.counters().words);
  require(fast.counters().totalEvents() == slow.counters().totalEvents());
  require(fast.halted() == slow.halted());
  if (!strict) {
    require(fast.counters().words == words.size());
  } else if (fast.halted()) {
    // The device stopped at the word of its first error and executed nothing after it.
    require(fast.counters().words == fast.haltEvent()->wordOffset + 1);
  } else {
    for (int k = 0; k < grinnell::device::EVENT_KIND_COUNT; ++k) {
      const auto kind = grinnell::device::EventKind(k);
      if (grinnell::device::severityOf(kind) == grinnell::device::Severity::Error) {
        require(fast.counters().eventsOf(kind) == 0);
      }
    }
  }
  for (int ch = 0; ch < fast.memory().channelCount(); ++ch) {
    const auto a = fast.memory().plane(ch), b = slow.memory().plane(ch);
    require(std::memcmp(a.data(), b.data(), a.size()) == 0);
  }
  require(fast.registers().Ea == slow.registers().Ea && fast.registers().La == slow.registers().La);
  checkInvariants(fast);
  if (data[0] & 8) {  // the video output, for a quarter of the inputs (it costs a whole frame)
    static grinnell::device::VideoFrame frame;
    fast.video(frame);
    require(frame.width == 512 && frame.height == config.displayedLines);
    require(frame.rgb.size() == std::size_t(512) * std::size_t(frame.height) * 3);
  }
  return 0;
}
