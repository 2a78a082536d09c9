#pragma once
// The Study dock's face: a preset or one's own axes, the design, the metric shown, Run and
// Cancel, progress, the heat map (StudyMap) and the hovered cell's values. It only shows
// and asks; the app runs the study (app/gui/study_dock.*).
#include <QElapsedTimer>
#include <QTimer>
#include <QWidget>
#include <optional>

#include "core/experiment/study/presets.hpp"
#include "core/experiment/study/study.hpp"

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;

namespace wmr::widgets {

class StudyMap;

class StudyPanel : public QWidget {
  Q_OBJECT
 public:
  explicit StudyPanel(QWidget* parent = nullptr);

  // What the fields ask for, over `base` (the main window's scenario and simulator):
  // throws study::StudyError naming the field that is wrong.
  study::StudyConfig config(const study::CellSettings& base) const;
  // The preset chosen, if any (the first entry of the list is "your own").
  const study::Preset* preset() const;
  void choosePreset(int index);  // 0: your own; 1..: study::presets() in order

  StudyMap* map() const { return map_; }
  QComboBox* metricBox() const { return metric_; }
  QComboBox* presetBox() const { return preset_; }
  QLineEdit* axisEdit(int axis) const { return axis == 0 ? xSpec_ : ySpec_; }
  QComboBox* axisParam(int axis) const { return axis == 0 ? xParam_ : yParam_; }
  QComboBox* designBox() const { return design_; }
  QPushButton* runButton() const { return run_; }
  QPushButton* cancelButton() const { return cancel_; }
  QLabel* statusLabel() const { return status_; }
  QLabel* hoverLabel() const { return hover_; }
  QLabel* explanationLabel() const { return explanation_; }

  // While running, the status ticks every 250 ms: the elapsed time, and the estimate
  // carried on from the last finished cell ("estimating..." before the first).
  void setRunning(bool running);
  void setProgress(const study::StudyProgress& p);
  void setStatus(const QString& text, bool error = false);
  // The fields that make a study (preset, design, axes, the gains' switch), in words: a
  // study's own are kept, so that a map can tell when they have changed since.
  QStringList fieldsText() const;

 signals:
  void runRequested();
  void cancelRequested();
  void fieldsChanged();  // any of fieldsText()
  void presetChosen(int index);  // the main window takes the preset's scenario
  void exportRequested(const QString& kind);  // "png", "pdf", "csv"

 private:
  void updateLanes();
  void showProgress();

  QComboBox* preset_ = nullptr;
  QLabel* explanation_ = nullptr;
  QComboBox* design_ = nullptr;
  QComboBox *xParam_ = nullptr, *yParam_ = nullptr;
  QLineEdit *xSpec_ = nullptr, *ySpec_ = nullptr;
  QCheckBox* keep_ = nullptr;
  QComboBox* metric_ = nullptr;
  QComboBox* lane_ = nullptr;
  QPushButton *run_ = nullptr, *cancel_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* status_ = nullptr;
  QLabel* hover_ = nullptr;
  StudyMap* map_ = nullptr;
  QTimer tick_;
  QElapsedTimer clock_;
  study::StudyProgress progressShown_;
};

}  // namespace wmr::widgets
