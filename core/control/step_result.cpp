#include "core/control/step_result.hpp"

namespace wmr {

const char* toString(SolveStatus s) {
  switch (s) {
    case SolveStatus::Solved: return "solved";
    case SolveStatus::SolvedAcceptable: return "solved (acceptable)";
    case SolveStatus::Infeasible: return "infeasible";
    case SolveStatus::IterationLimit: return "iteration limit";
    case SolveStatus::TimeLimit: return "time limit";
    case SolveStatus::NumericalError: return "numerical error";
    case SolveStatus::InvalidProblem: return "invalid problem";
  }
  return "unknown";
}

}  // namespace wmr
