#pragma once
// How a run is solved, whole: what every solver reads and each solver's own settings, as one
// value. A run, a scenario file's "solver", the CLI's flags, a lesson and the Controller
// panel hold it; makeController (controller_factory.hpp) hands each solver its part. It is a
// SolverOptions, so whatever reads only the common part takes it as one.
#include "core/control/solver_options.hpp"
#include "core/nmpc/ipopt_settings.hpp"
#include "core/riccati/riccati_settings.hpp"

namespace wmr {

struct SolverSettings : SolverOptions {
  IpoptSettings ipopt;      // read when solver is SolverKind::Ipopt
  RiccatiSettings riccati;  // read when solver is SolverKind::Riccati

  // Whether solves of different controllers may overlap in time: the structured solver's
  // always may; Ipopt's as IpoptSettings::solvesInParallel says.
  bool solvesInParallel() const { return solver != SolverKind::Ipopt || ipopt.solvesInParallel(); }
};

}  // namespace wmr
