// The two configurations and their switches.
//
// Models: the installation-dependent parts of a GMR-27: its channels, its video path, its
// peripheral map, and the documented guesses (switches).
// Sources: docs/reference/gmr27-sources.md, "Pixel stores" (UMD: "12 bits can display 4 bits of
// each of the three colors ... The 13th bit displays as a white overlay"; Utah: three 8-bit
// channels, LDC bits 0/1/2), "Video control" (480 lines shown), "Peripheral map" (UMD and Utah
// agree on 020, 040, 0400, 01000, 04000; Utah's digitizer is 01, UMD's 02), "LSM and pixel writes";
// the default unit is the Utah one (docs/gmr27.md, "Configurations").
// Not emulated: the GMR-270 and GR273 peripheral maps (PGPLOT's SPD 0xA001 and so on).
#include <grinnell/device/config.h>

#include <cstddef>
#include <functional>

namespace grinnell::device {
namespace {

void installCommonCards(Config& c) {
  c.peripherals[2] = Peripheral::Cursors;         // 0004 (UMD CURSOR)
  c.peripherals[4] = Peripheral::VideoControl;    // 0020
  c.peripherals[5] = Peripheral::ColourMaps;      // 0040
  c.peripherals[8] = Peripheral::MemoryReadback;  // 0400
  c.peripherals[9] = Peripheral::ByteUnpacker;    // 01000
  c.peripherals[10] = Peripheral::Interrupts;     // 02000 (UMD INTRP)
  c.peripherals[11] = Peripheral::SelfTest;       // 04000
}

struct Switch {
  Config::OptionInfo info;
  std::function<bool&(Config&)> flag;  // for on|off switches
  std::string_view on;                 // the value names for true and false
  std::string_view off;
};

// Each switch as a boolean with two named values. The 8-bit channel lane is the one switch that
// is not a plain flag; it is handled beside these.
const std::vector<Switch>& switches() {
  static const std::vector<Switch> all = {
      {{"lsm-masks-wid", "off|on",
        "LSM masks the bits WID writes (UMD intro.n says so; the pixel writers need off)"},
       [](Config& c) -> bool& { return c.lsmMasksWid; },
       "on",
       "off"},
      {{"additive", "transparent|ignored",
        "the A bit leaves background pixels of WAC/WGD unwritten, or does nothing"},
       [](Config& c) -> bool& { return c.additiveTransparent; },
       "transparent",
       "ignored"},
      {{"reverse-zero", "zeros|ones",
        "with R and Z set, unselected subchannels are written 0 or 1"},
       [](Config& c) -> bool& { return c.reverseZeroWritesOnes; },
       "ones",
       "zeros"},
      {{"wgd-order", "msb-first|lsb-first", "WGD draws bits 7..0 or 0..7 left to right"},
       [](Config& c) -> bool& { return c.wgdMsbFirst; },
       "msb-first",
       "lsb-first"},
      {{"wgd-update", "on|off", "LUM applies after each WGD"},
       [](Config& c) -> bool& { return c.wgdUpdates; },
       "on",
       "off"},
      {{"overlay-bit", "any|bit0", "the overlay is set by any selected data bit, or by bit 0"},
       [](Config& c) -> bool& { return c.overlayAnyBit; },
       "any",
       "bit0"},
      {{"readback-merge", "or|lowest",
        "memory readback with several channels ORs them, or reads the lowest"},
       [](Config& c) -> bool& { return c.readbackOr; },
       "or",
       "lowest"},
      {{"pan-origin", "centre|corner",
        "the zoom/pan point is the centre or the lower-left corner of the view"},
       [](Config& c) -> bool& { return c.panCentre; },
       "centre",
       "corner"},
      {{"double-size-wid", "on|off", "H and W double the pixels WID writes"},
       [](Config& c) -> bool& { return c.doubleSizeWid; },
       "on",
       "off"},
  };
  return all;
}

constexpr Config::OptionInfo CHANNEL_BITS{"channel-bits", "7-0|11-4",
                                          "an 8-bit colour channel stores data bits 7-0 or 11-4"};

bool isColourChannel(const ChannelSpec& c) {
  return c.role == ChannelRole::Red || c.role == ChannelRole::Green || c.role == ChannelRole::Blue;
}

}  // namespace

Config Config::standard() {
  Config c;
  c.name = "default";
  // UNVERIFIED: WID into an 8-bit channel stores data bits 7-0 (switch channel-bits).
  c.channels = {{ChannelRole::Red, 8, 0},
                {ChannelRole::Green, 8, 0},
                {ChannelRole::Blue, 8, 0},
                // UNVERIFIED: the Utah unit's overlay is not documented; this project places a
                // 1-bit white overlay at LDC bit 3.
                {ChannelRole::Overlay, 1, 0}};
  c.video = VideoPath::ThreeMaps;
  c.displayedLines = MEMORY_SIZE;
  c.peripherals.fill(Peripheral::None);
  // UNVERIFIED: Utah's fb.h names no cursor or interrupt card; the UMD cards stand at their UMD
  // bits, as UMD and Utah agree on the others (gmr27-sources.md, "Peripheral map").
  installCommonCards(c);
  c.peripherals[0] = Peripheral::Digitizer;  // 01 (Utah fb.h)
  c.peripherals[7] = Peripheral::ZoomPan;    // 0200 (Utah fb.h)
  return c;
}

Config Config::maryland() {
  Config c;
  c.name = "maryland";
  // UNVERIFIED: grdefs.7 names "bits(11-8) and (7-0)" for IMAGECH 3 without saying which LDC
  // bit is which; bit 0 takes bits 7-0, the lower bit for the lower half.
  c.channels = {
      {ChannelRole::ImageLow, 8, 0}, {ChannelRole::ImageHigh, 4, 8}, {ChannelRole::Overlay, 1, 0}};
  c.video = VideoPath::Packed444;
  c.displayedLines = 480;
  c.peripherals.fill(Peripheral::None);
  installCommonCards(c);
  c.peripherals[1] = Peripheral::Digitizer;  // 02 (UMD DIGITZ)
  return c;
}

std::optional<Config> Config::parse(std::string_view spec, std::string& error) {
  const std::size_t colon = spec.find(':');
  const std::string_view name = spec.substr(0, colon);
  std::optional<Config> c;
  if (name == "default") {
    c = standard();
  } else if (name == "maryland") {
    c = maryland();
  } else {
    error = "unknown configuration '" + std::string(name) + "' (expected default or maryland)";
    return std::nullopt;
  }
  if (colon == std::string_view::npos) return c;
  std::string_view rest = spec.substr(colon + 1);
  while (!rest.empty()) {
    const std::size_t comma = rest.find(',');
    const std::string_view item = rest.substr(0, comma);
    const std::size_t eq = item.find('=');
    if (eq == std::string_view::npos) {
      error = "configuration switch '" + std::string(item) + "' needs a value (name=value)";
      return std::nullopt;
    }
    if (!c->set(item.substr(0, eq), item.substr(eq + 1), error)) return std::nullopt;
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  return c;
}

bool Config::set(std::string_view option, std::string_view value, std::string& error) {
  if (option == CHANNEL_BITS.name) {
    if (value != "7-0" && value != "11-4") {
      error = "channel-bits takes 7-0 or 11-4, not '" + std::string(value) + "'";
      return false;
    }
    for (ChannelSpec& ch : channels) {
      if (isColourChannel(ch)) ch.shift = value == "7-0" ? 0 : 4;
    }
    return true;
  }
  for (const Switch& s : switches()) {
    if (s.info.name != option) continue;
    if (value == s.on || (s.on == "on" && value == "1")) {
      s.flag(*this) = true;
    } else if (value == s.off || (s.off == "off" && value == "0")) {
      s.flag(*this) = false;
    } else {
      error = std::string(option) + " takes " + std::string(s.info.values) + ", not '" +
              std::string(value) + "'";
      return false;
    }
    return true;
  }
  std::string known;
  for (const OptionInfo& o : options()) known += (known.empty() ? "" : ", ") + std::string(o.name);
  error = "unknown configuration switch '" + std::string(option) + "' (known: " + known + ")";
  return false;
}

std::optional<std::string> Config::get(std::string_view option) const {
  if (option == CHANNEL_BITS.name) {
    for (const ChannelSpec& ch : channels) {
      if (isColourChannel(ch)) return std::string(ch.shift == 4 ? "11-4" : "7-0");
    }
    return std::string("7-0");
  }
  for (const Switch& s : switches()) {
    if (s.info.name == option) {
      Config copy = *this;
      return std::string(s.flag(copy) ? s.on : s.off);
    }
  }
  return std::nullopt;
}

const std::vector<Config::OptionInfo>& Config::options() {
  static const std::vector<OptionInfo> all = [] {
    std::vector<OptionInfo> v;
    for (const Switch& s : switches()) v.push_back(s.info);
    v.push_back(CHANNEL_BITS);
    return v;
  }();
  return all;
}

std::string Config::spec() const {
  std::string error;
  const std::optional<Config> preset = parse(name, error);
  std::string s = name;
  if (!preset) return s;
  char sep = ':';
  for (const OptionInfo& o : options()) {
    const std::optional<std::string> mine = get(o.name);
    if (mine != preset->get(o.name)) {
      s += sep + std::string(o.name) + "=" + *mine;
      sep = ',';
    }
  }
  return s;
}

int Config::peripheralBit(Peripheral p) const {
  for (int b = 0; b < MAX_CHANNELS; ++b) {
    if (peripherals[std::size_t(b)] == p) return b;
  }
  return -1;
}

unsigned Config::imageDataMask() const {
  unsigned m = 0;
  for (const ChannelSpec& ch : channels) {
    if (ch.role != ChannelRole::Overlay) m |= ((1u << ch.bits) - 1u) << ch.shift;
  }
  return m & 07777u;
}

}  // namespace grinnell::device
