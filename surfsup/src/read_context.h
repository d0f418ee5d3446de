#pragma once
// What the statement readers share while one load() runs: the table being filled, the file
// reader, the include stack, and the names defined with errors (so that a use of them is not a
// second error). Each statement reader writes its diagnostics to the `Diagnostics` it is given,
// which the file loop merges in line order under the per-file error cap.
#include <map>
#include <string>
#include <vector>

#include "statement_args.h"
#include "surfsup/reader.h"
#include "surfsup/symbol_table.h"
#include "syntax.h"

namespace surfsup {

struct ReadContext {
  SymbolTable& table;
  Diagnostics& out;
  const FileReader& reader;
  std::vector<std::string> stack;  // normalised paths of the files being read, outermost first
  std::vector<std::string> chain;  // the same files as named
  int filesRead = 0;               // every file read so far, each include of a file counted
  // Names whose definition had errors, with where it stands: a later use is not an error, a
  // second definition is.
  std::map<std::string, SourceLocation> failedObjects;
  std::map<std::string, SourceLocation> failedMaterials;
  std::map<std::string, SourceLocation> instanceWhere;
  std::map<std::string, SourceLocation> lightWhere;
};

// Statement readers: one per statement kind.
void readObject(ReadContext& ctx, const std::string& file, const Statement& s, Diagnostics& d);
void readMaterial(ReadContext& ctx, const std::string& file, const Line& line, Diagnostics& d);
void readInstance(ReadContext& ctx, const std::string& file, const Line& line, Diagnostics& d);
void readLight(ReadContext& ctx, const std::string& file, const Line& line, Diagnostics& d);
void readCamera(ReadContext& ctx, const std::string& file, const Line& line, Diagnostics& d);
void readImage(ReadContext& ctx, const std::string& file, const Line& line, Diagnostics& d);
void readBox(ReadContext& ctx, const std::string& file, const Line& line, Diagnostics& d);
void readAmbient(ReadContext& ctx, const std::string& file, const Line& line, Diagnostics& d);
void readOption(ReadContext& ctx, const std::string& file, const Line& line, Diagnostics& d);

// A path named in `including` ("parts/lamp.surf", "models/chair.obj"), relative to that file's
// directory unless absolute, lexically normalised.
std::string resolvePath(const std::string& including, const std::string& path);

// The parameters "translate X Y Z", "rotate x|y|z DEG" and "scale S | scale SX SY SZ", which
// repeat and apply in the order written.
std::vector<StatementArgs::Param> transformParams(StatementArgs& args,
                                                  std::vector<TransformStep>& steps);

// Reports, as errors, the problems of `v` that no shadow mode can render (not finite,
// degenerate, non-planar, a closed surface not consistently outward). `faceWhere` gives the
// location of each face's line where there is one; other problems are reported at `where`.
// Returns false when it reported anything.
bool requireRenderable(const Validation& v, const SourceLocation& where,
                       const std::vector<SourceLocation>& faceWhere, Diagnostics& d);

// "(first defined at file:line:col)"
std::string firstDefined(const SourceLocation& where);

}  // namespace surfsup
