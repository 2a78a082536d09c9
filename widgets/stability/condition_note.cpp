#include "widgets/stability/condition_note.hpp"

#include <cmath>

#include "widgets/common/number_format.hpp"
#include "widgets/stability/interval_bar.hpp"
#include "widgets/stability/stability_panel.hpp"

namespace wmr::widgets {

QString equationHtml(Condition c) {
  switch (c) {
    case Condition::C17a:
      return QStringLiteral("α − q<sub>11</sub> − r<sub>11</sub> α<sup>2</sup> ≥ q<sub>22</sub>");
    case Condition::C17b:
      return QStringLiteral("β − q<sub>33</sub> − r<sub>22</sub> β<sup>2</sup> ≥ 0");
    case Condition::C18:
      return QStringLiteral("|x<sub>eT</sub>| ≥ |y<sub>eT</sub>| and y<sub>eT</sub> θ<sub>eT</sub> &lt; 0");
  }
  return {};
}

QString meaningText(Condition c) {
  switch (c) {
    case Condition::C17a:
      return QObject::tr("Along its heading, the terminal controller u1 = −α x_eT (15) must shrink "
                         "the terminal cost faster than the stage cost of the position error "
                         "(q11, q22) and of its own effort (r11 α²) grows.");
    case Condition::C17b:
      return QObject::tr("The terminal controller u2 = −β θ_eT (15) must turn the heading error "
                         "away faster than its stage cost (q33) and its own effort (r22 β²) grow.");
    case Condition::C18:
      return QObject::tr("The plan must end with the robot ahead of or behind its reference "
                         "rather than beside it, and turned toward it, where the terminal "
                         "controller (15) can finish the job.");
  }
  return {};
}

QString signedText(double v) {
  const QString t = significantText(std::abs(v), 4, 1e-12);
  if (t == QLatin1String("0")) return t;
  return (v < 0.0 ? QStringLiteral("−") : QStringLiteral("+")) + t;
}

// The target with `digits` significant digits, rounded the way the move goes (a lowered
// weight down, a raised gain up), so that the number a student types makes the condition hold.
static QString roundedToward(double target, int direction, int digits) {
  const double r = QString::number(target, 'g', digits).toDouble();
  if (direction * (r - target) >= 0.0 || target == 0.0) return QString::number(r, 'g', digits);
  const double step = std::pow(10.0, std::floor(std::log10(std::abs(target))) - digits + 1);
  return QString::number(r + direction * step, 'g', digits);
}

QString remedyText(const Remedy& r, const Interval& gainInterval) {
  const QString name = QString::fromStdString(r.parameter);
  if (!r.target)
    return r.direction > 0 ? QObject::tr("raising %1 alone cannot do it").arg(name)
                           : QObject::tr("lowering %1 alone cannot do it").arg(name);
  // A gain as "Put ... inside" puts it: the digits shown, rounded into its interval.
  const QString to = r.gain ? gainText(shownInside(gainInterval, *r.target))
                            : roundedToward(*r.target, r.direction, 4);
  return (r.direction > 0 ? QObject::tr("raise %1 to %2") : QObject::tr("lower %1 to %2")).arg(name, to);
}

ConditionNote::ConditionNote(Condition c, QWidget* parent) : QLabel(parent), condition_(c) {
  setObjectName(c == Condition::C17a ? "note17a" : c == Condition::C17b ? "note17b" : "note18");
  setWordWrap(true);
  setTextFormat(Qt::RichText);
  setTextInteractionFlags(Qt::TextSelectableByMouse);
  compose(QString());
}

void ConditionNote::compose(const QString& status) {
  const QString tag = condition_ == Condition::C17a ? "(17a)" : condition_ == Condition::C17b ? "(17b)" : "(18)";
  QString html = QStringLiteral("<b>%1</b>&nbsp;&nbsp;<span style='font-size:large'>%2</span><br>%3")
                     .arg(tag, equationHtml(condition_), meaningText(condition_).toHtmlEscaped());
  if (!status.isEmpty()) html += "<br>" + status;
  setText(html);
}

void ConditionNote::setCheck(const ConditionCheck& check, const std::vector<Remedy>& remedies,
                             const Interval& gainInterval) {
  QString status = tr("Margin <b>%1</b>: ").arg(signedText(check.margin));
  if (!check.satisfied) {
    status = "<span style='color:#b71c1c'>" + status + tr("fails.") + "</span>";
    QStringList moves;
    for (const Remedy& r : remedies) moves << remedyText(r, gainInterval);
    if (!moves.isEmpty()) {
      status += ' ' + tr("To make it hold: %1.").arg(moves.join(tr(", or ")));
      if (remedies.front().gain)
        status += ' ' + tr("The gain %1 changes no plan: it only certifies the design.")
                            .arg(QString::fromStdString(remedies.front().parameter));
    }
  } else {
    status += check.tight ? tr("holds with equality, on the edge.") : tr("holds.");
  }
  compose(status);
}

void ConditionNote::setUnknown(const QString& why) {
  compose("<span style='color:#b71c1c'>" + tr("Cannot evaluate: %1").arg(why.toHtmlEscaped()) + "</span>");
}

void ConditionNote::setRegion(const std::optional<RegionMembership>& m) {
  if (!m) {
    compose(tr("Margins: at the predicted terminal state of a run with the region design."));
    return;
  }
  const QString margins = tr("Margins: |x_eT| − |y_eT| = <b>%1</b>, −y_eT θ_eT = <b>%2</b>: ")
                              .arg(signedText(m->xDominance), signedText(-m->signProduct));
  if (m->insideClosed()) {
    compose(margins + (m->insideStrict() ? tr("inside.") : tr("on the edge, as the optimizer's closed form allows.")));
  } else {
    compose("<span style='color:#b71c1c'>" + margins + tr("outside.") + "</span> " +
         tr("No weight or gain moves (18): the region design imposes it on the plan, so a "
            "terminal state outside means the solve stopped short; a longer horizon N gives "
            "the plan room to reach it."));
  }
}

}  // namespace wmr::widgets
