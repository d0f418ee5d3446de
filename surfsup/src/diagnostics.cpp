#include "surfsup/diagnostics.h"

#include <utility>

namespace surfsup {

std::string SourceLocation::str() const {
  if (line <= 0) return file;
  return file + ":" + std::to_string(line) + ":" + std::to_string(column > 0 ? column : 1);
}

std::string Diagnostic::str() const {
  const char* kind = severity == Severity::Error     ? "error"
                     : severity == Severity::Warning ? "warning"
                                                     : "note";
  return where.str() + ": " + kind + ": " + message;
}

void Diagnostics::add(Diagnostic d) {
  if (d.severity == Severity::Error) ++m_errors;
  m_all.push_back(std::move(d));
}
void Diagnostics::error(const SourceLocation& where, std::string message) {
  add({Severity::Error, where, std::move(message)});
}
void Diagnostics::warning(const SourceLocation& where, std::string message) {
  add({Severity::Warning, where, std::move(message)});
}
void Diagnostics::note(const SourceLocation& where, std::string message) {
  add({Severity::Note, where, std::move(message)});
}
std::string Diagnostics::str() const {
  std::string out;
  for (const Diagnostic& d : m_all) out += d.str() + "\n";
  return out;
}
void Diagnostics::clear() {
  m_all.clear();
  m_errors = 0;
}

}  // namespace surfsup
