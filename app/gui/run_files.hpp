#pragma once
// Saved runs back into the app: CSV logs written by the app's Export, the CLI's --csv or a
// robot run (docs/log-format.md), read with their metadata into lanes for RunSession::load,
// or into overlay traces drawn beside another run for comparison.
#include <QString>
#include <QStringList>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "app/gui/run_session.hpp"
#include "core/experiment/run_metadata.hpp"

namespace wmr::gui {

struct OpenedRun {
  QString path;
  LoggedRun info;                    // the metadata, read
  RunSession::RecordedLane lane;     // scenario, settings, outcome and records
  bool hasScenario = false;          // the log carried its scenario (scenario.json)
  QString truncation;                // the log was cut off mid-row: where, and what was read
};

// Reads one log. Throws std::runtime_error whose message names the file, the line and the
// reason, or CsvLogCancelled when `progress` returned false; nothing is changed then.
OpenedRun readRunFile(const QString& path, const CsvProgress& progress = {});
// All of them, or none: the first bad file throws. `progress` hears the bytes of all.
std::vector<OpenedRun> readRunFiles(const QStringList& paths, const CsvProgress& progress = {});
// The size of the files together, in bytes.
std::uint64_t runFilesSize(const QStringList& paths);

// Two or more logs opened as one run are lanes of one scenario (compare mode: its designs
// side by side). For logs of different scenarios, the message that says so, each file
// labelled with its scenario and design; empty when they are one scenario.
QString differentScenarios(const std::vector<OpenedRun>& runs);

// The run's scenario as the panels can hold it: a log may last longer than a run can be
// set to (limits.hpp). Then the duration is the longest settable and `note` says so.
Scenario settableScenario(Scenario s, QString* note);

// The overlay traces of saved runs: their own colours, dashed paths, labelled with the file.
std::vector<widgets::RunTrace> overlayTraces(const std::vector<OpenedRun>& runs);
QColor overlayColor(TerminalDesign d);

}  // namespace wmr::gui
