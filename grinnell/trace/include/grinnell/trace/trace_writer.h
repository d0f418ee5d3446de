#pragma once
// Records a word stream, with its box marks and host reads, as a trace file.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <ostream>
#include <span>
#include <string>
#include <vector>

#include <fileio/output_file.h>
#include <grinnell/protocol/word_sink.h>
#include <grinnell/trace/trace_format.h>

namespace grinnell::trace {

class TraceWriter : public protocol::WordSink {
 public:
  // Writes to a stream the caller owns; the header goes out at once.
  TraceWriter(std::ostream& out, const TraceHeader& header);
  // Writes into an output file (fileio) that the caller owns and commits, alone or with the run's
  // other outputs; finish() ends its content.
  TraceWriter(fileio::OutputFile& out, const TraceHeader& header);
  // Writes a file of its own (fileio: a temporary renamed into place, a device or FIFO written
  // through), committed by finish(). Returns nothing and sets `error` when the file cannot be
  // written. A writer that was not finished leaves no trace behind.
  static std::unique_ptr<TraceWriter> create(const std::string& path, const TraceHeader& header,
                                             std::string& error);
  ~TraceWriter() override;

  using protocol::WordSink::write;
  void write(std::span<const protocol::Word> words) override;
  void mark(const protocol::BoxMark& box) override;
  // Records that the host read out.size() words here; a trace cannot answer, so `out` is zeroed
  // and 0 returned (replay asks the device).
  std::size_t read(std::span<protocol::Word> out) override;

  // Writes the end record and ends the content: flushes a stream, completes an output file (and
  // commits one of its own). Returns false with `error` set when any write failed.
  bool finish(std::string& error);

  std::uint64_t words() const { return m_words; }
  std::uint64_t marks() const { return m_marks; }

 private:
  TraceWriter(std::unique_ptr<fileio::OutputFile> owned, const TraceHeader& header);
  void writeHeader(const TraceHeader& header);
  void flushWords();
  void record(std::uint8_t type, const std::vector<std::uint8_t>& payload);
  void emit(const std::uint8_t* bytes, std::size_t size);

  std::unique_ptr<fileio::OutputFile> m_owned;  // a file of its own (create())
  std::ostream* m_stream = nullptr;             // or a stream
  fileio::OutputFile* m_file = nullptr;         // or an output file
  std::vector<protocol::Word> m_pending;
  std::uint64_t m_words = 0;
  std::uint64_t m_marks = 0;
  bool m_finished = false;
};

}  // namespace grinnell::trace
