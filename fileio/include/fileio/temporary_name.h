#pragma once
// The names of the writer's temporary files, in one place, so that tests can plant files at
// exactly the names the writer may use and look for any it left behind.
//
// A temporary beside target "DIR/NAME" is "DIR/.NAME.<16 hex digits>.tmp": hidden, in the
// target's folder (so the final rename stays on one file system), and unpredictable, the digits
// being a token from std::random_device. It is created with O_CREAT | O_EXCL | O_NOFOLLOW, so a
// file or symlink planted at the name is never opened or followed: the writer draws another token
// and tries again, at most MAX_ATTEMPTS times.
#include <cstdint>
#include <functional>
#include <string>

namespace fileio {

inline constexpr int MAX_ATTEMPTS = 64;

// The temporary for `target` with this token. A long NAME is cut so the name fits in 255 bytes.
std::string temporaryName(const std::string& target, std::uint64_t token);

// Whether a file name (without its folder) has the form of a temporary of this writer.
bool isTemporaryName(const std::string& name);

// Where the tokens come from. Tests set a source of their own to know every name the writer will
// try; an empty function restores std::random_device.
using TokenSource = std::function<std::uint64_t()>;
void setTokenSource(TokenSource source);
std::uint64_t nextToken();

}  // namespace fileio
