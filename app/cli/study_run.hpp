#pragma once
// What `sweep` and `robustness` share about running a long study: the journal that keeps
// every finished point (--journal, --resume), the outputs without the wall clock's columns
// (--no-timing), and the words that say how to resume one that stopped.
#include <memory>
#include <string>

#include "core/experiment/study/journal.hpp"

namespace CLI {
class App;
}  // namespace CLI

namespace wmr::cli {

struct StudyRunArgs {
  std::string journal;
  bool resume = false, noTiming = false;
};
// `unit`: what a point is called ("cells", "loops").
void addStudyRunOptions(CLI::App& verb, StudyRunArgs& a, const std::string& unit);
// The journal of `a` (none without a path), new or, with --resume, read back. A journal of
// another study is a usage error.
std::unique_ptr<study::Journal> openJournal(const StudyRunArgs& a, const std::string& identity);
// On stderr after a stop: the command to resume with, or that no journal was kept.
void sayHowToResume(const study::Journal* journal);
// A study that ended with every point done: its outputs hold it all, the journal goes.
void finishJournal(std::unique_ptr<study::Journal> journal);

}  // namespace wmr::cli
