#include "widgets/editors/simulator_panel.hpp"

#include <QCheckBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QVBoxLayout>

#include "widgets/editors/number_field.hpp"

namespace wmr::widgets {

NumberField* SimulatorPanel::add(const QString& name, const limits::Range& range, bool whole, const QString& help) {
  // The same limits as a scenario file's "simulator" section (limits.hpp), so that every
  // setting the panel takes is saved and opened again.
  const NumberRule rule = NumberRule::within(range, {}, whole);
  auto* f = new NumberField(name, rule);
  f->setHelp(help);
  fields_[name] = f;
  connect(f, &NumberField::edited, this, &SimulatorPanel::changed);
  return f;
}

QGroupBox* SimulatorPanel::group(const QString& title, const QString& help) {
  auto* g = new QGroupBox(title);
  g->setCheckable(true);
  g->setToolTip(help);
  connect(g, &QGroupBox::toggled, this, &SimulatorPanel::changed);
  return g;
}

SimulatorPanel::SimulatorPanel(QWidget* parent) : QWidget(parent) {
  auto* top = new QVBoxLayout(this);
  auto* intro = new QLabel(tr("The plant is the unicycle (1), its arcs integrated exactly in "
                              "substeps; the NMPC does not model the effects below."));
  intro->setWordWrap(true);
  top->addWidget(intro);

  noise_ = group(tr("Measurement noise"), tr("Gaussian noise on the measured pose fed to (3)."));
  auto* nf = new QFormLayout(noise_);
  nf->addRow(tr("sigma position (m)"), add("noisePosition", limits::kNoiseSigma, false, tr("Standard deviation of x and y.")));
  nf->addRow(tr("sigma heading (rad)"), add("noiseHeading", limits::kNoiseSigma, false, tr("Standard deviation of theta.")));
  top->addWidget(noise_);

  delay_ = new QCheckBox(tr("Actuation delay (one step)"));
  delay_->setToolTip(tr("The command of step k takes effect at step k + 1."));
  connect(delay_, &QCheckBox::toggled, this, &SimulatorPanel::changed);
  top->addWidget(delay_);

  accel_ = group(tr("Acceleration limits"),
                 tr("Velocities ramp toward the command (Pioneer 3-AT defaults); the paper "
                    "blames its oscillations on these unmodelled accelerations."));
  auto* af = new QFormLayout(accel_);
  af->addRow(tr("linear (m/s²)"), add("maxLinearAcceleration", limits::kAcceleration, false, tr("Bound on dv/dt.")));
  af->addRow(tr("angular (rad/s²)"), add("maxAngularAcceleration", limits::kAcceleration, false, tr("Bound on domega/dt.")));
  top->addWidget(accel_);

  slip_ = group(tr("Wheel slip"), tr("Achieved velocities are the commanded ones scaled by "
                                     "these factors, with a seeded random spread."));
  auto* sf = new QFormLayout(slip_);
  sf->addRow(tr("linear factor"), add("slipLinear", limits::kSlipFactor, false, tr("Fraction of v achieved.")));
  sf->addRow(tr("angular factor"), add("slipAngular", limits::kSlipFactor, false, tr("Fraction of omega achieved.")));
  sf->addRow(tr("spread (std)"), add("slipSpread", limits::kSlipSpread, false, tr("Per-step standard deviation of the factors.")));
  top->addWidget(slip_);

  quant_ = new QCheckBox(tr("Quantisation (whole mm/s and deg/s)"));
  quant_->setToolTip(tr("The Pioneer's command resolution."));
  connect(quant_, &QCheckBox::toggled, this, &SimulatorPanel::changed);
  top->addWidget(quant_);

  auto* common = new QFormLayout;
  common->addRow(tr("seed"), add("seed", limits::kSeed, true, tr("Seed of the noise and slip generators: the "
                                                   "same seed repeats a run exactly.")));
  common->addRow(tr("substeps"), add("substeps", limits::kSimulatorSubsteps, true, tr("Integration substeps of (1) per "
                                                            "control period.")));
  top->addLayout(common);
  top->addStretch(1);
  setOptions(SimulatorOptions{});
}

NumberField* SimulatorPanel::field(const QString& name) const {
  const auto it = fields_.find(name);
  return it == fields_.end() ? nullptr : it->second;
}

void SimulatorPanel::setOptions(const SimulatorOptions& o) {
  const QSignalBlocker b1(noise_), b2(accel_), b3(slip_), b4(delay_), b5(quant_);
  noise_->setChecked(o.noise);
  delay_->setChecked(o.actuationDelay);
  accel_->setChecked(o.accelerationLimits);
  slip_->setChecked(o.slip);
  quant_->setChecked(o.quantization);
  field("noisePosition")->setValue(o.noisePosition);
  field("noiseHeading")->setValue(o.noiseHeading);
  field("maxLinearAcceleration")->setValue(o.maxLinearAcceleration);
  field("maxAngularAcceleration")->setValue(o.maxAngularAcceleration);
  field("slipLinear")->setValue(o.slipLinear);
  field("slipAngular")->setValue(o.slipAngular);
  field("slipSpread")->setValue(o.slipSpread);
  field("seed")->setValue(o.seed);
  field("substeps")->setValue(o.substeps);
  emit changed();
}

SimulatorOptions SimulatorPanel::options() const {
  SimulatorOptions o;
  const auto set = [this](const char* name, double& target) {
    if (auto v = field(name)->value()) target = *v;
  };
  o.noise = noise_->isChecked();
  o.actuationDelay = delay_->isChecked();
  o.accelerationLimits = accel_->isChecked();
  o.slip = slip_->isChecked();
  o.quantization = quant_->isChecked();
  set("noisePosition", o.noisePosition);
  set("noiseHeading", o.noiseHeading);
  set("maxLinearAcceleration", o.maxLinearAcceleration);
  set("maxAngularAcceleration", o.maxAngularAcceleration);
  set("slipLinear", o.slipLinear);
  set("slipAngular", o.slipAngular);
  set("slipSpread", o.slipSpread);
  if (auto v = field("seed")->value()) o.seed = std::uint32_t(*v);
  if (auto v = field("substeps")->value()) o.substeps = int(*v);
  return o;
}

// Only the fields of effects that are switched on can stop a run.
QStringList SimulatorPanel::errors() const {
  QStringList out;
  const auto check = [&](bool on, std::initializer_list<const char*> names) {
    if (!on) return;
    for (const char* n : names)
      if (!field(n)->valid()) out << field(n)->error();
  };
  check(noise_->isChecked(), {"noisePosition", "noiseHeading"});
  check(accel_->isChecked(), {"maxLinearAcceleration", "maxAngularAcceleration"});
  check(slip_->isChecked(), {"slipLinear", "slipAngular", "slipSpread"});
  check(true, {"seed", "substeps"});
  return out;
}

}  // namespace wmr::widgets
