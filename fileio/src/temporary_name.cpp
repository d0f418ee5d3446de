#include "fileio/temporary_name.h"

#include <cstdio>
#include <mutex>
#include <random>
#include <utility>

namespace fileio {

namespace {

constexpr std::size_t NAME_MAX_BYTES = 255;
constexpr std::size_t TOKEN_DIGITS = 16;
constexpr char SUFFIX[] = ".tmp";

std::mutex g_mutex;
TokenSource g_source;

}  // namespace

std::string temporaryName(const std::string& target, std::uint64_t token) {
  const std::size_t slash = target.find_last_of('/');
  const std::string folder =
      slash == std::string::npos ? std::string() : target.substr(0, slash + 1);
  std::string name = slash == std::string::npos ? target : target.substr(slash + 1);
  // "." + NAME + "." + digits + ".tmp" must fit in one file name.
  const std::size_t room = NAME_MAX_BYTES - 2 - TOKEN_DIGITS - (sizeof SUFFIX - 1);
  if (name.size() > room) name.resize(room);
  char digits[TOKEN_DIGITS + 1];
  std::snprintf(digits, sizeof digits, "%016llx", static_cast<unsigned long long>(token));
  return folder + "." + name + "." + digits + SUFFIX;
}

bool isTemporaryName(const std::string& name) {
  const std::size_t tail = 1 + TOKEN_DIGITS + (sizeof SUFFIX - 1);
  if (name.size() < 2 + tail || name[0] != '.') return false;
  const std::size_t dot = name.size() - tail;
  if (name[dot] != '.' ||
      name.compare(name.size() - (sizeof SUFFIX - 1), std::string::npos, SUFFIX) != 0) {
    return false;
  }
  for (std::size_t i = dot + 1; i < dot + 1 + TOKEN_DIGITS; ++i) {
    const char c = name[i];
    if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) return false;
  }
  return true;
}

void setTokenSource(TokenSource source) {
  const std::lock_guard<std::mutex> lock(g_mutex);
  g_source = std::move(source);
}

std::uint64_t nextToken() {
  const std::lock_guard<std::mutex> lock(g_mutex);
  if (g_source) return g_source();
  // One device for the process: each call draws 64 fresh bits from the system's source.
  static std::random_device device;
  return (std::uint64_t(device()) << 32) ^ std::uint64_t(device());
}

}  // namespace fileio
