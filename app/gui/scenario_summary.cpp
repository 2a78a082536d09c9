#include "app/gui/scenario_summary.hpp"

#include <QCoreApplication>
#include <numbers>

#include "core/scenario/scenario_label.hpp"
#include "widgets/common/number_format.hpp"

namespace wmr::gui {

namespace {
bool samePose(const Pose& a, const Pose& b) { return a.x == b.x && a.y == b.y && a.theta == b.theta; }

bool sameSinusoid(const SinusoidParams& a, const SinusoidParams& b) {
  return a.cx == b.cx && a.ax == b.ax && a.wx == b.wx && a.px == b.px && a.cy == b.cy &&
         a.ay == b.ay && a.wy == b.wy && a.py == b.py;
}

QString pose(const Pose& p) {
  return QStringLiteral("(%1 m, %2 m, %3 deg)")
      .arg(widgets::significantText(p.x, 4), widgets::significantText(p.y, 4),
           widgets::significantText(p.theta * 180.0 / std::numbers::pi, 4));
}

QString tr(const char* text) { return QCoreApplication::translate("wmr::gui::ScenarioSummary", text); }
}  // namespace

bool sameTask(const Scenario& s, const Scenario& base) {
  const ReferenceSpec &a = s.reference, &b = base.reference;
  if (a.kind != b.kind || !samePose(s.start, base.start)) return false;
  if (a.kind == ReferenceKind::Parking) return samePose(a.goal, b.goal);
  return a.kind != ReferenceKind::Sinusoid || sameSinusoid(a.sinusoid, b.sinusoid);
}

QString scenarioSummary(const Scenario& s, const Scenario& base) {
  // The catalogue's scenarios, and those made from them, are described by their content.
  if (catalogueOrigin(s)) return QString::fromStdString(labelledByContent(s).description);
  if (sameTask(s, base) && !base.description.empty()) return QString::fromStdString(base.description);
  switch (s.reference.kind) {
    case ReferenceKind::Parking:
      return tr("Parking to %1 from %2").arg(pose(s.reference.goal), pose(s.start));
    case ReferenceKind::Circle: return tr("Tracking of the circle (19) from %1").arg(pose(s.start));
    case ReferenceKind::Eight: return tr("Tracking of the figure eight (20) from %1").arg(pose(s.start));
    case ReferenceKind::Sinusoid: return tr("Tracking of a sinusoidal path (2) from %1").arg(pose(s.start));
  }
  return {};
}

}  // namespace wmr::gui
