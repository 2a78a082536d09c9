// Every case the product offers, generated rather than hand-picked: each catalogue scenario
// under each terminal design, closed loop on the ideal simulator, every step re-solved by
// every other KKT solver from the same measured state. Each successful step must show its
// design's mathematics: a dynamically consistent plan, the terminal equality (8)-(9) met, the
// predicted terminal state inside region (18); and every KKT solver must find the same plan.
#include <QtTest>

#include <cmath>
#include <memory>

#include "core/experiment/controller_factory.hpp"
#include "core/experiment/runner.hpp"
#include "core/model/unicycle.hpp"
#include "core/settings/solver_settings.hpp"
#include "core/scenario/catalogue.hpp"
#include "core/simulation/simulator.hpp"
#include "tests/untimed.hpp"

using namespace wmr;
using wmr::testing::untimed;
using wmr::testing::untimedRun;

namespace {

constexpr TerminalDesign kDesigns[] = {TerminalDesign::Equality, TerminalDesign::Region,
                                       TerminalDesign::None};

QString describeStep(const StepRecord& r) {
  return QString("step %1 (t = %2 s): %3").arg(r.k).arg(r.t).arg(toString(r.solve.status));
}

}  // namespace

class TestCatalogueMatrix : public QObject {
  Q_OBJECT
 private slots:
  void designMathematicsAndSolversAgree_data() {
    QTest::addColumn<QString>("scenario");
    QTest::addColumn<int>("design");
    for (const Scenario& s : paperScenarios())
      for (TerminalDesign d : kDesigns)
        QTest::newRow(qPrintable(QString("%1/%2").arg(QString::fromStdString(s.name),
                                                    QString::fromUtf8(toString(d).data()))))
            << QString::fromStdString(s.name) << d.index();
  }

  void designMathematicsAndSolversAgree() {
    QFETCH(QString, scenario);
    QFETCH(int, design);
    Scenario sc = *findScenario(scenario.toStdString());
    sc.design = TerminalDesign::at(design);
    const std::string reference{kLinearSolvers.front()};

    // The closed loop on the default KKT solver.
    Simulator plant;
    RunSettings settings = untimedRun(sc);
    settings.solver.ipopt.linearSolver = reference;
    ClosedLoopRunner runner(settings, plant);
    const RunOutcome out = runner.run();
    QCOMPARE(int(out.end), int(RunEnd::Completed));
    QCOMPARE(out.steps, sc.steps());

    // Every other KKT solver, fed the same measurements in the same order (so that its warm
    // starts follow the same history).
    const auto ref = sc.reference.make();
    std::vector<std::unique_ptr<Controller>> others;
    for (std::string_view name : kLinearSolvers)
      if (name != reference) {
        SolverSettings o = untimed();
        o.ipopt.linearSolver = std::string(name);
        others.push_back(makeController(sc, o));
      }

    int solved = 0, disagreements = 0;
    bool sameHistory = true;
    for (const StepRecord& r : runner.records()) {
      const StepResult& s = r.solve;
      QVERIFY2(r.u.allFinite() && sc.bounds.contains(r.u), qPrintable(describeStep(r)));
      for (const auto& other : others) {
        if (!sameHistory) break;
        const StepResult o = other->solve(r.x, r.t, *ref);
        if (o.success() != s.success()) {
          // At the vertex of cone (18) the constraint qualification fails and Ipopt's
          // convergence depends on the pivots of the KKT solver (docs/performance.md).
          qInfo("%s: the other KKT solver %s after %d iterations (%d)",
                qPrintable(describeStep(r)), toString(o.status), o.iterations, s.iterations);
          ++disagreements;
          sameHistory = false;  // its warm starts now follow another history: stop comparing
          continue;
        }
        if (!s.success()) continue;
        QVERIFY2((o.u - s.u).norm() < 1e-6,
                 qPrintable(describeStep(r) + QString(": |du| = %1").arg((o.u - s.u).norm())));
        QVERIFY2(std::abs(*o.cost - *s.cost) <= 1e-6 * std::max(1.0, std::abs(*s.cost)),
                 qPrintable(describeStep(r) + QString(": cost %1 vs %2").arg(*o.cost).arg(*s.cost)));
      }
      if (!s.success()) continue;
      ++solved;
      // The plan obeys the model: x_{k+1} = F(x_k, u_k) (the continuity rows).
      QVERIFY2(s.constraintViolation < 1e-6,
               qPrintable(describeStep(r) + QString(": violation %1").arg(s.constraintViolation)));
      for (int k = 0; k < sc.N; ++k) {
        const State next = integrateUnicycle(s.predictedStates[k], s.predictedControls[k], sc.dt);
        QVERIFY2((next - s.predictedStates[k + 1]).lpNorm<Eigen::Infinity>() < 1e-6,
                 qPrintable(describeStep(r)));
        // (21) along the plan, to Ipopt's bound relaxation (bound_relax_factor 1e-8): the
        // applied control is clamped exactly.
        QVERIFY(sc.bounds.contains(s.predictedControls[k], 1e-7));
      }
      const ErrorState& eT = s.predictedErrors.back();
      if (sc.design == TerminalDesign::Equality)  // (8)-(9)
        QVERIFY2(eT.norm() < 1e-6, qPrintable(describeStep(r) + QString(": |x_e(T)| = %1").arg(eT.norm())));
      if (sc.design == TerminalDesign::Region) {  // (18), closed, as the NLP's two rows
        const double h1 = eT(0) * eT(0) - eT(1) * eT(1), h2 = eT(1) * eT(2);
        QVERIFY2(h1 >= -1e-6 && h2 <= 1e-6,
                 qPrintable(describeStep(r) + QString(": x_eT^2 - y_eT^2 = %1, y_eT theta_eT = %2")
                                                  .arg(h1).arg(h2)));
      }
    }
    // The equality design and the baseline solve every step of the paper's experiments. The
    // region design's cone (18) has a vertex where the constraint qualification fails; Ipopt
    // then fails a few steps (parallel-270: 3 of 100, carried by the previous plan), and the
    // structured solver is to remove them (docs/performance.md).
    if (sc.design == TerminalDesign::Region) {
      if (solved < out.steps) qInfo("%d of %d steps failed", out.steps - solved, out.steps);
      QVERIFY2(out.steps - solved <= out.steps / 20, qPrintable(QString::number(out.steps - solved)));
    } else {
      QCOMPARE(solved, out.steps);
    }
    // Only there may one KKT solver converge where another fails.
    QVERIFY(disagreements == 0 || sc.design == TerminalDesign::Region);
  }
};

QTEST_GUILESS_MAIN(TestCatalogueMatrix)
#include "test_catalogue_matrix.moc"
