#pragma once
// The files a lesson's manifest names: relative paths inside the lesson's folder (no "..",
// no absolute path, no link out of it), regular files, at most a given size. Errors are
// reasons (the caller names the file and field).
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace wmr::lesson {

// The path of `name` inside `folder`, or throws std::invalid_argument with the reason.
std::filesystem::path lessonFile(const std::filesystem::path& folder, const std::string& name);
// Its text, refused past maxBytes (std::invalid_argument).
std::string readLessonFile(const std::filesystem::path& path, std::size_t maxBytes);
// The images a Markdown text references (![alt](file)), in order. A lesson is read offline:
// each must be a file of the lesson (a web address is none).
std::vector<std::string> imageReferences(const std::string& markdown);

}  // namespace wmr::lesson
