#pragma once
// A lesson written as files into a temporary folder, for the suites that read lessons: a
// manifest text (the one below unless given) and the Markdown files it names.
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QString>
#include <QTemporaryDir>
#include <stdexcept>
#include <string>

namespace wmr::test {

// One step on forward-90 with a question, a check and an image in its text.
inline const char* kLessonJson = R"({
  "format": "wmr-nmpc-lesson/1",
  "id": "tiny",
  "title": "A tiny lesson",
  "summary": "One step",
  "steps": [
    { "id": "park", "title": "Park", "text": "01-park.md",
      "setup": { "scenario": "forward-90", "design": "region", "params": {"N": 12}, "duration": 6,
                 "highlight": ["map", "stability"] },
      "question": { "prompt": "Where does it stop?",
                    "choices": [ {"text": "at the goal", "correct_if": {"metric": "e_mm", "below": 1}},
                                 {"text": "short of it", "correct_if": {"metric": "e_mm", "at_least": 1}} ],
                    "explanation": "The region design stops inside (18)." },
      "check": { "task": "Keep R.", "pass_when": {"all": [{"stability": "17b", "holds": true}, {"unchanged": ["r11", "r22"]}]},
                 "hints": ["Look at (17b)."], "success": "Done." } }
  ]
})";

inline bool writeFile(const QString& path, const std::string& text) {
  QDir().mkpath(QFileInfo(path).absolutePath());
  QFile f(path);
  if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate)) return false;
  return f.write(text.data(), qint64(text.size())) == qint64(text.size());
}

// Writes the lesson into `dir`: lesson.json, 01-park.md (with an image) and the image.
inline bool writeLesson(const QString& dir, const std::string& manifest = kLessonJson) {
  return writeFile(dir + "/lesson.json", manifest) &&
         writeFile(dir + "/01-park.md", "# Park\n\nThe robot parks. ![the goal](img/goal.png)\n") &&
         writeFile(dir + "/img/goal.png", "\x89PNG\r\n\x1a\n");
}

// `text` with its first `from` replaced by `to` (a fixture error when absent).
inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto p = text.find(from);
  if (p == std::string::npos) throw std::runtime_error("test fixture: '" + from + "' not found");
  return text.replace(p, from.size(), to);
}

}  // namespace wmr::test
