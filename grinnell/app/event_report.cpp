#include "event_report.h"

#include <cstddef>
#include <iostream>
#include <string_view>
#include <utility>

namespace gmr27 {

namespace dev = grinnell::device;

EventReport::EventReport(EventsMode mode, bool strict, std::string prefix)
    : m_mode(mode), m_strict(strict), m_prefix(std::move(prefix)) {}

void EventReport::add(const dev::Event& e, const std::string& where) {
  Kind& k = m_kinds[std::size_t(e.kind)];
  if (k.count++ == 0) {
    k.firstOffset = e.wordOffset;
    k.firstWhere = where;
  }
  const bool note = dev::severityOf(e.kind) == dev::Severity::Note;
  // In strict mode the first error halts the device and is reported as the failure.
  if (m_strict && !note) return;
  if (m_mode == EventsMode::All || (m_strict && note)) {
    std::cerr << m_prefix << where << ": " << (note ? "note" : "warning") << ": " << e.str()
              << "\n";
  }
}

void EventReport::summarise(const std::string& name) const {
  if (m_mode != EventsMode::Summary) return;
  bool any = false;
  for (int i = 0; i < dev::EVENT_KIND_COUNT; ++i) {
    const Kind& k = m_kinds[std::size_t(i)];
    if (k.count == 0) continue;
    any = true;
    const dev::EventKind kind = dev::EventKind(i);
    // Located at the first event, so an editor can jump to it.
    std::cerr << m_prefix << k.firstWhere << ": events: " << dev::eventName(kind) << " ("
              << dev::severityName(dev::severityOf(kind)) << "): " << k.count
              << ", the first at word " << k.firstOffset << "\n";
  }
  if (!any) std::cerr << m_prefix << name << ": events: none\n";
}

}  // namespace gmr27
