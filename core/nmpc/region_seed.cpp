#include "core/nmpc/region_seed.hpp"

#include <stdexcept>

#include "core/nmpc/ipopt_options.hpp"

namespace wmr::nmpc {

namespace {

OcpSettings withoutTerminal(OcpSettings s) {
  s.design = TerminalDesign::None;
  return s;
}

}  // namespace

RegionSeed::RegionSeed(const OcpSettings& regionSettings, const SolverOptions& options) {
  app_ = IpoptApplicationFactory();
  SolverOptions quiet = options;
  quiet.printLevel = 0;
  applyCommonOptions(*app_, quiet);
  if (app_->Initialize() != Ipopt::Solve_Succeeded)
    throw std::runtime_error("Ipopt failed to initialise");
  nlp_ = new OcpNlp(withoutTerminal(regionSettings));
}

std::optional<PrimalDual> RegionSeed::solve(const State& x0, const std::vector<RefPoint>& refs,
                                            const PrimalDual& start) {
  nlp_->setProblem(x0, refs);
  PrimalDual primal;
  primal.z = start.z;
  nlp_->setStart(primal);
  const Ipopt::ApplicationReturnStatus st = app_->OptimizeTNLP(nlp_);
  if (st != Ipopt::Solve_Succeeded && st != Ipopt::Solved_To_Acceptable_Level) return std::nullopt;
  PrimalDual seed;
  seed.z = nlp_->solution().z;  // the duals belong to other constraints: primal only
  return seed;
}

}  // namespace wmr::nmpc
