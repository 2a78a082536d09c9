#include "core/control/fallback_plan.hpp"

#include "core/model/angle.hpp"

namespace wmr {

void sampleHorizon(const Reference& ref, double t, double dt, const State& x,
                   std::vector<ReferenceSample>& refs) {
  const ReferenceSample r0 = ref.at(t);
  const double shift = unwrapNear(r0.theta, x(2)) - r0.theta;
  for (std::size_t k = 0; k < refs.size(); ++k) {
    const ReferenceSample rk = k == 0 ? r0 : ref.at(t + double(k) * dt);
    refs[k] = ReferenceSample{rk.x, rk.y, rk.theta + shift, rk.v, rk.omega};
  }
}

}  // namespace wmr
