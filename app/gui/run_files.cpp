#include "app/gui/run_files.hpp"

#include <QFileInfo>
#include <algorithm>

#include "core/scenario/catalogue.hpp"

namespace wmr::gui {

OpenedRun readRunFile(const QString& path) {
  OpenedRun r;
  r.path = path;
  const QString name = QFileInfo(path).fileName();
  CsvLog log;
  try {
    log = readCsvLog(path.toStdString());
    r.info = describeLog(log, path.toStdString());
  } catch (const CsvLogError& e) {
    throw std::runtime_error(QStringLiteral("%1%2: %3")
                                 .arg(name, e.line > 0 ? QStringLiteral(", line %1").arg(e.line) : QString(),
                                      QString::fromStdString(e.reason))
                                 .toStdString());
  }
  if (log.records.empty()) throw std::runtime_error(name.toStdString() + ": the log holds no steps");
  RunDescription& d = r.lane.description;
  r.hasScenario = r.info.scenario.has_value();
  if (r.info.scenario) {
    d.scenario = *r.info.scenario;
  } else {
    // A log without metadata: the default scenario of its design, dt from its times.
    d.scenario = *findScenario("forward-90");
    d.scenario.name = QFileInfo(path).completeBaseName().toStdString();
    d.scenario.description = "a run log without metadata";
    d.scenario.design = r.info.design.value_or(TerminalDesign::Equality);
    if (log.records.size() > 1) d.scenario.dt = log.records[1].t - log.records[0].t;
    d.scenario.duration = log.records.back().t + d.scenario.dt;
  }
  d.app = r.info.app;
  d.version = r.info.version;
  d.solver = r.info.solver;
  d.substeps = r.info.substeps;
  d.simulator = r.info.simulator;
  d.plant = r.info.plant;
  d.outcome = r.info.outcome;
  r.lane.records = std::move(log.records);
  return r;
}

std::vector<OpenedRun> readRunFiles(const QStringList& paths) {
  std::vector<OpenedRun> out;
  for (const QString& p : paths) out.push_back(readRunFile(p));
  return out;
}

// Colour-blind safe, and none of the live designs' blue and orange.
QColor overlayColor(TerminalDesign d) {
  switch (d) {
    case TerminalDesign::Equality: return QColor(0, 158, 115);   // bluish green
    case TerminalDesign::Region: return QColor(204, 121, 167);   // reddish purple
    case TerminalDesign::None: return QColor(86, 180, 233);      // sky blue
  }
  return QColor(Qt::darkGray);
}

std::vector<widgets::RunTrace> overlayTraces(const std::vector<OpenedRun>& runs) {
  std::vector<widgets::RunTrace> out;
  for (const OpenedRun& r : runs) {
    widgets::RunTrace t;
    t.design = r.lane.description.scenario.design;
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
