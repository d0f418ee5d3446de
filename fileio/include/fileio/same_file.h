#pragma once
// Outputs that are also inputs: `tempus render s.surf --trace s.surf` must not replace the scene
// with its trace. Files are compared by device and inode, not by name, so a hard link, a symlink
// or "./s.surf" is caught as well.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace fileio {

struct FileId {
  std::uint64_t device = 0;
  std::uint64_t inode = 0;
  bool operator==(const FileId&) const = default;
};

// The regular file `path` names (symlinks followed); nothing when there is none.
std::optional<FileId> regularFileId(const std::string& path);

// A file of a run and what it is to the run ("--trace", "the scene", "an included file").
struct NamedFile {
  std::string path;
  std::string role;
};

// The first output that is the same file as an input or as another output, as a message:
// "--trace 's.surf' is the scene 's.surf' (the same file)". Outputs that are not regular files
// (devices, FIFOs) never conflict; two outputs that do not exist yet conflict when their paths
// name the same place.
std::optional<std::string> findSameFile(const std::vector<NamedFile>& outputs,
                                        const std::vector<NamedFile>& inputs);

}  // namespace fileio
