#pragma once
// The POSIX calls the writer repeats, each retried on EINTR and on short counts, each returning
// false with the errno value when it fails.
#include <cstddef>
#include <cstdint>
#include <string>

#include <sys/types.h>

namespace fileio::detail {

std::string errnoText(int err);
// "cannot write 'PATH': why"
std::string cannotWrite(const std::string& path, const std::string& why);

bool writeAll(int fd, const void* data, std::size_t size, int& err);
bool pwriteAll(int fd, const void* data, std::size_t size, std::uint64_t offset, int& err);
// Copies `size` bytes from the start of `from` to `to`: at the same offsets (pwrite) when
// `positional`, else appended in order (a FIFO or a device).
bool copyAll(int from, int to, std::uint64_t size, bool positional, int& err);

// Creates a new file exclusively at a temporary name beside `target` (temporary_name.h), trying
// another token while the name is taken. The open descriptor, its name in `name`; -1 and `err`.
int createTemporary(const std::string& target, mode_t mode, std::string& name, int& err);
// Links `existing` to a fresh temporary name beside it; false when the folder cannot hold a link.
bool linkTemporary(const std::string& existing, std::string& name, int& err);

std::string folderOf(const std::string& path);  // "." for a bare name
std::string nameOf(const std::string& path);
// Best effort: makes a rename in the folder of `path` durable.
void syncFolder(const std::string& path);
// Where staged content waits: $TMPDIR, or /tmp.
std::string stagingFolder();

}  // namespace fileio::detail
