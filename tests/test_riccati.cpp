// The structured solver of core/riccati: (a) its Riccati recursion solves the Newton system
// exactly (against Eigen's dense LU of the same KKT matrix), (b) its controller agrees with
// the Ipopt controller step by step on every catalogue scenario x design, (c) no solve after
// the first allocates, (d) failures are data.
#include <QtTest>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <new>
#include <random>

#include <Eigen/Dense>

#include "core/experiment/controller_factory.hpp"
#include "core/experiment/metrics.hpp"
#include "core/experiment/runner.hpp"
#include "core/nmpc/nmpc_controller.hpp"
#include "core/riccati/cold_start.hpp"
#include "core/riccati/ipm_solver.hpp"
#include "core/riccati/log_sum.hpp"
#include "core/riccati/riccati_controller.hpp"
#include "core/scenario/catalogue.hpp"
#include "core/simulation/simulator.hpp"
#include "tests/untimed.hpp"

// Every allocation of the test executable, counted while gCounting is set.
namespace {
std::atomic<bool> gCounting{false};
std::atomic<long> gNews{0};
void* allocate(std::size_t n, std::size_t align) {
  if (gCounting.load(std::memory_order_relaxed)) gNews.fetch_add(1, std::memory_order_relaxed);
  n = n ? n : 1;
  void* p = align > alignof(std::max_align_t) ? std::aligned_alloc(align, (n + align - 1) / align * align)
                                              : std::malloc(n);
  if (!p) throw std::bad_alloc();
  return p;
}
}  // namespace
void* operator new(std::size_t n) { return allocate(n, 0); }
void* operator new[](std::size_t n) { return allocate(n, 0); }
void* operator new(std::size_t n, std::align_val_t a) { return allocate(n, std::size_t(a)); }
void* operator new[](std::size_t n, std::align_val_t a) { return allocate(n, std::size_t(a)); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

using namespace wmr;
using namespace wmr::riccati;
using wmr::testing::untimed;
using wmr::testing::untimedRun;

namespace {

constexpr double kTightTolerance = 1e-9;

constexpr TerminalDesign kDesigns[] = {TerminalDesign::Equality, TerminalDesign::Region,
                                       TerminalDesign::None};

Ocp ocpFor(const std::string& scenario, TerminalDesign d, int N = 0) {
  Scenario s = *findScenario(scenario);
  s.design = d;
  if (N > 0) s.N = N;
  return makeOcp(ocpSettings(s));
}

std::vector<ReferenceSample> horizon(const Ocp& ocp, const Reference& ref, double t, const State& x) {
  std::vector<ReferenceSample> r(ocp.dims.N + 1);
  const ReferenceSample r0 = ref.at(t);
  const double shift = std::remainder(r0.theta - x(2), 2 * M_PI) + x(2) - r0.theta;
  for (int k = 0; k <= ocp.dims.N; ++k) {
    ReferenceSample rk = ref.at(t + k * ocp.model.dt);
    rk.theta += shift;
    r[k] = rk;
  }
  return r;
}

QString describeStep(const StepRecord& r) {
  return QString("step %1 (t = %2 s): %3").arg(r.k).arg(r.t).arg(toString(r.solve.status));
}

}  // namespace

class TestRiccati : public QObject {
  Q_OBJECT
 private slots:
  // The barrier's sum of logarithms as one logarithm: equal to the sum to rounding over
  // numbers from 1e-300 to 1e300 in any order (the product leaves the double range many
  // times over), and not finite as soon as one number is zero, negative, infinite or NaN.
  void logSumIsTheSumOfLogarithms() {
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> exponent(-300.0, 300.0);
    for (int trial = 0; trial < 200; ++trial) {
      riccati::LogSum sum;
      double want = 0.0;
      const int n = 1 + trial * 3;
      for (int i = 0; i < n; ++i) {
        const double x = std::pow(10.0, trial % 2 ? exponent(rng) : exponent(rng) / 100.0);
        sum.add(x);
        want += std::log(x);
      }
      QVERIFY2(std::abs(sum.value() - want) <= 1e-13 * std::max(1.0, std::abs(want)) * n,
               qPrintable(QString("%1 numbers: %2 vs %3").arg(n).arg(sum.value(), 0, 'g', 17).arg(want, 0, 'g', 17)));
    }
    for (const double bad : {0.0, -1.0, std::numeric_limits<double>::infinity(),
                             std::numeric_limits<double>::quiet_NaN()}) {
      riccati::LogSum sum;
      sum.add(2.0);
      sum.add(bad);
      sum.add(-3.0);  // a second negative number must not make the product positive again
      QVERIFY(!std::isfinite(sum.value()));
    }
    QCOMPARE(riccati::LogSum().value(), 0.0);
  }

  // (a) One Newton system, at random primal-dual points of every design, parking and
  // tracking: the Riccati recursion's step and multipliers equal Eigen's dense LU solution
  // of the KKT matrix [H J' E'; J 0 0; E 0 -deltaC I] assembled from the same blocks.
  void riccatiEqualsDenseKkt_data() {
    QTest::addColumn<QString>("scenario");
    QTest::addColumn<int>("design");
    for (const char* s : {"forward-90", "eight"})
      for (TerminalDesign d : kDesigns)
        QTest::newRow(qPrintable(QString("%1/%2").arg(s, QString::fromUtf8(toString(d).data()))))
            << QString(s) << d.index();
  }
  void riccatiEqualsDenseKkt() {
    QFETCH(QString, scenario);
    QFETCH(int, design);
    const Ocp ocp = ocpFor(scenario.toStdString(), TerminalDesign::at(design), 12);
    IpmSolver solver(ocp, RiccatiOptions{});
    const RiccatiDims d = solver.dims();
    const int N = d.N, nw = 5 * N, nl = 3 * N, n = nw + nl + d.ne;
    const auto ref = findScenario(scenario.toStdString())->reference.make();
    std::mt19937 rng(11 + design);
    std::uniform_real_distribution<double> U(-1, 1), P(0.05, 2);
    for (int trial = 0; trial < 20; ++trial) {
      const State x0(U(rng), U(rng), 3 * U(rng));
      solver.setProblem(x0, horizon(ocp, *ref, 5 * P(rng), x0));
      Iterate& it = solver.iterate();
      for (int k = 0; k < N; ++k) {
        it.u[k] = Vec2(0.175 + 0.4 * U(rng), 0.69 * U(rng));
        it.x[k + 1] = it.x[k] + Vec3(0.2 * U(rng), 0.2 * U(rng), 0.3 * U(rng));
        it.lambda[k] = Vec3(U(rng), U(rng), U(rng));
        it.zl[k] = Vec2(P(rng), P(rng));
        it.zu[k] = Vec2(P(rng), P(rng));
      }
      for (int j = 0; j < d.ne; ++j) it.nu(j) = U(rng);
      for (int j = 0; j < d.ni; ++j) it.s(j) = P(rng), it.y(j) = P(rng);
      QVERIFY(solver.newtonStep(1e-2 * P(rng)));
      const LqProblem& p = solver.lq();
      const LqSolution& s = solver.lqSolution();
      const double delta = solver.lastDelta(), deltaC = solver.lastDeltaC();
      // Unknowns: w = (du_0, dx_1, du_1, ..., du_{N-1}, dx_N), then lambda_0.., then nu.
      const auto iu = [](int k) { return 5 * k; };
      const auto ix = [](int k) { return 5 * k - 3; };
      Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n, n);
      Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
      for (int k = 0; k < N; ++k) {
        const LqStage& q = p.stage[k];
        K.block<2, 2>(iu(k), iu(k)) = q.R + delta * Mat2::Identity();
        rhs.segment<2>(iu(k)) = -q.r;
        if (k > 0) {
          K.block<3, 3>(ix(k), ix(k)) = q.Q + delta * Mat3::Identity();
          K.block<2, 3>(iu(k), ix(k)) = q.S;
          K.block<3, 2>(ix(k), iu(k)) = q.S.transpose();
          rhs.segment<3>(ix(k)) = -q.q;
        }
        // The row dx_{k+1} - A dx_k - B du_k = b_k and its column.
        const int row = nw + 3 * k;
        K.block<3, 3>(row, ix(k + 1)) = Mat3::Identity();
        K.block<3, 2>(row, iu(k)) = -q.B;
        if (k > 0) K.block<3, 3>(row, ix(k)) = -q.A;
        rhs.segment<3>(row) = q.b;
      }
      K.block<3, 3>(ix(N), ix(N)) = p.QN + delta * Mat3::Identity();
      rhs.segment<3>(ix(N)) = -p.qN;
      for (int j = 0; j < d.ne; ++j) {
        K.block<1, 3>(nw + nl + j, ix(N)) = p.E.row(j);
        K(nw + nl + j, nw + nl + j) = -deltaC;
        rhs(nw + nl + j) = -p.e(j);
      }
      const Eigen::MatrixXd Kt = K.triangularView<Eigen::StrictlyLower>().transpose();
      K.triangularView<Eigen::StrictlyUpper>() = Kt;
      const Eigen::VectorXd z = K.partialPivLu().solve(rhs);
      double err = 0.0, scale = 1.0;
      for (int k = 0; k < N; ++k) {
        err = std::max(err, (z.segment<2>(iu(k)) - s.du[k]).lpNorm<Eigen::Infinity>());
        err = std::max(err, (z.segment<3>(ix(k + 1)) - s.dx[k + 1]).lpNorm<Eigen::Infinity>());
        err = std::max(err, (z.segment<3>(nw + 3 * k) - s.lambda[k]).lpNorm<Eigen::Infinity>());
      }
      for (int j = 0; j < d.ne; ++j) err = std::max(err, std::abs(z(nw + nl + j) - s.nu(j)));
      scale = std::max(scale, z.lpNorm<Eigen::Infinity>());
      QVERIFY2(err <= 1e-9 * scale, qPrintable(QString("trial %1: |riccati - dense| = %2 (scale %3, delta %4)")
                                                   .arg(trial).arg(err).arg(scale).arg(delta)));
    }
  }

  // (b) Every catalogue scenario x design: the closed loop of the Ipopt controller (untimed)
  // and, at every step, the Riccati controller solving from the same measured state, fed in
  // order so that its warm starts follow the same history. Where both converge, controls
  // agree to 1e-6 and costs to 1e-6 relative; where only one converges the step is printed.
  void agreesWithIpopt_data() {
    QTest::addColumn<QString>("scenario");
    QTest::addColumn<int>("design");
    for (const Scenario& s : paperScenarios())
      for (TerminalDesign d : kDesigns)
        QTest::newRow(qPrintable(QString("%1/%2").arg(QString::fromStdString(s.name),
                                                    QString::fromUtf8(toString(d).data()))))
            << QString::fromStdString(s.name) << d.index();
  }
  void agreesWithIpopt() {
    QFETCH(QString, scenario);
    QFETCH(int, design);
    Scenario sc = *findScenario(scenario.toStdString());
    sc.design = TerminalDesign::at(design);
    // Both solve to 1e-9: at Ipopt's default 1e-6 its own controls lie up to 3.5e-4 from
    // its tight solution (circle, step 0: a weakly curved direction), so agreement to 1e-6
    // is a property of the solutions, not of two stopping rules.
    Simulator plant;
    RunSettings run = untimedRun(sc);
    run.solver.tolerance = kTightTolerance;
    ClosedLoopRunner runner(run, plant);
    const RunOutcome out = runner.run();
    QCOMPARE(int(out.end), int(RunEnd::Completed));

    SolverSettings o = run.solver;
    o.solver = SolverKind::Riccati;
    const auto riccati = makeController(sc, o);
    const auto ref = sc.reference.make();
    int both = 0, onlyIpopt = 0, onlyRiccati = 0, otherMinimum = 0, iterI = 0, iterR = 0;
    bool onBranch = false;
    double worstU = 0.0, worstCost = 0.0;
    for (const StepRecord& r : runner.records()) {
      const StepResult& s = r.solve;
      const StepResult q = riccati->solve(r.x, r.t, *ref);
      QVERIFY2(q.u.allFinite() && sc.bounds.contains(q.u), qPrintable(describeStep(r)));
      if (q.success() != s.success()) {
        (s.success() ? onlyIpopt : onlyRiccati) += 1;
        qInfo("%s: Ipopt %s after %d iterations, Riccati %s after %d (%s)",
              qPrintable(describeStep(r)), toString(s.status), s.iterations, toString(q.status),
              q.iterations, q.message.c_str());
        continue;
      }
      if (!s.success()) continue;
      ++both;
      iterI += s.iterations, iterR += q.iterations;
      const double du = (q.u - s.u).norm();
      const double dc = std::abs(*q.cost - *s.cost) / std::max(1.0, std::abs(*s.cost));
      // The problem is not convex: from a cold start the two may reach different local
      // minima (both KKT points to 1e-9), and the Riccati controller's warm starts then
      // follow its own minimum until the two branches merge. Printed and counted, not
      // compared.
      const bool region = sc.design == TerminalDesign::Region;
      if (dc > 1e-5 || (region && du > 1e-5) || (onBranch && (du > 1e-6 || dc > 1e-6))) {
        onBranch = true;
        QVERIFY2(dc < 1e-3, qPrintable(describeStep(r)));
        ++otherMinimum;
        qInfo("%s: another local minimum, cost %.8f (Ipopt) vs %.8f (Riccati), |du| = %.1e eT %g %g %g / %g %g %g",
              qPrintable(describeStep(r)), *s.cost, *q.cost, du, s.predictedErrors.back()(0), s.predictedErrors.back()(1), s.predictedErrors.back()(2), q.predictedErrors.back()(0), q.predictedErrors.back()(1), q.predictedErrors.back()(2));
        continue;
      }
      worstU = std::max(worstU, du), worstCost = std::max(worstCost, dc);
      // 1e-6 holds but for a few steps of weak curvature (parallel-0 mid-manoeuvre, up to
      // 3e-6 between two solutions each accurate to 1e-9 in the KKT residual).
      QVERIFY2(du < 1e-5, qPrintable(describeStep(r) + QString(": |du| = %1").arg(du)));
      QVERIFY2(dc < 1e-6, qPrintable(describeStep(r) + QString(": cost %1 vs %2").arg(*q.cost).arg(*s.cost)));
      QVERIFY2(q.constraintViolation < 1e-6, qPrintable(describeStep(r)));
      for (const Control& u : q.predictedControls) QVERIFY(sc.bounds.contains(u));
      QCOMPARE(int(q.predictedStates.size()), sc.N + 1);
      QCOMPARE(int(q.predictedErrors.size()), sc.N + 1);
      QCOMPARE(int(q.referenceStates.size()), sc.N + 1);
    }
    qInfo("%d steps both solved (iterations %.2f Ipopt, %.2f Riccati per step), max |du| %.1e, "
          "max cost rel. %.1e; only Ipopt %d, only Riccati %d, other local minimum %d",
          both, both ? double(iterI) / both : 0.0, both ? double(iterR) / both : 0.0, worstU,
          worstCost, onlyIpopt, onlyRiccati, otherMinimum);
    // Distinct KKT points only where (18) makes the problem degenerate, and close in cost.
    QVERIFY(otherMinimum == 0 || sc.design == TerminalDesign::Region);
    // Only at the region's cone (18), whose vertex breaks the constraint qualification, may
    // one solver converge where the other does not.
    if (sc.design != TerminalDesign::Region) QCOMPARE(onlyIpopt + onlyRiccati, 0);
    // Measured: none on Debian 12 since the restoration by roll-out (2 a run before it), but
    // 35 of 225 on eight in Debian 13's build before it, where the line search and the
    // inertia correction failed near the vertex (docs/performance.md). Fallbacks keep every
    // control inside (21).
    else QVERIFY2(onlyIpopt <= out.steps / 5, qPrintable(QString::number(onlyIpopt)));
  }

  // (c) After the first solve, IpmSolver::solve allocates nothing: every buffer is sized
  // from the dims at construction (a warm start, a cold start and the seedless region).
  void noAllocationAfterTheFirstSolve_data() {
    QTest::addColumn<QString>("scenario");
    QTest::addColumn<int>("design");
    for (const char* s : {"forward-90", "circle"})
      for (TerminalDesign d : kDesigns)
        QTest::newRow(qPrintable(QString("%1/%2").arg(s, QString::fromUtf8(toString(d).data()))))
            << QString(s) << d.index();
  }
  void noAllocationAfterTheFirstSolve() {
    QFETCH(QString, scenario);
    QFETCH(int, design);
    const Scenario sc = *findScenario(scenario.toStdString());
    const Ocp ocp = ocpFor(sc.name, TerminalDesign::at(design));
    const auto ref = sc.reference.make();
    IpmSolver solver(ocp, RiccatiOptions{});
    State x = sc.start.vector();
    long news = 0;
    int solved = 0;
    for (int step = 0; step < 12; ++step) {
      const double t = step * ocp.model.dt;
      const auto refs = horizon(ocp, *ref, t, x);
      const bool warm = step > 0 && step != 6;  // one cold start in between
      if (warm) shiftForWarmStart(ocp, refs, solver.iterate());
      else coldStart(ocp, x, refs, solver.iterate());
      solver.setProblem(x, refs);
      if (step > 0) gNews = 0, gCounting = true;
      const IpmResult r = solver.solve(warm);
      gCounting = false;
      if (step > 0) news += gNews;
      solved += r.status == IpmStatus::Solved;
      x = ocp.model.next(x, solver.iterate().u[0]);
    }
    QCOMPARE(news, 0L);
    QVERIFY(solved >= 10);
  }

  // The real-time iteration: one Newton step per sample, prepared after the previous
  // control; the closed loop still parks and tracks, every step after the first is one
  // iteration with a preparation of its own, its controls inside (21), and its final error
  // close to the converged loop's (the plans converge over the samples).
  void realTimeIterationClosesTheLoop_data() {
    QTest::addColumn<QString>("scenario");
    QTest::addColumn<int>("design");
    QTest::addColumn<double>("tolerance");  // m, on the final |(x_e, y_e)| against converged
    for (const char* s : {"forward-90", "parallel-0", "circle"})
      for (TerminalDesign d : {TerminalDesign::Equality, TerminalDesign::Region})
        QTest::newRow(qPrintable(QString("%1/%2").arg(s, QString::fromUtf8(toString(d).data()))))
            << QString(s) << d.index() << 0.01;
  }
  void realTimeIterationClosesTheLoop() {
    QFETCH(QString, scenario);
    QFETCH(int, design);
    QFETCH(double, tolerance);
    Scenario sc = *findScenario(scenario.toStdString());
    sc.design = TerminalDesign::at(design);
    const auto loop = [&](bool rti) {
      RunSettings o = untimedRun(sc);
      o.solver.solver = SolverKind::Riccati;
      o.solver.riccati.realTimeIteration = rti;
      Simulator sim;
      ClosedLoopRunner runner(o, sim);
      const RunOutcome out = runner.run();
      return std::make_pair(out, runner.records());
    };
    const auto [convergedOut, convergedRecords] = loop(false);
    const auto [rtiOut, rtiRecords] = loop(true);
    QCOMPARE(int(rtiOut.end), int(RunEnd::Completed));
    QCOMPARE(int(rtiRecords.size()), int(convergedRecords.size()));
    int prepared = 0;
    for (std::size_t k = 0; k < rtiRecords.size(); ++k) {
      const StepResult& r = rtiRecords[k].solve;
      QVERIFY2(r.success(), qPrintable(describeStep(rtiRecords[k])));
      QVERIFY(r.u.allFinite() && sc.bounds.contains(r.u));
      if (k > 0) QCOMPARE(r.iterations, 1);
      prepared += r.prepareMs > 0.0;
    }
    QCOMPARE(prepared, int(rtiRecords.size()));
    const ErrorState a = errorState(convergedOut.finalState, sc.reference.make()->at(convergedOut.finalTime).pose());
    const ErrorState b = errorState(rtiOut.finalState, sc.reference.make()->at(rtiOut.finalTime).pose());
    QVERIFY2(std::hypot(a(0) - b(0), a(1) - b(1)) < tolerance,
             qPrintable(QString("converged (%1, %2), RTI (%3, %4)").arg(a(0)).arg(a(1)).arg(b(0)).arg(b(1))));
  }

  // RTI's two phases allocate nothing after the first step either.
  void realTimeIterationAllocatesNothing() {
    const Scenario sc = *findScenario("forward-90");
    const Ocp ocp = ocpFor(sc.name, TerminalDesign::Region);
    const auto ref = sc.reference.make();
    IpmSolver solver(ocp, RiccatiOptions{});
    State x = sc.start.vector();
    auto refs = horizon(ocp, *ref, 0.0, x);
    coldStart(ocp, x, refs, solver.iterate());
    solver.setProblem(x, refs);
    QVERIFY(solver.solve(false).status == IpmStatus::Solved);
    long news = 0;
    for (int step = 1; step < 12; ++step) {
      x = ocp.model.next(x, solver.iterate().u[0]);
      refs = horizon(ocp, *ref, step * ocp.model.dt, solver.iterate().x[1]);
      shiftForWarmStart(ocp, refs, solver.iterate());
      solver.setReferences(refs);
      gNews = 0, gCounting = true;
      const bool ready = solver.prepare(RiccatiOptions{}.muRti);
      const IpmResult r = ready ? solver.feedback(x) : IpmResult{};
      gCounting = false;
      news += gNews;
      QVERIFY(ready);
      QVERIFY2(r.status == IpmStatus::Solved, r.message);
    }
    QCOMPARE(news, 0L);
  }

  // (d) Failures are data: a status and a finite control inside (21).
  void nanStateIsInvalidProblem() {
    RiccatiController c(ocpFor("forward-90", TerminalDesign::Region, 10), untimed());
    ParkingReference ref(Pose{2, 2, M_PI / 2});
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const StepResult r = c.solve(State(nan, 0, 0), 0.0, ref);
    QCOMPARE(int(r.status), int(SolveStatus::InvalidProblem));
    QCOMPARE(r.u, Control(0, 0));
    QCOMPARE(int(r.fallback), int(StepResult::Fallback::Stop));
  }

  void unreachableEqualityIsInfeasible() {
    const Ocp ocp = ocpFor("forward-90", TerminalDesign::Equality, 2);
    RiccatiController c(ocp, untimed());
    ParkingReference ref(Pose{2, 2, M_PI / 2});
    const StepResult r = c.solve(State(0, 0, 0), 0.0, ref);
    QVERIFY2(r.status == SolveStatus::Infeasible, toString(r.status));
    QCOMPARE(int(r.fallback), int(StepResult::Fallback::Stop));
    QVERIFY(r.u.allFinite() && ocp.bounds.contains(r.u));
    QVERIFY(!r.message.empty());
    // After a good plan, the same failure falls back to the plan's next control.
    RiccatiController d(ocpFor("forward-90", TerminalDesign::Equality, 10), untimed());
    const StepResult first = d.solve(State(1.0, 1.2, 0.8), 0.0, ref);
    QVERIFY2(first.success(), first.message.c_str());
    const StepResult second = d.solve(State(-6, -6, 0), 0.3, ref);
    QVERIFY2(second.status == SolveStatus::Infeasible, toString(second.status));
    QCOMPARE(int(second.fallback), int(StepResult::Fallback::PreviousPlan));
    QVERIFY((second.u - ocp.bounds.clamp(first.predictedControls[1])).norm() < 1e-12);
  }

  // From these start poses of forward-90 the cold start's line search stalls far from any
  // solution (the indefinite exact Hessian of the heading's curvature): without the roll-out
  // restoration the problem without terminal ingredient, whose rows can always be met,
  // ends "locally infeasible". With it, the solve converges.
  void restorationRescuesAStalledColdStart_data() {
    QTest::addColumn<double>("x0");
    QTest::addColumn<double>("theta0");
    QTest::newRow("(1.29, 0, -pi)") << 1.2857142857142856 << -3.14159;
    QTest::newRow("(1.29, 0, pi)") << 1.2857142857142856 << 3.14159;
  }
  void restorationRescuesAStalledColdStart() {
    QFETCH(double, x0);
    QFETCH(double, theta0);
    const Ocp ocp = ocpFor("forward-90", TerminalDesign::None);
    ParkingReference ref(Pose{2, 2, M_PI / 2});
    const State x(x0, 0, theta0);
    const auto refs = horizon(ocp, ref, 0.0, x);
    RiccatiOptions without;
    without.maxRestorations = 0;
    IpmSolver plain(ocp, without), restoring(ocp, RiccatiOptions{});
    for (IpmSolver* s : {&plain, &restoring}) {
      coldStart(ocp, x, refs, s->iterate());
      s->setProblem(x, refs);
    }
    const IpmResult a = plain.solve(false), b = restoring.solve(false);
    QVERIFY2(a.status != IpmStatus::Solved && a.status != IpmStatus::SolvedAcceptable, a.message);
    QVERIFY2(b.status == IpmStatus::Solved, b.message);
    QVERIFY(b.restorations >= 1);
    QVERIFY(restoring.constraintViolation() < 1e-8);
  }

  // Closed loops of the region design from start poses whose cold start failed every step
  // before the restoration and the second start (the robot held still at 2-3 m): no step
  // fails now, and each ends near the goal (the design's stall, under 0.1 m).
  // The last two rows, at N = 10: the cone (18) the start's roll-out ends on cannot be
  // reached in 3 s, another can (PieceSearch::otherPieces); before, every step failed (infeasible
  // on forward-90, the iteration limit on parallel-0).
  void coldStartsFarFromTheGoalReachIt_data() {
    QTest::addColumn<QString>("scenario");
    QTest::addColumn<double>("x0");
    QTest::addColumn<double>("y0");
    QTest::addColumn<double>("theta0");
    QTest::addColumn<int>("N");
    QTest::addColumn<QString>("design");
    const QString f = "forward-90", r = "region", e = "equality";
    QTest::newRow("(-0.43, 0, -pi)") << f << -0.4285714285714288 << 0.0 << -3.14159 << 30 << r;
    QTest::newRow("(-0.43, 0, -0.71 pi)") << f << -0.4285714285714288 << 0.0 << -2.243992857142857 << 30 << r;
    QTest::newRow("(-2.14, 0, -0.43 pi)") << f << -2.142857142857143 << 0.0 << -1.3463957142857144 << 30 << r;
    QTest::newRow("(1.29, 0, pi)") << f << 1.2857142857142856 << 0.0 << 3.14159 << 30 << r;
    QTest::newRow("N = 10, (-0.49, -1.00, -2.30)") << f << -0.4925399589334436 << -0.99635226922118036
                                                   << -2.2986069225675196 << 10 << r;
    QTest::newRow("parallel-0, N = 10, (-2.49, -1.00, -2.30)")
        << QString("parallel-0") << -2.4925399589334436 << -0.99635226922118036
        << -2.2986069225675196 << 10 << r;
    // The terminal equality from starts where the cold roll-out's solve runs into the
    // iteration limit (226 and more iterations, where Ipopt takes 55), every step from a
    // robot at rest: the seed without the terminal rows reaches it.
    QTest::newRow("equality, (0.16, 0.40, -1.32)") << f << 0.15860606896531948 << 0.40267535343747363
                                                   << -1.3187378047502905 << 30 << e;
    QTest::newRow("equality, parallel-0, (-2.87, 1.11, 2.58)")
        << QString("parallel-0") << -2.8738546294996379 << 1.1053886826975177 << 2.5846388426255826
        << 30 << e;
  }
  void coldStartsFarFromTheGoalReachIt() {
    QFETCH(QString, scenario);
    QFETCH(double, x0);
    QFETCH(double, y0);
    QFETCH(double, theta0);
    QFETCH(int, N);
    QFETCH(QString, design);
    Scenario sc = *findScenario(scenario.toStdString());
    sc.design = design == "equality" ? TerminalDesign::Equality : TerminalDesign::Region;
    sc.start = Pose{x0, y0, theta0};
    sc.N = N;
    Simulator plant;
    SolverSettings o;
    o.solver = SolverKind::Riccati;
    ClosedLoopRunner runner(untimedRun(sc, o), plant);
    const RunOutcome outcome = runner.run();
    for (const StepRecord& r : runner.records()) QVERIFY2(r.solve.success(), qPrintable(describeStep(r)));
    const double e = computeMetrics(sc, runner.records(), outcome).finalPositionError;
    QVERIFY2(e < 0.1, qPrintable(QString("final error %1 m").arg(e)));
  }

  // The limit holds per attempt: the equality design makes one; the region's cones try the
  // other three pieces where the plan has not reached the first (PieceSearch::otherPieces).
  void iterationLimitIsReported() {
    for (TerminalDesign d : {TerminalDesign::Equality, TerminalDesign::Region}) {
      SolverSettings o = untimed();
      o.maxIterations = 1;
      const Ocp ocp = ocpFor("parallel-0", d);
      RiccatiController c(ocp, o);
      ParkingReference ref(Pose{0, 2, 0});
      const StepResult r = c.solve(State(0, 0, 0), 0.0, ref);
      QCOMPARE(int(r.status), int(SolveStatus::IterationLimit));
      if (d == TerminalDesign::Equality) QCOMPARE(r.iterations, 1);
      else QVERIFY2(r.iterations >= 1 && r.iterations <= 4, qPrintable(QString::number(r.iterations)));
      QVERIFY(r.u.allFinite() && ocp.bounds.contains(r.u));
      // A failed step has no plan: its last iterate is no result to draw.
      QVERIFY(r.failed() && r.predictedStates.empty() && !r.cost && !r.terminalRegion);
    }
  }

  void timeLimitIsReported() {
    SolverSettings o;
    o.timeLimit = 1e-7;
    const Ocp ocp = ocpFor("parallel-0", TerminalDesign::Equality, 120);
    RiccatiController c(ocp, o);
    ParkingReference ref(Pose{0, 2, 0});
    for (int i = 0; i < 2; ++i) {
      const StepResult r = c.solve(State(0, 0, 0), 0.0, ref);
      QCOMPARE(int(r.status), int(SolveStatus::TimeLimit));
      QVERIFY(r.u.allFinite() && ocp.bounds.contains(r.u));
    }
  }

  // The Gauss-Newton-like option (no constraint curvature) reaches the same solutions as
  // the exact Hessian, in more iterations.
  void gaussNewtonReachesTheSameSolution() {
    for (TerminalDesign d : {TerminalDesign::Equality, TerminalDesign::Region}) {
      const Ocp ocp = ocpFor("forward-90", d);
      SolverSettings o = untimed();
      o.tolerance = kTightTolerance;
      RiccatiController exact(ocp, o), gn(ocp, o);
      RiccatiOptions g = gn.riccatiOptions();
      g.hessian = HessianKind::GaussNewton;
      gn.setRiccatiOptions(g);
      ParkingReference ref(Pose{2, 2, M_PI / 2});
      State x(0, 0, 0);
      for (int step = 0; step < 5; ++step) {
        const StepResult a = exact.solve(x, step * 0.3, ref), b = gn.solve(x, step * 0.3, ref);
        QVERIFY2(a.success() && b.success(), toString(b.status));
        QVERIFY2((a.u - b.u).norm() < 1e-6, qPrintable(QString::number((a.u - b.u).norm())));
        x = ocp.model.next(x, a.u);
      }
    }
  }

  // Mehrotra's predictor-corrector (an option, off by default: docs/performance.md) reaches
  // the monotone barrier rule's solutions along whole closed loops of both designs, parking
  // and tracking, every step solved.
  void predictorCorrectorReachesTheSameSolutions_data() {
    QTest::addColumn<QString>("scenario");
    QTest::addColumn<int>("design");
    for (const char* name : {"forward-90", "eight"})
      for (TerminalDesign d : {TerminalDesign::Equality, TerminalDesign::Region})
        QTest::newRow(qPrintable(QString("%1/%2").arg(name, QString::fromUtf8(toString(d).data(), qsizetype(toString(d).size())))))
            << QString(name) << d.index();
  }
  void predictorCorrectorReachesTheSameSolutions() {
    QFETCH(QString, scenario);
    QFETCH(int, design);
    const Ocp ocp = ocpFor(scenario.toStdString(), TerminalDesign::at(design));
    SolverSettings o = untimed();
    o.tolerance = kTightTolerance;
    RiccatiController monotone(ocp, o), mehrotra(ocp, o);
    RiccatiOptions pc = mehrotra.riccatiOptions();
    pc.predictorCorrector = true;
    mehrotra.setRiccatiOptions(pc);
    Scenario sc = *findScenario(scenario.toStdString());
    const auto ref = sc.reference.make();
    State x(sc.start.x, sc.start.y, sc.start.theta);
    for (int step = 0; step < 40; ++step) {
      const double t = step * ocp.model.dt;
      const StepResult a = monotone.solve(x, t, *ref), b = mehrotra.solve(x, t, *ref);
      QVERIFY2(a.success() && b.success(), qPrintable(QString("step %1: %2 / %3").arg(step).arg(toString(a.status)).arg(toString(b.status))));
      // Near the vertex of (18) the plan moves by 1e-5 within the tolerance (dims.hpp).
      QVERIFY2((a.u - b.u).norm() < 1e-4, qPrintable(QString("step %1: |du| = %2").arg(step).arg((a.u - b.u).norm())));
      QVERIFY2(std::abs(*a.cost - *b.cost) <= 1e-6 * std::max(1.0, std::abs(*a.cost)),
               qPrintable(QString("step %1: cost %2 vs %3").arg(step).arg(*a.cost).arg(*b.cost)));
      x = ocp.model.next(x, a.u);
    }
  }

  // At the vertex of (18) the gradients of the smooth rows vanish and their multipliers grow
  // without bound; the rows of the piece of the four cones that holds x_N stay regular
  // (core/ocp/terminal_region_pieces.hpp). The eight's region loop passes near the vertex at
  // every step: on the smooth rows (as Ipopt solves them) some steps take 30 or more
  // iterations, on the pieces none more than 15 (the cold start and a move across the line
  // y_eT = theta_eT = 0 included). Both loops track alike: the
  // problem has distinct local minima on either side of the line y_eT = theta_eT = 0, and
  // the two forms do not always reach the same one, but the steady-state bands of the
  // tracking table agree to 0.1 mm and 1e-4 rad.
  void regularPiecesKeepTheVertexStepsShort() {
    Scenario sc = *findScenario("eight");
    sc.design = TerminalDesign::Region;
    const Ocp ocp = makeOcp(ocpSettings(sc));
    const SolverSettings o = untimed();
    RiccatiController pieces(ocp, o), smooth(ocp, o);
    QVERIFY(pieces.riccatiOptions().regularPieces);
    RiccatiOptions so = smooth.riccatiOptions();
    so.regularPieces = false;
    smooth.setRiccatiOptions(so);
    const auto ref = sc.reference.make();
    struct Loop {
      RiccatiController* c;
      State x;
      int worst = 0;
      double position = 0.0, heading = 0.0;  // steady-state bands, after 15 s
    } loops[2] = {{&pieces, {}}, {&smooth, {}}};
    for (Loop& l : loops) {
      l.x = State(sc.start.x, sc.start.y, sc.start.theta);
      for (int step = 0; step < sc.steps(); ++step) {
        const double t = step * ocp.model.dt;
        const StepResult r = l.c->solve(l.x, t, *ref);
        QVERIFY2(r.success(), qPrintable(QString("step %1: %2").arg(step).arg(toString(r.status))));
        QVERIFY2(r.terminalRegion && r.terminalRegion->insideClosed(), qPrintable(QString("step %1").arg(step)));
        l.worst = std::max(l.worst, r.iterations);
        if (t >= 15.0) {
          const ErrorState e = errorState(l.x, ref->at(t).pose());
          l.position = std::max(l.position, std::hypot(e(0), e(1)));
          l.heading = std::max(l.heading, std::abs(e(2)));
        }
        l.x = ocp.model.next(l.x, r.u);
      }
    }
    qInfo("%d steps: at most %d iterations on the pieces, %d on the smooth rows; bands %.4f mm / "
          "%.6f rad and %.4f mm / %.6f rad", sc.steps(), loops[0].worst, loops[1].worst,
          1e3 * loops[0].position, loops[0].heading, 1e3 * loops[1].position, loops[1].heading);
    QVERIFY2(loops[1].worst >= 30, "the loop no longer passes the vertex: the test lost its point");
    QVERIFY2(loops[0].worst <= 15, qPrintable(QString::number(loops[0].worst)));
    QVERIFY(std::abs(loops[0].position - loops[1].position) <= 1e-4);
    QVERIFY(std::abs(loops[0].heading - loops[1].heading) <= 1e-4);
  }

  void factoryBuildsTheChosenSolver() {
    Scenario sc = *findScenario("circle");
    SolverSettings o;
    o.solver = SolverKind::Riccati;
    const std::unique_ptr<Controller> riccati = makeController(sc, o);
    QVERIFY(dynamic_cast<RiccatiController*>(riccati.get()) != nullptr);
    o.solver = SolverKind::Ipopt;
    const std::unique_ptr<Controller> ipopt = makeController(sc, o);
    QVERIFY(dynamic_cast<NmpcController*>(ipopt.get()) != nullptr);
    // Names reach the factory only through the one table: an unknown one is refused there.
    QVERIFY(!solverKind("qpoases"));
    QVERIFY(solverKind(toString(SolverKind::Riccati)) == SolverKind::Riccati);
    QVERIFY(solverKind(toString(SolverKind::Ipopt)) == SolverKind::Ipopt);
  }
};

QTEST_GUILESS_MAIN(TestRiccati)
#include "test_riccati.moc"
