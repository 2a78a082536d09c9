#pragma once
// What a user may choose of the structured solver beyond the options every solver reads
// (core/control/solver_options.hpp). Its algorithm's own constants are RiccatiOptions
// (core/riccati/dims.hpp), for tests and benchmarks.

namespace wmr {

struct RiccatiSettings {
  // The real-time iteration (Diehl's RTI): one Newton step per sample from the shifted plan,
  // prepared after the previous control and finished by the measurement, instead of a
  // converged solve: a bounded time per step for a plan that is not converged
  // (docs/theory.md). The first step and the step after a failure are converged solves.
  bool realTimeIteration = false;
};

}  // namespace wmr
