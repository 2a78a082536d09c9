// Stability conditions (17a), (17b), the admissible gains and region (18).
#include <QtTest>
#include <limits>

#include "core/scenario/catalogue.hpp"
#include "core/stability/conditions.hpp"
#include "core/stability/remedies.hpp"

using namespace wmr;

class TestStability : public QObject {
  Q_OBJECT
 private slots:
  void paperParkingSetHoldsWithEquality() {
    const Scenario s = *findScenario("forward-90");
    const StabilityReport r = checkStability(s.weights, s.gains);
    QVERIFY(r.valid());
    QVERIFY(r.c17a.satisfied && r.c17a.tight);
    QVERIFY(r.c17b.satisfied && r.c17b.tight);
    QCOMPARE(r.c17a.margin, 0.0);
    QCOMPARE(r.c17b.margin, 0.0);
    QVERIFY(r.satisfied());
    // alpha = 4 is the only root: 0.125 a^2 - a + 2 = 0 has the double root 4.
    QVERIFY(!r.alphaInterval.empty);
    QVERIFY(std::abs(r.alphaInterval.lo - 4.0) < 1e-6 && std::abs(r.alphaInterval.hi - 4.0) < 1e-6);
    QVERIFY(std::abs(r.betaInterval.lo - 0.25) < 1e-9 && std::abs(r.betaInterval.hi - 1.0) < 1e-9);
    // The paper's gains meet (17) with equality: they lie inside their intervals.
    QVERIFY(r.alphaInterval.contains(4.0));
    QVERIFY(r.betaInterval.contains(1.0));
    QVERIFY(!r.betaInterval.contains(1.001));
  }

  void paperTrackingSetMisses17b() {
    const Scenario s = *findScenario("circle");
    const StabilityReport r = checkStability(s.weights, s.gains);
    QVERIFY(r.valid());
    QVERIFY(r.c17a.satisfied && r.c17a.tight);
    QVERIFY(!r.c17b.satisfied);
    QVERIFY(std::abs(r.c17b.margin + 0.01) < 1e-12);
    QVERIFY(!r.satisfied());
    QVERIFY(!r.betaInterval.contains(8.0));
    QVERIFY(r.betaInterval.contains(r.betaInterval.nearest(8.0)));
    QVERIFY(QString::fromStdString(r.summary()).contains("(17b) is violated"));
  }

  void emptyIntervalWhenNoGainExists() {
    // 4 r11 (q11 + q22) = 4 * 1 * 2 > 1: no alpha satisfies (17a).
    const StabilityReport r = checkStability(Weights{1, 1, 0.2, 1.0, 0.8}, TerminalGains{4, 1});
    QVERIFY(r.alphaInterval.empty);
    QVERIFY(!r.c17a.satisfied);
    QVERIFY(r.c17a.margin < 0);
  }

  void invalidWeightsAreReported() {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    StabilityReport r = checkStability(Weights{-1, 1, 0.2, 0.125, nan}, TerminalGains{inf, 1});
    QVERIFY(!r.valid());
    QVERIFY(!r.satisfied());
    QCOMPARE(int(r.invalid.size()), 3);
    QVERIFY(QString::fromStdString(r.invalid[0]).startsWith("q11"));
    QVERIFY(QString::fromStdString(r.summary()).contains("r22"));
    r = checkStability(Weights{1, 0, 0.2, 0.125, 0.8}, TerminalGains{4, 1});
    QVERIFY(!r.valid());
  }

  void marginMovesWithWeights() {
    Weights w{1, 1, 0.2, 0.125, 0.8};
    const double m0 = checkStability(w, TerminalGains{4, 1}).c17a.margin;
    w.q11 = 0.5;
    const StabilityReport r = checkStability(w, TerminalGains{4, 1});
    QVERIFY(std::abs(r.c17a.margin - (m0 + 0.5)) < 1e-12);
    QVERIFY(r.c17a.satisfied && !r.c17a.tight);
  }

  void regionMembership18() {
    QVERIFY(terminalRegionMembership(ErrorState(0.3, 0.1, -0.2)).insideStrict());
    QVERIFY(!terminalRegionMembership(ErrorState(0.3, 0.1, 0.2)).insideClosed());  // sign
    QVERIFY(!terminalRegionMembership(ErrorState(0.1, 0.3, -0.2)).insideClosed());  // |x| < |y|
    const RegionMembership origin = terminalRegionMembership(ErrorState(0, 0, 0));
    QVERIFY(!origin.insideStrict());  // the origin is not in the strict region
    QVERIFY(origin.insideClosed());
    const RegionMembership edge = terminalRegionMembership(ErrorState(0.2, 0.2, 0.0));
    QVERIFY(edge.xDominates && edge.signClosed && !edge.signStrict);
  }
  // One bad input leaves what does not need it: a bad alpha keeps (17b) and alpha's own
  // interval (Q, R only); a bad q33 keeps (17a) and its interval.
  void partsWithValidInputsAreComputed() {
    const Scenario s = *findScenario("circle");
    const StabilityReport full = checkStability(s.weights, s.gains);
    TerminalGains g = s.gains;
    g.alpha = std::numeric_limits<double>::quiet_NaN();
    StabilityReport r = checkStability(s.weights, g);
    QVERIFY(!r.valid());
    QVERIFY(!r.has17a && r.has17b && r.hasAlphaInterval && r.hasBetaInterval);
    QCOMPARE(r.c17b.margin, full.c17b.margin);
    QCOMPARE(r.alphaInterval.lo, full.alphaInterval.lo);
    Weights w = s.weights;
    w.q33 = -1.0;
    r = checkStability(w, s.gains);
    QVERIFY(r.has17a && !r.has17b && r.hasAlphaInterval && !r.hasBetaInterval);
    QCOMPARE(r.c17a.margin, full.c17a.margin);
    QCOMPARE(int(r.invalid.size()), 1);
    QVERIFY(r.invalid[0].rfind("q33 ", 0) == 0);
  }

  // Each remedy, applied alone, makes its condition hold; its direction raises the margin.
  void remediesMakeTheConditionHold_data() {
    QTest::addColumn<double>("alpha");
    QTest::addColumn<double>("beta");
    QTest::addColumn<double>("r11");
    QTest::newRow("alpha below its point") << 3.0 << 1.0 << 0.125;
    QTest::newRow("beta above its interval") << 4.0 << 1.3 << 0.125;
    QTest::newRow("no alpha admissible") << 4.0 << 1.0 << 1.0;
  }
  void remediesMakeTheConditionHold() {
    QFETCH(double, alpha);
    QFETCH(double, beta);
    QFETCH(double, r11);
    Weights w;
    w.r11 = r11;
    const TerminalGains g{alpha, beta};
    const StabilityReport before = checkStability(w, g);
    QVERIFY(!before.satisfied());
    for (int c = 0; c < 2; ++c) {
      const bool failing = c == 0 ? !before.c17a.satisfied : !before.c17b.satisfied;
      const std::vector<Remedy> moves = c == 0 ? remedies17a(w, g) : remedies17b(w, g);
      QCOMPARE(moves.empty(), !failing);
      if (!failing) continue;
      QVERIFY(moves.front().gain);  // the free move first
      int applied = 0;
      for (const Remedy& m : moves) {
        Weights w2 = w;
        TerminalGains g2 = g;
        double* p = m.parameter == "alpha" ? &g2.alpha : m.parameter == "beta" ? &g2.beta
                  : m.parameter == "q11" ? &w2.q11 : m.parameter == "q22" ? &w2.q22
                  : m.parameter == "q33" ? &w2.q33 : m.parameter == "r11" ? &w2.r11 : &w2.r22;
        // A small step the remedy's way raises the margin.
        const double m0 = c == 0 ? before.c17a.margin : before.c17b.margin;
        const double saved = *p;
        *p = saved + m.direction * 1e-6 * std::max(1.0, std::abs(saved));
        const StabilityReport nudged = checkStability(w2, g2);
        QVERIFY2((c == 0 ? nudged.c17a.margin : nudged.c17b.margin) > m0, m.parameter.c_str());
        if (!m.target) continue;
        *p = *m.target;
        const StabilityReport after = checkStability(w2, g2);
        QVERIFY2(c == 0 ? after.c17a.satisfied : after.c17b.satisfied, m.parameter.c_str());
        ++applied;
      }
      QVERIFY(applied >= 1);
    }
  }
};

QTEST_GUILESS_MAIN(TestStability)
#include "test_stability.moc"
