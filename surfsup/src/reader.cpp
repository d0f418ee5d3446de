// Models: reading SurfsUp data files into the symbol table.
// Sources: the paper, "A Modified Depth-Buffer" ("Objects to be displayed are created or read
// from data files using the SurfsUp ... modeling system"; "stored in a symbol table").
// Not emulated: the 1984 file format is not described.
// FIDELITY: the .surf format is this project's own design (docs/surfsup-format.md); the paper
// says only that objects "are created or read from data files".
#include "surfsup/reader.h"

#include <algorithm>
#include <cerrno>
#include <cstddef>
#include <cstring>
#include <filesystem>
#include <map>
#include <utility>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "read_context.h"

namespace surfsup {

FileReader diskReader() {
  return [](const std::string& path, std::string& error) -> std::optional<std::string> {
    // O_NONBLOCK: opening a FIFO must not wait for a writer; only a regular file is read.
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
    if (fd < 0) {
      error = std::strerror(errno);
      return std::nullopt;
    }
    struct stat st {};
    if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
      error = S_ISDIR(st.st_mode)                          ? "it is a directory"
              : S_ISFIFO(st.st_mode)                       ? "it is a FIFO, not a file"
              : S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode) ? "it is a device, not a file"
                                                           : "it is not a regular file";
      ::close(fd);
      return std::nullopt;
    }
    // Up to one byte past the limit: enough for the reader to refuse an oversized file.
    std::string text;
    char chunk[65536];
    while (text.size() <= MAX_FILE_BYTES) {
      const ssize_t n = ::read(fd, chunk, sizeof chunk);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) {
        error = std::strerror(errno);
        ::close(fd);
        return std::nullopt;
      }
      if (n == 0) break;
      text.append(chunk, std::size_t(n));
    }
    ::close(fd);
    return text;
  };
}

namespace {

const char* const STATEMENTS =
    "object, material, instance, light, camera, image, box, ambient, option, include";

// Merges one file's diagnostics into the output, in line order, stopping the file after
// MAX_ERRORS_PER_FILE errors of its own.
class FileReport {
 public:
  FileReport(Diagnostics& out, std::string file) : m_out(out), m_file(std::move(file)) {}

  bool capped() const { return m_capped; }
  void emit(const Diagnostic& d) {
    if (m_capped) return;
    if (d.severity == Severity::Error) {
      if (m_errors == MAX_ERRORS_PER_FILE) {
        m_capped = true;
        m_out.error(d.where, "too many errors in this file (" +
                                 std::to_string(MAX_ERRORS_PER_FILE) +
                                 "); the rest of it is not read");
        return;
      }
      ++m_errors;
    }
    m_out.add(d);
  }
  void emitAll(const Diagnostics& d) {
    for (const Diagnostic& x : d.all()) emit(x);
  }
  // Emits the pending diagnostics of lines up to `line` (all of them for line < 0).
  void flushPending(Diagnostics& pending, std::size_t& next, int line) {
    const auto& all = pending.all();
    while (next < all.size() && (line < 0 || all[next].where.line <= line)) emit(all[next++]);
  }

 private:
  Diagnostics& m_out;
  std::string m_file;
  int m_errors = 0;
  bool m_capped = false;
};

void readFile(ReadContext& ctx, const std::string& path, const SourceLocation* includedAt,
              Diagnostics* includeErrors);

void readInclude(ReadContext& ctx, const std::string& file, const Line& line, Diagnostics& d) {
  StatementArgs args(file, line, d);
  const auto path = args.string("the included file");
  if (!path) return;
  const Token& pathToken = *args.last();
  args.expectEnd("the included file");
  if (path->empty()) {
    args.error(pathToken, "the included file's name is empty");
    return;
  }
  if (args.failed()) return;
  const SourceLocation where = args.at(pathToken);
  readFile(ctx, resolvePath(file, *path), &where, &d);
}

void readStatement(ReadContext& ctx, const std::string& file, const Statement& s, Diagnostics& d) {
  const Line& line = *s.line;
  const std::string& k = keyword(line);
  const SourceLocation where{file, line.number, line.tokens.front().column};
  if (k == "object") {
    readObject(ctx, file, s, d);
  } else if (k == "material") {
    readMaterial(ctx, file, line, d);
  } else if (k == "instance") {
    readInstance(ctx, file, line, d);
  } else if (k == "light") {
    readLight(ctx, file, line, d);
  } else if (k == "camera") {
    readCamera(ctx, file, line, d);
  } else if (k == "image") {
    readImage(ctx, file, line, d);
  } else if (k == "box") {
    readBox(ctx, file, line, d);
  } else if (k == "ambient") {
    readAmbient(ctx, file, line, d);
  } else if (k == "option") {
    readOption(ctx, file, line, d);
  } else if (k == "include") {
    readInclude(ctx, file, line, d);
  } else if (k == "vertex" || k == "face") {
    d.error(where, "'" + k + "' is only allowed inside a mesh block (object NAME mesh ... end)");
  } else {
    const Token& t = line.tokens.front();
    d.error(where, (t.kind == Token::Kind::Word ? "unknown statement '" + t.text + "'"
                                                : "expected a statement, found '" + t.text + "'") +
                       "; expected one of: " + STATEMENTS);
  }
}

// Whether `path` may be read from where it is included: not a cycle, not too deep, not one file
// too many. Otherwise the including statement's diagnostics say why.
bool mayInclude(ReadContext& ctx, const std::string& path, const std::string& key,
                const SourceLocation* includedAt, Diagnostics* includeErrors) {
  if (std::find(ctx.stack.begin(), ctx.stack.end(), key) != ctx.stack.end()) {
    std::string chain;
    for (const std::string& f : ctx.chain) chain += f + " -> ";
    includeErrors->error(*includedAt, "include cycle: " + chain + path);
    return false;
  }
  if (int(ctx.stack.size()) >= MAX_INCLUDE_DEPTH) {
    includeErrors->error(*includedAt, "includes are nested deeper than " +
                                          std::to_string(MAX_INCLUDE_DEPTH) + " files");
    return false;
  }
  // Every read counts, a file included twice twice: a chain of files that each include the next
  // one twice would otherwise read 2^depth files.
  if (ctx.filesRead >= MAX_FILES_READ) {
    includeErrors->error(*includedAt,
                         "more than " + std::to_string(MAX_FILES_READ) +
                             " files read for one scene (a file included twice counts twice)");
    return false;
  }
  return true;
}

// The file's text through the context's reader, or nothing after an error naming the file (at
// the including statement when there is one).
std::optional<std::string> readText(ReadContext& ctx, const std::string& path,
                                    const SourceLocation* includedAt, Diagnostics* includeErrors) {
  ++ctx.filesRead;
  std::string readError;
  std::optional<std::string> text = ctx.reader(path, readError);
  if (!text) {
    if (includedAt != nullptr) {
      includeErrors->error(*includedAt, "cannot read included file '" + path + "': " + readError);
    } else {
      ctx.out.error({path, 0, 0}, "cannot read file: " + readError);
    }
  }
  return text;
}

// Reads the file's statements in order, each statement's diagnostics merged with the lexer's
// pending ones by line, until the report is capped.
void readStatements(ReadContext& ctx, const std::string& path,
                    const std::vector<Statement>& statements, Diagnostics& pending,
                    FileReport& report) {
  std::size_t next = 0;
  for (const Statement& s : statements) {
    report.flushPending(pending, next, s.line->number);
    if (report.capped()) break;
    const bool bad = s.line->bad || std::any_of(s.body.begin(), s.body.end(),
                                                [](const Line* l) { return l->bad; });
    if (bad) {
      // Already reported by the lexer; reading the rest of the statement would only guess.
      if (keyword(*s.line) == "object" && s.line->tokens.size() >= 2) {
        ctx.failedObjects.emplace(s.line->tokens[1].text,
                                  SourceLocation{path, s.line->number, s.line->tokens[0].column});
      }
      continue;
    }
    Diagnostics d;
    readStatement(ctx, path, s, d);
    report.emitAll(d);
    if (report.capped()) break;
  }
  report.flushPending(pending, next, -1);
}

void readFile(ReadContext& ctx, const std::string& path, const SourceLocation* includedAt,
              Diagnostics* includeErrors) {
  const std::string key = std::filesystem::path(path).lexically_normal().string();
  if (!mayInclude(ctx, path, key, includedAt, includeErrors)) return;
  const std::optional<std::string> text = readText(ctx, path, includedAt, includeErrors);
  if (!text) return;
  if (std::find(ctx.table.files.begin(), ctx.table.files.end(), path) == ctx.table.files.end()) {
    ctx.table.files.push_back(path);
  }
  // The including statement's own diagnostics come before the included file's.
  if (includeErrors != nullptr) {
    for (const Diagnostic& x : includeErrors->all()) ctx.out.add(x);
    includeErrors->clear();
  }

  FileReport report(ctx.out, path);
  Diagnostics pending;  // lexical and block errors, emitted in line order with the statements
  const LexedFile lexed = lex(path, *text, pending);
  if (!lexed.text) {
    report.emitAll(pending);
    return;
  }
  const std::vector<Statement> statements = surfsup::statements(lexed, pending);
  if (statements.empty() && !pending.hasErrors()) {
    report.emit({Severity::Error, {path, 1, 1}, "file is empty: expected at least one statement"});
    return;
  }
  ctx.stack.push_back(key);
  ctx.chain.push_back(path);
  readStatements(ctx, path, statements, pending, report);
  ctx.stack.pop_back();
  ctx.chain.pop_back();
}

}  // namespace

bool load(const std::string& path, const FileReader& reader, SymbolTable& table,
          Diagnostics& diagnostics) {
  const int before = diagnostics.errorCount();
  ReadContext ctx{table, diagnostics, reader, {}, {}, 0, {}, {}, {}, {}};
  readFile(ctx, path, nullptr, nullptr);
  return diagnostics.errorCount() == before;
}

bool load(const std::string& path, SymbolTable& table, Diagnostics& diagnostics) {
  return load(path, diskReader(), table, diagnostics);
}

}  // namespace surfsup
