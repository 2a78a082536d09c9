#include "widgets/model/run_trace.hpp"

#include <algorithm>
#include <limits>

#include "widgets/common/design_style.hpp"

namespace wmr::widgets {

void RunTrace::append(const StepRecord& r) {
  t.push_back(r.t);
  if (r.controllerChanged) controllerChanges.push_back(r.t);
  x.push_back(r.x(0));
  y.push_back(r.x(1));
  theta.push_back(r.x(2));
  refX.push_back(r.ref.x);
  refY.push_back(r.ref.y);
  xe.push_back(r.xe(0));
  ye.push_back(r.xe(1));
  thetaE.push_back(r.xe(2));
  v.push_back(r.u(0));
  omega.push_back(r.u(1));
  vRef.push_back(r.ref.v);
  omegaRef.push_back(r.ref.omega);
  solveMs.push_back(r.solve.solveMs);
  iterations.push_back(r.solve.iterations);
  cost.push_back(r.solve.cost && !r.solve.failed() ? *r.solve.cost : std::numeric_limits<double>::quiet_NaN());
  failed.push_back(r.solve.failed());
  failedStatus.push_back(r.solve.failed() ? QString::fromUtf8(toString(r.solve.status)) : QString());
  const bool terminal = !r.solve.failed() && !r.solve.predictedErrors.empty();
  termAt.push_back(terminal ? int(termX.size()) : -1);
  QVector<double> px, py;
  px.reserve(qsizetype(r.solve.predictedStates.size()));
  py.reserve(qsizetype(r.solve.predictedStates.size()));
  if (!r.solve.failed())
    for (const State& s : r.solve.predictedStates) px.push_back(s(0)), py.push_back(s(1));
  planX.push_back(std::move(px));
  planY.push_back(std::move(py));
  if (terminal) {
    const ErrorState& e = r.solve.predictedErrors.back();
    termX.push_back(e(0));
    termY.push_back(e(1));
    termTheta.push_back(e(2));
    termInside.push_back(r.solve.terminalRegion && r.solve.terminalRegion->insideClosed());
  }
  last = r;
}

void RunTrace::clear() {
  for (QVector<double>* c : {&t, &x, &y, &theta, &refX, &refY, &xe, &ye, &thetaE, &v, &omega,
                             &vRef, &omegaRef, &solveMs, &iterations, &cost, &termX, &termY,
                             &termTheta})
    c->clear();
  termInside.clear();
  failed.clear();
  failedStatus.clear();
  termAt.clear();
  planX.clear();
  planY.clear();
  controllerChanges.clear();
  last.reset();
  finished = false;
}

int RunTrace::stepAt(double time) const {
  if (t.isEmpty()) return -1;
  const auto it = std::lower_bound(t.begin(), t.end(), time);
  if (it == t.end()) return int(t.size()) - 1;
  const int k = int(it - t.begin());
  if (k > 0 && time - t[k - 1] < *it - time) return k - 1;
  return k;
}

int TraceSet::steps() const {
  int n = 0;
  for (const RunTrace& tr : traces) n = std::max(n, tr.size());
  return n;
}

int TraceSet::lanes() const {
  return int(std::count_if(traces.begin(), traces.end(), [](const RunTrace& t) { return !t.overlay; }));
}

void TraceSet::reset(const std::vector<TerminalDesign>& designs) {
  traces.clear();
  for (TerminalDesign d : designs) {
    RunTrace tr;
    tr.design = d;
    tr.label = designTitle(d);
    tr.color = designColor(d);
    traces.push_back(std::move(tr));
  }
  ++generation;
}

}  // namespace wmr::widgets
