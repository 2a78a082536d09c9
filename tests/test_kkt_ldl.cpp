// The KKT factorisation of core/nmpc/kkt_ldl against Eigen's dense solvers: solutions,
// inertia, singular systems, Ipopt's triplet conventions (duplicates, either triangle), and
// through Ipopt itself on a problem that is not an OCP.
#include <QtTest>
#include <Eigen/Dense>
#include <random>
#include <vector>

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include "core/nmpc/kkt_ldl.hpp"
#include "core/nmpc/ipopt_solver.hpp"

using namespace wmr::nmpc;

namespace {

// A matrix in Ipopt's augmented-system layout (primal unknowns first, then multipliers)
// as 1-based triplets of its lower triangle, and the same matrix dense.
struct Kkt {
  int n = 0;
  std::vector<int> row, col;
  std::vector<double> value;
  Eigen::MatrixXd dense;
  void add(int i, int j, double v) {  // 0-based, any triangle
    row.push_back(std::max(i, j) + 1), col.push_back(std::min(i, j) + 1), value.push_back(v);
    dense(i, j) += v;
    if (i != j) dense(j, i) += v;
  }
};

// A stage-wise chain like the OCP's: nPrimal unknowns in blocks of 5 coupled to their
// neighbours, nDual multipliers each tied to a few consecutive primal unknowns, an
// optional regularisation -delta_c on the multipliers and a diagonal shift on W.
Kkt chainKkt(int nPrimal, int nDual, double shift, double deltaC, unsigned seed,
             bool duplicateLastRow = false) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Kkt k;
  k.n = nPrimal + nDual;
  k.dense = Eigen::MatrixXd::Zero(k.n, k.n);
  for (int i = 0; i < nPrimal; ++i) {
    k.add(i, i, shift + 2.0 + u(rng));
    for (int j = std::max(0, i - 4); j < i; ++j) k.add(i, j, 0.3 * u(rng));
  }
  std::vector<std::vector<std::pair<int, double>>> rows(nDual);
  for (int d = 0; d < nDual; ++d) {
    const int first = (d * (nPrimal - 6)) / std::max(nDual - 1, 1);
    for (int j = first; j < first + 6 && j < nPrimal; ++j)
      if (u(rng) > -0.4 || j == first) rows[d].emplace_back(j, u(rng) + (j == first ? 2.0 : 0.0));
  }
  if (duplicateLastRow && nDual > 1) rows[nDual - 1] = rows[nDual - 2];  // J loses rank
  for (int d = 0; d < nDual; ++d) {
    for (const auto& [j, v] : rows[d]) k.add(nPrimal + d, j, v);
    k.add(nPrimal + d, nPrimal + d, -deltaC);
  }
  return k;
}

// The end of the equality design's KKT matrix: a chain, then the last state x_N (three
// unknowns that no cost touches: no primal neighbour, diagonal delta_w), coupled to the rest
// by the continuity rows of the last interval and fixed by the terminal rows x_N = x_r.
Kkt terminalStateKkt(int nChain, double deltaW, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int nDual = nChain / 2;
  Kkt chain = chainKkt(nChain, nDual, 1.0, 0.0, seed);
  Kkt k;
  k.n = nChain + 3 + nDual + 6;
  k.dense = Eigen::MatrixXd::Zero(k.n, k.n);
  const int xN = nChain, firstDual = nChain + 3;
  for (size_t t = 0; t < chain.row.size(); ++t) {  // shift the chain's multipliers down
    const auto shift = [&](int i) { return i - 1 >= nChain ? i - 1 + 3 : i - 1; };
    k.add(shift(chain.row[t]), shift(chain.col[t]), chain.value[t]);
  }
  for (int i = 0; i < 3; ++i) {
    k.add(xN + i, xN + i, deltaW);
    const int continuity = firstDual + nDual + i, terminal = continuity + 3;
    for (int j = nChain - 5; j < nChain; ++j) k.add(continuity, j, u(rng));
    k.add(continuity, xN + i, 1.0);
    k.add(terminal, xN + i, 1.0);
  }
  return k;
}

struct Solved {
  ldl::FactorInfo info;
  Eigen::VectorXd x;
  long nnzL = 0;
};

Solved factorAndSolve(const Kkt& k, const Eigen::VectorXd& b) {
  const ldl::Triplets t{k.n, k.row, k.col};
  std::vector<int> ikeep(3 * k.n);
  const ldl::Analysis an{{ikeep.data(), size_t(k.n)},
                         {ikeep.data() + k.n, size_t(k.n)},
                         {ikeep.data() + 2 * k.n, size_t(k.n)}};
  Solved s;
  ldl::analyse(t, an);
  s.nnzL = ldl::factorNonzeros(t, k.value);
  std::vector<int> colStart(k.n + 1), rowIndex(s.nnzL), perm(k.n);
  std::vector<double> L(s.nnzL), D(k.n), work(k.n);
  const ldl::Factor f{colStart, rowIndex, L, D};
  s.info = ldl::factorize(t, k.value, f, perm);
  if (s.info.zeroPivots == 0) {
    s.x = b;
    ldl::solve(f, perm, {s.x.data(), size_t(k.n)}, work);
  }
  return s;
}

int negativeEigenvalues(const Eigen::MatrixXd& a) {
  const Eigen::VectorXd ev = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(a).eigenvalues();
  return int((ev.array() < 0.0).count());
}

// Hock-Schittkowski problem 71, Ipopt's own first example: min x1 x4 (x1 + x2 + x3) + x3
// s.t. x1 x2 x3 x4 >= 25, x1^2 + x2^2 + x3^2 + x4^2 = 40, 1 <= x <= 5. Not an OCP: a dense
// Hessian, an inequality with its slack, bounds; the adapter must serve it as MA27 would.
class Hs071 final : public Ipopt::TNLP {
 public:
  double x[4] = {0, 0, 0, 0}, f = 0.0;
  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nj, Ipopt::Index& nh,
                    IndexStyleEnum& style) override {
    n = 4, m = 2, nj = 8, nh = 10, style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Ipopt::Index, double* xl, double* xu, Ipopt::Index, double* gl,
                       double* gu) override {
    for (int i = 0; i < 4; ++i) xl[i] = 1.0, xu[i] = 5.0;
    gl[0] = 25.0, gu[0] = 2e19, gl[1] = gu[1] = 40.0;
    return true;
  }
  bool get_starting_point(Ipopt::Index, bool, double* x0, bool, double*, double*, Ipopt::Index,
                          bool, double*) override {
    x0[0] = 1.0, x0[1] = 5.0, x0[2] = 5.0, x0[3] = 1.0;
    return true;
  }
  bool eval_f(Ipopt::Index, const double* v, bool, double& obj) override {
    obj = v[0] * v[3] * (v[0] + v[1] + v[2]) + v[2];
    return true;
  }
  bool eval_grad_f(Ipopt::Index, const double* v, bool, double* g) override {
    g[0] = v[3] * (2 * v[0] + v[1] + v[2]), g[1] = v[0] * v[3], g[2] = v[0] * v[3] + 1;
    g[3] = v[0] * (v[0] + v[1] + v[2]);
    return true;
  }
  bool eval_g(Ipopt::Index, const double* v, bool, Ipopt::Index, double* g) override {
    g[0] = v[0] * v[1] * v[2] * v[3];
    g[1] = v[0] * v[0] + v[1] * v[1] + v[2] * v[2] + v[3] * v[3];
    return true;
  }
  bool eval_jac_g(Ipopt::Index, const double* v, bool, Ipopt::Index, Ipopt::Index, int* r, int* c,
                  double* val) override {
    if (!val) {
      for (int k = 0; k < 8; ++k) r[k] = k / 4, c[k] = k % 4;
      return true;
    }
    val[0] = v[1] * v[2] * v[3], val[1] = v[0] * v[2] * v[3], val[2] = v[0] * v[1] * v[3];
    val[3] = v[0] * v[1] * v[2];
    for (int k = 0; k < 4; ++k) val[4 + k] = 2 * v[k];
    return true;
  }
  bool eval_h(Ipopt::Index, const double* v, bool, double s, Ipopt::Index, const double* l, bool,
              Ipopt::Index, int* r, int* c, double* val) override {
    if (!val) {
      int k = 0;
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j <= i; ++j) r[k] = i, c[k] = j, ++k;
      return true;
    }
    // lower triangle by rows: (0,0) (1,0) (1,1) (2,0) (2,1) (2,2) (3,0) (3,1) (3,2) (3,3)
    val[0] = s * 2 * v[3] + l[1] * 2;
    val[1] = s * v[3] + l[0] * v[2] * v[3];
    val[2] = l[1] * 2;
    val[3] = s * v[3] + l[0] * v[1] * v[3];
    val[4] = l[0] * v[0] * v[3];
    val[5] = l[1] * 2;
    val[6] = s * (2 * v[0] + v[1] + v[2]) + l[0] * v[1] * v[2];
    val[7] = s * v[0] + l[0] * v[0] * v[2];
    val[8] = s * v[0] + l[0] * v[0] * v[1];
    val[9] = l[1] * 2;
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index, const double* v, const double*,
                         const double*, Ipopt::Index, const double*, const double*, double obj,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    for (int i = 0; i < 4; ++i) x[i] = v[i];
    f = obj;
  }
};

}  // namespace

class TestKktLdl : public QObject {
  Q_OBJECT
 private slots:
  void solvesAndCountsInertia_data() {
    QTest::addColumn<int>("primal");
    QTest::addColumn<int>("dual");
    QTest::addColumn<double>("deltaC");
    QTest::newRow("small") << 10 << 6 << 0.0;
    QTest::newRow("OCP-sized") << 150 << 92 << 0.0;
    QTest::newRow("regularised") << 150 << 92 << 1e-9;
    QTest::newRow("N=120-sized") << 600 << 362 << 0.0;
  }
  void solvesAndCountsInertia() {
    QFETCH(int, primal);
    QFETCH(int, dual);
    QFETCH(double, deltaC);
    for (unsigned seed = 1; seed <= 5; ++seed) {
      const Kkt k = chainKkt(primal, dual, 1.0, deltaC, seed);
      const Eigen::VectorXd b = Eigen::VectorXd::Random(k.n);
      const Solved s = factorAndSolve(k, b);
      QCOMPARE(s.info.zeroPivots, 0);
      QCOMPARE(s.info.negativePivots, dual);  // W positive definite, J full row rank
      QCOMPARE(s.info.negativePivots, negativeEigenvalues(k.dense));
      const double residual = (k.dense * s.x - b).norm() / b.norm();
      QVERIFY2(residual < 1e-10, qPrintable(QString("residual %1").arg(residual)));
      // Stage-wise ordering keeps the factor banded: far from a dense triangle.
      QVERIFY2(s.nnzL < 20L * k.n, qPrintable(QString("nnz(L) = %1").arg(s.nnzL)));
    }
  }

  // An indefinite W is what Ipopt's inertia correction looks for: the count must be exact.
  void inertiaOfIndefiniteW() {
    int checked = 0;
    for (unsigned seed = 1; seed <= 5; ++seed) {
      const Kkt k = chainKkt(40, 20, -2.0, 0.0, seed);
      const Solved s = factorAndSolve(k, Eigen::VectorXd::Ones(k.n));
      if (s.info.zeroPivots > 0) continue;  // a vanishing leading minor: reported, not wrong
      QVERIFY(s.info.negativePivots > 20);  // W's own negative directions are counted
      QCOMPARE(s.info.negativePivots, negativeEigenvalues(k.dense));
      QVERIFY((k.dense * s.x - Eigen::VectorXd::Ones(k.n)).norm() < 1e-8 * k.n);
      ++checked;
    }
    QVERIFY(checked >= 3);
  }

  // A Jacobian without full row rank makes the KKT matrix singular: reported as such,
  // and a regularisation -delta_c removes it, as Ipopt's perturbation handler expects.
  void rankDeficientJacobian() {
    const Kkt singular = chainKkt(30, 12, 1.0, 0.0, 3, true);
    QVERIFY(factorAndSolve(singular, Eigen::VectorXd::Ones(singular.n)).info.zeroPivots > 0);
    const Kkt regular = chainKkt(30, 12, 1.0, 1e-8, 3, true);
    const Solved s = factorAndSolve(regular, Eigen::VectorXd::Ones(regular.n));
    QCOMPARE(s.info.zeroPivots, 0);
    QCOMPARE(s.info.negativePivots, 12);
  }

  // x_N has no curvature: with delta_w = 0 it must not be a pivot before its continuity row
  // (that was a zero pivot, and Ipopt regularised every iteration). Both orders, the one for
  // delta_w = 0 and the base one once Ipopt adds delta_w, give the exact inertia.
  void terminalStateWithoutCurvature_data() {
    QTest::addColumn<double>("deltaW");
    QTest::newRow("delta_w = 0") << 0.0;
    QTest::newRow("delta_w = 1e-4") << 1e-4;
    QTest::newRow("delta_w = 1e-12") << 1e-12;
  }
  void terminalStateWithoutCurvature() {
    QFETCH(double, deltaW);
    for (unsigned seed = 1; seed <= 5; ++seed) {
      const Kkt k = terminalStateKkt(60, deltaW, seed);
      const Eigen::VectorXd b = Eigen::VectorXd::Random(k.n);
      const Solved s = factorAndSolve(k, b);
      QCOMPARE(s.info.zeroPivots, 0);
      QCOMPARE(s.info.negativePivots, negativeEigenvalues(k.dense));
      QCOMPARE(s.info.negativePivots, 60 / 2 + 6);
      const double residual = (k.dense * s.x - b).norm() / b.norm();
      QVERIFY2(residual < 1e-9, qPrintable(QString("residual %1").arg(residual)));
    }
  }

  // Ipopt may pass an entry in pieces (W and delta_w), from either triangle, and MA27
  // ignores entries out of range.
  void tripletConventions() {
    Kkt k = chainKkt(12, 5, 1.0, 0.0, 9);
    Kkt split = k;
    split.row.clear(), split.col.clear(), split.value.clear();
    for (size_t t = 0; t < k.row.size(); ++t) {
      // upper triangle, in two halves
      split.row.push_back(k.col[t]), split.col.push_back(k.row[t]), split.value.push_back(0.5 * k.value[t]);
      split.row.push_back(k.row[t]), split.col.push_back(k.col[t]), split.value.push_back(0.5 * k.value[t]);
    }
    split.row.push_back(k.n + 3), split.col.push_back(1), split.value.push_back(1e6);
    const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(k.n, -1.0, 2.0);
    const Solved a = factorAndSolve(k, b), c = factorAndSolve(split, b);
    QCOMPARE(a.info.negativePivots, c.info.negativePivots);
    QVERIFY((a.x - c.x).norm() < 1e-12 * a.x.norm());
  }

  // The analysis is kept per pattern (a few per thread): more patterns than it keeps,
  // taken in turn, must each still factor with their own structure.
  void patternsInTurn() {
    std::vector<Kkt> ks;
    for (int i = 0; i < 6; ++i) ks.push_back(chainKkt(20 + 5 * i, 10 + 2 * i, 1.0, 0.0, 40 + i));
    for (int round = 0; round < 3; ++round)
      for (const Kkt& k : ks) {
        const Eigen::VectorXd b = Eigen::VectorXd::Random(k.n);
        const Solved s = factorAndSolve(k, b);
        QCOMPARE(s.info.zeroPivots, 0);
        QVERIFY((k.dense * s.x - b).norm() < 1e-10 * b.norm());
      }
  }

  // Through Ipopt, by whichever route this Ipopt version takes (core/nmpc/kkt_route.hpp),
  // on a problem that is not an OCP, against MUMPS and the known optimum.
  void ipoptSolvesHs071AsWithMumps() {
    double xs[2][4];
    int iterations[2];
    const char* solvers[2] = {"ldl", "mumps"};
    for (int k = 0; k < 2; ++k) {
      wmr::SolverOptions o;
      o.tolerance = 1e-8;
      wmr::IpoptSettings ipopt;
      ipopt.linearSolver = solvers[k];
      wmr::nmpc::IpoptSolver solver(o, ipopt);
      Hs071* p = new Hs071;
      Ipopt::SmartPtr<Ipopt::TNLP> nlp = p;
      QCOMPARE(int(solver.optimize(nlp, true)), int(Ipopt::Solve_Succeeded));
      QVERIFY2(std::abs(p->f - 17.014017145) < 1e-6, qPrintable(QString::number(p->f, 'g', 12)));
      std::copy(p->x, p->x + 4, xs[k]);
      iterations[k] = solver.iterations();
      // Solved again with the algorithm of the first solve: the same answer.
      QCOMPARE(int(solver.optimize(nlp, false)), int(Ipopt::Solve_Succeeded));
      QVERIFY(std::abs(p->f - 17.014017145) < 1e-6);
    }
    for (int i = 0; i < 4; ++i) QVERIFY(std::abs(xs[0][i] - xs[1][i]) < 1e-7);
    QVERIFY2(std::abs(iterations[0] - iterations[1]) <= 1,
             qPrintable(QString("%1 vs %2 iterations").arg(iterations[0]).arg(iterations[1])));
  }

  void nanIsNeverARegularPivot() {
    Kkt k = chainKkt(10, 4, 1.0, 0.0, 2);
    k.value[0] = std::numeric_limits<double>::quiet_NaN();
    QVERIFY(factorAndSolve(k, Eigen::VectorXd::Ones(k.n)).info.zeroPivots > 0);
  }
};

QTEST_APPLESS_MAIN(TestKktLdl)
#include "test_kkt_ldl.moc"
