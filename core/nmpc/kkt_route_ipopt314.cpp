#include "core/nmpc/kkt_route.hpp"

#include <IpAlgBuilder.hpp>
#include <IpSparseSymLinearSolverInterface.hpp>
#include <IpStdAugSystemSolver.hpp>
#include <IpTNLPAdapter.hpp>
#include <IpTSymLinearSolver.hpp>

#include <span>
#include <vector>

#include "core/nmpc/kkt_ldl.hpp"

// Ipopt 3.14's route (kkt_route.hpp), the one its AlgorithmBuilder documents: a custom
// augmented-system solver handed to the builder, with linear_solver = custom. Inside it is
// Ipopt's own StdAugSystemSolver and TSymLinearSolver (which assemble the KKT matrix in
// triplets and handle the regularisation), over a SparseSymLinearSolverInterface that factors
// with kkt_ldl. Unlike MA27's arrays, the factor here lives in this object.

namespace wmr::nmpc {

namespace {

using Ipopt::ESymSolverStatus;
using Ipopt::Index;

class KktLdlInterface final : public Ipopt::SparseSymLinearSolverInterface {
 public:
  bool InitializeImpl(const Ipopt::OptionsList&, const std::string&) override { return true; }

  // The pattern comes again with every MultiSolve; kkt_ldl keeps its analysis per pattern.
  ESymSolverStatus InitializeStructure(Index dim, Index nonzeros, const Index*, const Index*) override {
    n_ = dim;
    values_.assign(static_cast<size_t>(nonzeros), 0.0);
    return Ipopt::SYMSOLVER_SUCCESS;
  }

  double* GetValuesArrayPtr() override { return values_.data(); }

  ESymSolverStatus MultiSolve(bool newMatrix, const Index* ia, const Index* ja, Index nrhs,
                              double* rhs, bool checkNegEVals, Index numberOfNegEVals) override {
    const ldl::Triplets t{n_, {ia, values_.size()}, {ja, values_.size()}};
    if (newMatrix || !factored_) {
      factored_ = false;
      try {
        const long nnzL = ldl::factorNonzeros(t, values_);
        colStart_.resize(size_t(n_) + 1);
        rowIndex_.resize(size_t(nnzL));
        L_.resize(size_t(nnzL));
        D_.resize(size_t(n_));
        perm_.resize(size_t(n_));
        work_.resize(size_t(n_));
        const ldl::FactorInfo fi = ldl::factorize(t, values_, factor(), perm_);
        negativePivots_ = fi.negativePivots;
        // As with MA27: a zero pivot is a singular matrix, and Ipopt regularises.
        if (fi.zeroPivots > 0) return Ipopt::SYMSOLVER_SINGULAR;
      } catch (const std::bad_alloc&) {
        return Ipopt::SYMSOLVER_FATAL_ERROR;
      }
      factored_ = true;
    }
    if (checkNegEVals && negativePivots_ != numberOfNegEVals) return Ipopt::SYMSOLVER_WRONG_INERTIA;
    for (Index k = 0; k < nrhs; ++k)
      ldl::solve(factor(), perm_, {rhs + size_t(k) * size_t(n_), size_t(n_)}, work_);
    return Ipopt::SYMSOLVER_SUCCESS;
  }

  Index NumberOfNegEVals() const override { return negativePivots_; }
  // The factorisation does not pivot: there is no tolerance to raise, and Ipopt goes
  // straight to regularisation (as the 3.11 route's pivtol = pivtolmax does).
  bool IncreaseQuality() override { return false; }
  bool ProvidesInertia() const override { return true; }
  EMatrixFormat MatrixFormat() const override { return Triplet_Format; }  // 1-based, as kkt_ldl reads

 private:
  ldl::Factor factor() { return {colStart_, rowIndex_, L_, D_}; }

  int n_ = 0;
  std::vector<double> values_, L_, D_, work_;
  std::vector<int> colStart_, rowIndex_, perm_;
  int negativePivots_ = 0;
  bool factored_ = false;
};

}  // namespace

struct KktRoute::State {
  Ipopt::SmartPtr<Ipopt::NLP> adapter;  // what ReOptimizeNLP must be given again
};

KktRoute::KktRoute(bool ldl) : ldl_(ldl), state_(std::make_unique<State>()) {}

KktRoute::~KktRoute() = default;

IpoptOptions KktRoute::options() const {
  // Ipopt 3.14 times its tasks only when asked; say so, in case a default changes.
  IpoptOptions o{{"timing_statistics", std::string("no")}};
  if (ldl_) o.push_back({"linear_solver", std::string("custom")});
  return o;
}

IpoptOptions KktRoute::timeLimit(double seconds) const { return {{"max_wall_time", seconds}}; }

Ipopt::ApplicationReturnStatus KktRoute::optimize(Ipopt::IpoptApplication& app,
                                                  const Ipopt::SmartPtr<Ipopt::TNLP>& nlp,
                                                  bool rebuild) {
  if (!ldl_) return rebuild ? app.OptimizeTNLP(nlp) : app.ReOptimizeTNLP(nlp);
  if (rebuild || Ipopt::IsNull(state_->adapter)) {
    state_->adapter = new Ipopt::TNLPAdapter(nlp, Ipopt::ConstPtr(app.Jnlst()));
    Ipopt::SmartPtr<Ipopt::SymLinearSolver> linear =
        new Ipopt::TSymLinearSolver(new KktLdlInterface, nullptr);
    Ipopt::SmartPtr<Ipopt::AugSystemSolver> aug = new Ipopt::StdAugSystemSolver(*linear);
    Ipopt::SmartPtr<Ipopt::AlgorithmBuilder> builder = new Ipopt::AlgorithmBuilder(aug, "ldl");
    return app.OptimizeNLP(state_->adapter, builder);
  }
  return app.ReOptimizeNLP(state_->adapter);
}

bool KktRoute::ipoptSerializesMumps() { return true; }
bool KktRoute::isTimeLimit(Ipopt::ApplicationReturnStatus s) {
  return s == Ipopt::Maximum_CpuTime_Exceeded || s == Ipopt::Maximum_WallTime_Exceeded;
}
const char* KktRoute::ldlSolverName() { return "custom"; }
const char* KktRoute::ipoptVersion() { return "3.14"; }

}  // namespace wmr::nmpc
