#pragma once
// The files one `tempus render` writes, written as one (fileio, docs/architecture.md "Writing
// files"). Before anything is written, an output that is one of the run's inputs (the scene, an
// included file, an OBJ file, compared by device and inode) or another of its outputs is refused.
// Every output is created before the render, so an unwritable path fails at once; each writer
// puts its content into its own output; and only when all are complete are they committed
// together, so a failure leaves none of them and the files that were there before stay as they
// were. The frames of --frames are the exception: each is a file of its own, written as its box
// arrives, and they are kept when the run fails later (the run says so).
#include <memory>
#include <string>
#include <vector>

#include <fileio/output_file.h>
#include <fileio/same_file.h>
#include <surfsup/symbol_table.h>

#include "commands.h"
#include "teaching.h"

namespace tempus::app {

// True, with "tempus: error: ..." printed, when an output is one of the scene's files or another
// output. Empty paths are no outputs.
bool refuseSameFiles(const std::vector<fileio::NamedFile>& outputs,
                     const surfsup::SymbolTable& table);
// The same for every output of `tempus render` (the image, records, trace, GIF and frames).
bool refuseSameFiles(const RenderArgs& args, const std::string& image,
                     const surfsup::SymbolTable& table, int boxCount);

class RenderOutputs {
 public:
  RenderOutputs() = default;
  RenderOutputs(const RenderOutputs&) = delete;
  RenderOutputs& operator=(const RenderOutputs&) = delete;
  // Says what is kept when the run did not commit (the frames written so far).
  ~RenderOutputs();

  // Creates the image, records, trace, GIF and frame-list outputs the arguments ask for (after
  // the frames folder is made). False with `error` when one cannot be written.
  bool create(const RenderArgs& args, const std::string& image, std::string& error);
  // The frames a failed run leaves, to be named when it fails.
  void keepsFramesOf(const TeachingSession& session) { m_session = &session; }

  fileio::OutputFile& image() { return *m_image; }
  bool hasImage() const { return m_image != nullptr; }
  // Whether any output was asked for, and their paths ("a.png, a.gmr").
  bool any() const;
  std::string names() const;
  fileio::OutputFile* records() { return m_records.get(); }
  fileio::OutputFile* trace() { return m_trace.get(); }
  fileio::OutputFile* gif() { return m_gif.get(); }
  fileio::OutputFile* frameList() { return m_frameList.get(); }

  // Every output's content ended: commits them all, or none.
  bool commit(std::string& error);

 private:
  std::unique_ptr<fileio::OutputFile> m_image, m_records, m_trace, m_gif, m_frameList;
  const TeachingSession* m_session = nullptr;
  bool m_committed = false;
};

}  // namespace tempus::app
