#pragma once
// The parts of the "object" statement that have files of their own.
#include <optional>
#include <string>
#include <vector>

#include "read_context.h"

namespace surfsup {

// The mesh block of "object NAME mesh": its vertex and face lines, up to "end". `args` is the
// object line's reader, positioned after "mesh". Fills `faceWhere` with each face's line, so
// that validation problems are reported where the face is written.
std::optional<Polyhedron> readMesh(const std::string& file, const Statement& s, StatementArgs& args,
                                   std::vector<SourceLocation>& faceWhere);

}  // namespace surfsup
