#pragma once
// The embedded simulator's non-idealities (SimulatorOptions): each one can be switched on
// alone, so that a user sees which effect produces which deviation from the ideal loop.
#include <QStringList>
#include <QWidget>
#include <map>

#include "core/scenario/limits.hpp"
#include "core/simulation/simulator_options.hpp"

class QCheckBox;
class QGroupBox;

namespace wmr::widgets {

class NumberField;

class SimulatorPanel : public QWidget {
  Q_OBJECT
 public:
  explicit SimulatorPanel(QWidget* parent = nullptr);

  void setOptions(const SimulatorOptions& o);
  SimulatorOptions options() const;  // the valid fields over the defaults
  QStringList errors() const;
  NumberField* field(const QString& name) const;

 signals:
  void changed();

 private:
  NumberField* add(const QString& name, const limits::Range& range, bool whole, const QString& help);
  QGroupBox* group(const QString& title, const QString& help);

  QGroupBox* noise_ = nullptr;
  QGroupBox* accel_ = nullptr;
  QGroupBox* slip_ = nullptr;
  QCheckBox* delay_ = nullptr;
  QCheckBox* quant_ = nullptr;
  std::map<QString, NumberField*> fields_;
};

}  // namespace wmr::widgets
