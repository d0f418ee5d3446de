#include "render_outputs.h"

#include <algorithm>
#include <cstddef>
#include <iostream>
#include <optional>

#include <fileio/commit_group.h>

namespace tempus::app {

namespace {

std::vector<fileio::NamedFile> inputsOf(const surfsup::SymbolTable& table) {
  std::vector<fileio::NamedFile> inputs;
  for (std::size_t i = 0; i < table.files.size(); ++i) {
    inputs.push_back({table.files[i], i == 0 ? "the scene" : "a file the scene reads"});
  }
  return inputs;
}

bool refuse(const std::string& why) {
  std::cerr << "tempus: error: " << why << "; nothing was written\n";
  return true;
}

// Creates `out` for `path` unless it is empty; false with `error` when it cannot be.
bool open(const std::string& path, std::unique_ptr<fileio::OutputFile>& out, std::string& error) {
  if (path.empty()) return true;
  out = fileio::OutputFile::create(path, error);
  return out != nullptr;
}

}  // namespace

bool refuseSameFiles(const std::vector<fileio::NamedFile>& outputs,
                     const surfsup::SymbolTable& table) {
  std::vector<fileio::NamedFile> named;
  for (const fileio::NamedFile& f : outputs) {
    if (!f.path.empty()) named.push_back(f);
  }
  const std::optional<std::string> same = fileio::findSameFile(named, inputsOf(table));
  return same && refuse(*same);
}

bool refuseSameFiles(const RenderArgs& args, const std::string& image,
                     const surfsup::SymbolTable& table, int boxCount) {
  const std::string& frames = args.teaching.frames;
  if (refuseSameFiles({{image, "-o"},
                       {args.records, "--records"},
                       {args.trace, "--trace"},
                       {args.teaching.gif, "--gif"},
                       {frameListPath(frames), "--frames"}},
                      table)) {
    return true;
  }
  // The frames one at a time: they are many, and distinct by their numbers.
  for (int k = 0; !frames.empty() && k < boxCount; ++k) {
    if (refuseSameFiles({{framePath(frames, k, boxCount), "--frames"}}, table)) return true;
  }
  return false;
}

RenderOutputs::~RenderOutputs() {
  const int kept = m_session ? m_session->framesWritten() : 0;
  if (m_committed || kept == 0) return;
  std::cerr << "tempus: note: the " << kept << (kept == 1 ? " frame" : " frames")
            << " written before the failure " << (kept == 1 ? "is" : "are") << " kept in '"
            << m_session->framesFolder()
            << "' (each a complete file); no other output was written\n";
}

bool RenderOutputs::create(const RenderArgs& args, const std::string& image, std::string& error) {
  return open(image, m_image, error) && open(args.records, m_records, error) &&
         open(args.trace, m_trace, error) && open(args.teaching.gif, m_gif, error) &&
         open(frameListPath(args.teaching.frames), m_frameList, error);
}

bool RenderOutputs::any() const { return !names().empty(); }

std::string RenderOutputs::names() const {
  std::string out;
  for (const fileio::OutputFile* o :
       {m_image.get(), m_records.get(), m_trace.get(), m_gif.get(), m_frameList.get()}) {
    if (!o) continue;
    if (!out.empty()) out += ", ";
    out += o->path();
  }
  return out;
}

bool RenderOutputs::commit(std::string& error) {
  fileio::CommitGroup group;
  for (fileio::OutputFile* o :
       {m_image.get(), m_records.get(), m_trace.get(), m_gif.get(), m_frameList.get()}) {
    if (o) group.add(*o);
  }
  m_committed = group.commit(error);
  return m_committed;
}

}  // namespace tempus::app
