// The optimal control problem as data (core/ocp): the layout derived from the dims, a
// terminal design added as one class, and Jacobian patterns that cannot drift from their
// values.
#include <QtTest>

#include <Eigen/Dense>

#include <random>
#include <set>

#include "core/experiment/controller_factory.hpp"
#include "core/ocp/terminal_designs.hpp"
#include "core/settings/parameter.hpp"
#include "core/model/unicycle.hpp"
#include "core/nmpc/nmpc_controller.hpp"
#include "core/nmpc/ocp_nlp.hpp"
#include "core/ocp/terminal_region.hpp"
#include "core/ocp/terminal_region_pieces.hpp"
#include "core/scenario/catalogue.hpp"
#include "core/simulation/simulator.hpp"
#include "core/util/dual.hpp"
#include "tests/terminal_penalty.hpp"
#include "tests/untimed.hpp"

using namespace wmr;
using wmr::testing::untimed;

namespace {

// A row whose Jacobian leaves out entries that happen to be zero: its pattern (taken at one
// point) and its values (at another) disagree. The NLP must refuse it, not mis-assign values.
class DriftingRow final : public TerminalIngredient {
 public:
  int rows() const override { return 1; }
  void bounds(double* lo, double* hi) const override { lo[0] = -kNoBound, hi[0] = kNoBound; }
  void constraints(const State& x, const ReferenceSample&, double* h) const override {
    h[0] = x(0) * x(1);
  }
  void jacobian(const State& x, const ReferenceSample&, int row0, int col0,
                TripletSink& out) const override {
    if (x(1) != 0.0) out.add(row0, col0, x(1));
    if (x(0) != 0.0) out.add(row0, col0 + 1, x(0));
  }
};

// The closed loop of a controller on the ideal simulator; the final error state (3).
ErrorState finalError(Controller& c, const Scenario& sc) {
  Simulator plant;
  const auto ref = sc.reference.make();
  Measurement m = plant.reset(sc.start);
  for (int k = 0; k < sc.steps(); ++k) m = plant.step(c.solve(m.x, k * sc.dt, *ref).u, sc.dt);
  return errorState(m.x, ref->at(sc.steps() * sc.dt).pose());
}

}  // namespace

class TestOcpAsData : public QObject {
  Q_OBJECT
 private slots:
  // Every decision variable has exactly one owner (a u_k or an x_k), every constraint row
  // one interval or terminal row, for any N and design.
  void layoutCoversTheVectorsOnce_data() {
    QTest::addColumn<int>("N");
    QTest::addColumn<int>("design");
    for (int N : {1, 2, 30})
      for (TerminalDesign d : {TerminalDesign::Equality, TerminalDesign::Region, TerminalDesign::None})
        QTest::newRow(qPrintable(QString("N=%1/%2").arg(N).arg(toString(d).data()))) << N << d.index();
  }
  void layoutCoversTheVectorsOnce() {
    QFETCH(int, N);
    QFETCH(int, design);
    OcpSettings s;
    s.dims.N = N;
    s.design = TerminalDesign::at(design);
    const Ocp ocp = makeOcp(s);
    const Layout L = ocp.layout();
    std::multiset<int> owned;
    for (int k = 0; k < N; ++k)
      for (int i = 0; i < Layout::nu; ++i) owned.insert(L.u(k) + i);
    for (int k = 1; k <= N; ++k)
      for (int i = 0; i < Layout::nx; ++i) owned.insert(L.x(k) + i);
    QCOMPARE(int(owned.size()), L.variables());
    QCOMPARE(int(std::set<int>(owned.begin(), owned.end()).size()), L.variables());
    QCOMPARE(*owned.begin(), 0);
    QCOMPARE(*owned.rbegin(), L.variables() - 1);
    QCOMPARE(L.constraints(), Layout::nx * N + ocp.terminal->rows());
    QCOMPARE(L.terminalRow(0), L.continuityRow(N - 1) + Layout::nx);
    // What Ipopt is told agrees with the layout.
    Ipopt::SmartPtr<nmpc::OcpNlp> nlp = new nmpc::OcpNlp(ocp);
    Ipopt::Index n, m, nnzJ, nnzH;
    Ipopt::TNLP::IndexStyleEnum style;
    nlp->get_nlp_info(n, m, nnzJ, nnzH, style);
    QCOMPARE(int(n), L.variables());
    QCOMPARE(int(m), L.constraints());
  }

  // A fourth terminal design is one class: the controller, the warm start, the fallback and
  // the Ipopt problem take it unchanged, and it does what its mathematics says. A strong
  // terminal penalty pulls the end of the horizon to the goal, so forward-90 parks far
  // closer than with no terminal ingredient at all.
  // The region (18) is the union of its four polyhedral pieces: a terminal error state meets
  // the smooth rows exactly when it meets every row of some piece, and the piece that
  // regionPieceOf() names holds it. Each piece's Jacobian has full rank 3, also at the
  // vertex, where the smooth rows' vanishes.
  void regionIsTheUnionOfItsPieces() {
    const ReferenceSample r{0.5, -1.0, 0.3};
    const TerminalRegion smooth;
    TerminalRegionPieces pieces;
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> d(-0.3, 0.3);
    int inside = 0;
    for (int trial = 0; trial < 4000; ++trial) {
      // Every fourth sample on a face (y_e = 0 or theta_e = 0, |x_e| = |y_e|), where the
      // pieces meet and rounding decides the side.
      double xe = d(rng), ye = d(rng), the = d(rng);
      if (trial % 4 == 1) ye = 0.0;
      if (trial % 4 == 2) the = 0.0;
      if (trial % 4 == 3) xe = (xe < 0 ? -1 : 1) * std::abs(ye);
      // The robot's pose whose error state (3) is (xe, ye, the) from r.
      const double th = r.theta - the, c = std::cos(th), sn = std::sin(th);
      const State x(r.x - (c * xe - sn * ye), r.y - (sn * xe + c * ye), th);
      double h[2];
      smooth.constraints(x, r, h);
      const bool inRegion = h[0] >= -1e-12 && h[1] <= 1e-12;
      inside += inRegion;
      bool inSomePiece = false;
      for (int p = 0; p < pieces.pieces(); ++p) {
        pieces.setPiece(p);
        double g[3];
        pieces.constraints(x, r, g);
        inSomePiece = inSomePiece || (g[0] >= -1e-12 && g[1] >= -1e-12 && g[2] >= -1e-12);
      }
      QVERIFY2(inRegion == inSomePiece, qPrintable(QString("e = (%1, %2, %3)").arg(xe).arg(ye).arg(the)));
      if (!inRegion) continue;
      pieces.setPiece(pieces.pieceOf(x, r));
      QCOMPARE(pieces.piece(), regionPieceOf(xe, ye, the).index());
      double g[3];
      pieces.constraints(x, r, g);
      QVERIFY2(g[0] >= -1e-12 && g[1] >= -1e-12 && g[2] >= -1e-12,
               qPrintable(QString("e = (%1, %2, %3)").arg(xe).arg(ye).arg(the)));
    }
    QVERIFY(inside > 500 && inside < 3500);  // both sides sampled
    // At the vertex: the pieces' rows have independent gradients, the smooth rows none.
    const State vertex(r.x, r.y, r.theta);
    for (int p = 0; p < pieces.pieces(); ++p) {
      pieces.setPiece(p);
      std::vector<int> row, col;
      TripletSink pattern = TripletSink::pattern(row, col);
      pieces.jacobian(vertex, r, 0, 0, pattern);
      std::vector<double> v(row.size());
      TripletSink values = TripletSink::values(row, col, v.data(), int(v.size()));
      pieces.jacobian(vertex, r, 0, 0, values);
      Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
      for (std::size_t i = 0; i < v.size(); ++i) J(row[i], col[i]) += v[i];
      QVERIFY2(std::abs(J.determinant()) > 0.5, qPrintable(QString::number(J.determinant())));
    }
    double h[2];
    smooth.constraints(vertex, r, h);
    QCOMPARE(h[0], 0.0);
  }

  // The fourth design is a registered one (tests/terminal_penalty.cpp): chosen by its name
  // and built with its parameter like the paper's, on both solvers.
  void fourthDesignIsOneClass_data() {
    QTest::addColumn<QString>("solver");
    QTest::newRow("ipopt") << "ipopt";
    QTest::newRow("riccati") << "riccati";
  }
  void fourthDesignIsOneClass() {
    QFETCH(QString, solver);
    const TerminalDesign penalty = wmr::test::terminalPenalty();
    QVERIFY(parseTerminalDesign("penalty") == penalty);
    Scenario sc = *findScenario("forward-90");
    sc.design = penalty;
    sc.extra["penalty_p"] = 200.0;
    const Ocp ocp = makeOcp(ocpSettings(sc));
    QVERIFY(ocp.design == penalty);
    QCOMPARE(ocp.terminal->rows(), 0);
    QVERIFY(ocp.terminal->curved());
    SolverSettings settings = untimed();
    settings.solver = *solverKind(solver.toStdString());
    const auto withPenalty = makeController(sc, settings);
    QVERIFY2(QString::fromStdString(withPenalty->describe()).contains("terminal penalty"), withPenalty->describe().c_str());
    sc.design = TerminalDesign::None;
    const auto without = makeController(sc, settings);
    const ErrorState ep = finalError(*withPenalty, sc), en = finalError(*without, sc);
    const double dp = std::hypot(ep(0), ep(1)), dn = std::hypot(en(0), en(1));
    qInfo("final position error: penalty %.4f m, none %.4f m", dp, dn);
    QVERIFY2(dp < 0.25 * dn, qPrintable(QString("penalty %1 m, none %2 m").arg(dp).arg(dn)));
  }

  // Its weight is its parameter: a larger P pulls x_e(T) nearer the goal within the horizon.
  void theDesignsParameterReachesItsIngredient() {
    const ReferenceSample r{1.0, 2.0, 0.5};
    const State x(1.5, 1.0, 0.0);
    const auto weak = makeTerminalIngredient(wmr::test::terminalPenalty(), {{"penalty_p", 1.0}});
    const auto strong = makeTerminalIngredient(wmr::test::terminalPenalty(), {{"penalty_p", 4.0}});
    QVERIFY(weak->cost(x, r) > 0.0);
    QCOMPARE(strong->cost(x, r), 4.0 * weak->cost(x, r));
    // A value the run leaves out is the row's initial one.
    const auto initial = makeTerminalIngredient(wmr::test::terminalPenalty());
    QCOMPARE(initial->cost(x, r), settings::parameter("penalty_p").initial * weak->cost(x, r));
  }

  void registeringRefusesWhatIsNoDesign() {
    const auto make = [](const ParameterValues&) { return std::make_shared<NoTerminal>(); };
    for (const char* name : {"penalty", "equality", "compare", "Big", "", "a-b"}) {
      bool refused = false;
      try {
        registerTerminalDesign({name, "", "", ""}, make);
      } catch (const std::invalid_argument& e) {
        refused = true;
        qInfo("%s: %s", name, e.what());
      }
      QVERIFY2(refused, name);
    }
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, registerTerminalDesign({"nofactory", "", "", ""}, {}));
    QVERIFY(!parseTerminalDesign("nofactory"));
    QCOMPARE(toString(terminalDesigns().back()), std::string_view("penalty"));
  }

  void patternAndValuesCannotDrift() {
    OcpSettings s;
    s.dims.N = 3;
    Ocp ocp = makeOcp(s);
    ocp.terminal = std::make_shared<DriftingRow>();
    Ipopt::SmartPtr<nmpc::OcpNlp> nlp = new nmpc::OcpNlp(ocp);
    Ipopt::Index n, m, nnzJ, nnzH;
    Ipopt::TNLP::IndexStyleEnum style;
    nlp->get_nlp_info(n, m, nnzJ, nnzH, style);
    std::vector<double> z(n, 0.5), values(nnzJ + 2);
    QVERIFY(!nlp->eval_jac_g(n, z.data(), true, m, nnzJ, nullptr, nullptr, values.data()));
    // The same function at a point of the same pattern is accepted.
    std::fill(z.begin(), z.end(), 0.0);
    QVERIFY(nlp->eval_jac_g(n, z.data(), true, m, nnzJ, nullptr, nullptr, values.data()));
  }
};

QTEST_GUILESS_MAIN(TestOcpAsData)
#include "test_ocp_as_data.moc"
