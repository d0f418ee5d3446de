#include "fileio/commit_group.h"

namespace fileio {

void CommitGroup::add(OutputFile& output) { m_outputs.push_back(&output); }

bool CommitGroup::commit(std::string& error) {
  for (OutputFile* o : m_outputs) {
    if (!o->complete(error)) return false;
  }
  // With one output there is nothing to take back and no backup is needed.
  const bool keepPrevious = m_outputs.size() > 1;
  std::vector<OutputFile*> published;
  // The renames first (pass 0), as they can be taken back; then the targets written in place or
  // through (pass 1), which cannot.
  for (int pass = 0; pass < 2; ++pass) {
    for (OutputFile* o : m_outputs) {
      if ((o->method() == Method::Replace) != (pass == 0)) continue;
      if (!o->publish(keepPrevious, error)) {
        for (auto it = published.rbegin(); it != published.rend(); ++it) (*it)->revert();
        return false;
      }
      published.push_back(o);
    }
  }
  for (OutputFile* o : published) o->finishPublish();
  return true;
}

}  // namespace fileio
