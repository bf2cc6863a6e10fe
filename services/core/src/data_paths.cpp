// Install-relative data folders (see data_paths.h).
#include "asymov/core/data_paths.h"

#include <filesystem>
#include <system_error>

namespace asymov {

std::string executableDirectory() {
  std::error_code ec;
  std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  return exe.parent_path().string();
}

std::string installedDataDirectory(const std::string& relative, const std::string& build_tree_fallback) {
  const std::string exe_dir = executableDirectory();
  if (!exe_dir.empty()) {
    std::error_code ec;
    std::filesystem::path candidate =
        std::filesystem::path(exe_dir).parent_path() / "share" / "asymov" / relative;
    if (std::filesystem::is_directory(candidate, ec)) return candidate.lexically_normal().string();
  }
  return build_tree_fallback;
}

}  // namespace asymov
