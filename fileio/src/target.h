#pragma once
// What an output's target is, and so how it is written (output_file.h describes the methods).
#include <string>

#include <sys/stat.h>

#include "fileio/output_file.h"

namespace fileio::detail {

struct Target {
  Method method = Method::Replace;
  std::string final;     // Replace: the name to rename over (a dangling symlink's end)
  bool existed = false;  // Replace: over an existing regular file, whose stat is `st`
  struct stat st {};
  int fd = -1;  // InPlace and WriteThrough: the target, open for writing
};

// Looks at `path` and decides; false with `why` (without the path) when it cannot be written:
// a directory, a file of another user, a permission the target denies.
bool inspectTarget(const std::string& path, Target& target, std::string& why);

}  // namespace fileio::detail
