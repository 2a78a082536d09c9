#pragma once
// Saved runs back into the app: CSV logs written by the app's Export, the CLI's --csv or a
// robot run (docs/log-format.md), read with their metadata into lanes for RunSession::load,
// or into overlay traces drawn beside another run for comparison.
#include <QString>
#include <QStringList>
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
};

// Reads one log. Throws std::runtime_error whose message names the file, the line and the
// reason; nothing is changed then.
OpenedRun readRunFile(const QString& path);
// All of them, or none: the first bad file throws.
std::vector<OpenedRun> readRunFiles(const QStringList& paths);

// The overlay traces of saved runs: their own colours, dashed paths, labelled with the file.
std::vector<widgets::RunTrace> overlayTraces(const std::vector<OpenedRun>& runs);
QColor overlayColor(TerminalDesign d);

}  // namespace wmr::gui
