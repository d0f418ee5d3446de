#pragma once
// The second stage of reading: lines to statements. A statement is one line, except the mesh
// block, which runs from "object NAME mesh" to "end" and holds "vertex" and "face" lines. The
// reader and the formatter share this one rule for where a block ends.
#include <string>
#include <vector>

#include "lexer.h"

namespace surfsup {

struct Statement {
  const Line* line = nullptr;
  std::vector<const Line*> body;  // a mesh block's vertex and face lines
  const Line* end = nullptr;      // its "end" line, when there is one
};

// Whether a line opens a mesh block ("object NAME mesh ...").
bool opensBlock(const Line& line);
// Whether a line may stand inside a mesh block ("vertex ..." or "face ...").
bool blockLine(const Line& line);
// The first word of a line's statement, or "" for a blank or comment line.
const std::string& keyword(const Line& line);

// Groups the lines of a file into statements, reporting a block without "end" and an "end"
// without a block. Blank and comment lines belong to no statement.
std::vector<Statement> statements(const LexedFile& file, Diagnostics& diagnostics);

}  // namespace surfsup
