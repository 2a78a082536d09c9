#include "app/gui/run_files.hpp"

#include <QCoreApplication>
#include <QFileInfo>
#include <algorithm>
#include <cmath>
#include <iterator>

#include "core/scenario/catalogue.hpp"
#include "core/scenario/limits.hpp"
#include "core/scenario/scenario_label.hpp"

namespace wmr::gui {

OpenedRun readRunFile(const QString& path, const CsvProgress& progress) {
  OpenedRun r;
  r.path = path;
  const QString name = QFileInfo(path).fileName();
  CsvLog log;
  try {
    log = readCsvLog(path.toStdString(), progress);
    r.info = describeLog(log, path.toStdString());
  } catch (const CsvLogError& e) {
    throw std::runtime_error(QStringLiteral("%1%2: %3")
                                 .arg(name, e.line > 0 ? QStringLiteral(", line %1").arg(e.line) : QString(),
                                      QString::fromStdString(e.reason))
                                 .toStdString());
  }
  if (log.records.empty())
    throw std::runtime_error(name.toStdString() + ": the log holds no steps" +
                             (log.truncatedLine ? " (it ends inside line " + std::to_string(log.truncatedLine) +
                                                      ", its first row)"
                                                : std::string()));
  if (log.truncatedLine) r.truncation = name + ": " + QString::fromStdString(truncationNote(log));
  // The run as its log describes it, settings whole (a log without metadata: the default
  // scenario of its design, dt from its times).
  r.lane.description = r.info.description;
  r.hasScenario = r.info.hasScenario;
  r.lane.records = std::move(log.records);
  // The steps where a paused run's edit took effect: marked in the plots as in the run.
  for (int k : r.info.changedAt)
    if (k < int(r.lane.records.size())) r.lane.records[std::size_t(k)].controllerChanged = true;
  return r;
}

std::uint64_t runFilesSize(const QStringList& paths) {
  std::uint64_t bytes = 0;
  for (const QString& p : paths) bytes += std::uint64_t(std::max<qint64>(0, QFileInfo(p).size()));
  return bytes;
}

std::vector<OpenedRun> readRunFiles(const QStringList& paths, const CsvProgress& progress) {
  std::vector<OpenedRun> out;
  const std::uint64_t total = runFilesSize(paths);
  std::uint64_t before = 0;
  for (const QString& p : paths) {
    CsvProgress each;
    if (progress) each = [&](std::uint64_t read, std::uint64_t) { return progress(before + read, total); };
    out.push_back(readRunFile(p, each));
    before += std::uint64_t(std::max<qint64>(0, QFileInfo(p).size()));
  }
  return out;
}

QString differentScenarios(const std::vector<OpenedRun>& runs) {
  if (runs.size() < 2) return {};
  const Scenario& first = runs.front().lane.description.settings.scenario;
  std::vector<std::string> changed;
  for (const OpenedRun& r : runs)
    for (const std::string& d : contentDifferences(first, r.lane.description.settings.scenario))
      if (std::find(changed.begin(), changed.end(), d) == changed.end()) changed.push_back(d);
  if (changed.empty()) return {};
  QStringList each, what;
  for (const OpenedRun& r : runs) {
    const Scenario& s = r.lane.description.settings.scenario;
    each << QStringLiteral("%1: %2 (%3), %4")
                .arg(QFileInfo(r.path).fileName(), QString::fromStdString(s.name),
                     QString::fromUtf8(toString(s.design).data()), QString::fromStdString(s.description));
  }
  for (const std::string& d : changed) what << QString::fromStdString(d);
  return QCoreApplication::translate("wmr::gui::RunFiles",
                                     "These logs are runs of different scenarios (they differ in %1), not one "
                                     "compare run of the designs on one scenario:\n%2\nOpen one of them and "
                                     "overlay the other (File > Overlay run) to see them side by side.")
      .arg(what.join(", "), each.join("\n"));
}

Scenario settableScenario(Scenario s, QString* note) {
  // The longest duration that limits.hpp lets a run have at this dt and N.
  const double steps = std::min(limits::kMaxSteps, std::floor(limits::kMaxHorizonSteps / std::max(1, s.N)));
  const double longest = std::min(limits::kDuration.hi, steps * s.dt);
  if (limits::kDuration.contains(s.duration) && !limits::runSizeError(s)) return s;
  if (note)
    *note = QCoreApplication::translate("wmr::gui::RunFiles",
                                        "the log lasts %1 s, longer than a run can be set to: it is shown whole, "
                                        "and Duration holds the longest run at this dt and N (%2 s)")
                .arg(s.duration, 0, 'g', 6)
                .arg(longest, 0, 'g', 6);
  s.duration = longest;
  return s;
}

// Colour-blind safe, and none of the live designs' blue and orange.
QColor overlayColor(TerminalDesign d) {
  static const QColor palette[] = {QColor(0, 158, 115),    // bluish green
                                   QColor(204, 121, 167),  // reddish purple
                                   QColor(86, 180, 233),   // sky blue
                                   QColor(213, 94, 0),     // vermillion
                                   QColor(240, 228, 66)};  // yellow
  return palette[std::size_t(d.index()) % std::size(palette)];
}

std::vector<widgets::RunTrace> overlayTraces(const std::vector<OpenedRun>& runs) {
  std::vector<widgets::RunTrace> out;
  for (const OpenedRun& r : runs) {
    widgets::RunTrace t;
    t.design = r.lane.description.settings.scenario.design;
    // "run-equality.csv" of compare mode already names its design.
    const QString stem = QFileInfo(r.path).completeBaseName();
    const QString design = QString::fromUtf8(toString(t.design).data());
    t.label = stem.endsWith(design) ? stem : stem + " " + design;
    t.color = overlayColor(t.design);
    t.overlay = true;
    for (const StepRecord& rec : r.lane.records) t.append(rec);
    t.finished = true;
    out.push_back(std::move(t));
  }
  return out;
}

}  // namespace wmr::gui
