#include "core/lesson/lesson_files.hpp"

#include <fstream>
#include <stdexcept>

#include "core/util/regular_file.hpp"

namespace wmr::lesson {

namespace fs = std::filesystem;

fs::path lessonFile(const fs::path& folder, const std::string& name) {
  if (name.empty()) throw std::invalid_argument("names no file");
  const fs::path rel(name);
  if (rel.is_absolute() || rel.has_root_name() || rel.has_root_directory())
    throw std::invalid_argument("'" + name + "' is an absolute path; name a file inside the lesson's folder");
  for (const fs::path& part : rel)
    if (part == "..") throw std::invalid_argument("'" + name + "' leaves the lesson's folder (\"..\")");
  const fs::path full = folder / rel;
  std::error_code ec;
  if (!fs::exists(full, ec)) throw std::invalid_argument("no file '" + name + "' in " + folder.string());
  // A link may point anywhere: what it resolves to must be inside the folder too.
  const fs::path real = fs::canonical(full, ec), root = fs::canonical(folder, ec);
  const std::string r = real.string(), base = root.string() + "/";
  if (ec || r.compare(0, base.size(), base) != 0)
    throw std::invalid_argument("'" + name + "' resolves outside the lesson's folder");
  if (fs::is_directory(real, ec)) throw std::invalid_argument("'" + name + "' is a directory, not a file");
  if (const std::string why = notARegularFile(real.string()); !why.empty()) throw std::invalid_argument(why);
  return full;
}

std::string readLessonFile(const fs::path& path, std::size_t maxBytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument("cannot open " + path.string());
  std::string text(maxBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > maxBytes)
    throw std::invalid_argument(path.filename().string() + " is larger than the " + std::to_string(maxBytes >> 10) +
                                " KiB a lesson's file may have");
  return text;
}

std::vector<std::string> imageReferences(const std::string& md) {
  std::vector<std::string> out;
  for (std::size_t at = md.find("!["); at != std::string::npos; at = md.find("![", at + 2)) {
    const std::size_t close = md.find("](", at);
    if (close == std::string::npos) break;
    const std::size_t end = md.find(')', close + 2);
    if (end == std::string::npos) break;
    std::string target = md.substr(close + 2, end - close - 2);
    if (const std::size_t sp = target.find(' '); sp != std::string::npos) target.resize(sp);  // a title
    out.push_back(target);
  }
  return out;
}

}  // namespace wmr::lesson
