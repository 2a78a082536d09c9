#include "core/experiment/study/journal.hpp"

#include <cerrno>
#include <cstdint>
#include <iterator>
#include <chrono>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

#include "core/experiment/study/param_spec.hpp"

namespace wmr::study {

namespace {

constexpr const char* kMagic = "# wmr-nmpc journal v1 ";

}  // namespace

std::string fingerprintOf(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

Journal::Journal(std::string path, std::string fingerprint, bool resume) : path_(std::move(path)) {
  const std::string head = kMagic + fingerprint;
  bool fresh = true;
  if (resume) {
    std::ifstream in(path_, std::ios::binary);
    if (in) {
      const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      if (!text.empty()) {
        fresh = false;
        const std::size_t firstEnd = text.find('\n');
        const std::string first = text.substr(0, firstEnd);
        if (first.rfind(kMagic, 0) != 0)
          throw StudyError(path_ + " is not a study journal");
        if (first != head)
          throw StudyError(path_ + " is the journal of another study (other settings, axes or starts); "
                           "run without --resume to start this one afresh");
        std::size_t at = firstEnd == std::string::npos ? text.size() : firstEnd + 1;
        while (at < text.size()) {
          const std::size_t end = text.find('\n', at);
          if (end == std::string::npos) break;  // the line being written when the process died
          const std::string line = text.substr(at, end - at);
          at = end + 1;
          const std::size_t space = line.find(' ');
          char* stop = nullptr;
          const long index = std::strtol(line.c_str(), &stop, 10);
          if (space == std::string::npos || stop != line.c_str() + space || index < 0)
            throw StudyError(path_ + ": a line that is not a point's: " + line.substr(0, 60));
          done_[int(index)] = line.substr(space + 1);
        }
        // Drop a torn last line so that the next append starts on a line of its own.
        if (at < text.size() && ::truncate(path_.c_str(), off_t(at)) != 0)
          throw std::runtime_error("cannot write " + path_ + ": " + std::strerror(errno));
      }
    }
  }
  file_ = std::fopen(path_.c_str(), fresh ? "wb" : "ab");
  if (!file_) throw std::runtime_error("cannot write " + path_ + ": " + std::strerror(errno));
  if (fresh) {
    std::fprintf(file_, "%s\n", head.c_str());
    std::fflush(file_);
  }
}

Journal::~Journal() {
  if (file_) std::fclose(file_);
}

void Journal::append(int index, const std::string& payload) {
  if (payload.find('\n') != std::string::npos) throw std::logic_error("a journal line with a newline");
  std::fprintf(file_, "%d %s\n", index, payload.c_str());
  // fflush hands the line to the kernel (safe from SIGKILL); fdatasync, at most once a second
  // so that a study of short loops does not wait on the disk, makes it safe from a lost node.
  if (std::fflush(file_) != 0)
    throw std::runtime_error("error while writing " + path_ + ": " + std::strerror(errno));
  const auto now = std::chrono::steady_clock::now();
  if (now - synced_ >= std::chrono::seconds(1)) {
    ::fdatasync(fileno(file_));
    synced_ = now;
  }
  done_[index] = payload;
}

}  // namespace wmr::study
