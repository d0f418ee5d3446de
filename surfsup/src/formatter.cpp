// `surfsup format`: one canonical layout for a data file. Tokens are kept exactly as written
// (numbers keep their digits, strings their escapes), so the symbol table read from the result
// is the one read from the original; only the space between them changes:
//   - one space between tokens, and one before a trailing comment;
//   - the lines of a mesh block (and comments among them) indented by two spaces;
//   - runs of blank lines become one, none at the start or end, one newline at the end.
#include "surfsup/formatter.h"

#include <cstddef>
#include <set>
#include <vector>

#include "syntax.h"

namespace surfsup {

namespace {

const std::set<std::string>& statementWords() {
  static const std::set<std::string> words = {"object", "material", "instance", "light",
                                              "camera", "image",    "box",      "ambient",
                                              "option", "include"};
  return words;
}

// Unknown statements are syntax errors the formatter must not hide by reformatting them.
void checkKeywords(const LexedFile& file, Diagnostics& d) {
  for (const Statement& s : statements(file, d)) {
    const Line& line = *s.line;
    const std::string& k = keyword(line);
    if (statementWords().count(k) == 0) {
      d.error({file.name, line.number, line.tokens.front().column},
              k == "vertex" || k == "face"
                  ? "'" + k + "' is only allowed inside a mesh block (object NAME mesh ... end)"
                  : "unknown statement '" + k + "'");
    }
  }
}

std::string layout(const Line& line, bool indent) {
  std::string out = indent ? "  " : "";
  for (std::size_t i = 0; i < line.tokens.size(); ++i) {
    if (i > 0) out += ' ';
    out += line.tokens[i].text;
  }
  if (!line.comment.empty()) {
    if (!line.tokens.empty()) out += ' ';
    out += line.comment;
  }
  return out;
}

}  // namespace

std::optional<std::string> formatText(const std::string& fileName, std::string_view text,
                                      Diagnostics& diagnostics) {
  Diagnostics local;
  const LexedFile lexed = lex(fileName, text, local);
  if (lexed.text) checkKeywords(lexed, local);
  if (local.hasErrors()) {
    for (const Diagnostic& d : local.all()) diagnostics.add(d);
    return std::nullopt;
  }
  std::string out;
  bool inBlock = false;
  bool blankPending = false;
  for (const Line& line : lexed.lines) {
    if (line.tokens.empty() && line.comment.empty()) {
      blankPending = !out.empty();
      continue;
    }
    if (!line.tokens.empty()) {
      if (keyword(line) == "end") {
        inBlock = false;
      } else if (!blockLine(line)) {
        inBlock = false;
      }
    }
    if (blankPending) out += '\n';
    blankPending = false;
    const bool indent = inBlock && (line.tokens.empty() || blockLine(line));
    out += layout(line, indent);
    out += '\n';
    if (opensBlock(line)) inBlock = true;
  }
  return out;
}

}  // namespace surfsup
