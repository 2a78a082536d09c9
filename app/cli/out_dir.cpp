#include "app/cli/out_dir.hpp"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace wmr::cli {

namespace {

// access(2) asks the kernel with the real user's rights, so a root-owned `/` counts as not
// writable for a user and as writable for root, as creating the folder would find.
bool writableDir(const std::string& dir) {
  std::error_code ec;
  return !dir.empty() && std::filesystem::is_directory(dir, ec) && ::access(dir.c_str(), W_OK) == 0;
}

}  // namespace

std::string defaultReproductionDir(const std::string& cwd, const std::string& home) {
  const auto in = [](const std::string& dir) {
    return (std::filesystem::path(dir) / kDefaultReproductionFolder).string();
  };
  if (writableDir(cwd)) return in(cwd);
  if (writableDir(home)) return in(home);
  throw std::runtime_error("no --out given, and neither the current directory (" + cwd +
                           ") nor $HOME (" + (home.empty() ? std::string("unset") : home) +
                           ") is writable; pass --out DIR");
}

std::string defaultReproductionDir() {
  std::error_code ec;
  const std::string cwd = std::filesystem::current_path(ec).string();
  const char* home = std::getenv("HOME");
  return defaultReproductionDir(ec ? std::string() : cwd, home ? home : "");
}

}  // namespace wmr::cli
