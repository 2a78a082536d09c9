// The model of paper section II: (3) wrapped, (4) = d/dt (3), (5) = Jacobian of (4).
#include <QtTest>
#include <random>

#include "core/model/angle.hpp"
#include "core/model/rk4_derivatives.hpp"
#include "core/model/sin_cos.hpp"
#include "core/model/unicycle.hpp"
#include "core/util/dual.hpp"

using namespace wmr;

class TestModel : public QObject {
  Q_OBJECT
 private slots:
  void wrapAngleInterval() {
    QCOMPARE(wrapAngle(M_PI), M_PI);
    QCOMPARE(wrapAngle(-M_PI), M_PI);  // (-pi, pi]: -pi maps to +pi
    QVERIFY(std::abs(wrapAngle(3 * M_PI / 2) + M_PI / 2) < 1e-12);
    QVERIFY(std::abs(wrapAngle(7.0) - (7.0 - 2 * M_PI)) < 1e-12);
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> d(-50, 50);
    for (int i = 0; i < 1000; ++i) {
      const double a = d(rng), w = wrapAngle(a);
      QVERIFY(w > -M_PI && w <= M_PI);
      QVERIFY(std::abs(std::remainder(a - w, 2 * M_PI)) < 1e-9);
    }
  }

  void errorStateIsInRobotFrame() {
    // Reference 1 m ahead of a robot facing +y: x_e = 1, y_e = 0.
    const ErrorState xe = errorState(State(0, 0, M_PI / 2), State(0, 1, M_PI / 2));
    QVERIFY((xe - ErrorState(1, 0, 0)).norm() < 1e-12);
    // Reference 1 m to the robot's left.
    const ErrorState xl = errorState(State(0, 0, 0), State(0, 1, 0.5));
    QVERIFY((xl - ErrorState(0, 1, 0.5)).norm() < 1e-12);
    // Heading error wrapped: 3pi/2 - 0 reads as -pi/2.
    const ErrorState xw = errorState(State(0, 0, 0), State(2, 2, 3 * M_PI / 2));
    QVERIFY(std::abs(xw(2) + M_PI / 2) < 1e-12);
  }

  // Along random trajectories of the robot and of the reference robot (2), the central
  // difference of (3) in time equals (4).
  void errorDynamicsIsTimeDerivative() {
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> pos(-3, 3), ang(-M_PI, M_PI), v(-0.5, 0.6),
        w(-0.7, 0.7);
    const double h = 1e-5;
    for (int trial = 0; trial < 200; ++trial) {
      const State x(pos(rng), pos(rng), ang(rng)), xr(pos(rng), pos(rng), ang(rng));
      const Control u(v(rng), w(rng)), ur(v(rng), w(rng));
      const ErrorState plus = errorStateUnwrapped(exactUnicycle(x, u, h), exactUnicycle(xr, ur, h));
      const ErrorState minus =
          errorStateUnwrapped(exactUnicycle(x, u, -h), exactUnicycle(xr, ur, -h));
      const ErrorState fd = (plus - minus) / (2 * h);
      const ErrorState analytic = errorDynamics(errorStateUnwrapped(x, xr), u, ur);
      QVERIFY2((fd - analytic).norm() < 1e-7,
               qPrintable(QString("trial %1: |fd - (4)| = %2").arg(trial).arg((fd - analytic).norm())));
    }
  }

  // (5) is the Jacobian of (4) written in (x_e, u_e) at x_e = 0, u_e = 0.
  void linearModelIsJacobian() {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> v(-0.5, 0.6), w(-0.7, 0.7);
    for (int trial = 0; trial < 50; ++trial) {
      const Control ur(v(rng), w(rng));
      // (4) as a function of (x_e, u_e): u = (v_r cos(theta_e) - u1, omega_r - u2).
      const auto f = [&](const Eigen::Matrix<double, 5, 1>& z) {
        const ErrorState xe = z.head<3>();
        const Control u(ur(0) * std::cos(xe(2)) - z(3), ur(1) - z(4));
        return errorDynamics(xe, u, ur);
      };
      Eigen::Matrix<double, 3, 5> J;
      const double h = 1e-6;
      for (int j = 0; j < 5; ++j) {
        Eigen::Matrix<double, 5, 1> zp = Eigen::Matrix<double, 5, 1>::Zero(), zm = zp;
        zp(j) = h;
        zm(j) = -h;
        J.col(j) = (f(zp) - f(zm)) / (2 * h);
      }
      QVERIFY(f(Eigen::Matrix<double, 5, 1>::Zero()).norm() < 1e-12);  // equilibrium
      const LinearErrorModel lin = linearErrorModel(ur);
      QVERIFY2((J.leftCols<3>() - lin.A).norm() < 1e-8, "A differs from the Jacobian of (4)");
      QVERIFY2((J.rightCols<2>() - lin.B).norm() < 1e-8, "B differs from the Jacobian of (4)");
    }
  }

  void errorControlMatchesPaper() {
    const ErrorControl ue = errorControl(ErrorState(0, 0, 0.3), Control(0.2, 0.1), Control(0.5, 0.4));
    QVERIFY(std::abs(ue(0) - (-0.2 + 0.5 * std::cos(0.3))) < 1e-12);
    QVERIFY(std::abs(ue(1) - (0.4 - 0.1)) < 1e-12);
  }

  void rk4ConvergesToExactArc() {
    const State x0(0.1, -0.2, 0.4);
    const Control u(0.6, 0.7);
    const State exact = exactUnicycle(x0, u, 0.3);
    const double e1 = (integrateUnicycle(x0, u, 0.3, 1) - exact).norm();
    const double e4 = (integrateUnicycle(x0, u, 0.3, 4) - exact).norm();
    QVERIFY(e1 < 1e-5);
    QVERIFY(e4 < e1 / 100.0);  // fourth order: 4x substeps, ~256x smaller error
    // The straight-line limit of the exact solution.
    const State line = exactUnicycle(State(0, 0, 0), Control(0.5, 0.0), 2.0);
    QVERIFY((line - State(1, 0, 0)).norm() < 1e-12);
  }

  // The model's derivatives, as the optimal control problem takes them (ad::Dual through
  // the same template), against central differences of the model itself; and the
  // first-order duals agree with the second-order ones the Hessian uses.
  void modelDerivativesMatchFiniteDifferences() {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> ang(-M_PI, M_PI), v(-0.5, 0.6), w(-0.7, 0.7);
    const double h = 1e-6;
    for (int trial = 0; trial < 200; ++trial) {
      const double in[3] = {ang(rng), v(rng), w(rng)};
      const int substeps = 1 + trial % 4;
      const auto d = unicycle::rk4(ad::seed1<3>(in[0], 0), ad::seed1<3>(in[1], 1),
                                   ad::seed1<3>(in[2], 2), 0.3, substeps);
      const auto d2 = unicycle::rk4(ad::seed2<3>(in[0], 0), ad::seed2<3>(in[1], 1),
                                    ad::seed2<3>(in[2], 2), 0.3, substeps);
      for (int i = 0; i < 3; ++i) {
        double p[3] = {in[0], in[1], in[2]}, m[3] = {in[0], in[1], in[2]};
        p[i] += h, m[i] -= h;
        const auto fp = unicycle::rk4(p[0], p[1], p[2], 0.3, substeps);
        const auto fm = unicycle::rk4(m[0], m[1], m[2], 0.3, substeps);
        const double fd[3] = {(fp.dx - fm.dx) / (2 * h), (fp.dy - fm.dy) / (2 * h),
                              (fp.dtheta - fm.dtheta) / (2 * h)};
        const double ad1[3] = {d.dx.d[i], d.dy.d[i], d.dtheta.d[i]};
        const double ad2[3] = {ad::gradient(d2.dx, i), ad::gradient(d2.dy, i),
                               ad::gradient(d2.dtheta, i)};
        for (int c = 0; c < 3; ++c) {
          QVERIFY2(std::abs(ad1[c] - fd[c]) < 1e-8,
                   qPrintable(QString("trial %1, d%2/din%3: %4 vs %5").arg(trial).arg(c).arg(i).arg(ad1[c]).arg(fd[c])));
          QCOMPARE(ad2[c], ad1[c]);
        }
      }
    }
  }

  // The simulator's exact flow and the NMPC's RK4 are the same model (1): they agree to
  // RK4's order, and the exact flow is the closed-form solution of unicycleRhs.
  void exactFlowSolvesTheRightHandSide() {
    const State x0(0.3, -1.0, 2.0);
    const Control u(0.4, -0.6);
    const double h = 1e-6;
    const State fd = (exactUnicycle(x0, u, h) - exactUnicycle(x0, u, -h)) / (2 * h);
    QVERIFY((fd - unicycleRhs(x0, u)).norm() < 1e-8);
  }

  // The closed-form derivatives of the RK4 increment (what both solvers differentiate) are
  // those of the dual numbers through unicycle::rk4, and the value is rk4's with the same
  // sin and cos kernel to the last bit (the line search rolls the plan out with it),
  // at random headings, speeds and turn rates, for 1 to 4 substeps.
  void rk4DerivativesAreTheDualNumbers() {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> th(-10.0, 10.0), v(-1.0, 1.0), w(-2.0, 2.0), h(0.01, 1.0);
    for (int trial = 0; trial < 400; ++trial) {
      const double t0 = th(rng), v0 = v(rng), w0 = w(rng), h0 = h(rng);
      const int n = 1 + trial % 4;
      const auto exact = unicycle::rk4Derivatives(t0, v0, w0, h0, n);
      const auto plain = unicycle::rk4<double, unicycle::KernelTrig>(t0, v0, w0, h0, n);
      QCOMPARE(exact.value.dx, plain.dx);
      QCOMPARE(exact.value.dy, plain.dy);
      QCOMPARE(exact.value.dtheta, plain.dtheta);
      const auto d = unicycle::rk4(ad::seed2<3>(t0, 0), ad::seed2<3>(v0, 1), ad::seed2<3>(w0, 2), h0, n);
      const auto close = [](double a, double b) { return std::abs(a - b) <= 1e-13 * std::max(1.0, std::abs(b)); };
      for (int a = 0; a < 3; ++a) {
        QVERIFY2(close(exact.gx[a], ad::gradient(d.dx, a)), qPrintable(QString("gx %1 trial %2").arg(a).arg(trial)));
        QVERIFY2(close(exact.gy[a], ad::gradient(d.dy, a)), qPrintable(QString("gy %1 trial %2").arg(a).arg(trial)));
        for (int b = 0; b < 3; ++b) {
          QVERIFY2(close(exact.hx[a][b], ad::hessian(d.dx, a, b)), qPrintable(QString("hx %1 %2").arg(a).arg(b)));
          QVERIFY2(close(exact.hy[a][b], ad::hessian(d.dy, a, b)), qPrintable(QString("hy %1 %2").arg(a).arg(b)));
        }
      }
    }
  }
  // The model's sin and cos kernel agrees with the C library's to 2 ulp wherever it is
  // used (|x| < 1e5): random angles at four scales, angles next to multiples of pi/2 where
  // the reduction cancels, tiny angles and signed zeros. Beyond, and for inf and NaN, it is
  // the library's.
  void sinCosAgreesWithTheLibrary() {
    const auto ulps = [](double got, double want) {
      if (got == want) return 0.0;
      const double unit = std::ldexp(1.0, std::max(std::ilogb(want), -1022) - 52);
      return std::abs(got - want) / unit;
    };
    double worst = 0.0;
    const auto check = [&](double x) {
      const SinCos r = sinCos(x);
      worst = std::max({worst, ulps(r.s, std::sin(x)), ulps(r.c, std::cos(x))});
      if (worst > 2.0) QFAIL(qPrintable(QString("x = %1: %2 ulp").arg(x, 0, 'g', 17).arg(worst)));
    };
    std::mt19937_64 rng(11);
    for (const double scale : {1.0, 10.0, 1e3, 99999.0}) {
      std::uniform_real_distribution<double> x(-scale, scale);
      for (int i = 0; i < 200000; ++i) check(x(rng));
    }
    for (long k = -60000; k <= 60000; k += 7) {
      const double m = double(k) * (M_PI / 2);
      for (const double x : {m, std::nextafter(m, 1e300), std::nextafter(m, -1e300), m + 1e-9, m - 1e-7})
        check(x);
    }
    for (const double x : {1e-300, -1e-300, 1e-20, 4.9e-324, 1e-8, 0.7853981633974483, 0.7853981633974484})
      check(x);
    QVERIFY(std::signbit(sinCos(-0.0).s) && sinCos(-0.0).c == 1.0);
    QVERIFY(!std::signbit(sinCos(0.0).s));
    for (const double x : {1e5, -1e5, 3e7, 1e300}) {
      QCOMPARE(sinCos(x).s, std::sin(x));
      QCOMPARE(sinCos(x).c, std::cos(x));
    }
    for (const double x : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity()}) {
      QVERIFY(std::isnan(sinCos(x).s));
      QVERIFY(std::isnan(sinCos(x).c));
    }
    qInfo("largest difference from the library: %.2f ulp", worst);
  }
};

QTEST_GUILESS_MAIN(TestModel)
#include "test_model.moc"
