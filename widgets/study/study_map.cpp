#include "widgets/study/study_map.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/experiment/study/study_boundary.hpp"
#include "widgets/common/view_style.hpp"

namespace wmr::widgets {

namespace {

QString num(double v) { return QString::number(v, 'g', 4); }

QString qs(const std::string& s) { return QString::fromStdString(s); }

}  // namespace

StudyMap::StudyMap(QWidget* parent) : QCustomPlot(parent) {
  setObjectName("studyMap");
  setMinimumSize(200, 160);
  followTheme(this);
  title_ = new QCPTextElement(this, QString(), QFont(font().family(), 10, QFont::Bold));
  plotLayout()->insertRow(0);
  plotLayout()->addElement(0, 0, title_);
  map_ = new QCPColorMap(xAxis, yAxis);
  map_->setInterpolate(false);
  map_->setTightBoundary(false);
  scale_ = new QCPColorScale(this);
  plotLayout()->addElement(1, 1, scale_);
  scale_->setType(QCPAxis::atRight);
  map_->setColorScale(scale_);
  // Viridis: perceptually uniform and readable in grey; a cell not run yet shows the grey
  // background.
  QCPColorGradient g;
  g.setColorStops({{0.0, QColor(68, 1, 84)},
                   {0.25, QColor(59, 82, 139)},
                   {0.5, QColor(33, 145, 140)},
                   {0.75, QColor(94, 201, 98)},
                   {1.0, QColor(253, 231, 37)}});
  g.setNanHandling(QCPColorGradient::nhTransparent);
  axisRect()->setBackground(QColor(225, 225, 225));
  map_->setGradient(g);
  auto* group = new QCPMarginGroup(this);
  axisRect()->setMarginGroup(QCP::msBottom | QCP::msTop, group);
  scale_->setMarginGroup(QCP::msBottom | QCP::msTop, group);
  admissibleLabel_ = new QCPItemText(this);
  admissibleLabel_->setColor(Qt::black);
  admissibleLabel_->setBrush(QColor(255, 255, 255, 200));
  admissibleLabel_->setPen(QPen(Qt::black));
  admissibleLabel_->setPadding(QMargins(3, 1, 3, 1));
  admissibleLabel_->setFont(QFont(font().family(), 9, QFont::Bold));
  admissibleLabel_->setVisible(false);
  failed_ = addGraph();
  failed_->setLineStyle(QCPGraph::lsNone);
  failed_->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCross, QPen(Qt::red, 2.0), Qt::NoBrush, 9));
  failed_->setSelectable(QCP::stNone);
  setMouseTracking(true);
}

void StudyMap::setAxisTicks(QCPAxis* axis, const study::StudyAxis& a) {
  // The map is drawn in cell units (uniform cells whatever the spacing of the values), so
  // the ticks sit where round values of the parameter fall between the cells
  // (study_ticks.hpp): as many labels as fit (about 70 px each), at most eight.
  QSharedPointer<QCPAxisTickerText> t(new QCPAxisTickerText);
  const int room = axis->orientation() == Qt::Horizontal ? axisRect()->width() : axisRect()->height();
  const int most = std::clamp(room / 70, 2, 8);
  for (const study::AxisTick& tick : study::axisTicks(a, most))
    t->addTick(tick.index, QString::fromStdString(tick.label));
  axis->setTicker(t);
  const int n = int(a.values.size());
  const study::ParamInfo& pi = study::info(a.param);
  QString label = QString::fromStdString(pi.axisLabel());
  if (a.scale == study::AxisScale::Log) label += " [log scale]";
  axis->setLabel(label);
  axis->setRange(-0.5, n - 0.5);
}

void StudyMap::setStudy(const study::StudyConfig& c) {
  config_ = c;
  cells_.assign(std::size_t(c.cells()), study::CellResult{});
  for (int i = 0; i < c.cells(); ++i) {
    cells_[std::size_t(i)].index = i;
    cells_[std::size_t(i)].column = i % c.columns();
    cells_[std::size_t(i)].row = i / c.columns();
  }
  lane_ = std::min(lane_, int(c.designs().size()) - 1);
  map_->data()->setSize(c.columns(), c.rows());
  map_->data()->setRange(QCPRange(0, c.columns() - 1), QCPRange(0, c.rows() - 1));
  map_->data()->fill(std::numeric_limits<double>::quiet_NaN());
  earlier_.clear();
  setAxisTicks(xAxis, c.axes.at(0));
  if (c.axes.size() > 1) {
    setAxisTicks(yAxis, c.axes[1]);
  } else {
    yAxis->setTicker(QSharedPointer<QCPAxisTickerText>(new QCPAxisTickerText));
    yAxis->setLabel(QString());
    yAxis->setRange(-0.5, 0.5);
  }
  for (QCPCurve* b : boundary_) removePlottable(b);
  boundary_.clear();
  const study::Admissibility adm = study::admissibility(c, 12);
  admissibleLabel_->setVisible(false);
  switch (adm.kind) {
    case study::Admissibility::Kind::Everywhere:
      admissibilityText_ = tr("(17) holds in every cell");
      break;
    case study::Admissibility::Kind::Nowhere:
      admissibilityText_ = tr("(17) fails in every cell");
      break;
    case study::Admissibility::Kind::Partly: {
      admissibilityText_ = tr("dashed: edge of (17)");
      for (const auto& line : study::polylines(adm.boundary)) {
        QVector<double> xs, ys;
        for (const study::Point& p : line) {
          xs << p.x;
          ys << p.y;
        }
        // White dashes on black: visible over any colour of the map.
        for (const QPen& pen : {QPen(Qt::black, 4.0), QPen(Qt::white, 2.0, Qt::DashLine)}) {
          auto* curve = new QCPCurve(xAxis, yAxis);
          curve->setData(xs, ys);
          curve->setPen(pen);
          curve->setSelectable(QCP::stNone);
          boundary_.push_back(curve);
        }
      }
      // The label sits on the admissible cell nearest the middle of the admissible ones.
      double sx = 0, sy = 0;
      int count = 0;
      for (int i = 0; i < c.cells(); ++i)
        if (study::admissibleAt(c, i % c.columns(), i / c.columns())) {
          sx += i % c.columns();
          sy += i / c.columns();
          ++count;
        }
      if (count > 0) {
        double best = std::numeric_limits<double>::infinity();
        int at = 0;
        for (int i = 0; i < c.cells(); ++i) {
          const int x = i % c.columns(), y = i / c.columns();
          const double d = std::hypot(x - sx / count, y - sy / count);
          if (study::admissibleAt(c, x, y) && d < best) {
            best = d;
            at = i;
          }
        }
        admissibleLabel_->position->setCoords(at % c.columns(), at / c.columns());
        admissibleLabel_->setText(tr("(17) holds"));
        admissibleLabel_->setVisible(true);
      }
      break;
    }
  }
  refresh();
}

void StudyMap::setMetric(const QString& name) {
  if (!study::findMetric(name.toStdString())) return;
  metric_ = name;
  refresh();
}

void StudyMap::setLane(int lane) {
  if (lane < 0 || lane >= int(config_.designs().size())) return;
  lane_ = lane;
  refresh();
}

void StudyMap::setCell(const study::CellResult& r) {
  if (r.index < 0 || r.index >= int(cells_.size())) return;
  cells_[std::size_t(r.index)] = r;
}

void StudyMap::setCells(const std::vector<study::CellResult>& cells) {
  for (const study::CellResult& r : cells) setCell(r);
  refresh();
}

double StudyMap::valueOf(int index) const {
  const study::MetricInfo* m = study::findMetric(metric_.toStdString());
  if (!m || index < 0 || index >= int(cells_.size())) return std::numeric_limits<double>::quiet_NaN();
  const study::CellResult& r = cells_[std::size_t(index)];
  if (!r.done || !r.error.empty() || lane_ >= int(r.lanes.size()))
    return std::numeric_limits<double>::quiet_NaN();
  return m->value(r.lanes[std::size_t(lane_)]);
}

void StudyMap::refresh() {
  const study::MetricInfo* m = study::findMetric(metric_.toStdString());
  std::vector<double> finite;
  QVector<double> fx, fy;
  const int cols = std::max(1, config_.columns());
  for (int i = 0; i < int(cells_.size()); ++i) {
    const double v = valueOf(i);
    map_->data()->setCell(i % cols, i / cols, v);
    if (std::isfinite(v)) finite.push_back(v);
    const study::CellResult& r = cells_[std::size_t(i)];
    if (r.done && r.error.empty() && lane_ < int(r.lanes.size()) && r.lanes[std::size_t(lane_)].run.failures > 0) {
      fx << i % cols;
      fy << i / cols;
    }
  }
  failed_->setData(fx, fy);
  updateTicks();
  std::sort(finite.begin(), finite.end());
  double lo = finite.empty() ? 0.0 : finite.front(), hi = finite.empty() ? 1.0 : finite.back();
  clipped_ = false;
  if (finite.size() >= 8) {
    const double p90 = finite[std::size_t(0.9 * double(finite.size() - 1))];
    if (hi - lo > 4.0 * (p90 - lo) && p90 > lo) {
      hi = p90;
      clipped_ = true;
    }
  }
  spread_ = {};
  if (m) spread_ = study::spreadOf(config_, cells_, *m, lane_);
  if (spread_.constant()) {
    // One colour for values the solver cannot tell apart: the band they lie in, centred.
    const double mid = 0.5 * (spread_.lo + spread_.hi);
    const double half = std::max({spread_.floor, 0.5 * (spread_.hi - spread_.lo), 1e-9 * std::abs(mid), 1e-12});
    lo = mid - half;
    hi = mid + half;
    clipped_ = false;
    for (int i = 0; i < int(cells_.size()); ++i)
      if (std::isfinite(valueOf(i))) map_->data()->setCell(i % cols, i / cols, mid);
  } else if (hi - lo < 1e-12) {
    const double pad = std::max(1e-9, std::abs(lo) * 0.05);
    lo -= pad;
    hi += pad;
  }
  map_->setDataRange(QCPRange(lo, hi));
  if (m) {
    QString label = QString::fromUtf8(m->label.data(), int(m->label.size()));
    if (clipped_) label += tr("; cells above %1 at the top colour").arg(num(hi));
    if (spread_.constant()) label += tr("; one value within the noise floor");
    scale_->axis()->setLabel(label);
  }
  QString title;
  if (config_.axes.empty()) {
    // Before any study: nothing ran, so no scenario and no design to name.
    // On two lines: one is wider than the map beside the fields at 1600 x 1000.
    title = tr("No study yet:\nchoose a preset or the axes, then Run study");
  } else {
    title = QString::fromStdString(config_.base.scenario.name);
    const auto designs = config_.designs();
    if (!designs.empty())
      title += tr(", design %1").arg(QString::fromUtf8(toString(designs[std::size_t(lane_)]).data()));
    if (config_.compare) title += tr(" (compare)");
    if (!earlier_.isEmpty()) title = tr("Earlier study: %1\n(%2)").arg(title, earlier_);
  }
  QStringList captions;
  if (!admissibilityText_.isEmpty() && !config_.axes.empty()) captions << admissibilityText_;
  if (!fx.isEmpty()) captions << tr("red x: solves failed");
  if (!captions.isEmpty()) title += "\n" + captions.join("; ");
  if (QString c = constantText(); !c.isEmpty()) {
    // The cells' range on a line of its own: the caption fits a map of the dock's width.
    if (const int at = c.lastIndexOf(" ("); at > 0) c[at] = '\n';
    title += "\n" + c;
  }
  // An earlier study's title in the colour of a warning, so that a glance tells.
  title_->setTextColor(earlier_.isEmpty() ? QColor(Qt::black) : QColor(176, 0, 32));
  scale_->setVisible(!config_.axes.empty());
  title_->setText(title);
  replot(QCustomPlot::rpQueuedReplot);
}

QString StudyMap::constantText() const {
  const study::MetricInfo* m = study::findMetric(metric_.toStdString());
  return m ? qs(study::constantText(spread_, *m)) : QString();
}

void StudyMap::setEarlier(const QString& why) {
  if (why == earlier_) return;
  earlier_ = why;
  refresh();
}

std::vector<study::AxisTick> StudyMap::ticks(Qt::Orientation o) const {
  std::vector<study::AxisTick> out;
  QCPAxis* axis = o == Qt::Horizontal ? xAxis : yAxis;
  auto t = axis->ticker().dynamicCast<QCPAxisTickerText>();
  if (!t) return out;
  for (auto it = t->ticks().cbegin(); it != t->ticks().cend(); ++it) out.push_back({it.key(), it.value().toStdString()});
  return out;
}

std::optional<int> StudyMap::cellAt(const QPoint& pos) const {
  if (config_.cells() == 0 || !axisRect()->rect().contains(pos)) return std::nullopt;
  const int x = int(std::lround(xAxis->pixelToCoord(pos.x())));
  const int y = config_.axes.size() > 1 ? int(std::lround(yAxis->pixelToCoord(pos.y()))) : 0;
  if (x < 0 || x >= config_.columns() || y < 0 || y >= config_.rows()) return std::nullopt;
  return y * config_.columns() + x;
}

QString StudyMap::describeCell(int index) const {
  if (index < 0 || index >= int(cells_.size())) return {};
  const study::CellResult& r = cells_[std::size_t(index)];
  QStringList parts;
  const auto axisText = [&](const study::StudyAxis& a, int i) {
    const double v = a.values[std::size_t(i)];
    QString text = QString::fromUtf8(study::info(a.param).name.data(), int(study::info(a.param).name.size())) + " = " + num(v);
    if (study::isAngle(a.param)) text += " rad (" + qs(study::angleText(v)) + ")";
    return text;
  };
  parts << axisText(config_.axes[0], r.column);
  if (config_.axes.size() > 1) parts << axisText(config_.axes[1], r.row);
  QString text = parts.join(", ");
  if (!r.done) return text + tr(": not run yet");
  if (!r.error.empty()) return text + tr(": could not run: %1").arg(QString::fromStdString(r.error));
  const study::CellMetrics& c = r.lanes.at(std::size_t(lane_));
  const RunMetrics& m = c.run;
  text += tr(": |e| %1 mm (x_e %2, y_e %3 mm, theta_e %4 rad), gamma %5, C median %6 ms, "
             "p99 %7 ms, %8 failures, %9 deadline misses, %10; (17a) margin %11, (17b) margin %12")
              .arg(num(m.finalPositionError * 1000), num(m.finalError(0) * 1000), num(m.finalError(1) * 1000),
                   num(m.finalError(2)), num(m.gamma), num(m.solveMs.median), num(m.solveMs.p99))
              .arg(m.failures)
              .arg(m.deadlineMisses)
              .arg(c.atRest ? tr("at rest") : tr("still moving"))
              .arg(num(c.conditions.c17a.margin), num(c.conditions.c17b.margin));
  return text;
}

void StudyMap::mouseMoveEvent(QMouseEvent* e) {
  QCustomPlot::mouseMoveEvent(e);
  const int at = cellAt(e->pos()).value_or(-1);
  if (at == hovered_) return;
  hovered_ = at;
  setToolTip(at >= 0 ? describeCell(at) : QString());
  emit cellHovered(at);
}

void StudyMap::mouseReleaseEvent(QMouseEvent* e) {
  QCustomPlot::mouseReleaseEvent(e);
  if (e->button() != Qt::LeftButton) return;
  if (auto at = cellAt(e->pos())) emit cellClicked(*at);
}

void StudyMap::resizeEvent(QResizeEvent* e) {
  QCustomPlot::resizeEvent(e);
  updateTicks();
}

void StudyMap::updateTicks() {
  if (config_.axes.empty()) return;
  setAxisTicks(xAxis, config_.axes[0]);
  if (config_.axes.size() > 1) setAxisTicks(yAxis, config_.axes[1]);
}

void StudyMap::leaveEvent(QEvent* e) {
  QCustomPlot::leaveEvent(e);
  if (hovered_ != -1) {
    hovered_ = -1;
    emit cellHovered(-1);
  }
}

}  // namespace wmr::widgets
