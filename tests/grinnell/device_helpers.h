#pragma once
// Helpers for the device tests: feed words, read pixels in device coordinates.
#include <initializer_list>
#include <vector>

#include <grinnell/device/device.h>
#include <grinnell/protocol/encode.h>
#include <grinnell/protocol/mode_bits.h>

namespace grinnell_test {

using grinnell::device::Config;
using grinnell::device::Device;
using grinnell::device::EventKind;
using grinnell::protocol::Word;
namespace enc = grinnell::protocol::encode;
namespace lwm = grinnell::protocol::lwm;
namespace lum = grinnell::protocol::lum;
namespace spd = grinnell::protocol::spd;

inline void run(Device& d, std::initializer_list<Word> words) {
  d.execute(std::span<const Word>(words.begin(), words.size()));
}
inline void run(Device& d, const std::vector<Word>& words) { d.execute(words); }

inline unsigned px(const Device& d, int ch, unsigned x, unsigned y) {
  return d.memory().pixel(ch, x, y);
}

// Number of pixels of channel ch that hold v.
inline long count(const Device& d, int ch, unsigned v) {
  long n = 0;
  for (std::uint8_t p : d.memory().plane(ch)) n += p == v;
  return n;
}

inline std::vector<Word> readWords(Device& d, std::size_t n) {
  std::vector<Word> out(n);
  d.read(out);
  return out;
}

}  // namespace grinnell_test
