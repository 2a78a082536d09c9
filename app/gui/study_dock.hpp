#pragma once
// The Study dock: a parameter study over the main window's settings (or a preset's), run off
// the GUI thread by a StudySession, its heat map filling in live; a click on a cell loads
// that cell's settings into the main window and runs them there, with the map, plots and
// scrubbing of any run.
#include <QDockWidget>
#include <QStringList>
#include <QVariant>
#include <QVector>

#include "core/experiment/study/study.hpp"

namespace wmr::widgets {
class StudyPanel;
}

namespace wmr::gui {

class MainWindow;
class StudySession;

class StudyDock : public QDockWidget {
  Q_OBJECT
 public:
  explicit StudyDock(MainWindow* window);

  widgets::StudyPanel* panel() const { return panel_; }
  StudySession* session() const { return session_; }

  // Starts the study the panel describes; false (with the reason in the panel) when its
  // fields are wrong or one runs already.
  bool runStudy();
  void cancelStudy();
  // The cell's settings in the main window's panels, then a run of them there.
  void loadCell(int index);
  // Throw std::runtime_error when the file cannot be written.
  void exportMap(const QString& path, const QString& kind) const;  // "png" or "pdf"
  void exportCsv(const QString& path) const;

 signals:
  void studyFinished();

 private:
  void onPresetChosen(int index);
  void onExportRequested(const QString& kind);
  // Marks the map as the earlier study's when the main window's settings or the dock's
  // fields are no longer those it ran with (and unmarks it when they are again).
  void checkEarlier();

  MainWindow* window_;
  widgets::StudyPanel* panel_;
  StudySession* session_;
  // What the map's study ran with: the main window's settings (its base, and each cell
  // loaded from the map since, which is the same study) and the dock's fields.
  QList<QVector<QVariant>> studySettings_;
  QStringList studyFields_;
  bool hasStudy_ = false;
};

}  // namespace wmr::gui
