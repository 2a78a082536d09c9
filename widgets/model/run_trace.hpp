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
  // A run opened for comparison (File > Overlay run), drawn in its own colour and with
  // dashed lines; never a lane of the session.
  bool overlay = false;

  QVector<double> t;
  QVector<double> x, y, theta;      // measured pose (1)
  QVector<double> refX, refY;       // x_r(t) (2)
  QVector<double> xe, ye, thetaE;   // error state (3)
  QVector<double> v, omega;         // applied control, inside (21)
  QVector<double> vRef, omegaRef;   // u_r(t) (2)
  QVector<double> solveMs, iterations;
  QVector<double> cost;             // J of (7); NaN (a gap in a plot) for a failed step
  // Per step: the solve failed (StepResult::failed): no plan, no cost, no terminal state.
  QVector<bool> failed;
  QVector<QString> failedStatus;    // its solver status in words, empty for a good step
  QVector<double> termX, termY, termTheta;  // predicted terminal error x_e(t+T)
  QVector<bool> termInside;                 // (18), closed form, at each step
  // Per step: the index into termX.. of its predicted terminal error, -1 for a step
  // without a plan (a failed one); and the predicted horizon (N + 1 positions), for scrubbing.
  QVector<int> termAt;
  QVector<QVector<double>> planX, planY;
  // The times of the steps whose controller a paused run's edit replaced
  // (StepRecord::controllerChanged).
  QVector<double> controllerChanges;

  std::optional<StepRecord> last;  // the latest step, with its predicted horizon
  bool finished = false;

  int size() const { return int(t.size()); }
  void append(const StepRecord& r);
  // The step whose time is nearest t (lanes in lock step share their times); -1 if empty.
  int stepAt(double time) const;
  void clear();
};

// The traces of one session: one per design (two in compare mode).
struct TraceSet {
  std::vector<RunTrace> traces;
  // Bumped on every clear, so that views notice a restart even when sizes coincide.
  int generation = 0;
  void reset(const std::vector<TerminalDesign>& designs);
  // Steps of the longest trace (0 when none has any).
  int steps() const;
  // Traces of the session's own lanes, overlays not counted (they come after the lanes).
  int lanes() const;
};

}  // namespace wmr::widgets
