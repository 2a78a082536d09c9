#pragma once
// Ipopt as the MPC wrapper's solver (core/control/ocp_solver.hpp).
#include <memory>
#include <optional>

#include "core/control/ocp_solver.hpp"
#include "core/control/solver_options.hpp"
#include "core/nmpc/ipopt_settings.hpp"
#include "core/nmpc/ipopt_solver.hpp"
#include "core/nmpc/ocp_nlp.hpp"
#include "core/nmpc/region_seed.hpp"

namespace wmr::nmpc {

// One Ipopt application per kind of start, each with its options set once: a
// re-optimisation reuses the algorithm objects that the application's first solve built
// (the iterate initializer, cold or warm, is one of them), so a cold solve between warm ones
// rebuilds nothing and no option is set again per step.
struct StartSolver {
  std::unique_ptr<IpoptSolver> solver;
  bool optimizedOnce = false;
};

class IpoptOcpSolver final : public OcpSolver {
 public:
  IpoptOcpSolver(const Ocp& ocp, const SolverOptions& options, const IpoptSettings& ipopt,
                 double timeLimit);
  ~IpoptOcpSolver() override;

  std::string name() const override { return "Ipopt/" + ipopt_.linearSolver; }
  void setProblem(const State& x, const std::vector<ReferenceSample>& refs,
                  Clock::time_point deadline) override;
  Attempt attempt(Start start) override;
  bool hasWarmStart() const override { return havePrevious_; }
  SolveReport report() const override;
  bool plan(StepResult& r) const override;
  void accept() override;
  void reject(const std::vector<ReferenceSample>& refs) override;
  void forget() override { havePrevious_ = false; }
  std::unique_lock<std::mutex> exclusive() override;

 private:
  bool usesMumps() const;
  const std::optional<PrimalDual>& seeded();

  const Ocp& ocp_;
  IpoptSettings ipopt_;
  StartSolver cold_, warm_;
  Ipopt::SmartPtr<OcpNlp> nlp_;
  // The problem without the terminal ingredient, whose plan seeds a cold start; only for an
  // ingredient with rows.
  std::optional<RegionSeed> seed_;
  // The last successful solution, shifted once per step since (the warm start).
  PrimalDual previous_;
  bool havePrevious_ = false;

  // The step: its problem, the roll-out and the seed's plan (each made once, when a start
  // needs it), and the outcome of the attempts so far.
  State x_ = State::Zero();
  const std::vector<ReferenceSample>* refs_ = nullptr;
  Clock::time_point deadline_{};
  std::optional<PrimalDual> roll_, seeded_;
  bool seedTried_ = false;
  Ipopt::ApplicationReturnStatus status_ = Ipopt::Internal_Error;
  std::string error_;
  int iterations_ = 0;
};

}  // namespace wmr::nmpc
