#pragma once
// Where an installed tempus finds what it reads (README, "Install"): share/tempus/ of its prefix,
// found from the program's own place (bin/), so that a prefix may be moved. No path of the build
// tree is built in.
#include <filesystem>
#include <optional>

namespace tempus::app {

// The folder `name` (e.g. "scenes", "docs") of the installed data beside this program, when the
// program runs from an installed prefix that has it; nothing otherwise (a build tree).
std::optional<std::filesystem::path> installedData(const char* name);

}  // namespace tempus::app
