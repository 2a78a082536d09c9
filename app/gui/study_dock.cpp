#include "app/gui/dock_scroll.hpp"
#include "app/gui/study_dock.hpp"

#include <QComboBox>
#include <QFileDialog>
#include <QLabel>
#include <QMessageBox>
#include <QTimer>
#include <stdexcept>

#include "app/gui/main_window.hpp"
#include "app/gui/settings_undo.hpp"
#include "app/gui/study_session.hpp"
#include "core/experiment/study/study_io.hpp"
#include "widgets/editors/controller_panel.hpp"
#include "widgets/editors/experiment_panel.hpp"
#include "widgets/editors/simulator_panel.hpp"
#include "widgets/study/study_map.hpp"
#include "widgets/study/study_panel.hpp"

namespace wmr::gui {

using widgets::StudyPanel;

StudyDock::StudyDock(MainWindow* window)
    : QDockWidget(QObject::tr("Study"), window), window_(window) {
  setObjectName("dock-study");
  panel_ = new StudyPanel;
  // Scrolled when the bottom of the window is smaller than the fields beside the map (a
  // projector at scale 2): the dock shares its room with the time plots as a tab, and its
  // minimum would be theirs.
  setWidget(dockScrollArea(panel_));
  session_ = new StudySession(this);
  connect(panel_, &StudyPanel::runRequested, this, &StudyDock::runStudy);
  connect(panel_, &StudyPanel::cancelRequested, this, &StudyDock::cancelStudy);
  connect(panel_, &StudyPanel::presetChosen, this, &StudyDock::onPresetChosen);
  connect(panel_, &StudyPanel::exportRequested, this, &StudyDock::onExportRequested);
  connect(panel_->map(), &widgets::StudyMap::cellClicked, this, &StudyDock::loadCell);
  connect(panel_, &StudyPanel::fieldsChanged, this, &StudyDock::checkEarlier);
  connect(window->experimentPanel(), &widgets::ExperimentPanel::changed, this, &StudyDock::checkEarlier);
  connect(window->controllerPanel(), &widgets::ControllerPanel::changed, this, &StudyDock::checkEarlier);
  connect(window->simulatorPanel(), &widgets::SimulatorPanel::changed, this, &StudyDock::checkEarlier);
  connect(session_, &StudySession::frame, this,
          [this](const std::vector<study::CellResult>& cells, const study::StudyProgress& p) {
            for (const study::CellResult& r : cells) panel_->map()->setCell(r);
            panel_->map()->refresh();
            panel_->setProgress(p);
          });
  connect(session_, &StudySession::finished, this, [this](bool cancelled, const QString& error) {
    panel_->setRunning(false);
    int done = 0;
    for (const study::CellResult& r : panel_->map()->cells()) done += r.done ? 1 : 0;
    const int total = int(panel_->map()->cells().size());
    if (!error.isEmpty()) panel_->setStatus(tr("The study stopped: %1").arg(error), true);
    else if (cancelled) panel_->setStatus(tr("Cancelled: %1 of %2 cells finished and kept").arg(done).arg(total));
    else panel_->setStatus(tr("%1 cells finished on %2 threads. Click a cell to run it in the main window.")
                               .arg(total)
                               .arg(session_->threads()));
    emit studyFinished();
  });
}

void StudyDock::onPresetChosen(int) {
  // A preset is a scenario too: the main window shows it, so that a study's base and a
  // clicked cell's run start from the same settings.
  if (const study::Preset* p = panel_->preset()) {
    window_->applyScenario(p->config.base.scenario);
    window_->simulatorPanel()->setOptions(p->config.base.simulator);
  }
}

bool StudyDock::runStudy() {
  if (session_->running()) return false;
  if (const QStringList errors = window_->validationErrors(); !errors.isEmpty()) {
    panel_->setStatus(tr("The main window's settings cannot run: %1").arg(errors.join("; ")), true);
    return false;
  }
  study::StudyConfig c;
  try {
    c = panel_->config(study::CellSettings{.scenario = window_->currentScenario(), .simulator = window_->simulatorPanel()->options()});
  } catch (const study::StudyError& e) {
    panel_->setStatus(QString::fromStdString(e.what()), true);
    return false;
  }
  // The controller panel's solver: its default limit is none, so that the cells do not
  // depend on how busy the machine is (StudyConfig::solver).
  c.base.solver = window_->currentSolverOptions();
  c.base.solver.realTime = false;
  panel_->map()->setStudy(c);
  // (The window's undo is made after its docks: connected here, once.)
  connect(window_->settingsUndo(), &SettingsUndo::restored, this, &StudyDock::checkEarlier,
          Qt::UniqueConnection);
  studySettings_ = {window_->settingsUndo()->snapshot()};
  studyFields_ = panel_->fieldsText();
  hasStudy_ = true;
  panel_->setRunning(true);
  panel_->setProgress({0, c.cells(), 0.0, 0.0});
  session_->start(c);
  return true;
}

void StudyDock::checkEarlier() {
  if (!hasStudy_) return;
  QStringList changed;
  if (!studySettings_.contains(window_->settingsUndo()->snapshot())) changed << tr("main window's settings");
  if (panel_->fieldsText() != studyFields_) changed << tr("study's fields");
  panel_->map()->setEarlier(changed.isEmpty() ? QString() : tr("the %1 changed since").arg(changed.join(tr(" and "))));
}

void StudyDock::cancelStudy() { session_->cancel(); }

void StudyDock::loadCell(int index) {
  const study::StudyConfig& c = panel_->map()->config();
  if (index < 0 || index >= c.cells()) return;
  const study::CellSettings s = c.cell(index);
  const auto designs = c.designs();
  const TerminalDesign shown = designs.at(std::size_t(panel_->map()->lane()));
  // A run in progress ends first; the cell's run starts once it has.
  if (window_->session()->active()) {
    window_->stop();
    QTimer::singleShot(50, this, [this, index] { loadCell(index); });
    return;
  }
  window_->applyScenario(s.scenario);
  window_->simulatorPanel()->setOptions(s.simulator);
  auto* controller = window_->controllerPanel();
  controller->setDesignChoice(c.compare ? widgets::DesignChoice::Compare : widgets::DesignChoice::of(shown));
  if (hasStudy_) studySettings_.append(window_->settingsUndo()->snapshot());
  checkEarlier();
  window_->resetRun();
  window_->run();
  panel_->hoverLabel()->setText(tr("Running in the main window: %1").arg(panel_->map()->describeCell(index)));
}

void StudyDock::exportMap(const QString& path, const QString& kind) const {
  widgets::StudyMap* map = panel_->map();
  const bool ok = kind == "pdf" ? map->savePdf(path, 900, 700) : map->savePng(path, 900, 700);
  if (!ok) throw std::runtime_error("cannot write " + path.toStdString());
}

void StudyDock::exportCsv(const QString& path) const {
  study::writeCsv(path.toStdString(), panel_->map()->config(), panel_->map()->cells());
}

void StudyDock::onExportRequested(const QString& kind) {
  const QString filter = kind == "csv" ? tr("CSV (*.csv)") : kind == "pdf" ? tr("PDF (*.pdf)") : tr("PNG (*.png)");
  const QString path = QFileDialog::getSaveFileName(this, tr("Export the study"), "study." + kind, filter);
  if (path.isEmpty()) return;
  try {
    if (kind == "csv") exportCsv(path);
    else exportMap(path, kind);
    panel_->setStatus(tr("Wrote %1").arg(path));
  } catch (const std::exception& e) {
    QMessageBox::warning(this, tr("Export failed"), QString::fromStdString(e.what()));
  }
}

}  // namespace wmr::gui
