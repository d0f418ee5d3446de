#pragma once
// Reads a trace file and delivers its words, box marks and host reads to a WordSink, in order.
// A truncated or corrupt trace stops at the first damaged record with an error that gives the
// word offset (the number of words delivered before it); everything before it is delivered.
#include <cstdint>
#include <istream>
#include <string>
#include <string_view>

#include <grinnell/protocol/word_sink.h>
#include <grinnell/trace/trace_format.h>

namespace grinnell::trace {

struct TraceReadResult {
  bool ok = false;
  bool headerOk = false;  // the header was read (so `header` is valid)
  TraceHeader header;
  std::uint64_t words = 0;  // words delivered
  std::uint64_t marks = 0;
  std::uint64_t reads = 0;  // read records delivered
  std::string error;        // "truncated trace: ..." or "corrupt trace: ..." (when !ok)
  std::uint64_t errorWordOffset = 0;
  std::uint64_t errorByteOffset = 0;
};

// Reads the header only (for a program that must configure a device before the words come).
TraceReadResult readTraceHeader(std::istream& in);
// Reads the records after readTraceHeader() returned `header`.
TraceReadResult readTraceBody(std::istream& in, const TraceReadResult& header,
                              protocol::WordSink& sink);
// Both in one.
TraceReadResult readTrace(std::istream& in, protocol::WordSink& sink);
TraceReadResult readTrace(std::string_view bytes, protocol::WordSink& sink);

}  // namespace grinnell::trace
