// The trace writer (format: trace_format.h).
#include <grinnell/trace/trace_writer.h>

namespace grinnell::trace {
namespace {

void put16(std::vector<std::uint8_t>& b, unsigned v) {
  b.push_back(std::uint8_t(v & 0xFFu));
  b.push_back(std::uint8_t((v >> 8) & 0xFFu));
}
void put32(std::vector<std::uint8_t>& b, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) b.push_back(std::uint8_t((v >> (8 * i)) & 0xFFu));
}
void put64(std::vector<std::uint8_t>& b, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) b.push_back(std::uint8_t((v >> (8 * i)) & 0xFFu));
}

}  // namespace

TraceWriter::TraceWriter(std::ostream& out, const TraceHeader& header) : m_stream(&out) {
  writeHeader(header);
}

TraceWriter::TraceWriter(fileio::OutputFile& out, const TraceHeader& header) : m_file(&out) {
  writeHeader(header);
}

TraceWriter::TraceWriter(std::unique_ptr<fileio::OutputFile> owned, const TraceHeader& header)
    : m_owned(std::move(owned)), m_file(m_owned.get()) {
  writeHeader(header);
}

std::unique_ptr<TraceWriter> TraceWriter::create(const std::string& path, const TraceHeader& header,
                                                 std::string& error) {
  std::unique_ptr<fileio::OutputFile> file = fileio::OutputFile::create(path, error);
  if (!file) return nullptr;
  return std::unique_ptr<TraceWriter>(new TraceWriter(std::move(file), header));
}

// An unfinished file of its own is abandoned with its OutputFile: the target stays as it was.
TraceWriter::~TraceWriter() = default;

void TraceWriter::emit(const std::uint8_t* bytes, std::size_t size) {
  if (m_file) {
    m_file->write(bytes, size);
  } else {
    m_stream->write(reinterpret_cast<const char*>(bytes), std::streamsize(size));
  }
}

void TraceWriter::writeHeader(const TraceHeader& header) {
  std::vector<std::uint8_t> b(TRACE_MAGIC.begin(), TRACE_MAGIC.end());
  put16(b, unsigned(TRACE_VERSION));
  put16(b, unsigned(header.width) & 0xFFFFu);
  put16(b, unsigned(header.height) & 0xFFFFu);
  const std::string config = header.config.substr(0, MAX_CONFIG_BYTES);
  put16(b, unsigned(config.size()));
  b.insert(b.end(), config.begin(), config.end());
  put32(b, crc32(b.data(), b.size()));
  emit(b.data(), b.size());
}

void TraceWriter::record(std::uint8_t type, const std::vector<std::uint8_t>& payload) {
  std::uint32_t crc = crc32(&type, 1);
  crc = crc32(payload.data(), payload.size(), crc);
  std::vector<std::uint8_t> tail;
  put32(tail, crc);
  emit(&type, 1);
  emit(payload.data(), payload.size());
  emit(tail.data(), tail.size());
}

void TraceWriter::flushWords() {
  if (m_pending.empty()) return;
  std::vector<std::uint8_t> payload;
  payload.reserve(4 + 2 * m_pending.size());
  put32(payload, std::uint32_t(m_pending.size()));
  for (protocol::Word w : m_pending) put16(payload, w);
  record(RECORD_WORDS, payload);
  m_pending.clear();
}

void TraceWriter::write(std::span<const protocol::Word> words) {
  m_words += words.size();
  while (!words.empty()) {
    const std::size_t room = MAX_BLOCK_WORDS - m_pending.size();
    const std::size_t n = std::min(room, words.size());
    m_pending.insert(m_pending.end(), words.begin(), words.begin() + std::ptrdiff_t(n));
    words = words.subspan(n);
    if (m_pending.size() == MAX_BLOCK_WORDS) flushWords();
  }
}

void TraceWriter::mark(const protocol::BoxMark& box) {
  flushWords();
  std::vector<std::uint8_t> payload;
  for (int v : {box.index, box.x, box.y, box.w, box.h}) put32(payload, std::uint32_t(v));
  record(RECORD_MARK, payload);
  ++m_marks;
}

std::size_t TraceWriter::read(std::span<protocol::Word> out) {
  flushWords();
  std::vector<std::uint8_t> payload;
  put32(payload, std::uint32_t(out.size()));
  record(RECORD_READ, payload);
  for (protocol::Word& w : out) w = 0;
  return 0;
}

bool TraceWriter::finish(std::string& error) {
  if (m_finished) return true;
  flushWords();
  std::vector<std::uint8_t> payload;
  put64(payload, m_words);
  put64(payload, m_marks);
  record(RECORD_END, payload);
  if (m_file) {
    if (!(m_owned ? m_file->commit(error) : m_file->complete(error))) return false;
  } else if (!m_stream->flush()) {
    error = "cannot write the trace stream: the write failed";
    return false;
  }
  m_finished = true;
  return true;
}

}  // namespace grinnell::trace
