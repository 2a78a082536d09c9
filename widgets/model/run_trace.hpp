#pragma once
// The data of one closed-loop run as the views need it: one column per plotted quantity,
// appended step by step, plus the latest step in full for the predicted horizon. Views
// remember how many rows they have drawn and append only the rest, so a frame costs the
// new steps, not the whole run.
#include <QColor>
#include <QString>
#include <QVector>
#include <optional>
#include <vector>

#include "core/experiment/step_record.hpp"
#include "core/scenario/scenario.hpp"

namespace wmr::widgets {

struct RunTrace {
  TerminalDesign design = TerminalDesign::Equality;
  QString label;
  QColor color;

  QVector<double> t;
  QVector<double> x, y, theta;      // measured pose (1)
  QVector<double> refX, refY;       // x_r(t) (2)
  QVector<double> xe, ye, thetaE;   // error state (3)
  QVector<double> v, omega;         // applied control, inside (21)
  QVector<double> vRef, omegaRef;   // u_r(t) (2)
  QVector<double> solveMs, iterations, cost;
  QVector<double> termX, termY, termTheta;  // predicted terminal error x_e(t+T)
  QVector<bool> termInside;                 // (18), closed form, at each step

  std::optional<StepRecord> last;  // the latest step, with its predicted horizon
  bool finished = false;

  int size() const { return int(t.size()); }
  void append(const StepRecord& r);
  void clear();
};

// The traces of one session: one per design (two in compare mode).
struct TraceSet {
  std::vector<RunTrace> traces;
  // Bumped on every clear, so that views notice a restart even when sizes coincide.
  int generation = 0;
  void reset(const std::vector<TerminalDesign>& designs);
};

}  // namespace wmr::widgets
