// References of section II-B: parking, the circle (19), the figure eight (20), and the
// general parametric trajectory.
#include <QtTest>
#include <cmath>

#include "core/model/angle.hpp"
#include "core/model/unicycle.hpp"
#include "core/reference/parametric.hpp"
#include "core/scenario/scenario.hpp"

using namespace wmr;

class TestReference : public QObject {
  Q_OBJECT
 private slots:
  void parkingIsStationary() {
    ParkingReference r(Pose{2, 2, M_PI / 2});
    QVERIFY(r.isStationary());
    const auto s = r.at(17.0);
    QCOMPARE(s.x, 2.0);
    QCOMPARE(s.theta, M_PI / 2);
    QCOMPARE(s.v, 0.0);
    QCOMPARE(s.omega, 0.0);
  }

  // (19) and (20): the peak reference speeds over one full period stay inside (21),
  // as the paper claims. The peaks are printed for docs/theory.md.
  void paperTrajectoriesRespectBounds_data() {
    QTest::addColumn<int>("kind");
    QTest::newRow("circle (19)") << 0;
    QTest::newRow("eight (20)") << 1;
  }
  void paperTrajectoriesRespectBounds() {
    QFETCH(int, kind);
    const SinusoidParams p = kind == 0 ? SinusoidParams::circle19() : SinusoidParams::eight20();
    SinusoidTrajectory tr(p, "test");
    const double period = p.period();
    QVERIFY(period > 0);
    const InputBounds b;
    double v_max = -1e9, v_min = 1e9, wMax = -1e9, wMin = 1e9;
    for (double t = 0; t <= period; t += 0.005) {
      const auto s = tr.at(t);
      v_max = std::max(v_max, s.v);
      v_min = std::min(v_min, s.v);
      wMax = std::max(wMax, s.omega);
      wMin = std::min(wMin, s.omega);
      QVERIFY2(b.contains(s.control()),
               qPrintable(QString("t=%1 v_r=%2 omega_r=%3").arg(t).arg(s.v).arg(s.omega)));
    }
    qInfo("period %.3f s: v_r in [%.4f, %.4f] m/s, omega_r in [%.4f, %.4f] rad/s", period, v_min,
          v_max, wMin, wMax);
    if (kind == 0) {  // a circle of radius 2 m at 0.25 rad/s: v_r = 0.5, omega_r = 0.25
      QVERIFY(std::abs(v_max - 0.5) < 1e-9 && std::abs(v_min - 0.5) < 1e-9);
      QVERIFY(std::abs(std::abs(wMax) - 0.25) < 1e-9);
    }
  }

  // theta_r = atan2(y', x'), v_r and omega_r agree with finite differences of the path,
  // and theta_r never jumps by 2 pi.
  void derivativesAndContinuity() {
    for (const auto& p : {SinusoidParams::circle19(), SinusoidParams::eight20()}) {
      SinusoidTrajectory tr(p, "test");
      double prev = tr.at(0).theta;
      const double h = 1e-5;
      for (double t = 0.01; t < 200; t += 0.37) {
        const auto s = tr.at(t), sp = tr.at(t + h), sm = tr.at(t - h);
        QVERIFY(std::abs(wrapAngle(s.theta - std::atan2(sp.y - sm.y, sp.x - sm.x))) < 1e-6);
        QVERIFY(std::abs(std::hypot(sp.x - sm.x, sp.y - sm.y) / (2 * h) - s.v) < 1e-6);
        QVERIFY(std::abs((sp.theta - sm.theta) / (2 * h) - s.omega) < 1e-5);
        QVERIFY2(std::abs(s.theta - prev) < 0.37 * 0.7 + 1e-3, "heading jumped");
        prev = s.theta;
      }
      // Queried out of order, the heading is the same continuous function.
      QCOMPARE(tr.at(150.0).theta, SinusoidTrajectory(p, "again").at(150.0).theta);
    }
  }

  // The reference robot (2) driven by (v_r, omega_r) reproduces the path: the triple is
  // consistent with (1).
  void referenceControlsDriveThePath() {
    SinusoidTrajectory tr(SinusoidParams::eight20(), "eight");
    State x = tr.at(0).pose();
    const double h = 0.01;
    for (double t = 0; t < 40; t += h) x = integrateUnicycle(x, tr.at(t + h / 2).control(), h);
    const auto end = tr.at(40.0);
    QVERIFY2(std::hypot(x(0) - end.x, x(1) - end.y) < 1e-3, "open-loop reference drifted");
  }

  void generalParametric() {
    // A straight line at 0.3 m/s heading 3pi/4, then a check of describe().
    ParametricTrajectory line(
        [](double t) {
          return PathPoint{-0.3 * t / std::sqrt(2.0), 0.3 * t / std::sqrt(2.0),
                           -0.3 / std::sqrt(2.0),     0.3 / std::sqrt(2.0), 0, 0};
        },
        "line");
    const auto s = line.at(3.0);
    QVERIFY(std::abs(s.theta - 3 * M_PI / 4) < 1e-12);
    QVERIFY(std::abs(s.v - 0.3) < 1e-12);
    QVERIFY(std::abs(s.omega) < 1e-12);
    QCOMPARE(QString::fromStdString(line.describe()), QString("line"));
  }

  // A run may last far past the 600 s of the heading's table (a robot demo of an hour).
  // There the circle's and the eight's heading is found a whole number of periods back, in
  // constant time: it must equal the heading unwrapped by walking the path from the end of
  // the table (the general method), and stay continuous across the table's end and every
  // period.
  void periodicHeadingPastTheTable_data() {
    QTest::addColumn<int>("which");
    QTest::newRow("circle (19)") << 0;
    QTest::newRow("eight (20)") << 1;
  }
  void periodicHeadingPastTheTable() {
    QFETCH(int, which);
    const SinusoidParams p = which == 0 ? SinusoidParams::circle19() : SinusoidParams::eight20();
    QVERIFY(p.period() > 0.0 && p.period() < 600.0);
    const SinusoidTrajectory periodic(p, "periodic");
    // The same path without a period: past the table it walks, as every path did before.
    const ParametricTrajectory walking([p](double t) { return p.point(t); }, "walking");
    for (double t : {0.0, 123.4, 599.99, 600.0, 600.01, 777.7, 1000.0, 1234.5678, 2000.0}) {
      const ReferenceSample a = periodic.at(t), b = walking.at(t);
      QVERIFY2(std::abs(a.theta - b.theta) < 1e-9,
               qPrintable(QString("t = %1: %2 vs %3").arg(t).arg(a.theta).arg(b.theta)));
      QCOMPARE(a.x, b.x);
      QCOMPARE(a.v, b.v);
    }
    double last = periodic.at(590.0).theta;
    for (double t = 590.01; t < 590.0 + 2.5 * p.period(); t += 0.01) {
      const double theta = periodic.at(t).theta;
      QVERIFY2(std::abs(theta - last) < 0.05, qPrintable(QString("jump at t = %1").arg(t)));
      last = theta;
    }
  }
};

QTEST_GUILESS_MAIN(TestReference)
#include "test_reference.moc"
