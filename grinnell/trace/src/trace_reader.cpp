// The trace reader (format: trace_format.h).
#include <grinnell/trace/trace_reader.h>

#include <array>
#include <cstdio>
#include <span>
#include <utility>
#include <vector>

namespace grinnell::trace {
namespace {

// Reads exact byte counts and keeps the offset.
class Input {
 public:
  explicit Input(std::istream& in, std::uint64_t offset = 0) : m_in(in), m_offset(offset) {}
  // Reads n bytes into out; returns how many it got (short at the end of the file).
  std::size_t get(std::uint8_t* out, std::size_t n) {
    m_in.read(reinterpret_cast<char*>(out), std::streamsize(n));
    const std::size_t got = std::size_t(m_in.gcount());
    m_offset += got;
    return got;
  }
  bool atEnd() { return m_in.peek() == std::char_traits<char>::eof(); }
  std::uint64_t offset() const { return m_offset; }

 private:
  std::istream& m_in;
  std::uint64_t m_offset;
};

unsigned get16(const std::uint8_t* p) { return unsigned(p[0]) | (unsigned(p[1]) << 8); }
std::uint32_t get32(const std::uint8_t* p) {
  return std::uint32_t(p[0]) | (std::uint32_t(p[1]) << 8) | (std::uint32_t(p[2]) << 16) |
         (std::uint32_t(p[3]) << 24);
}
std::uint64_t get64(const std::uint8_t* p) {
  return std::uint64_t(get32(p)) | (std::uint64_t(get32(p + 4)) << 32);
}

class MemoryBuffer : public std::streambuf {
 public:
  MemoryBuffer(const char* begin, const char* end) {
    setg(const_cast<char*>(begin), const_cast<char*>(begin), const_cast<char*>(end));
  }
};

std::string where(std::uint64_t byte, std::uint64_t word) {
  return " (byte " + std::to_string(byte) + ", word offset " + std::to_string(word) + ")";
}

// A record type's name in messages; nullptr for a type the format does not have.
const char* recordName(std::uint8_t type) {
  return type == RECORD_WORDS  ? "word block"
         : type == RECORD_MARK ? "box mark"
         : type == RECORD_READ ? "read record"
         : type == RECORD_END  ? "end record"
                               : nullptr;
}

// The rest of a record whose type byte has been read: its payload (a word block's words with
// it) and its checksum, which must match. "" or what is wrong.
std::string readRecord(Input& input, std::uint8_t type, const char* name,
                       std::vector<std::uint8_t>& payload) {
  const std::size_t size = type == RECORD_MARK ? 20 : type == RECORD_END ? 16 : 4;
  payload.resize(size);
  if (input.get(payload.data(), size) != size) {
    return "truncated trace: the file ends inside a " + std::string(name);
  }
  if (type == RECORD_WORDS) {
    const std::uint32_t count = get32(payload.data());
    if (count == 0 || count > MAX_BLOCK_WORDS) {
      return "corrupt trace: a word block of " + std::to_string(count) + " words";
    }
    payload.resize(4 + 2 * std::size_t(count));
    const std::size_t more = 2 * std::size_t(count);
    if (input.get(payload.data() + 4, more) != more)
      return "truncated trace: the file ends inside a word block";
  }
  std::array<std::uint8_t, 4> tail{};
  if (input.get(tail.data(), 4) != 4)
    return "truncated trace: the file ends inside a " + std::string(name);
  std::uint32_t crc = crc32(&type, 1);
  crc = crc32(payload.data(), payload.size(), crc);
  if (crc != get32(tail.data()))
    return "corrupt trace: the checksum of a " + std::string(name) + " does not match";
  return {};
}

// A word block, box mark or read record handed to the sink and counted in `r`. "" or what is
// wrong.
std::string deliver(std::uint8_t type, const std::vector<std::uint8_t>& payload,
                    std::vector<protocol::Word>& words, protocol::WordSink& sink,
                    TraceReadResult& r) {
  if (type == RECORD_WORDS) {
    const std::size_t count = (payload.size() - 4) / 2;
    words.resize(count);
    for (std::size_t k = 0; k < count; ++k)
      words[k] = protocol::Word(get16(payload.data() + 4 + 2 * k));
    sink.write(std::span<const protocol::Word>(words));
    r.words += count;
  } else if (type == RECORD_MARK) {
    const std::uint8_t* p = payload.data();
    protocol::BoxMark m{int(get32(p)), int(get32(p + 4)), int(get32(p + 8)), int(get32(p + 12)),
                        int(get32(p + 16))};
    sink.mark(m);
    ++r.marks;
  } else {  // a read
    const std::uint32_t count = get32(payload.data());
    if (count > MAX_BLOCK_WORDS)
      return "corrupt trace: a read of " + std::to_string(count) + " words";
    std::vector<protocol::Word> buffer(count);
    sink.read(buffer);
    ++r.reads;
  }
  return {};
}

}  // namespace

TraceReadResult readTraceHeader(std::istream& in) {
  TraceReadResult r;
  Input input(in);
  std::vector<std::uint8_t> b(TRACE_MAGIC.size() + 8);
  if (input.get(b.data(), b.size()) != b.size()) {
    r.error = input.offset() >= TRACE_MAGIC.size() &&
                      std::string_view(reinterpret_cast<const char*>(b.data()),
                                       TRACE_MAGIC.size()) == TRACE_MAGIC
                  ? "truncated trace: the file ends inside its header" + where(input.offset(), 0)
                  : "not a GMR-27 trace (it does not begin with " + std::string(TRACE_MAGIC) + ")";
    r.errorByteOffset = input.offset();
    return r;
  }
  if (std::string_view(reinterpret_cast<const char*>(b.data()), TRACE_MAGIC.size()) !=
      TRACE_MAGIC) {
    r.error = "not a GMR-27 trace (it does not begin with " + std::string(TRACE_MAGIC) + ")";
    return r;
  }
  const std::uint8_t* p = b.data() + TRACE_MAGIC.size();
  r.header.version = int(get16(p));
  r.header.width = int(get16(p + 2));
  r.header.height = int(get16(p + 4));
  const unsigned n = get16(p + 6);
  if (r.header.version != TRACE_VERSION) {
    r.error = "trace format version " + std::to_string(r.header.version) +
              " is not supported (this program reads version " + std::to_string(TRACE_VERSION) +
              ")";
    r.errorByteOffset = TRACE_MAGIC.size();
    return r;
  }
  if (n > MAX_CONFIG_BYTES) {
    r.error = "corrupt trace: the header's configuration is " + std::to_string(n) + " bytes long" +
              where(TRACE_MAGIC.size() + 6, 0);
    r.errorByteOffset = TRACE_MAGIC.size() + 6;
    return r;
  }
  std::vector<std::uint8_t> rest(n + 4);
  if (input.get(rest.data(), rest.size()) != rest.size()) {
    r.error = "truncated trace: the file ends inside its header" + where(input.offset(), 0);
    r.errorByteOffset = input.offset();
    return r;
  }
  std::uint32_t crc = crc32(b.data(), b.size());
  crc = crc32(rest.data(), n, crc);
  if (crc != get32(rest.data() + n)) {
    r.error = "corrupt trace: the header's checksum does not match" + where(input.offset() - 4, 0);
    r.errorByteOffset = input.offset() - 4;
    return r;
  }
  r.header.config.assign(reinterpret_cast<const char*>(rest.data()), n);
  r.headerOk = true;
  r.ok = true;
  r.errorByteOffset = input.offset();  // where the records start
  return r;
}

TraceReadResult readTraceBody(std::istream& in, const TraceReadResult& head,
                              protocol::WordSink& sink) {
  TraceReadResult r = head;
  r.ok = false;
  if (!head.headerOk) return r;
  Input input(in, head.errorByteOffset);
  r.errorByteOffset = 0;
  std::vector<std::uint8_t> payload;
  std::vector<protocol::Word> words;
  auto fail = [&](std::string message, std::uint64_t byte) {
    r.error = std::move(message) + where(byte, r.words);
    r.errorWordOffset = r.words;
    r.errorByteOffset = byte;
    return r;
  };
  while (true) {
    const std::uint64_t start = input.offset();
    std::uint8_t type = 0;
    if (input.get(&type, 1) != 1) {
      return fail("truncated trace: the file ends without its end record", start);
    }
    const char* name = recordName(type);
    if (!name) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02x", unsigned(type));
      return fail("corrupt trace: unknown record type " + std::string(hex), start);
    }
    if (std::string e = readRecord(input, type, name, payload); !e.empty())
      return fail(std::move(e), start);
    if (type != RECORD_END) {
      if (std::string e = deliver(type, payload, words, sink, r); !e.empty())
        return fail(std::move(e), start);
      continue;
    }
    const std::uint64_t totalWords = get64(payload.data());
    const std::uint64_t totalMarks = get64(payload.data() + 8);
    if (totalWords != r.words || totalMarks != r.marks) {
      return fail("corrupt trace: the end record counts " + std::to_string(totalWords) +
                      " words and " + std::to_string(totalMarks) + " marks, the trace holds " +
                      std::to_string(r.words) + " and " + std::to_string(r.marks),
                  start);
    }
    if (!input.atEnd()) return fail("corrupt trace: bytes follow the end record", input.offset());
    r.ok = true;
    r.error.clear();
    return r;
  }
}

TraceReadResult readTrace(std::istream& in, protocol::WordSink& sink) {
  const TraceReadResult head = readTraceHeader(in);
  if (!head.headerOk) return head;
  return readTraceBody(in, head, sink);
}

TraceReadResult readTrace(std::string_view bytes, protocol::WordSink& sink) {
  MemoryBuffer buffer(bytes.data(), bytes.data() + bytes.size());
  std::istream in(&buffer);
  return readTrace(in, sink);
}

}  // namespace grinnell::trace
