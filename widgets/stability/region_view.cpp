#include "widgets/stability/region_view.hpp"

#include <QLabel>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <qcustomplot.h>

#include "core/stability/conditions.hpp"
#include "widgets/common/number_format.hpp"
#include "widgets/common/view_style.hpp"
#include "widgets/stability/condition_note.hpp"

namespace wmr::widgets {

namespace {
constexpr double kFar = 1e3;  // the cones reach beyond any zoom
constexpr int kTrail = 60;    // solves kept in the trail

// A shaded part of (18); only the first of each kind names itself in the legend, so that an
// exported figure has one entry per meaning and none without a name.
QCPCurve* polygon(QCustomPlot* p, const QVector<double>& xs, const QVector<double>& ys,
                  const QColor& fill, const QString& name = {}) {
  auto* c = new QCPCurve(p->xAxis, p->yAxis);
  c->setData(xs, ys);
  c->setPen(Qt::NoPen);
  c->setBrush(fill);
  c->setSelectable(QCP::stNone);
  c->setName(name);
  if (name.isEmpty()) c->removeFromLegend();
  return c;
}
}  // namespace

RegionView::RegionView(QWidget* parent) : QWidget(parent) {
  auto* l = new QVBoxLayout(this);
  l->setContentsMargins(0, 0, 0, 0);
  plot_ = new QCustomPlot;
  plot_->setObjectName("regionPlot");
  plot_->setMinimumHeight(110);
  followTheme(plot_);
  plot_->xAxis->setLabel("x_eT (m)");
  plot_->yAxis->setLabel("y_eT (m)");
  plot_->setToolTip(tr("Region (18): |x_eT| >= |y_eT| (light) and y_eT theta_eT < 0 (dark half, "
                       "for the current sign of theta_eT).\nDots: the predicted terminal error "
                       "x_e(t+T) of the latest solve, StepResult::predictedErrors.back().\n"
                       "The optimizer imposes the closed form y theta <= 0; the origin "
                       "(the equality design's target) lies on its boundary."));
  const QColor cone(76, 175, 80, 60);
  polygon(plot_, {0, kFar, kFar, 0}, {0, kFar, -kFar, 0}, cone, tr("|x_eT| >= |y_eT| (18)"));
  polygon(plot_, {0, -kFar, -kFar, 0}, {0, kFar, -kFar, 0}, cone);
  halfRight_ = polygon(plot_, {}, {}, QColor(46, 125, 50, 90), tr("and y_eT theta_eT < 0 (18)"));
  halfLeft_ = polygon(plot_, {}, {}, QColor(46, 125, 50, 90));
  for (double s : {1.0, -1.0}) {
    auto* diag = new QCPItemStraightLine(plot_);
    diag->point1->setCoords(0, 0);
    diag->point2->setCoords(1, s);
    diag->setPen(QPen(QColor(46, 125, 50), 1, Qt::DashLine));
  }
  plot_->xAxis->setRange(-extent_, extent_);
  plot_->yAxis->setRange(-extent_, extent_);
  note_ = new ConditionNote(Condition::C18);
  l->addWidget(note_);
  l->addWidget(plot_, 1);
  sign_ = new QLabel;
  sign_->setObjectName("regionSign");
  sign_->setWordWrap(true);
  l->addWidget(sign_);
  banner_ = new QLabel;
  banner_->setObjectName("regionBanner");
  banner_->setWordWrap(true);
  banner_->setTextFormat(Qt::RichText);
  l->addWidget(banner_);
  shadeSign(0.0);
}

// y theta < 0: for theta > 0 the lower halves of the cones, for theta < 0 the upper ones.
// The sign is (18)'s, with its tolerance: rounding noise of theta_eT = 0 shades no half.
void RegionView::shadeSign(std::optional<double> thetaE) {
  const int sign = thetaE ? regionThetaSign(*thetaE) : 0;
  const double s = sign > 0 ? -kFar : sign < 0 ? kFar : 0.0;
  halfRight_->setData(QVector<double>{0, kFar, kFar, 0}, QVector<double>{0, 0, s, 0});
  halfLeft_->setData(QVector<double>{0, -kFar, -kFar, 0}, QVector<double>{0, 0, s, 0});
  // With theta_eT = 0 the halves have no area: a polygon of zero area is no shape to draw
  // (its PDF path closes without a current point), so it is hidden, and so is its entry.
  for (QCPCurve* h : {halfRight_, halfLeft_}) h->setVisible(s != 0.0);
  if (s != 0.0) halfRight_->addToLegend(); else halfRight_->removeFromLegend();
  if (!thetaE)
    sign_->setText(tr("No terminal state: the latest solve failed, so (18) has nothing to judge"));
  else if (sign > 0)
    sign_->setText(tr("theta_eT > 0 (%1 rad): (18) needs y_eT < 0").arg(significantText(*thetaE, 3)));
  else if (sign < 0)
    sign_->setText(tr("theta_eT < 0 (%1 rad): (18) needs y_eT > 0").arg(significantText(*thetaE, 3)));
  else
    sign_->setText(tr("theta_eT = 0 (within %1 rad): only the closed form y_eT theta_eT <= 0 holds")
                       .arg(significantText(kRegionTolerance, 3)));
}

void RegionView::configure(const TraceSet& set) {
  for (Lane& l : lanes_) {
    plot_->removePlottable(l.trail);
    plot_->removePlottable(l.point);
  }
  lanes_.clear();
  for (const RunTrace& rt : set.traces) {
    Lane l;
    l.trail = new QCPCurve(plot_->xAxis, plot_->yAxis);
    QColor faded = rt.color;
    faded.setAlpha(110);
    l.trail->setPen(QPen(faded, 1.2));
    l.trail->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, faded, 3));
    l.trail->removeFromLegend();
    l.point = new QCPCurve(plot_->xAxis, plot_->yAxis);
    l.point->setLineStyle(QCPCurve::lsNone);
    l.point->setName(rt.label);
    lanes_.push_back(l);
  }
  generation_ = set.generation;
  extent_ = 0.1;
  plot_->xAxis->setRange(-extent_, extent_);
  plot_->yAxis->setRange(-extent_, extent_);
  shadeSign(0.0);
  note_->setRegion(std::nullopt);
  banner_->setText(tr("Predicted terminal error: appears during a run."));
  plot_->replot(QCustomPlot::rpQueuedReplot);
}

void RegionView::refresh(const TraceSet& set) {
  if (set.generation != generation_ || set.traces.size() != lanes_.size()) configure(set);
  QStringList lines;
  int primary = 0;  // the region design decides the shading when it runs
  for (std::size_t i = 0; i < set.traces.size(); ++i)
    if (set.traces[i].design == TerminalDesign::Region) primary = int(i);
  for (std::size_t i = 0; i < lanes_.size(); ++i) {
    const RunTrace& rt = set.traces[i];
    Lane& l = lanes_[i];
    const int n = rt.size();
    if (n == 0) continue;
    for (int k = l.drawn; k < n; ++k) {
      if (rt.failed[k]) ++l.failures;
      else if (rt.termAt[k] >= 0 && !rt.termInside[rt.termAt[k]]) ++l.exits;
    }
    l.drawn = n;
    const int terms = int(rt.termX.size());
    const int from = std::max(0, terms - kTrail);
    l.trail->setData(rt.termX.mid(from), rt.termY.mid(from));
    drawPoint(rt, l, n - 1);
    lines << bannerLine(rt, n - 1, l.exits, l.failures, n);
    if (int(i) == primary) {
      const int term = rt.termAt[n - 1];
      shadeSign(term >= 0 ? std::optional<double>(rt.termTheta[term]) : std::nullopt);
      noteMargins(rt, n - 1);
    }
  }
  if (!lines.isEmpty()) banner_->setText(lines.join("<br>"));
  plot_->xAxis->setRange(-extent_, extent_);
  plot_->yAxis->setRange(-extent_, extent_);
  plot_->replot(QCustomPlot::rpQueuedReplot);
}

void RegionView::noteMargins(const RunTrace& rt, int step) {
  const int term = rt.termAt[step];
  if (rt.design != TerminalDesign::Region || term < 0) {
    note_->setRegion(std::nullopt);
    return;
  }
  note_->setRegion(terminalRegionMembership(ErrorState(rt.termX[term], rt.termY[term], rt.termTheta[term])));
}

bool RegionView::inside(int trace) const { return lanes_.at(trace).inside; }
bool RegionView::failed(int trace) const { return lanes_.at(trace).failed; }
QString RegionView::signText() const { return sign_->text(); }
int RegionView::exits(int trace) const { return lanes_.at(trace).exits; }
QString RegionView::banner() const { return banner_->text(); }

}  // namespace wmr::widgets
