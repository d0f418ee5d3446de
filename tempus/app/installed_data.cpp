#include "installed_data.h"

#include <system_error>

namespace tempus::app {

namespace fs = std::filesystem;

std::optional<fs::path> installedData(const char* name) {
  std::error_code ec;
  // Linux names the running program's file in /proc; the data is TEMPUS_DATA_FROM_BIN from its
  // folder ("../share/tempus" for the default GNU layout).
  const fs::path program = fs::read_symlink("/proc/self/exe", ec);
  if (ec || program.empty()) return std::nullopt;
  const fs::path dir = (program.parent_path() / TEMPUS_DATA_FROM_BIN / name).lexically_normal();
  if (!fs::is_directory(dir, ec)) return std::nullopt;
  return dir;
}

}  // namespace tempus::app
