#include "core/nmpc/region_seed.hpp"

#include <stdexcept>

namespace wmr::nmpc {

namespace {

IpoptSettings quiet(IpoptSettings ipopt) {
  ipopt.printLevel = 0;
  return ipopt;
}

}  // namespace

RegionSeed::RegionSeed(const Ocp& ocp, const SolverOptions& options, const IpoptSettings& ipopt)
    : solver_(options, quiet(ipopt)) {
  solver_.set(startOptions(false));
  nlp_ = new OcpNlp(ocp.withoutTerminal());
}

std::optional<PrimalDual> RegionSeed::solve(const State& x0, const std::vector<ReferenceSample>& refs,
                                            const PrimalDual& start) {
  nlp_->setProblem(x0, refs);
  PrimalDual primal;
  primal.z = start.z;
  nlp_->setStart(primal);
  const Ipopt::ApplicationReturnStatus st = solver_.optimize(nlp_, true);
  if (st != Ipopt::Solve_Succeeded && st != Ipopt::Solved_To_Acceptable_Level) return std::nullopt;
  PrimalDual seed;
  seed.z = nlp_->solution().z;  // the duals belong to other constraints: primal only
  return seed;
}

}  // namespace wmr::nmpc
