#include "app/cli/lesson_paths.hpp"

#include <filesystem>
#include <system_error>

#include "app/common/command_line.hpp"

namespace wmr::cli {

std::string lessonRoot() {
  namespace fs = std::filesystem;
  std::error_code ec;
  // build/app/wmr-nmpc-cli finds build/lessons; an installed program has no such neighbour.
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path built = self.parent_path().parent_path() / "lessons";
    if (fs::is_directory(built, ec)) return built.string();
  }
  return installedLessons();
}

}  // namespace wmr::cli
