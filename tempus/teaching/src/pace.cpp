// The boxes' pace and the model's time of a frame as its boxes arrive (see pace.h).
#include "tempus/teaching/pace.h"

#include <cmath>
#include <cstdlib>
#include <vector>

#include "tempus/teaching/teaching_views.h"

namespace tempus {

namespace {

bool parseNumber(const std::string& text, double& out) {
  if (text.empty()) return false;
  char* end = nullptr;
  out = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && std::isfinite(out);
}

}  // namespace

bool parsePace(const std::string& text, Pace& out, std::string& error) {
  out = Pace{};
  if (text.empty()) return true;
  const std::vector<std::string> parts = splitColons(text);
  if (parts[0] == "vax" && parts.size() <= 2) {
    out.kind = Pace::Kind::Vax;
    if (parts.size() == 2 && !(parseNumber(parts[1], out.scale) && out.scale > 0.0)) {
      error = "--pace '" + text +
              "': the scale after vax: must be a positive number (vax:0.01 is 100 times faster)";
      return false;
    }
    return true;
  }
  if (parts.size() == 1 && parseNumber(text, out.seconds) && out.seconds >= 0.0 &&
      out.seconds <= MAX_PACE_SECONDS) {
    out.kind = out.seconds > 0.0 ? Pace::Kind::Seconds : Pace::Kind::None;
    return true;
  }
  error =
      "--pace '" + text + "': expected seconds per box (0 to 3600, e.g. 0.25), vax, or vax:SCALE";
  return false;
}

void VaxFrameModel::begin(const Scene& scene, const FrameGeometry& geometry,
                          const BoxWriterOptions& writer) {
  m_start = VaxTime{};
  m_start.setup = vaxFrameSetupTime(countFrameOperations(scene, geometry)).setup;
  BoxStats prologue;
  prologue.words = BoxWriter::prologueWords(writer);
  m_start.display = vaxBoxTime(prologue).display;
  m_frame = m_start;
}

double VaxFrameModel::seconds(const BoxStats& stats, bool first) const {
  return (first ? m_start.total() : 0.0) + vaxBoxTime(stats).total();
}

double VaxFrameModel::add(const BoxStats& stats, bool first) {
  const VaxTime t = vaxBoxTime(stats);
  m_frame.tiling += t.tiling;
  m_frame.shadows += t.shadows;
  m_frame.shading += t.shading;
  m_frame.display += t.display;
  return (first ? m_start.total() : 0.0) + t.total();
}

}  // namespace tempus
