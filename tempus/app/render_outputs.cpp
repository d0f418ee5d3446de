#include "render_outputs.h"

#include <iostream>

#include <fileio/commit_group.h>

namespace tempus::app {

namespace {

// Creates `out` for `path` unless it is empty; false with `error` when it cannot be.
bool open(const std::string& path, std::unique_ptr<fileio::OutputFile>& out, std::string& error) {
  if (path.empty()) return true;
  out = fileio::OutputFile::create(path, error);
  return out != nullptr;
}

}  // namespace

RenderOutputs::~RenderOutputs() {
  const int kept = m_session ? m_session->framesWritten() : 0;
  if (m_committed || kept == 0) return;
  std::cerr << "tempus: note: the " << kept << (kept == 1 ? " frame" : " frames") << " written before the failure "
            << (kept == 1 ? "is" : "are") << " kept in '" << m_session->framesFolder()
            << "' (each a complete file); no other output was written\n";
}

bool RenderOutputs::create(const RenderArgs& args, const std::string& image, std::string& error) {
  return open(image, m_image, error) && open(args.records, m_records, error) && open(args.trace, m_trace, error) &&
         open(args.teaching.gif, m_gif, error) && open(frameListPath(args.teaching.frames), m_frameList, error);
}

bool RenderOutputs::commit(std::string& error) {
  fileio::CommitGroup group;
  for (fileio::OutputFile* o : {m_image.get(), m_records.get(), m_trace.get(), m_gif.get(), m_frameList.get()}) {
    if (o) group.add(*o);
  }
  m_committed = group.commit(error);
  return m_committed;
}

}  // namespace tempus::app
