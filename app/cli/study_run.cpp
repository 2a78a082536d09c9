#include "app/cli/study_run.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>

#include "app/common/command_line.hpp"
#include "core/experiment/study/param_spec.hpp"

namespace wmr::cli {

void addStudyRunOptions(CLI::App& verb, StudyRunArgs& a, const std::string& unit) {
  verb.add_option("--journal", a.journal,
                  "append each finished point to FILE as it ends (default:\n"
                  "the --csv file's name + .journal; removed once all are written)")
      ->type_name("FILE");
  verb.add_flag("--resume", a.resume,
                "run only the " + unit + " that the journal does not hold (after a\n"
                "crash, a kill or Ctrl-C); the outputs equal an uninterrupted run's");
  verb.add_flag("--no-timing", a.noTiming,
                "leave the wall clock's columns out of the table, so that\n"
                "two runs (one process or MPI, resumed or not) compare byte for byte");
}

std::unique_ptr<study::Journal> openJournal(const StudyRunArgs& a, const std::string& identity) {
  if (a.journal.empty()) return nullptr;
  try {
    return std::make_unique<study::Journal>(a.journal, study::fingerprintOf(identity), a.resume);
  } catch (const study::StudyError& e) {
    throw UsageError(std::string("--resume: ") + e.what());
  }
}

void sayHowToResume(const study::Journal* journal) {
  if (journal)
    std::fprintf(stderr, "the finished points are kept in %s: run the same command with --resume to do the rest\n",
                 journal->path().c_str());
  else
    std::fprintf(stderr, "no journal was kept (give --csv FILE or --journal FILE to keep one and --resume)\n");
}

void finishJournal(std::unique_ptr<study::Journal> journal) {
  if (!journal) return;
  const std::string path = journal->path();
  journal.reset();
  std::error_code ignored;
  std::filesystem::remove(path, ignored);
}

}  // namespace wmr::cli
