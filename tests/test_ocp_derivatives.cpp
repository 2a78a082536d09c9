// The derivatives that core hands to Ipopt (core/nmpc/ocp_nlp.*), against central finite
// differences of core's own functions: the cost gradient, the constraint Jacobian and the
// Hessian of the Lagrangian, at random points, for every design, parking and tracking.
// Independent of Ipopt's version and of its derivative checker's log text.
#include <QtTest>

#include <Eigen/Dense>
#include <random>

#include "core/experiment/controller_factory.hpp"
#include "core/nmpc/ocp_nlp.hpp"
#include "core/ocp/error_derivatives.hpp"
#include "core/ocp/terminal_region_pieces.hpp"
#include "core/scenario/catalogue.hpp"
#include "core/util/dual.hpp"
#include "tests/stage_cost_duals.hpp"

using namespace wmr;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

struct Problem {
  Ipopt::SmartPtr<nmpc::OcpNlp> nlp;
  int n = 0, m = 0, nnzJ = 0, nnzH = 0;
};

// design "region-piece-P": the region as its piece P of four (terminal_region_pieces.hpp).
Problem makeProblem(const std::string& scenario, const std::string& design, std::mt19937& rng) {
  Scenario sc = *findScenario(scenario);
  const bool piece = design.rfind("region-piece-", 0) == 0;
  sc.design = piece ? TerminalDesign::Region : *parseTerminalDesign(design);
  sc.N = 6;
  OcpSettings s = ocpSettings(sc);
  s.substeps = 2;
  Ocp ocp = makeOcp(s);
  if (piece) ocp.terminal = std::make_shared<TerminalRegionPieces>(RegionPiece::of(design.back() - '0'));
  Problem p;
  p.nlp = new nmpc::OcpNlp(ocp);
  const auto ref = sc.reference.make();
  std::uniform_real_distribution<double> pos(-2, 2), ang(-3, 3), time(0, 20);
  const double t0 = time(rng);
  std::vector<ReferenceSample> refs;
  for (int k = 0; k <= s.dims.N; ++k) refs.push_back(ref->at(t0 + k * s.dt));
  p.nlp->setProblem(State(pos(rng), pos(rng), ang(rng)), refs);
  Ipopt::TNLP::IndexStyleEnum style;
  p.nlp->get_nlp_info(p.n, p.m, p.nnzJ, p.nnzH, style);
  return p;
}

VectorXd randomPoint(int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> d(-1.5, 1.5);
  VectorXd z(n);
  for (int i = 0; i < n; ++i) z(i) = d(rng);
  return z;
}

double cost(Problem& p, const VectorXd& z) {
  double f = 0;
  p.nlp->eval_f(p.n, z.data(), true, f);
  return f;
}
VectorXd constraints(Problem& p, const VectorXd& z) {
  VectorXd g(p.m);
  p.nlp->eval_g(p.n, z.data(), true, p.m, g.data());
  return g;
}
VectorXd gradient(Problem& p, const VectorXd& z) {
  VectorXd g(p.n);
  p.nlp->eval_grad_f(p.n, z.data(), true, g.data());
  return g;
}
MatrixXd jacobian(Problem& p, const VectorXd& z) {
  std::vector<int> r(p.nnzJ), c(p.nnzJ);
  std::vector<double> v(p.nnzJ);
  p.nlp->eval_jac_g(p.n, nullptr, true, p.m, p.nnzJ, r.data(), c.data(), nullptr);
  p.nlp->eval_jac_g(p.n, z.data(), true, p.m, p.nnzJ, nullptr, nullptr, v.data());
  MatrixXd J = MatrixXd::Zero(p.m, p.n);
  for (int k = 0; k < p.nnzJ; ++k) J(r[k], c[k]) += v[k];  // C-style indices
  return J;
}
// The Hessian of sigma f + lambda' g, both triangles.
MatrixXd hessian(Problem& p, const VectorXd& z, double sigma, const VectorXd& lambda) {
  std::vector<int> r(p.nnzH), c(p.nnzH);
  std::vector<double> v(p.nnzH);
  p.nlp->eval_h(p.n, nullptr, true, sigma, p.m, nullptr, true, p.nnzH, r.data(), c.data(), nullptr);
  p.nlp->eval_h(p.n, z.data(), true, sigma, p.m, lambda.data(), true, p.nnzH, nullptr, nullptr, v.data());
  MatrixXd H = MatrixXd::Zero(p.n, p.n);
  for (int k = 0; k < p.nnzH; ++k) {
    H(r[k], c[k]) += v[k];
    if (r[k] != c[k]) H(c[k], r[k]) += v[k];
  }
  return H;
}

// The entries that the problem declares (structure calls), both triangles of the Hessian.
using Pattern = Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic>;
Pattern jacobianPattern(Problem& p) {
  std::vector<int> r(p.nnzJ), c(p.nnzJ);
  p.nlp->eval_jac_g(p.n, nullptr, true, p.m, p.nnzJ, r.data(), c.data(), nullptr);
  Pattern P = Pattern::Constant(p.m, p.n, false);
  for (int k = 0; k < p.nnzJ; ++k) P(r[k], c[k]) = true;
  return P;
}
Pattern hessianPattern(Problem& p) {
  std::vector<int> r(p.nnzH), c(p.nnzH);
  p.nlp->eval_h(p.n, nullptr, true, 1.0, p.m, nullptr, true, p.nnzH, r.data(), c.data(), nullptr);
  Pattern P = Pattern::Constant(p.n, p.n, false);
  for (int k = 0; k < p.nnzH; ++k) P(r[k], c[k]) = P(c[k], r[k]) = true;
  return P;
}
// The first entry that finite differences see (|fd| > floor) outside the declared pattern,
// as "(row, col) = value"; empty when there is none.
QString entryOutside(const Pattern& P, const MatrixXd& fd, double floor) {
  for (Eigen::Index i = 0; i < fd.rows(); ++i)
    for (Eigen::Index j = 0; j < fd.cols(); ++j)
      if (!P(i, j) && std::abs(fd(i, j)) > floor) return QString("(%1, %2) = %3").arg(i).arg(j).arg(fd(i, j));
  return {};
}

// max |a - b| relative to max(1, |b|), entry by entry.
double relativeError(const MatrixXd& a, const MatrixXd& b) {
  return ((a - b).array().abs() / b.array().abs().max(1.0)).maxCoeff();
}

}  // namespace

class TestOcpDerivatives : public QObject {
  Q_OBJECT
 private slots:
  void matchFiniteDifferences_data() {
    QTest::addColumn<QString>("scenario");
    QTest::addColumn<QString>("design");
    for (const char* sc : {"forward-90", "circle"})
      for (const char* d : {"equality", "region", "none", "region-piece-0", "region-piece-1",
                            "region-piece-2", "region-piece-3"})
        QTest::newRow((std::string(sc) + "/" + d).c_str()) << sc << d;
  }
  void matchFiniteDifferences() {
    QFETCH(QString, scenario);
    QFETCH(QString, design);
    std::mt19937 rng(11);
    for (int trial = 0; trial < 4; ++trial) {
      Problem p = makeProblem(scenario.toStdString(), design.toStdString(), rng);
      const VectorXd z = randomPoint(p.n, rng);
      VectorXd lambda = randomPoint(p.m, rng);
      const double sigma = 0.7, h = 1e-6;
      MatrixXd gFd(p.n, 1), jFd(p.m, p.n), hFd(p.n, p.n);
      for (int i = 0; i < p.n; ++i) {
        VectorXd zp = z, zm = z;
        zp(i) += h, zm(i) -= h;
        gFd(i, 0) = (cost(p, zp) - cost(p, zm)) / (2 * h);
        jFd.col(i) = (constraints(p, zp) - constraints(p, zm)) / (2 * h);
        // A column of the Hessian: the difference of the Lagrangian's exact gradients.
        const auto gradL = [&](const VectorXd& x) {
          return VectorXd(sigma * gradient(p, x) + jacobian(p, x).transpose() * lambda);
        };
        hFd.col(i) = (gradL(zp) - gradL(zm)) / (2 * h);
      }
      const double eg = relativeError(gradient(p, z), gFd);
      const double ej = relativeError(jacobian(p, z), jFd);
      const double eh = relativeError(hessian(p, z, sigma, lambda), hFd);
      QVERIFY2(eg < 1e-6, qPrintable(QString("trial %1: gradient error %2").arg(trial).arg(eg)));
      QVERIFY2(ej < 1e-6, qPrintable(QString("trial %1: Jacobian error %2").arg(trial).arg(ej)));
      QVERIFY2(eh < 1e-5, qPrintable(QString("trial %1: Hessian error %2").arg(trial).arg(eh)));
      // The declared patterns must not drop entries that finite differences see: an entry
      // missing from the structure would be lost to Ipopt however right its value.
      QVERIFY(hFd.allFinite() && jFd.allFinite());
      const QString outH = entryOutside(hessianPattern(p), hFd, 1e-6);
      QVERIFY2(outH.isEmpty(), qPrintable(QString("trial %1: Hessian entry outside the pattern %2").arg(trial).arg(outH)));
      const QString outJ = entryOutside(jacobianPattern(p), jFd, 1e-6);
      QVERIFY2(outJ.isEmpty(), qPrintable(QString("trial %1: Jacobian entry outside the pattern %2").arg(trial).arg(outJ)));
    }
  }

  // A wrong derivative must be caught: the test's own finite differences are not blind.
  void finiteDifferencesSeeAWrongGradient() {
    std::mt19937 rng(3);
    Problem p = makeProblem("forward-90", "region", rng);
    const VectorXd z = randomPoint(p.n, rng);
    MatrixXd gFd(p.n, 1);
    for (int i = 0; i < p.n; ++i) {
      VectorXd zp = z, zm = z;
      zp(i) += 1e-6, zm(i) -= 1e-6;
      gFd(i, 0) = (cost(p, zp) - cost(p, zm)) / 2e-6;
    }
    VectorXd wrong = gradient(p, z);
    wrong(p.n / 2) *= 1.001;
    wrong(p.n / 2) += 1e-3;
    QVERIFY(relativeError(wrong, gFd) > 1e-4);
  }

  // The stage cost's closed form (StageCost::evaluate, both solvers') against dual numbers of
  // its definition (tests/stage_cost_duals.hpp), at random states, controls, weights and
  // reference samples (tracking: v_r != 0), with the library's sine and cosine (Ipopt's path)
  // and the model's kernel (the structured solver's): the value (the library's to the last
  // bit: the same arithmetic), the gradient and the Hessian.
  void stageCostIsTheDualNumbers_data() {
    QTest::addColumn<bool>("kernel");
    QTest::newRow("library") << false;
    QTest::newRow("kernel") << true;
  }
  void stageCostIsTheDualNumbers() {
    QFETCH(bool, kernel);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> p(-3.0, 3.0), a(-7.0, 7.0), w(0.05, 5.0);
    using H5 = ad::Dual2<5>;
    for (int trial = 0; trial < 300; ++trial) {
      StageCost c;
      c.w = Weights{w(rng), w(rng), w(rng), w(rng), w(rng)};
      ReferenceSample r;
      r.x = p(rng), r.y = p(rng), r.theta = a(rng), r.v = 0.3 * p(rng), r.omega = 0.2 * p(rng);
      const double z[5] = {p(rng), p(rng), a(rng), 0.3 * p(rng), 0.3 * p(rng)};
      double g[5], H[25];
      const double l =
          kernel ? c.evaluate<unicycle::KernelTrig>(z[0], z[1], z[2], z[3], z[4], r, g, H)
                 : c.evaluate(z[0], z[1], z[2], z[3], z[4], r, g, H);
      H5 s[5];
      for (int i = 0; i < 5; ++i) s[i] = ad::seed2<5>(z[i], i);
      const H5 d = test::stageCostOf(c, s[0], s[1], s[2], s[3], s[4], r);
      const double value = ad::value(d);
      if (kernel)
        QVERIFY(std::abs(l - value) <= 1e-13 * std::max(1.0, std::abs(value)));
      else
        QVERIFY2(l == value, qPrintable(QString("trial %1: %2 vs %3").arg(trial).arg(l, 0, 'g', 17)
                                            .arg(value, 0, 'g', 17)));
      for (int i = 0; i < 5; ++i) {
        const double ref = ad::gradient(d, i);
        QVERIFY2(std::abs(g[i] - ref) <= 1e-12 * std::max(1.0, std::abs(ref)),
                 qPrintable(QString("trial %1, d/dz%2: %3 vs %4").arg(trial).arg(i).arg(g[i]).arg(ref)));
        for (int j = 0; j < 5; ++j) {
          const double ref2 = ad::hessian(d, std::max(i, j), std::min(i, j));
          QVERIFY2(std::abs(H[5 * i + j] - ref2) < 1e-10 * std::max(1.0, std::abs(ref2)),
                   qPrintable(QString("trial %1, (%2,%3): %4 vs %5")
                                  .arg(trial).arg(i).arg(j).arg(H[5 * i + j]).arg(ref2)));
        }
      }
    }
  }

  // The error state's derivatives in closed form (error_derivatives.hpp) against dual
  // numbers of the model's error state (3).
  void errorDerivativesAreTheDualNumbers() {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> p(-3.0, 3.0), a(-7.0, 7.0);
    using H3 = ad::Dual2<3>;
    for (int trial = 0; trial < 300; ++trial) {
      ReferenceSample r;
      r.x = p(rng), r.y = p(rng), r.theta = a(rng);
      const State x(p(rng), p(rng), a(rng));
      const ErrorDerivatives d = errorDerivatives(x, r);
      const auto e = unicycle::error(ad::seed2<3>(x(0), 0), ad::seed2<3>(x(1), 1),
                                     ad::seed2<3>(x(2), 2), r.x, r.y, r.theta);
      const H3* ref[3] = {&e.xe, &e.ye, &e.the};
      for (int i = 0; i < 3; ++i) {
        QVERIFY(d.e[i] == ad::value(*ref[i]));
        for (int j = 0; j < 3; ++j) {
          QVERIFY(std::abs(d.J[i][j] - ad::gradient(*ref[i], j)) <= 1e-14);
          for (int k = 0; k < 3; ++k) {
            const double h = i < 2 ? d.H[i][j][k] : 0.0;  // theta_e does not curve
            QVERIFY(std::abs(h - ad::hessian(*ref[i], std::max(j, k), std::min(j, k))) <= 1e-14);
          }
        }
      }
    }
  }
};

QTEST_APPLESS_MAIN(TestOcpDerivatives)
#include "test_ocp_derivatives.moc"
