#include "syntax.h"

namespace surfsup {

namespace {
const std::string NONE;
}

const std::string& keyword(const Line& line) {
  return line.tokens.empty() ? NONE : line.tokens.front().text;
}

bool opensBlock(const Line& line) {
  return line.tokens.size() >= 3 && line.tokens[0].text == "object" &&
         line.tokens[2].text == "mesh";
}

bool blockLine(const Line& line) {
  const std::string& k = keyword(line);
  return k == "vertex" || k == "face";
}

std::vector<Statement> statements(const LexedFile& file, Diagnostics& diagnostics) {
  std::vector<Statement> out;
  const std::vector<Line>& lines = file.lines;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const Line& line = lines[i];
    if (line.tokens.empty()) continue;
    if (keyword(line) == "end") {
      diagnostics.error({file.name, line.number, line.tokens[0].column},
                        "'end' without a mesh block to close");
      continue;
    }
    Statement s;
    s.line = &line;
    if (opensBlock(line)) {
      std::size_t j = i + 1;
      for (; j < lines.size(); ++j) {
        if (lines[j].tokens.empty()) continue;
        if (!blockLine(lines[j])) break;
        s.body.push_back(&lines[j]);
      }
      if (j < lines.size() && keyword(lines[j]) == "end") {
        s.end = &lines[j];
        i = j;
      } else {
        const Line& at = j < lines.size() ? lines[j] : line;
        const int column = j < lines.size() ? at.tokens[0].column : line.tokens[0].column;
        diagnostics.error(
            {file.name, at.number, column},
            "expected 'end' to close the mesh block opened at line " + std::to_string(line.number));
        i = j - 1;  // the line that ended the block is read as a statement of its own
      }
    }
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace surfsup
