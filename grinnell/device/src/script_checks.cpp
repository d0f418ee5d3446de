// The .expect statements of word scripts (script_runner.h lists the forms).
#include "script_checks.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <span>
#include <string_view>

#include <grinnell/device/script_runner.h>
#include <grinnell/protocol/disassembler.h>
#include <grinnell/protocol/number.h>

namespace grinnell::device::checks {

using protocol::Directive;

// What `.expect NAME VALUE` can name, and how to read it from the device.
struct StateName {
  std::string_view name;
  std::function<long long(const Device&)> value;
  bool octal;  // shown in octal in messages
};

namespace {

bool same(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(a[i])) !=
        std::tolower(static_cast<unsigned char>(b[i])))
      return false;
  }
  return true;
}

const std::vector<StateName>& stateNames() {
  static const std::vector<StateName> names = {
      {"Ea", [](const Device& d) { return d.registers().Ea; }, true},
      {"Eb", [](const Device& d) { return d.registers().Eb; }, true},
      {"Ec", [](const Device& d) { return d.registers().Ec; }, true},
      {"La", [](const Device& d) { return d.registers().La; }, true},
      {"Lb", [](const Device& d) { return d.registers().Lb; }, true},
      {"Lc", [](const Device& d) { return d.registers().Lc; }, true},
      {"LWM", [](const Device& d) { return d.registers().LWM; }, true},
      {"LUM", [](const Device& d) { return d.registers().LUM; }, true},
      {"LDC", [](const Device& d) { return d.registers().LDC; }, true},
      {"LSM", [](const Device& d) { return d.registers().LSM; }, true},
      {"SPD", [](const Device& d) { return d.registers().SPD; }, true},
      {"scroll", [](const Device& d) { return d.registers().scroll; }, false},
      {"grey", [](const Device& d) { return d.grey(); }, false},
      {"overlay", [](const Device& d) { return d.overlayShown(); }, false},
      {"bypass", [](const Device& d) { return d.colourMaps().bypass(); }, false},
      {"zoom", [](const Device& d) { return d.zoomPan().factor(); }, false},
      {"zoom-on", [](const Device& d) { return d.zoomPan().enabled(); }, false},
      {"zoom-x", [](const Device& d) { return d.zoomPan().x(); }, false},
      {"zoom-y", [](const Device& d) { return d.zoomPan().y(); }, false},
      {"zoom-cursor", [](const Device& d) { return d.zoomPan().cursorOn(); }, false},
      {"zoom-wrap", [](const Device& d) { return d.zoomPan().wrap(); }, false},
      {"unpack", [](const Device& d) { return d.unpacker().remaining(); }, false},
      {"enter", [](const Device& d) { return d.cursors().enterFlag(); }, false},
      {"interrupt", [](const Device& d) { return d.interruptPending(); }, false},
      {"words", [](const Device& d) { return (long long)d.counters().words; }, false},
  };
  return names;
}

std::string show(long long v, bool inOctal) {
  if (inOctal && v >= 0) return protocol::octal(unsigned(v));
  return std::to_string(v);
}

using Readback = std::vector<protocol::Word>;

// The evaluators: each returns the failure message, or "" when the check holds.

std::string evaluateValue(const Check& c, const Device& d, const Readback&, Between&) {
  const long long v = c.state->value(d);
  if (v == c.n[0]) return "";
  return std::string("expected ") + std::string(c.state->name) + " = " +
         show(c.n[0], c.state->octal) + ", found " + show(v, c.state->octal);
}

std::string evaluatePixel(const Check& c, const Device& d, const Readback&, Between&) {
  const std::vector<long long>& n = c.n;
  const unsigned v = d.memory().pixel(int(n[0]), unsigned(n[1]), unsigned(n[2]));
  if (v == n[3]) return "";
  return "expected channel " + std::to_string(n[0]) + " pixel (" + std::to_string(n[1]) + ", " +
         std::to_string(n[2]) + ") = " + show(n[3], true) + ", found " + show(v, true);
}

std::string evaluateRect(const Check& c, const Device& d, const Readback&, Between&) {
  const std::vector<long long>& n = c.n;
  std::size_t wrong = 0;
  std::string first;
  for (long long y = n[2]; y <= n[4]; ++y) {
    for (long long x = n[1]; x <= n[3]; ++x) {
      const unsigned v = d.memory().pixel(int(n[0]), unsigned(x), unsigned(y));
      if (v != n[5] && wrong++ == 0) {
        first = "(" + std::to_string(x) + ", " + std::to_string(y) + ") is " + show(v, true);
      }
    }
  }
  if (wrong == 0) return "";
  return "expected channel " + std::to_string(n[0]) + " = " + show(n[5], true) + " in (" +
         std::to_string(n[1]) + ", " + std::to_string(n[2]) + ")-(" + std::to_string(n[3]) + ", " +
         std::to_string(n[4]) + "); " + first + " (" + std::to_string(wrong) + " pixels differ)";
}

std::string evaluateCount(const Check& c, const Device& d, const Readback&, Between&) {
  const std::vector<long long>& n = c.n;
  long long count = 0;
  for (std::uint8_t v : d.memory().plane(int(n[0]))) count += v == n[1];
  if (count == n[2]) return "";
  return "expected " + std::to_string(n[2]) + " pixels of channel " + std::to_string(n[0]) + " = " +
         show(n[1], true) + ", found " + std::to_string(count);
}

std::string evaluateLut(const Check& c, const Device& d, const Readback&, Between&) {
  const std::vector<long long>& n = c.n;
  const unsigned v = d.colourMaps().entry(int(n[0]), unsigned(n[1]));
  if (v == n[2]) return "";
  return "expected map " + std::to_string(n[0]) + " entry " + std::to_string(n[1]) + " = " +
         show(n[2], true) + ", found " + show(v, true);
}

std::string evaluateCursor(const Check& c, const Device& d, const Readback&, Between&) {
  const std::vector<long long>& n = c.n;
  const Cursor& k = d.cursors().cursor(int(n[0]));
  if (k.x == n[1] && k.y == n[2] && k.visible == (n[3] != 0) && k.white == (n[4] != 0)) return "";
  return "expected cursor " + std::to_string(n[0]) + " at (" + std::to_string(n[1]) + ", " +
         std::to_string(n[2]) + ") visible " + std::to_string(n[3]) + " white " +
         std::to_string(n[4]) + ", found (" + std::to_string(k.x) + ", " + std::to_string(k.y) +
         ") visible " + std::to_string(k.visible) + " white " + std::to_string(k.white);
}

// The video output over columns c0..c1 and rows r0..r1 against one colour.
std::string videoArea(const Device& d, Between& between, long long c0, long long r0, long long c1,
                      long long r1, const long long* rgb) {
  const VideoFrame& f = between.video(d);
  std::size_t wrong = 0;
  std::string first;
  for (long long r = r0; r <= r1; ++r) {
    for (long long col = c0; col <= c1; ++col) {
      const std::uint8_t* p = f.pixel(int(col), int(r));
      if ((p[0] != rgb[0] || p[1] != rgb[1] || p[2] != rgb[2]) && wrong++ == 0) {
        first = "(" + std::to_string(col) + ", " + std::to_string(r) + ") is (" +
                std::to_string(p[0]) + ", " + std::to_string(p[1]) + ", " + std::to_string(p[2]) +
                ")";
      }
    }
  }
  if (wrong == 0) return "";
  return "expected video (" + std::to_string(rgb[0]) + ", " + std::to_string(rgb[1]) + ", " +
         std::to_string(rgb[2]) + ") at column " + std::to_string(c0) + "-" + std::to_string(c1) +
         ", row " + std::to_string(r0) + "-" + std::to_string(r1) + "; " + first + " (" +
         std::to_string(wrong) + " pixels differ)";
}

std::string evaluateVideo(const Check& c, const Device& d, const Readback&, Between& between) {
  return videoArea(d, between, c.n[0], c.n[1], c.n[0], c.n[1], c.n.data() + 2);
}

std::string evaluateVideoRect(const Check& c, const Device& d, const Readback&, Between& between) {
  return videoArea(d, between, c.n[0], c.n[1], c.n[2], c.n[3], c.n.data() + 4);
}

std::string evaluateReadback(const Check& c, const Device&, const Readback& readback,
                             Between& between) {
  std::size_t& used = between.readbackUsed;
  const std::vector<long long>& n = c.n;
  std::string got;
  bool ok = used + n.size() <= readback.size();
  for (std::size_t k = 0; k < n.size(); ++k) {
    const std::size_t i = used + k;
    if (i < readback.size()) {
      if (k) got += ' ';
      got += protocol::octal(readback[i]);
      ok = ok && readback[i] == n[k];
    }
  }
  used = std::min(readback.size(), used + n.size());
  if (ok) return "";
  std::string wanted;
  for (std::size_t k = 0; k < n.size(); ++k) {
    if (k) wanted += ' ';
    wanted += show(n[k], true);
  }
  return "expected readback words " + wanted + ", found " +
         (got.empty() ? std::string("none") : got);
}

std::string evaluateEvents(const Check& c, const Device& d, const Readback&, Between&) {
  const std::uint64_t v = c.allEvents ? d.counters().totalEvents() : d.counters().eventsOf(c.event);
  if ((long long)v == c.n[0]) return "";
  return "expected " + std::to_string(c.n[0]) + " " +
         (c.allEvents ? std::string("events") : std::string(eventName(c.event)) + " events") +
         ", found " + std::to_string(v);
}

std::string evaluateExecuted(const Check& c, const Device& d, const Readback&, Between&) {
  const std::uint64_t v = d.counters().executedOf(c.opcode);
  if ((long long)v == c.n[0]) return "";
  return "expected " + std::to_string(c.n[0]) + " " + std::string(protocol::mnemonic(c.opcode)) +
         " words executed, found " + std::to_string(v);
}

std::string hashMessage(const char* kind, std::uint64_t want, std::uint64_t h) {
  if (h == want) return "";
  char buf[96];
  std::snprintf(buf, sizeof buf, "expected %s 0x%016llx, found 0x%016llx", kind,
                (unsigned long long)want, (unsigned long long)h);
  return buf;
}

std::string evaluateHash(const Check& c, const Device& d, const Readback&, Between&) {
  const std::span<const std::uint8_t> p = d.memory().plane(int(c.n[0]));
  return hashMessage("hash", std::uint64_t(c.n.back()), fnv1a64(p.data(), p.size()));
}

std::string evaluateVideoHash(const Check& c, const Device& d, const Readback&, Between& between) {
  const VideoFrame& f = between.video(d);
  return hashMessage("video-hash", std::uint64_t(c.n.back()), fnv1a64(f.rgb.data(), f.rgb.size()));
}

// Checks the numbers of one parsed check against their ranges, naming the first one outside.
struct Limits {
  const Check& c;
  const std::vector<protocol::ScriptToken>& a;
  std::size_t first;  // the argument of c.n[0]
  std::string& error;
  int& column;
  bool operator()(std::size_t k, long long lo, long long hi, const char* what) const {
    if (c.n[k] >= lo && c.n[k] <= hi) return true;
    error = std::string(what) + " " + std::to_string(c.n[k]) + " is outside " + std::to_string(lo) +
            "-" + std::to_string(hi);
    column = a[k + first].column;
    return false;
  }
};

constexpr long long LAST = MEMORY_SIZE - 1;

bool pixelRanges(const Limits& in, const Config&) {
  return in(1, 0, LAST, "x") && in(2, 0, LAST, "y");
}
bool rectRanges(const Limits& in, const Config&) {
  return in(1, 0, LAST, "x0") && in(2, 0, LAST, "y0") && in(3, in.c.n[1], LAST, "x1") &&
         in(4, in.c.n[2], LAST, "y1");
}
bool lutRanges(const Limits& in, const Config& config) {
  const bool three = config.video == VideoPath::ThreeMaps;
  return in(0, 0, three ? 2 : 0, "map") && in(1, 0, three ? 255 : 4095, "index");
}
bool cursorRanges(const Limits& in, const Config&) {
  return in(0, 0, Cursors::COUNT - 1, "cursor");
}
bool videoRanges(const Limits& in, const Config& config) {
  return in(0, 0, LAST, "column") && in(1, 0, config.displayedLines - 1, "row");
}
bool videoRectRanges(const Limits& in, const Config& config) {
  const long long rows = config.displayedLines - 1;
  return in(0, 0, LAST, "column") && in(1, 0, rows, "row") && in(2, in.c.n[0], LAST, "column") &&
         in(3, in.c.n[1], rows, "row");
}

// What comes between the kind and the numbers.
enum class Lead {
  None,
  Event,   // an event kind, or all
  Opcode,  // a mnemonic
};

}  // namespace

// One form of .expect: its name, its arguments and its evaluator.
struct Form {
  std::string_view kind;
  std::size_t args;  // after the kind; 0 = any number >= 1 (readback)
  Lead lead;
  bool channel;  // the first number is a channel of the configuration
  bool hash;     // the last argument is a 64-bit hash
  bool (*ranges)(const Limits&, const Config&);  // the numbers' ranges, or nullptr
  std::string (*evaluate)(const Check&, const Device&, const Readback&, Between&);
};

namespace {

// `.expect NAME VALUE` for a name of stateNames().
constexpr Form VALUE{"value", 1, Lead::None, false, false, nullptr, evaluateValue};

// Every other form, by the word that starts it.
constexpr Form FORMS[] = {
    {"pixel", 4, Lead::None, true, false, pixelRanges, evaluatePixel},
    {"rect", 6, Lead::None, true, false, rectRanges, evaluateRect},
    {"count", 3, Lead::None, true, false, nullptr, evaluateCount},
    {"lut", 3, Lead::None, false, false, lutRanges, evaluateLut},
    {"cursor", 5, Lead::None, false, false, cursorRanges, evaluateCursor},
    {"video", 5, Lead::None, false, false, videoRanges, evaluateVideo},
    {"video-rect", 7, Lead::None, false, false, videoRectRanges, evaluateVideoRect},
    {"readback", 0, Lead::None, false, false, nullptr, evaluateReadback},
    {"events", 2, Lead::Event, false, false, nullptr, evaluateEvents},
    {"executed", 2, Lead::Opcode, false, false, nullptr, evaluateExecuted},
    {"hash", 2, Lead::None, true, true, nullptr, evaluateHash},
    {"video-hash", 1, Lead::None, false, true, nullptr, evaluateVideoHash},
};

const Form* formNamed(std::string_view word) {
  for (const Form& f : FORMS) {
    if (same(f.kind, word)) return &f;
  }
  return nullptr;
}

std::string unknownForm(const std::string& word) {
  std::string names;
  for (const Form& f : FORMS) names += ", " + std::string(f.kind);
  return "unknown .expect '" + word + "' (a register or state name" + names + ")";
}

// Reads the argument between the kind and the numbers, if the form has one.
bool readLead(const Form& form, const protocol::ScriptToken& t, Check& c, std::string& error,
              int& column) {
  if (form.lead == Lead::Event) {
    if (t.text == "all") {
      c.allEvents = true;
    } else if (!eventNamed(t.text, c.event)) {
      error = "unknown event kind '" + t.text + "'";
      column = t.column;
      return false;
    }
  } else if (form.lead == Lead::Opcode) {
    const std::optional<protocol::Opcode> op = protocol::opcodeNamed(t.text);
    if (!op) {
      error = "unknown mnemonic '" + t.text + "'";
      column = t.column;
      return false;
    }
    c.opcode = *op;
  }
  return true;
}

// A number, or for `hash` a 64-bit hash: 0x and up to 16 hexadecimal digits.
bool readNumber(const protocol::ScriptToken& t, bool isHash, long long& out, std::string& error,
                int& column) {
  if (isHash) {
    const std::string& s = t.text;
    const bool hex = s.size() > 2 && s.size() <= 18 && s[0] == '0' &&
                     (s[1] == 'x' || s[1] == 'X') &&
                     s.find_first_not_of("0123456789abcdefABCDEF", 2) == std::string::npos;
    if (!hex) {
      error = "a hash is written 0x and 16 hexadecimal digits, not '" + s + "'";
      column = t.column;
      return false;
    }
    out = (long long)std::strtoull(s.c_str() + 2, nullptr, 16);
    return true;
  }
  const std::optional<long long> v = protocol::parseNumber(t.text);
  if (!v) {
    error = "'" + t.text + "' is not a number";
    column = t.column;
    return false;
  }
  out = *v;
  return true;
}

// `.expect NAME VALUE` for a state name.
std::optional<Check> parseValue(const StateName& s, const Directive& d, std::string& error,
                                int& column) {
  const std::vector<protocol::ScriptToken>& a = d.args;
  if (a.size() != 2) {
    error = ".expect " + std::string(s.name) + " takes one value";
    return std::nullopt;
  }
  Check c;
  c.form = &VALUE;
  c.state = &s;
  c.n.resize(1);
  if (!readNumber(a[1], false, c.n[0], error, column)) return std::nullopt;
  return c;
}

}  // namespace

std::optional<Check> parseCheck(const Directive& d, const Config& config, std::string& error,
                                int& column) {
  const std::vector<protocol::ScriptToken>& a = d.args;
  column = a.empty() ? d.pos.column : a[0].column;
  for (const StateName& s : stateNames()) {
    if (same(s.name, a[0].text)) return parseValue(s, d, error, column);
  }
  const Form* form = formNamed(a[0].text);
  if (!form) {
    error = unknownForm(a[0].text);
    return std::nullopt;
  }
  if ((form->args == 0 && a.size() < 2) || (form->args != 0 && a.size() != form->args + 1)) {
    error =
        ".expect " + std::string(form->kind) + " takes " +
        (form->args ? std::to_string(form->args) + " arguments" : std::string("at least one word"));
    return std::nullopt;
  }
  Check c;
  c.form = form;
  const std::size_t first = form->lead == Lead::None ? 1 : 2;
  if (!readLead(*form, a[1], c, error, column)) return std::nullopt;
  for (std::size_t k = first; k < a.size(); ++k) {
    long long v = 0;
    if (!readNumber(a[k], form->hash && k + 1 == a.size(), v, error, column)) return std::nullopt;
    c.n.push_back(v);
  }
  if (form->channel && (c.n[0] < 0 || c.n[0] >= (long long)config.channels.size())) {
    error = "channel " + a[1].text + " does not exist in the " + config.name +
            " configuration (0-" + std::to_string(config.channels.size() - 1) + ")";
    column = a[1].column;
    return std::nullopt;
  }
  if (form->ranges && !form->ranges(Limits{c, a, first, error, column}, config))
    return std::nullopt;
  return c;
}

const VideoFrame& Between::video(const Device& d) {
  if (!m_videoValid) {
    d.video(m_video);
    m_videoValid = true;
  }
  return m_video;
}

std::string evaluate(const Check& c, const Device& d, const std::vector<protocol::Word>& readback,
                     Between& between) {
  return c.form->evaluate(c, d, readback, between);
}

}  // namespace grinnell::device::checks
