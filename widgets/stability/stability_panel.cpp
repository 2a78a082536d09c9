#include "widgets/stability/stability_panel.hpp"

#include <QGridLayout>
#include <QGroupBox>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

#include <cmath>
#include <optional>

#include "widgets/common/number_format.hpp"
#include "widgets/stability/condition_note.hpp"
#include "widgets/stability/conditions_table.hpp"
#include "widgets/stability/interval_bar.hpp"
#include "widgets/stability/region_view.hpp"

namespace wmr::widgets {

// The interval's ends are roots with 16 digits (7.989987468652...): the gain a button puts
// has the digits that the panel shows, rounded toward the inside so that it still meets the
// condition, and the field, the label and the bar then show that one number.
double shownInside(const Interval& iv, double v) {
  const double n = iv.nearest(v);
  if (iv.empty || n == 0.0 || !std::isfinite(n)) return n;
  for (int digits = kGainDigits; digits <= 17; ++digits) {
    const double r0 = QString::number(n, 'g', digits).toDouble();
    const double step = std::pow(10.0, std::floor(std::log10(std::abs(r0))) - digits + 1);
    std::optional<double> best;
    for (double c : {r0, r0 - step, r0 + step}) {
      const double r = QString::number(c, 'g', digits).toDouble();  // the decimal, not c + 1e-16
      if (iv.contains(r) && (!best || std::abs(r - n) < std::abs(*best - n))) best = r;
    }
    if (best) return *best;
  }
  return n;
}

StabilityPanel::StabilityPanel(QWidget* parent) : QWidget(parent) {
  auto* top = new QVBoxLayout(this);
  auto* cond = new QGroupBox(tr("Conditions (17a), (17b)"));
  auto* cl = new QVBoxLayout(cond);
  table_ = new ConditionsTable;
  cl->addWidget(table_);
  summary_ = new QLabel;
  summary_->setObjectName("stabilitySummary");
  summary_->setWordWrap(true);
  cl->addWidget(summary_);
  note17a_ = new ConditionNote(Condition::C17a);
  note17b_ = new ConditionNote(Condition::C17b);
  cl->addWidget(note17a_);
  cl->addWidget(note17b_);
  top->addWidget(cond);

  auto* gains = new QGroupBox(tr("Admissible gains of (15)"));
  auto* gl = new QGridLayout(gains);
  alphaBar_ = new IntervalBar;
  alphaBar_->setObjectName("alphaBar");
  alphaBar_->setToolTip(tr("alphas that satisfy (17a): between the roots of "
                           "r11 a^2 - a + q11 + q22 = 0. Click to pick a value."));
  betaBar_ = new IntervalBar;
  betaBar_->setObjectName("betaBar");
  betaBar_->setToolTip(tr("betas that satisfy (17b): between the roots of "
                          "r22 b^2 - b + q33 = 0. Click to pick a value."));
  alphaText_ = new QLabel;
  betaText_ = new QLabel;
  alphaFix_ = new QPushButton(tr("Put alpha inside"));
  alphaFix_->setObjectName("alphaFix");
  alphaFix_->setToolTip(tr("Moves alpha to the nearest value that satisfies (17a)."));
  betaFix_ = new QPushButton(tr("Put beta inside"));
  betaFix_->setObjectName("betaFix");
  betaFix_->setToolTip(tr("Moves beta to the nearest value that satisfies (17b)."));
  gl->addWidget(new QLabel(tr("alpha (17a)")), 0, 0);
  gl->addWidget(alphaBar_, 0, 1);
  gl->addWidget(alphaFix_, 0, 2);
  gl->addWidget(alphaText_, 1, 1, 1, 2);
  gl->addWidget(new QLabel(tr("beta (17b)")), 2, 0);
  gl->addWidget(betaBar_, 2, 1);
  gl->addWidget(betaFix_, 2, 2);
  gl->addWidget(betaText_, 3, 1, 1, 2);
  gl->setColumnStretch(1, 1);
  top->addWidget(gains);

  auto* reg = new QGroupBox(tr("Terminal region (18)"));
  auto* rl = new QVBoxLayout(reg);
  region_ = new RegionView;
  rl->addWidget(region_);
  top->addWidget(reg, 1);

  connect(alphaFix_, &QPushButton::clicked, this,
          [this] { emit alphaSuggested(shownInside(alphaIv_, gains_.alpha)); });
  connect(betaFix_, &QPushButton::clicked, this,
          [this] { emit betaSuggested(shownInside(betaIv_, gains_.beta)); });
  connect(alphaBar_, &IntervalBar::valuePicked, this, &StabilityPanel::alphaSuggested);
  connect(betaBar_, &IntervalBar::valuePicked, this, &StabilityPanel::betaSuggested);
}

static QString describeInterval(const char* name, const Interval& iv, double v) {
  if (iv.empty) return QObject::tr("no %1 satisfies the condition for these Q, R").arg(name);
  if (!std::isfinite(v))
    return QObject::tr("%1 admissible [%2, %3]").arg(name, gainText(iv.lo), gainText(iv.hi));
  return QObject::tr("%1 = %2, admissible [%3, %4]")
      .arg(name, gainText(v), gainText(iv.lo), gainText(iv.hi));
}

namespace {
// The errors of the fields named: "q33: ..." blames q33, not "Q, R".
QStringList errorsOf(const QStringList& errors, std::initializer_list<const char*> names) {
  QStringList out;
  for (const QString& e : errors)
    for (const char* n : names)
      if (e.startsWith(QLatin1String(n) + ':')) out << e;
  return out;
}

// What core lists as invalid, for the fields the caller gave no error of (a value that
// parses but that core refuses).
QStringList coreErrorsOf(const StabilityReport& r, std::initializer_list<const char*> names) {
  QStringList out;
  for (const std::string& e : r.invalid)
    for (const char* n : names)
      if (e.rfind(std::string(n) + ' ', 0) == 0) out << QString::fromStdString(e);
  return out;
}
}  // namespace

void StabilityPanel::evaluate(const Weights& w, const TerminalGains& g, const QStringList& fieldErrors) {
  const StabilityReport r = checkStability(w, g);
  if (r.valid()) {
    setReport(r, g);
    note17a_->setCheck(r.c17a, remedies17a(w, g), r.alphaInterval);
    note17b_->setCheck(r.c17b, remedies17b(w, g), r.betaInterval);
    return;
  }
  setEnabled(true);
  gains_ = g;
  const auto blame = [&](std::initializer_list<const char*> names) {
    QStringList e = errorsOf(fieldErrors, names);
    if (e.isEmpty()) e = coreErrorsOf(r, names);
    return e.join("; ");
  };
  const QString why17a = blame({"q11", "q22", "r11", "alpha"});
  const QString why17b = blame({"q33", "r22", "beta"});
  const QString whyAlphaIv = blame({"q11", "q22", "r11"});
  const QString whyBetaIv = blame({"q33", "r22"});
  QStringList all = fieldErrors;
  if (all.isEmpty()) for (const std::string& e : r.invalid) all << QString::fromStdString(e);
  summary_->setText(tr("Cannot evaluate all of (17): %1").arg(all.join("; ")));
  summary_->setStyleSheet("color: #b71c1c;");
  if (r.has17a) {
    table_->setCheck(ConditionsTable::k17a, r.c17a);
    note17a_->setCheck(r.c17a, remedies17a(w, g), r.alphaInterval);
  } else {
    note17a_->setUnknown(why17a);
  }
  if (r.has17b) {
    table_->setCheck(ConditionsTable::k17b, r.c17b);
    note17b_->setCheck(r.c17b, remedies17b(w, g), r.betaInterval);
  } else {
    note17b_->setUnknown(why17b);
  }
  if (!r.has17a) table_->setRowInvalid(ConditionsTable::k17a, why17a);
  if (!r.has17b) table_->setRowInvalid(ConditionsTable::k17b, why17b);
  // Each bar needs only its own Q, R entries; its marker needs its own gain.
  const auto bar = [](IntervalBar* b, QLabel* text, QPushButton* fix, bool has, const Interval& iv,
                      double v, const char* name, const QString& why) {
    if (!has) {
      b->setUnknown();
      text->setText(QObject::tr("%1: no interval while %2").arg(name, why));
      fix->setEnabled(false);
      return;
    }
    b->setInterval(iv.empty, iv.lo, iv.hi);
    b->setValue(v);
    text->setText(describeInterval(name, iv, v));
    fix->setEnabled(std::isfinite(v) && !iv.empty && !iv.contains(v));
  };
  alphaIv_ = r.alphaInterval;
  betaIv_ = r.betaInterval;
  bar(alphaBar_, alphaText_, alphaFix_, r.hasAlphaInterval, alphaIv_, g.alpha, "alpha", whyAlphaIv);
  bar(betaBar_, betaText_, betaFix_, r.hasBetaInterval, betaIv_, g.beta, "beta", whyBetaIv);
}

void StabilityPanel::setReport(const StabilityReport& r, const TerminalGains& g) {
  if (!r.valid()) {
    setInvalid(QStringList{QString::fromStdString(r.summary())});
    return;
  }
  setEnabled(true);
  gains_ = g;
  alphaIv_ = r.alphaInterval;
  betaIv_ = r.betaInterval;
  table_->setReport(r);
  summary_->setText(QString::fromStdString(r.summary()));
  summary_->setStyleSheet(r.satisfied() ? "color: #1b5e20;" : "color: #b71c1c;");
  alphaBar_->setInterval(alphaIv_.empty, alphaIv_.lo, alphaIv_.hi);
  alphaBar_->setValue(g.alpha);
  betaBar_->setInterval(betaIv_.empty, betaIv_.lo, betaIv_.hi);
  betaBar_->setValue(g.beta);
  alphaText_->setText(describeInterval("alpha", alphaIv_, g.alpha));
  betaText_->setText(describeInterval("beta", betaIv_, g.beta));
  alphaFix_->setEnabled(!alphaIv_.empty && !alphaIv_.contains(g.alpha));
  betaFix_->setEnabled(!betaIv_.empty && !betaIv_.contains(g.beta));
  note17a_->setCheck(r.c17a, {});
  note17b_->setCheck(r.c17b, {});
}

void StabilityPanel::setInvalid(const QStringList& errors) {
  table_->setInvalid(errors.join('\n'));
  summary_->setText(tr("Cannot evaluate (17): %1").arg(errors.join("; ")));
  summary_->setStyleSheet("color: #b71c1c;");
  // The intervals of the last valid input no longer describe this one.
  alphaBar_->setUnknown();
  betaBar_->setUnknown();
  alphaText_->setText(tr("alpha: no interval without valid Q, R"));
  betaText_->setText(tr("beta: no interval without valid Q, R"));
  alphaFix_->setEnabled(false);
  betaFix_->setEnabled(false);
  note17a_->setUnknown(errors.join("; "));
  note17b_->setUnknown(errors.join("; "));
}

QString StabilityPanel::alphaText() const { return alphaText_->text(); }
QString StabilityPanel::betaText() const { return betaText_->text(); }

QString StabilityPanel::summary() const { return summary_->text(); }

}  // namespace wmr::widgets
