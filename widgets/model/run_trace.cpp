#include "widgets/model/run_trace.hpp"

#include "widgets/common/design_style.hpp"

namespace wmr::widgets {

void RunTrace::append(const StepRecord& r) {
  t.push_back(r.t);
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
  cost.push_back(r.solve.cost);
  if (!r.solve.predictedErrors.empty()) {
    const ErrorState& e = r.solve.predictedErrors.back();
    termX.push_back(e(0));
    termY.push_back(e(1));
    termTheta.push_back(e(2));
    termInside.push_back(r.solve.terminalRegion.insideClosed());
  }
  last = r;
}

void RunTrace::clear() {
  for (QVector<double>* c : {&t, &x, &y, &theta, &refX, &refY, &xe, &ye, &thetaE, &v, &omega,
                             &vRef, &omegaRef, &solveMs, &iterations, &cost, &termX, &termY,
                             &termTheta})
    c->clear();
  termInside.clear();
  last.reset();
  finished = false;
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
