#pragma once
// The release and the commit a build was made from (docs/testing.md, "Versions and releases").
// The values are written by CMake when the build is configured: the project's VERSION, and the
// commit `git describe` names for the source tree, or none for a tree outside git (an archive).
#include <string>

namespace tempus_version {

// The project's version, e.g. "0.2.0".
const char* version();
// The commit, e.g. "g1a2b3c4" ("g1a2b3c4-dirty" for uncommitted changes), or "" without git.
const char* commit();
// What a program answers to --version: "PROGRAM 0.2.0 (g1a2b3c4)", or "PROGRAM 0.2.0".
std::string line(const std::string& program);

}  // namespace tempus_version
