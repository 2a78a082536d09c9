#include "widgets/editors/field_labels.hpp"

#include <QCoreApplication>
#include <QHash>

namespace wmr::widgets {

QString fieldLabel(const QString& name) {
  // The same words as the panels' rows (controller, experiment, simulator).
  static const QHash<QString, const char*> labels = {
      {"dt", "dt (s)"},
      {"v_min", "v min (m/s)"},
      {"v_max", "v max (m/s)"},
      {"omega_min", "omega min (rad/s)"},
      {"omega_max", "omega max (rad/s)"},
      {"tolerance", "tolerance"},
      {"maxIterations", "max iter"},
      {"timeLimitMs", "time limit (ms)"},
      {"goalX", "goal x (m)"},
      {"goalY", "goal y (m)"},
      {"goalTheta", "goal theta (deg)"},
      {"startX", "start x (m)"},
      {"startY", "start y (m)"},
      {"startTheta", "start theta (deg)"},
      {"duration", "duration (s)"},
      {"noisePosition", "sigma position (m)"},
      {"noiseHeading", "sigma heading (rad)"},
      {"maxLinearAcceleration", "linear acceleration limit (m/s²)"},
      {"maxAngularAcceleration", "angular acceleration limit (rad/s²)"},
      {"slipLinear", "slip linear factor"},
      {"slipAngular", "slip angular factor"},
      {"slipSpread", "slip spread (std)"},
  };
  const auto it = labels.constFind(name);
  return it == labels.constEnd() ? name : QCoreApplication::translate("wmr::widgets::NumberField", *it);
}

}  // namespace wmr::widgets
