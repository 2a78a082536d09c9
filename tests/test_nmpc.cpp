// The NMPC of core/nmpc: the stage cost's Hessian, the terminal designs'
// open-loop properties, optimality against perturbed plans, and safe failures.
#include <QtTest>
#include <map>
#include <limits>
#include <atomic>
#include <random>
#include <thread>

#include "core/control/fallback_plan.hpp"
#include "core/experiment/controller_factory.hpp"
#include "core/model/unicycle.hpp"
#include "core/nmpc/ipopt_solver.hpp"
#include "core/nmpc/nmpc_controller.hpp"
#include "core/nmpc/ocp_nlp.hpp"
#include "core/nmpc/warm_start.hpp"
#include "core/scenario/catalogue.hpp"
#include "tests/untimed.hpp"

using namespace wmr;
using wmr::testing::untimed;

namespace {

OcpSettings settingsFor(const std::string& scenario, TerminalDesign d, int N = 0) {
  Scenario s = *findScenario(scenario);
  s.design = d;
  if (N > 0) s.N = N;
  return ocpSettings(s);
}

// The cost (7) (+ (12)) of a plan rolled out from x0 with controls u, and its terminal
// error state, with the same RK4 and reference sampling as the NLP.
struct Rollout {
  double cost = 0.0;
  ErrorState xeT;
};
Rollout rollout(const OcpSettings& s, const StepResult& r, const std::vector<Control>& u) {
  Rollout out;
  State x = r.predictedStates.front();
  const Weights& w = s.weights;
  for (int k = 0; k < s.dims.N; ++k) {
    const State& xr = r.referenceStates[k];
    const ErrorState xe = errorStateUnwrapped(x, xr);
    const ErrorControl ue(-u[k](0), -u[k](1));  // parking: u_r = 0
    out.cost += s.dt * (w.q11 * xe(0) * xe(0) + w.q22 * xe(1) * xe(1) + w.q33 * xe(2) * xe(2) +
                        w.r11 * ue(0) * ue(0) + w.r22 * ue(1) * ue(1));
    x = integrateUnicycle(x, u[k], s.dt, s.substeps);
  }
  out.xeT = errorStateUnwrapped(x, r.referenceStates.back());
  if (s.design == TerminalDesign::Region) out.cost += 0.5 * out.xeT.squaredNorm();
  return out;
}

bool insideBounds(const InputBounds& b, const Control& u) { return u.allFinite() && b.contains(u); }

}  // namespace

class TestNmpc : public QObject {
  Q_OBJECT
 private slots:
  // Ipopt reads no options file of its own: an ipopt.opt in the working directory, which
  // Ipopt's default Initialize() would read and which core could not override, changes
  // nothing.
  void workingDirectoryIpoptOptIsIgnored() {
    const OcpSettings s = settingsFor("forward-90", TerminalDesign::Region);
    ParkingReference ref(Pose{2, 2, M_PI / 2});
    const auto solveHere = [&] {
      NmpcController c(s, untimed());
      return c.solve(State(0, 0, 0), 0.0, ref);
    };
    const StepResult before = solveHere();
    QVERIFY2(before.success(), before.message.c_str());
    QTemporaryDir dir;
    QFile opt(dir.filePath("ipopt.opt"));
    QVERIFY(opt.open(QIODevice::WriteOnly));
    opt.write("linear_solver mumps\nmax_iter 0\ntol 1e-1\n");
    opt.close();
    const QString cwd = QDir::currentPath();
    QVERIFY(QDir::setCurrent(dir.path()));
    const StepResult there = solveHere();
    QVERIFY(QDir::setCurrent(cwd));
    QVERIFY2(there.success(), there.message.c_str());
    QCOMPARE(there.iterations, before.iterations);
    QVERIFY((there.u - before.u).norm() == 0.0);
  }

  // A user's options file is applied over core's, and what Ipopt does not accept is refused
  // with the option named.
  void userIpoptOptionsFile() {
    const OcpSettings s = settingsFor("forward-90", TerminalDesign::Region);
    ParkingReference ref(Pose{2, 2, M_PI / 2});
    QTemporaryDir dir;
    const auto write = [&](const char* name, const char* text) {
      QFile f(dir.filePath(name));
      f.open(QIODevice::WriteOnly);
      f.write(text);
      return dir.filePath(name).toStdString();
    };
    SolverSettings o = untimed();
    o.ipopt.optionsFile = write("iter.opt", "# three iterations at most\nmax_iter 3   # per solve\n");
    {
      NmpcController c(s, o, o.ipopt);
      const StepResult r = c.solve(State(0, 0, 0), 0.0, ref);
      QCOMPARE(int(r.status), int(SolveStatus::IterationLimit));
      QCOMPARE(r.iterations, 3);
      QVERIFY(insideBounds(s.bounds, r.u));
    }
    const auto refusal = [&](const char* text) -> std::string {
      SolverSettings bad;
      bad.ipopt.optionsFile = write("bad.opt", text);
      try {
        NmpcController c(s, bad, bad.ipopt);
      } catch (const std::invalid_argument& e) {
        return e.what();
      }
      return "accepted";
    };
    const std::string unknown = refusal("tol 1e-8\nmax_itr 5\n");
    QVERIFY2(unknown.find("bad.opt:2") != std::string::npos && unknown.find("max_itr") != std::string::npos,
             unknown.c_str());
    const std::string badValue = refusal("mu_strategy sometimes\n");
    QVERIFY2(badValue.find("mu_strategy") != std::string::npos && badValue.find("sometimes") != std::string::npos,
             badValue.c_str());
    const std::string badNumber = refusal("tol fast\n");
    QVERIFY2(badNumber.find("tol") != std::string::npos, badNumber.c_str());
    const std::string negative = refusal("max_iter -4\n");
    QVERIFY2(negative.find("max_iter") != std::string::npos, negative.c_str());
    const std::string missing = refusal("print_level\n");
    QVERIFY2(missing.find("no value") != std::string::npos, missing.c_str());
    SolverSettings absent;
    absent.ipopt.optionsFile = dir.filePath("nosuch.opt").toStdString();
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, NmpcController(s, absent, absent.ipopt));
  }

  // What an options file may not set is refused when the controller is made, with the
  // option named: files and output, linear solvers this Ipopt lacks, a changed problem, a
  // stopping test that makes "solved" meaningless (docs/reliability.md).
  void refusedIpoptOptions_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("option");
    QTest::newRow("output_file") << "output_file victim.txt" << "output_file";
    QTest::newRow("file_print_level") << "file_print_level 5" << "file_print_level";
    QTest::newRow("print_level") << "print_level 12" << "print_level";
    QTest::newRow("print_user_options") << "print_user_options yes" << "print_user_options";
    QTest::newRow("option_file_name") << "option_file_name other.opt" << "option_file_name";
    QTest::newRow("ma57") << "linear_solver ma57" << "linear_solver";
    QTest::newRow("pardiso") << "linear_solver pardiso" << "linear_solver";
    QTest::newRow("ma57 option") << "ma57_pivtol 0.1" << "ma57_pivtol";
    QTest::newRow("mc19") << "linear_system_scaling mc19" << "linear_system_scaling";
    QTest::newRow("maximise") << "obj_scaling_factor -1" << "obj_scaling_factor";
    QTest::newRow("tiny scaling") << "obj_scaling_factor 1e-9" << "obj_scaling_factor";
    QTest::newRow("tol") << "tol 1e10" << "tol";
    QTest::newRow("acceptable_tol") << "acceptable_tol 1" << "acceptable_tol";
    QTest::newRow("constr_viol_tol") << "constr_viol_tol 0.5" << "constr_viol_tol";
    QTest::newRow("dual_inf_tol") << "dual_inf_tol 100" << "dual_inf_tol";
    QTest::newRow("bound_relax_factor") << "bound_relax_factor 0.1" << "bound_relax_factor";
    QTest::newRow("honor_original_bounds") << "honor_original_bounds no" << "honor_original_bounds";
    QTest::newRow("fixed_variable_treatment") << "fixed_variable_treatment relax_bounds" << "fixed_variable_treatment";
    QTest::newRow("nlp_upper_bound_inf") << "nlp_upper_bound_inf 0.1" << "nlp_upper_bound_inf";
    QTest::newRow("hessian_constant") << "hessian_constant yes" << "hessian_constant";
    QTest::newRow("mu_target") << "mu_target 0.1" << "mu_target";
    QTest::newRow("max_cpu_time") << "max_cpu_time 0.001" << "max_cpu_time";
    QTest::newRow("warm_start_init_point") << "warm_start_init_point yes" << "warm_start_init_point";
  }
  void refusedIpoptOptions() {
    QFETCH(QString, text);
    QFETCH(QString, option);
    QTemporaryDir dir;
    const QString path = dir.filePath("refused.opt");
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(("tol 1e-7\n" + text + "\n").toUtf8());
    f.close();
    SolverSettings o = untimed();
    o.solver = SolverKind::Ipopt;
    o.ipopt.optionsFile = path.toStdString();
    std::string what = "accepted";
    try {
      NmpcController c(settingsFor("forward-90", TerminalDesign::Equality), o, o.ipopt);
    } catch (const std::invalid_argument& e) {
      what = e.what();
    }
    QVERIFY2(what.find("refused.opt:2") != std::string::npos && what.find("\"" + option.toStdString() + "\" is refused") != std::string::npos,
             what.c_str());
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, nmpc::checkIpoptOptionsFile(path.toStdString()));
    QVERIFY(!QFile::exists(dir.filePath("victim.txt")));
  }

  // What a file may set still reaches Ipopt, and a log can say what it was.
  void allowedIpoptOptionsAreDescribed() {
    QTemporaryDir dir;
    const QString path = dir.filePath("ok.opt");
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("tol 1e-7  # tighter\nmax_iter 50\nlinear_solver mumps\nmu_strategy monotone\nobj_scaling_factor 2\n");
    f.close();
    QVERIFY_THROWS_NO_EXCEPTION(nmpc::checkIpoptOptionsFile(path.toStdString()));
    QCOMPARE(nmpc::ipoptOptionsContent(path.toStdString()),
             std::string("tol=1e-07; max_iter=50; linear_solver=mumps; mu_strategy=monotone; obj_scaling_factor=2"));
    QVERIFY(nmpc::ipoptOptionsContent(dir.filePath("none.opt").toStdString()).rfind("not read: ", 0) == 0);
  }

  // Whatever Ipopt throws stops at IpoptSolver::optimize: ReOptimizeTNLP with another problem
  // than the last throws INVALID_WARMSTART (as it did, uncaught, after a first solve that could
  // not load MA57), which is no std::exception. The solve fails with Ipopt's message, and
  // the next one builds Ipopt's algorithm again and solves.
  void ipoptExceptionsFailTheSolve() {
    const Scenario sc = *findScenario("forward-90");
    const Ocp ocp = makeOcp(ocpSettings(sc));
    SolverSettings o = untimed();
    o.solver = SolverKind::Ipopt;
    o.ipopt.linearSolver = "mumps";  // Ipopt's own route on either version
    nmpc::IpoptSolver solver(o, o.ipopt);
    solver.set(nmpc::startOptions(false));
    std::vector<ReferenceSample> refs(ocp.dims.N + 1);
    const State x0(sc.start.x, sc.start.y, sc.start.theta);
    sampleHorizon(*sc.reference.make(), 0.0, ocp.model.dt, x0, refs);
    const auto problem = [&] {
      Ipopt::SmartPtr<nmpc::OcpNlp> nlp = new nmpc::OcpNlp(ocp);
      nlp->setProblem(x0, refs);
      nlp->setStart(nmpc::coldStart(ocp, x0, refs));
      return nlp;
    };
    const Ipopt::SmartPtr<nmpc::OcpNlp> first = problem(), other = problem();
    QCOMPARE(int(solver.optimize(first, true)), int(Ipopt::Solve_Succeeded));
    QVERIFY(solver.error().empty());
    Ipopt::ApplicationReturnStatus st = Ipopt::Solve_Succeeded;
    QVERIFY_THROWS_NO_EXCEPTION(st = solver.optimize(other, false));
    // Ipopt 3.11 throws INVALID_WARMSTART here (measured); should another version accept the
    // re-solve instead, nothing may escape either way, and a throw must read as a failure.
    if (!solver.error().empty() || st != Ipopt::Solve_Succeeded) {
      QCOMPARE(int(st), int(Ipopt::Unrecoverable_Exception));
      QVERIFY2(solver.error().find("Ipopt threw") != std::string::npos &&
                   solver.error().find("ReOptimizeTNLP") != std::string::npos,
               solver.error().c_str());
    }
    QCOMPARE(int(solver.optimize(other, false)), int(Ipopt::Solve_Succeeded));
    QVERIFY(solver.error().empty());
  }

  // The shifted plan (the warm start): every block one interval to the left, and the
  // appended interval from the old terminal state. N = 1 has no x_{N-1} in z (it is x_0):
  // the old terminal state must come from the plan as it was, never from z[-3..-1].
  void warmStartShiftsThePlan_data() {
    QTest::addColumn<int>("N");
    QTest::newRow("N=1") << 1;
    QTest::newRow("N=2") << 2;
    QTest::newRow("N=30") << 30;
  }
  void warmStartShiftsThePlan() {
    QFETCH(int, N);
    const OcpSettings s = settingsFor("forward-90", TerminalDesign::Region, N);
    const Ocp ocp = makeOcp(s);
    const Layout L = ocp.layout();
    std::mt19937 rng(2);
    std::uniform_real_distribution<double> d(-0.5, 0.5);
    nmpc::PrimalDual prev;
    for (int i = 0; i < L.variables(); ++i) prev.z.push_back(d(rng));
    std::vector<ReferenceSample> refs(N + 1, ReferenceSample{2, 2, M_PI / 2, 0.1, 0.2});
    const nmpc::PrimalDual p = nmpc::shifted(ocp, prev, refs);
    QCOMPARE(int(p.z.size()), L.variables());
    for (int k = 0; k + 1 < N; ++k)
      for (int i = 0; i < 2; ++i) QCOMPARE(p.z[L.u(k) + i], prev.z[L.u(k + 1) + i]);
    for (int k = 1; k < N; ++k)
      for (int i = 0; i < 3; ++i) QCOMPARE(p.z[L.x(k) + i], prev.z[L.x(k + 1) + i]);
    const State xOld(prev.z[L.x(N)], prev.z[L.x(N) + 1], prev.z[L.x(N) + 2]);
    const Control u(p.z[L.u(N - 1)], p.z[L.u(N - 1) + 1]);
    QCOMPARE(u, s.bounds.clamp(Control(0.1, 0.2)));
    const State xN = integrateUnicycle(xOld, u, s.dt, s.substeps);
    for (int i = 0; i < 3; ++i) QCOMPARE(p.z[L.x(N) + i], xN(i));
  }

  // N = 1 is a valid horizon: the warm-started loop on the eight solves every step.
  void horizonOfOneStepRunsClean() {
    const Scenario sc = *findScenario("eight");
    const auto ref = sc.reference.make();
    for (TerminalDesign d : {TerminalDesign::Region, TerminalDesign::None}) {
      const OcpSettings s = settingsFor(sc.name, d, 1);
      SolverSettings o = untimed();
      NmpcController c(s, o, o.ipopt);
      State x = sc.start.vector();
      for (int k = 0; k < 60; ++k) {
        const StepResult r = c.solve(x, k * s.dt, *ref);
        QVERIFY2(r.success(), qPrintable(QString("step %1: %2").arg(k).arg(r.message.c_str())));
        QVERIFY(insideBounds(s.bounds, r.u));
        x = integrateUnicycle(x, r.u, s.dt, s.substeps);
      }
    }
  }

  void equalityMeetsTerminalConstraint() {
    const OcpSettings s = settingsFor("forward-90", TerminalDesign::Equality);
    NmpcController c(s, untimed());
    ParkingReference ref(Pose{2, 2, M_PI / 2});
    const StepResult r = c.solve(State(0, 0, 0), 0.0, ref);
    QVERIFY2(r.success(), r.message.c_str());
    QCOMPARE(int(r.predictedStates.size()), s.dims.N + 1);
    QCOMPARE(int(r.predictedControls.size()), s.dims.N);
    QVERIFY2(r.predictedErrors.back().norm() < 1e-6,
             qPrintable(QString("|x_e(T)| = %1").arg(r.predictedErrors.back().norm())));
    QVERIFY(r.constraintViolation < 1e-6);
    QVERIFY(insideBounds(s.bounds, r.u));
    for (const Control& u : r.predictedControls) QVERIFY(s.bounds.contains(u, 1e-7));
  }

  void regionMeetsRegion18AndIsOptimal() {
    const OcpSettings s = settingsFor("forward-90", TerminalDesign::Region);
    NmpcController c(s, untimed());
    ParkingReference ref(Pose{2, 2, M_PI / 2});
    const StepResult r = c.solve(State(0, 0, 0), 0.0, ref);
    QVERIFY2(r.success(), r.message.c_str());
    QVERIFY(r.terminalRegion && r.cost);
    QVERIFY(r.terminalRegion->xDominance >= -1e-6);
    QVERIFY(r.terminalRegion->signProduct <= 1e-6);
    QVERIFY(r.terminalRegion->insideClosed());

    // The rolled-out plan reproduces the NLP's cost; no feasible perturbation beats it.
    const Rollout best = rollout(s, r, r.predictedControls);
    QVERIFY2(std::abs(best.cost - *r.cost) < 1e-6 * std::max(1.0, *r.cost),
             qPrintable(QString("%1 vs %2").arg(best.cost).arg(*r.cost)));
    std::mt19937 rng(5);
    std::normal_distribution<double> n(0.0, 1.0);
    int feasible = 0;
    for (int trial = 0; trial < 400; ++trial) {
      const double scale = trial < 200 ? 0.01 : 0.05;
      std::vector<Control> u = r.predictedControls;
      for (Control& uk : u) uk = s.bounds.clamp(uk + scale * Control(n(rng), n(rng)));
      const Rollout p = rollout(s, r, u);
      const RegionMembership m = terminalRegionMembership(p.xeT);
      if (!m.insideClosed()) continue;
      ++feasible;
      QVERIFY2(p.cost >= *r.cost - 1e-7,
               qPrintable(QString("perturbed plan %1 < optimum %2").arg(p.cost).arg(*r.cost)));
    }
    QVERIFY2(feasible >= 20, qPrintable(QString("only %1 feasible perturbations").arg(feasible)));
  }

  void noneDesignIsOptimal() {
    const OcpSettings s = settingsFor("forward-0", TerminalDesign::None);
    NmpcController c(s, untimed());
    ParkingReference ref(Pose{2, 2, 0});
    const StepResult r = c.solve(State(0, 0, 0), 0.0, ref);
    QVERIFY2(r.success(), r.message.c_str());
    std::mt19937 rng(9);
    std::normal_distribution<double> n(0.0, 0.02);
    for (int trial = 0; trial < 100; ++trial) {
      std::vector<Control> u = r.predictedControls;
      for (Control& uk : u) uk = s.bounds.clamp(uk + Control(n(rng), n(rng)));
      QVERIFY(rollout(s, r, u).cost >= *r.cost - 1e-7);
    }
  }

  // A horizon of 0.9 s cannot reach a goal 2.8 m away: the terminal equality is
  // infeasible. The controller says so and stops.
  void infeasibleProblemFallsBackToStop() {
    const OcpSettings s = settingsFor("forward-90", TerminalDesign::Equality, 3);
    NmpcController c(s, untimed());
    ParkingReference ref(Pose{2, 2, M_PI / 2});
    const StepResult r = c.solve(State(0, 0, 0), 0.0, ref);
    QVERIFY(!r.success());
    // Ipopt proves infeasibility only locally, and how it gives up depends on its version and
    // linear solver: it converges to a point of local infeasibility (Infeasible), its
    // restoration phase fails (NumericalError), or its iterations run out first
    // (IterationLimit). Each is a right answer; what must hold is the stop, and a message
    // that says which of them it was.
    const std::map<SolveStatus, std::string> says{
        {SolveStatus::Infeasible, "Ipopt: converged to a point of local infeasibility"},
        {SolveStatus::IterationLimit, "Ipopt: maximum number of iterations exceeded"},
        {SolveStatus::NumericalError, "Ipopt: "}};
    QVERIFY2(says.count(r.status) == 1, toString(r.status));
    QVERIFY2(r.message.find(says.at(r.status)) != std::string::npos,
             qPrintable(QString("%1: %2").arg(toString(r.status), QString::fromStdString(r.message))));
    qInfo("status %s: %s", toString(r.status), r.message.c_str());
    QCOMPARE(int(r.fallback), int(StepResult::Fallback::Stop));
    QVERIFY(insideBounds(s.bounds, r.u));
    QCOMPARE(r.u, Control(0, 0));
    QVERIFY(!r.message.empty());
  }

  // After a good plan, a failed solve applies the plan's next control.
  void failureFallsBackToPreviousPlan() {
    const OcpSettings s = settingsFor("forward-90", TerminalDesign::Equality, 10);
    NmpcController c(s, untimed());
    ParkingReference ref(Pose{2, 2, M_PI / 2});
    const StepResult first = c.solve(State(1.0, 1.2, 0.8), 0.0, ref);
    QVERIFY2(first.success(), first.message.c_str());
    // The robot "jumps" far away: the 3 s horizon cannot reach the goal any more.
    const StepResult second = c.solve(State(-6, -6, 0), 0.3, ref);
    QVERIFY(!second.success());
    QCOMPARE(int(second.fallback), int(StepResult::Fallback::PreviousPlan));
    QVERIFY((second.u - s.bounds.clamp(first.predictedControls[1])).norm() < 1e-12);
    QVERIFY(insideBounds(s.bounds, second.u));
  }

  void invalidInputIsRefused() {
    OcpSettings s = settingsFor("forward-90", TerminalDesign::Region, 10);
    ParkingReference ref(Pose{2, 2, M_PI / 2});
    {
      NmpcController c(s, untimed());
      const double nan = std::numeric_limits<double>::quiet_NaN();
      const StepResult r = c.solve(State(nan, 0, 0), 0.0, ref);
      QCOMPARE(int(r.status), int(SolveStatus::InvalidProblem));
      QCOMPARE(r.u, Control(0, 0));
    }
    s.weights.r22 = -1.0;
    NmpcController c(s, untimed());
    const StepResult r = c.solve(State(0, 0, 0), 0.0, ref);
    QCOMPARE(int(r.status), int(SolveStatus::InvalidProblem));
    QVERIFY(QString::fromStdString(r.message).contains("weights"));
    QVERIFY(insideBounds(s.bounds, r.u));
    OcpSettings none = settingsFor("forward-90", TerminalDesign::None);
    none.dims.N = 0;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, NmpcController{none});
  }

  // The time limit stops a solve and the step still returns a safe control.
  void timeLimitIsHonoured() {
    const OcpSettings s = settingsFor("parallel-0", TerminalDesign::Equality, 120);
    SolverSettings o;
    o.timeLimit = 1e-4;
    NmpcController c(s, o, o.ipopt);
    ParkingReference ref(Pose{0, 2, 0});
    for (int i = 0; i < 3; ++i) {  // Ipopt 3.11's own limit would stay tripped after one hit
      const StepResult r = c.solve(State(0, 0, 0), 0.0, ref);
      QCOMPARE(int(r.status), int(SolveStatus::TimeLimit));
      QVERIFY(insideBounds(s.bounds, r.u));
      QVERIFY(r.solveMs < 1000.0);
    }
  }

  // Two controllers solving at once on two threads must both succeed (the GUI's compare
  // mode does exactly this): MUMPS, not reentrant, behind a lock; ldl in parallel.
  void concurrentControllers_data() {
    QTest::addColumn<QString>("linearSolver");
    QTest::newRow("ldl") << "ldl";
    QTest::newRow("mumps") << "mumps";
  }
  void concurrentControllers() {
    QFETCH(QString, linearSolver);
    SolverSettings o = untimed();
    o.ipopt.linearSolver = linearSolver.toStdString();
    ParkingReference ref(Pose{2, 2, M_PI / 2});
    std::atomic<int> solved{0};
    const auto work = [&](TerminalDesign d) {
      NmpcController c(settingsFor("forward-90", d), o, o.ipopt);
      State x(0, 0, 0);
      for (int k = 0; k < 15; ++k) {
        const StepResult r = c.solve(x, 0.3 * k, ref);
        if (r.success()) ++solved;
        x = integrateUnicycle(x, r.u, 0.3, 4);
      }
    };
    std::thread a(work, TerminalDesign::Equality), b(work, TerminalDesign::Region);
    a.join();
    b.join();
    QCOMPARE(solved.load(), 30);
  }

  // Reentrancy in earnest: three closed loops on three threads at once give exactly the
  // controls they give one after the other (ldl keeps no state outside Ipopt's arrays but
  // per-thread caches, and Ipopt's own counter is per thread).
  void parallelLoopsMatchSequentialOnes() {
    struct Case {
      const char* scenario;
      TerminalDesign design;
    };
    const std::vector<Case> cases{{"eight", TerminalDesign::Region},
                                  {"forward-90", TerminalDesign::Equality},
                                  {"circle", TerminalDesign::None}};
    const auto loop = [](const Case& c) {
      const Scenario sc = *findScenario(c.scenario);
      const auto ref = sc.reference.make();
      const OcpSettings s = settingsFor(sc.name, c.design);
      NmpcController ctl(s, untimed());
      State x = sc.start.vector();
      std::vector<Control> us;
      for (int k = 0; k < 40; ++k) {
        const StepResult r = ctl.solve(x, k * s.dt, *ref);
        us.push_back(r.u);
        x = integrateUnicycle(x, r.u, s.dt, s.substeps);
      }
      return us;
    };
    std::vector<std::vector<Control>> sequential, parallel(cases.size());
    for (const Case& c : cases) sequential.push_back(loop(c));
    std::vector<std::thread> threads;
    for (size_t i = 0; i < cases.size(); ++i)
      threads.emplace_back([&, i] { parallel[i] = loop(cases[i]); });
    for (auto& t : threads) t.join();
    for (size_t i = 0; i < cases.size(); ++i) {
      QCOMPARE(parallel[i].size(), sequential[i].size());
      for (size_t k = 0; k < sequential[i].size(); ++k)
        QVERIFY2(parallel[i][k] == sequential[i][k],
                 qPrintable(QString("%1, step %2").arg(cases[i].scenario).arg(k)));
    }
  }

  // The stage-ordered LDL^T and MUMPS solve the same KKT systems: the same plans, step
  // after step, and iteration counts within one of each other, on parking and tracking, on
  // either Ipopt version (rounding differs between the two factorisations, so an exact
  // count would test luck). No wall-clock limit: this is a test of mathematics.
  void linearSolversAgree_data() {
    QTest::addColumn<QString>("scenario");
    QTest::addColumn<QString>("design");
    QTest::newRow("forward-90/equality") << "forward-90" << "equality";
    QTest::newRow("parallel-0/region") << "parallel-0" << "region";
    QTest::newRow("eight/region") << "eight" << "region";
    QTest::newRow("eight/equality") << "eight" << "equality";  // x_N without curvature
    QTest::newRow("circle/none") << "circle" << "none";
  }
  void linearSolversAgree() {
    QFETCH(QString, scenario);
    QFETCH(QString, design);
    const Scenario sc = *findScenario(scenario.toStdString());
    const auto ref = sc.reference.make();
    const OcpSettings s = settingsFor(sc.name, *parseTerminalDesign(design.toStdString()));
    SolverSettings withLdl = untimed(), withMumps = untimed();
    withMumps.ipopt.linearSolver = "mumps";
    NmpcController ldl(s, withLdl, withLdl.ipopt), mumps(s, withMumps, withMumps.ipopt);
    QCOMPARE(ldl.ipoptSettings().linearSolver, std::string("ldl"));  // the default
    State x = sc.start.vector();
    int ldlIterations = 0, mumpsIterations = 0;
    const int steps = 25;
    for (int k = 0; k < steps; ++k) {
      const StepResult a = ldl.solve(x, k * s.dt, *ref), b = mumps.solve(x, k * s.dt, *ref);
      QVERIFY2(a.success() && b.success(), (a.message + " / " + b.message).c_str());
      QVERIFY2((a.u - b.u).norm() < 1e-6,
               qPrintable(QString("step %1: |u_ldl - u_mumps| = %2").arg(k).arg((a.u - b.u).norm())));
      QVERIFY(std::abs(*a.cost - *b.cost) <= 1e-6 * std::max(1.0, std::abs(*b.cost)));
      QVERIFY2(std::abs(a.iterations - b.iterations) <= 1,
               qPrintable(QString("step %1: %2 vs %3 iterations").arg(k).arg(a.iterations).arg(b.iterations)));
      ldlIterations += a.iterations, mumpsIterations += b.iterations;
      x = integrateUnicycle(x, a.u, s.dt, s.substeps);
    }
    QVERIFY2(std::abs(ldlIterations - mumpsIterations) <= std::max(2, mumpsIterations / 20),
             qPrintable(QString("%1 vs %2 iterations in all").arg(ldlIterations).arg(mumpsIterations)));
  }

  void unknownLinearSolverIsRefused() {
    SolverSettings o;
    o.ipopt.linearSolver = "ma57";
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             NmpcController(settingsFor("forward-90", TerminalDesign::Equality), o, o.ipopt));
  }

  // Tracking: the reference heading is unwrapped to the robot's, so a robot that has
  // turned many times still sees a small theta_e.
  void horizonHeadingIsUnwrapped() {
    const Scenario sc = *findScenario("circle");
    const auto ref = sc.reference.make();
    NmpcController c(ocpSettings(sc), untimed());
    const ReferenceSample r0 = ref->at(10.0);
    const StepResult r = c.solve(State(r0.x, r0.y, r0.theta + 4 * M_PI), 10.0, *ref);
    QVERIFY2(r.success(), r.message.c_str());
    for (const ErrorState& e : r.predictedErrors) QVERIFY(std::abs(e(2)) < 0.5);
  }
};

QTEST_GUILESS_MAIN(TestNmpc)
#include "test_nmpc.moc"
