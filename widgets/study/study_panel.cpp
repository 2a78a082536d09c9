#include "widgets/study/study_panel.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QVBoxLayout>

#include "widgets/study/study_map.hpp"

namespace wmr::widgets {

namespace {

QString qs(std::string_view s) { return QString::fromUtf8(s.data(), int(s.size())); }

// "log:0.5:20:16" of an axis, the part after "name=".
QString specOf(const study::StudyAxis& a) {
  const std::string t = a.text();
  return QString::fromStdString(t.substr(t.find('=') + 1));
}

QString seconds(double s) {
  if (s < 60) return QString::number(s, 'f', 1) + " s";
  return QString("%1 min %2 s").arg(int(s) / 60).arg(int(s) % 60);
}

}  // namespace

StudyPanel::StudyPanel(QWidget* parent) : QWidget(parent) {
  auto* top = new QHBoxLayout(this);
  auto* side = new QVBoxLayout;
  auto* form = new QFormLayout;
  form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);

  preset_ = new QComboBox;
  preset_->setObjectName("studyPreset");
  preset_->addItem(tr("Your own (the main window's settings)"));
  for (const study::Preset& p : study::presets()) preset_->addItem(qs(p.title));
  form->addRow(tr("Preset"), preset_);
  explanation_ = new QLabel;
  explanation_->setObjectName("studyExplanation");
  explanation_->setWordWrap(true);
  form->addRow(explanation_);

  design_ = new QComboBox;
  design_->setObjectName("studyDesign");
  for (const TerminalDesign d : terminalDesigns()) design_->addItem(qs(toString(d)));
  design_->addItem("compare");
  design_->setCurrentIndex(1);
  form->addRow(tr("Design"), design_);

  const auto axisRow = [&](QComboBox*& param, QLineEdit*& spec, bool optional, const QString& name) {
    param = new QComboBox;
    param->setObjectName("studyParam" + name);
    if (optional) param->addItem(tr("(none)"));
    for (const study::ParamInfo& p : study::params()) {
      param->addItem(qs(p.name));
      param->setItemData(param->count() - 1, qs(p.help), Qt::ToolTipRole);
    }
    spec = new QLineEdit;
    spec->setObjectName("studySpec" + name);
    spec->setToolTip(tr("LO:HI:COUNT (evenly spaced, ends included), log:LO:HI:COUNT, or a list V1,V2,..."));
    auto* row = new QHBoxLayout;
    row->addWidget(param);
    row->addWidget(spec, 1);
    form->addRow(name == "X" ? tr("x axis") : tr("y axis"), row);
  };
  axisRow(xParam_, xSpec_, false, "X");
  axisRow(yParam_, ySpec_, true, "Y");
  xParam_->setCurrentText("q22");
  xSpec_->setText("log:0.5:20:8");
  yParam_->setCurrentText("alpha");
  ySpec_->setText("1:30:8");

  keep_ = new QCheckBox(tr("keep alpha and beta inside (17a), (17b)"));
  keep_->setObjectName("studyKeepAdmissible");
  keep_->setToolTip(tr("Each cell's alpha and beta move to the nearest admissible value for its Q and R"));
  form->addRow(keep_);

  metric_ = new QComboBox;
  metric_->setObjectName("studyMetric");
  for (const study::MetricInfo& m : study::metrics()) {
    metric_->addItem(qs(m.name));
    metric_->setItemData(metric_->count() - 1, qs(m.label), Qt::ToolTipRole);
  }
  form->addRow(tr("Metric"), metric_);
  lane_ = new QComboBox;
  lane_->setObjectName("studyLane");
  form->addRow(tr("Map shows"), lane_);
  side->addLayout(form);

  auto* buttons = new QHBoxLayout;
  run_ = new QPushButton(tr("Run study"));
  run_->setObjectName("studyRun");
  cancel_ = new QPushButton(tr("Cancel"));
  cancel_->setObjectName("studyCancel");
  cancel_->setEnabled(false);
  buttons->addWidget(run_);
  buttons->addWidget(cancel_);
  side->addLayout(buttons);
  progress_ = new QProgressBar;
  progress_->setObjectName("studyProgress");
  progress_->setRange(0, 1);
  progress_->setValue(0);
  side->addWidget(progress_);
  status_ = new QLabel;
  status_->setObjectName("studyStatus");
  status_->setWordWrap(true);
  side->addWidget(status_);
  auto* exports = new QHBoxLayout;
  for (const char* kind : {"png", "pdf", "csv"}) {
    auto* b = new QPushButton(tr("Export %1").arg(QString(kind).toUpper()));
    b->setObjectName(QString("studyExport") + kind);
    connect(b, &QPushButton::clicked, this, [this, kind] { emit exportRequested(kind); });
    exports->addWidget(b);
  }
  side->addLayout(exports);
  side->addStretch(1);

  auto* right = new QVBoxLayout;
  map_ = new StudyMap;
  right->addWidget(map_, 1);
  hover_ = new QLabel(tr("Hover a cell for its values; click it to run it in the main window."));
  hover_->setObjectName("studyHover");
  hover_->setWordWrap(true);
  hover_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  right->addWidget(hover_);
  // The fields keep a column of their own; the map takes the rest of the dock.
  // The fields keep a column of their own, scrolled when the dock is low; the map takes the
  // rest of the dock.
  auto* sideBox = new QWidget;
  sideBox->setLayout(side);
  auto* scroll = new QScrollArea;
  scroll->setWidget(sideBox);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  scroll->setMinimumWidth(220);  // the dock shares the bottom with the time plots on a 1280 px screen
  scroll->setMaximumWidth(360);
  top->addWidget(scroll, 0);
  top->addLayout(right, 1);

  connect(preset_, &QComboBox::currentIndexChanged, this, [this](int i) {
    choosePreset(i);
    emit presetChosen(i);
  });
  connect(design_, &QComboBox::currentIndexChanged, this, &StudyPanel::updateLanes);
  connect(metric_, &QComboBox::currentTextChanged, map_, &StudyMap::setMetric);
  connect(lane_, &QComboBox::currentIndexChanged, map_, [this](int i) { map_->setLane(std::max(0, i)); });
  connect(run_, &QPushButton::clicked, this, &StudyPanel::runRequested);
  connect(cancel_, &QPushButton::clicked, this, &StudyPanel::cancelRequested);
  connect(map_, &StudyMap::cellHovered, this, [this](int i) {
    if (i >= 0) hover_->setText(map_->describeCell(i));
  });
  updateLanes();
  metric_->setCurrentText("e_mm");
  tick_.setInterval(250);
  connect(&tick_, &QTimer::timeout, this, &StudyPanel::showProgress);
  for (QComboBox* b : {preset_, design_, xParam_, yParam_})
    connect(b, &QComboBox::currentIndexChanged, this, &StudyPanel::fieldsChanged);
  for (QLineEdit* e : {xSpec_, ySpec_}) connect(e, &QLineEdit::textChanged, this, &StudyPanel::fieldsChanged);
  connect(keep_, &QCheckBox::toggled, this, &StudyPanel::fieldsChanged);
}

QStringList StudyPanel::fieldsText() const {
  return {preset_->currentText(), design_->currentText(),      xParam_->currentText(), xSpec_->text().trimmed(),
          yParam_->currentText(), ySpec_->text().trimmed(), keep_->isChecked() ? "keep" : "free"};
}

void StudyPanel::updateLanes() {
  const bool compare = design_->currentText() == "compare";
  lane_->clear();
  if (compare) lane_->addItems({"equality", "region"});
  else lane_->addItem(design_->currentText());
  lane_->setEnabled(compare);
}

const study::Preset* StudyPanel::preset() const {
  const int i = preset_->currentIndex();
  if (i <= 0 || i > int(study::presets().size())) return nullptr;
  return &study::presets()[std::size_t(i - 1)];
}

void StudyPanel::choosePreset(int index) {
  if (preset_->currentIndex() != index) {
    preset_->setCurrentIndex(index);  // comes back here through the signal
    return;
  }
  const study::Preset* p = preset();
  if (!p) {
    explanation_->clear();
    return;
  }
  explanation_->setText(qs(p->sentence));
  const study::StudyConfig& c = p->config;
  design_->setCurrentText(c.compare ? "compare" : qs(toString(c.base.scenario.design)));
  xParam_->setCurrentText(qs(study::info(c.axes[0].param).name));
  xSpec_->setText(specOf(c.axes[0]));
  if (c.axes.size() > 1) {
    yParam_->setCurrentText(qs(study::info(c.axes[1].param).name));
    ySpec_->setText(specOf(c.axes[1]));
  } else {
    yParam_->setCurrentIndex(0);
    ySpec_->clear();
  }
  keep_->setChecked(c.keepGainsAdmissible);
  metric_->setCurrentText(qs(p->metric));
}

study::StudyConfig StudyPanel::config(const study::CellSettings& base) const {
  study::StudyConfig c;
  c.base = base;
  const QString design = design_->currentText();
  c.compare = design == "compare";
  if (!c.compare) c.base.scenario.design = *parseTerminalDesign(design.toStdString());
  const auto axis = [](QComboBox* param, QLineEdit* spec, const QString& which) {
    try {
      return study::parseAxis((param->currentText() + "=" + spec->text().trimmed()).toStdString());
    } catch (const study::StudyError& e) {
      throw study::StudyError(which.toStdString() + ": " + e.what());
    }
  };
  c.axes.push_back(axis(xParam_, xSpec_, tr("x axis")));
  if (yParam_->currentIndex() > 0) c.axes.push_back(axis(yParam_, ySpec_, tr("y axis")));
  c.keepGainsAdmissible = keep_->isChecked();
  study::validate(c);
  return c;
}

void StudyPanel::setRunning(bool running) {
  run_->setEnabled(!running);
  cancel_->setEnabled(running);
  for (QWidget* w : std::initializer_list<QWidget*>{preset_, design_, xParam_, yParam_, xSpec_, ySpec_, keep_})
    w->setEnabled(!running);
  if (running) {
    clock_.start();
    progressShown_ = {};
    tick_.start();
  } else {
    tick_.stop();
  }
}

void StudyPanel::setProgress(const study::StudyProgress& p) {
  progressShown_ = p;
  progress_->setRange(0, std::max(1, p.total));
  progress_->setValue(p.done);
  showProgress();
}

void StudyPanel::showProgress() {
  const study::StudyProgress& p = progressShown_;
  // The panel's clock, not the last cell's: the time goes on between cells.
  const double now = clock_.isValid() ? std::max(p.elapsedS, clock_.elapsed() / 1000.0) : p.elapsedS;
  const std::optional<double> left = p.remainingAt(now);
  QString estimate = tr("estimating\u2026");
  if (left && *left >= 0.5) estimate = tr("about %1 left").arg(seconds(*left));
  else if (left) estimate = tr("nearly done");
  // The rate and the failures as the CLI's progress line gives them, once a cell of this run
  // has finished and given the rate a basis; on a line of their own, so that a narrow dock
  // does not break "cells/s" at its slash.
  const QString rate = p.estimated() ? tr("\n%1 cells/s, %n failed", nullptr, p.failures)
                                           .arg(QLocale().toString(p.rate(), 'g', 3))
                                     : QString();
  setStatus(tr("%1 of %2 cells, %3 elapsed, %4").arg(p.done).arg(p.total).arg(seconds(now), estimate) + rate);
}

void StudyPanel::setStatus(const QString& text, bool error) {
  status_->setText(text);
  status_->setStyleSheet(error ? "color: #b00020;" : QString());
}

}  // namespace wmr::widgets
