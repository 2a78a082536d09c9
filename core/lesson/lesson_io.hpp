#pragma once
// Lesson folders: DIR/lesson.json (format "wmr-nmpc-lesson/1", docs/lessons-format.md) and
// the Markdown and image files it names, read as strictly as scenario files: an unknown
// member is refused by name, every value's type is checked, and every error names the file,
// the JSON path of the field and the reason. A referenced file must be a regular file inside
// the lesson's folder (no "..", no absolute path) and small (kMaxTextBytes, kMaxImageBytes).
#include <cstddef>
#include <filesystem>
#include <vector>

#include "core/lesson/lesson.hpp"

namespace wmr::lesson {

inline constexpr const char* kFormat = "wmr-nmpc-lesson/1";
inline constexpr std::size_t kMaxManifestBytes = 1 << 20;
inline constexpr std::size_t kMaxTextBytes = 256 << 10;
inline constexpr std::size_t kMaxImageBytes = 4 << 20;

// Reads DIR/lesson.json and every file it names. Throws LessonError, whose what() is
// "FILE: FIELD: reason", e.g.
// "/x/lesson.json: steps[2].check.pass_when.metric: unknown metric 'e_m' (known: e_mm, ...)".
Lesson loadLesson(const std::filesystem::path& dir);
// Every lesson folder under `root` in name order (a folder without lesson.json is skipped;
// a malformed one is reported by loadLesson when opened). A root that does not exist: none.
std::vector<std::filesystem::path> lessonFolders(const std::filesystem::path& root);

}  // namespace wmr::lesson
