#pragma once
// Reading .surf data files into a SymbolTable (grammar: docs/surfsup-format.md). Every error of a
// file is reported in one run as "file:line:col: error: ...".
#include <cstddef>
#include <functional>
#include <optional>
#include <string>

#include "surfsup/diagnostics.h"
#include "surfsup/limits.h"
#include "surfsup/symbol_table.h"

namespace surfsup {

// Reads a file's bytes for the reader: the text, or nothing with `error` set ("no such file").
// The path is as the reader resolved it (relative to the including file).
using FileReader =
    std::function<std::optional<std::string>(const std::string& path, std::string& error)>;

// The file system. Reads at most MAX_FILE_BYTES + 1 bytes, so that the reader can refuse a file
// over the limit without reading all of it.
FileReader diskReader();

// Reads `path` and every file it includes. Returns true when no error was reported; the table is
// filled as far as it could be either way.
bool load(const std::string& path, SymbolTable& table, Diagnostics& diagnostics);
bool load(const std::string& path, const FileReader& reader, SymbolTable& table,
          Diagnostics& diagnostics);

}  // namespace surfsup
