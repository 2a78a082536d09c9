#pragma once
// The structured interior point solver (ipm_solver.hpp) as the MPC wrapper's solver
// (core/control/ocp_solver.hpp): its starts, its warm start and its real-time iteration.
#include <optional>

#include "core/control/ocp_solver.hpp"
#include "core/control/solver_options.hpp"
#include "core/riccati/ipm_solver.hpp"
#include "core/riccati/riccati_settings.hpp"

namespace wmr::riccati {

class RiccatiOcpSolver final : public OcpSolver {
 public:
  RiccatiOcpSolver(const Ocp& ocp, const RiccatiOptions& options, const RiccatiSettings& own);

  std::string name() const override;
  void setProblem(const State& x, const std::vector<ReferenceSample>& refs,
                  Clock::time_point deadline) override;
  Attempt attempt(Start start) override;
  bool hasWarmStart() const override { return havePrevious_; }
  SolveReport report() const override;
  bool plan(StepResult& r) const override;
  void accept() override;
  void reject(const std::vector<ReferenceSample>& refs) override;
  void forget() override { havePrevious_ = false; }
  bool realTimeIteration() const override { return own_.realTimeIteration; }
  bool prepareNext(double t, const Reference& ref, std::vector<ReferenceSample>& refs) override;
  void feedback(const State& x) override;

  const RiccatiOptions& options() const { return solver_->options(); }
  // Rebuilds the solver when regularPieces changes (the number of rows depends on it); the
  // warm start is then gone.
  void setOptions(const RiccatiOptions& o);

 private:
  bool solveSeed();
  void fromSeed(bool duals);

  const Ocp& ocp_;
  RiccatiSettings own_;
  std::optional<IpmSolver> solver_;  // rebuilt by setOptions when regularPieces changes
  // The problem without the terminal ingredient, whose plan seeds a cold start (Start::
  // Seeded, SeededPrimal); only for an ingredient with rows.
  std::optional<IpmSolver> seed_;
  Iterate previous_;  // the last good solution, shifted once per step since
  bool havePrevious_ = false;

  // The step: its problem, the seed's solve (once per step, when a start needs it), and the
  // result of the attempts so far.
  State x_ = State::Zero();
  const std::vector<ReferenceSample>* refs_ = nullptr;
  Clock::time_point deadline_{};
  bool seedTried_ = false, seedSolved_ = false;
  IpmResult res_;
  int iterations_ = 0;  // of every attempt (the seed's not counted, as on the Ipopt path)
};

}  // namespace wmr::riccati
