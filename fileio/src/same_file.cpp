#include "fileio/same_file.h"

#include <cstddef>
#include <filesystem>
#include <system_error>

#include <sys/stat.h>

namespace fileio {

namespace {

// Where a path that names no file yet would be made: its folder resolved, its name kept.
std::string placeOf(const std::string& path) {
  std::error_code ec;
  const std::filesystem::path absolute = std::filesystem::absolute(path, ec);
  if (ec) return path;
  const std::filesystem::path place = std::filesystem::weakly_canonical(absolute, ec);
  return ec ? absolute.lexically_normal().string() : place.string();
}

bool exists(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0;
}

std::string sameAs(const NamedFile& output, const NamedFile& other) {
  return output.role + " '" + output.path + "' is " + other.role + " '" + other.path +
         "' (the same file)";
}

}  // namespace

std::optional<FileId> regularFileId(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return std::nullopt;
  return FileId{std::uint64_t(st.st_dev), std::uint64_t(st.st_ino)};
}

std::optional<std::string> findSameFile(const std::vector<NamedFile>& outputs,
                                        const std::vector<NamedFile>& inputs) {
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const NamedFile& output = outputs[i];
    const std::optional<FileId> id = regularFileId(output.path);
    const bool isNew = !id && !exists(output.path);
    if (!id && !isNew) continue;  // a device or a FIFO is written through: it is nobody's input
    if (id) {
      for (const NamedFile& input : inputs) {
        if (regularFileId(input.path) == id) return sameAs(output, input);
      }
    }
    for (std::size_t j = 0; j < i; ++j) {
      const NamedFile& earlier = outputs[j];
      const bool same = id ? regularFileId(earlier.path) == id
                           : !exists(earlier.path) && placeOf(earlier.path) == placeOf(output.path);
      if (same) return sameAs(output, earlier);
    }
  }
  return std::nullopt;
}

}  // namespace fileio
