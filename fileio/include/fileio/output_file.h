#pragma once
// One output file of a run, written the one way every output of the project is written.
//
//   auto out = fileio::OutputFile::create("pic.png", error);   // decides how, checks ownership
//   out->write(bytes);                                          // every write checked
//   out->commit(error);                                         // or let it go: the destructor aborts
//
// create() looks at the target and picks one of three methods:
// - Replace: the target does not exist, or is a regular file with one link. The content goes to a
//   temporary created exclusively (O_CREAT | O_EXCL | O_NOFOLLOW, an unpredictable name from
//   temporary_name.h) in the target's folder; commit() gives it the old file's mode and group,
//   fsyncs and closes it (each checked) and renames it over the target.
// - InPlace: a regular file with more than one hard link, or reached through a symlink. The
//   content is staged in an unlinked temporary file (in $TMPDIR, or /tmp); commit() reserves the space in the target,
//   then copies the content into it, so every link (and the symlink) still names the new content
//   and the file keeps its inode, owner and mode.
// - WriteThrough: not a regular file (a character device, a FIFO, a terminal, /dev/stdout on a
//   pipe). The content is staged the same way and written to the target by commit(); the target
//   is never replaced.
// A symlink that names no file yet makes that file (Replace at the link's end; the link stays).
// An existing regular file that belongs to another user is refused, as are a directory and a file
// whose mode does not let this user write it (root excepted). Until commit() succeeds the target is as it was; a failed or abandoned OutputFile removes its
// temporary. Several outputs of one run commit together through a CommitGroup (commit_group.h).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <sys/types.h>

namespace fileio {

enum class Method { Replace, InPlace, WriteThrough };

class OutputFile {
 public:
  // Nothing, with `error` ("cannot write 'PATH': why"), when the target cannot be written.
  static std::unique_ptr<OutputFile> create(const std::string& path, std::string& error);
  // Aborts an output that was not committed: its temporary is removed, the target untouched.
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  // Appends. The first failure is kept (error()) and every later write is refused, so a producer
  // may write on and check once; commit() never publishes a failed output.
  bool write(const void* data, std::size_t size);
  bool write(std::string_view bytes) { return write(bytes.data(), bytes.size()); }
  // Writes at an offset, for encoders that go back to fill in a table (TIFF, OpenEXR).
  bool writeAt(const void* data, std::size_t size, std::uint64_t offset);
  // Reads back what was written (some encoders read their own output); the bytes read.
  std::size_t readAt(void* data, std::size_t size, std::uint64_t offset);
  std::uint64_t size() const { return m_size; }

  // Marks the output failed for a reason of the producer's own (an encoder's error).
  void fail(const std::string& why);
  bool ok() const { return m_error.empty(); }
  const std::string& error() const { return m_error; }

  // Ends the content: every write checked and flushed; for Replace also the mode, group, fsync
  // and close of the temporary. Nothing is published yet. False with `error` on any failure.
  bool complete(std::string& error);
  // complete(), then publishes: the rename, or the copy into the target.
  bool commit(std::string& error);

  const std::string& path() const { return m_path; }  // as given
  Method method() const { return m_method; }
  const std::string& temporary() const { return m_temporary; }  // Replace: the temporary's path
  bool committed() const { return m_state == State::Committed; }

 private:
  friend class CommitGroup;
  enum class State { Open, Completed, Published, Committed, Failed };
  OutputFile() = default;
  bool flush();
  bool setError(const std::string& why);
  bool setErrno(int err);
  bool completeTemporary();
  // Publishing, as a CommitGroup does it: with `keepPrevious`, a Replace over an existing file
  // first links the old file to a backup name, so that revert() can put it back.
  bool publish(bool keepPrevious, std::string& error);
  void revert();
  void finishPublish();
  bool copyInto(std::string& error);

  std::string m_path;       // as given
  std::string m_final;      // the name the temporary is renamed to (Replace)
  std::string m_temporary;  // Replace: the temporary; empty for staged output
  std::string m_backup;     // the previous file, linked aside while a group commits
  Method m_method = Method::Replace;
  State m_state = State::Open;
  int m_fd = -1;                // the temporary, or the staging file
  int m_target = -1;            // InPlace and WriteThrough: the target, opened by create()
  bool m_existed = false;       // Replace over an existing file
  mode_t m_mode = 0;            // its mode (Replace over an existing file)
  gid_t m_group = 0;            // and group
  std::uint64_t m_size = 0;     // bytes of content, buffered ones included
  std::uint64_t m_flushed = 0;  // bytes already in the file
  std::vector<char> m_buffer;   // appended bytes not yet in the file
  std::string m_error;
};

}  // namespace fileio
