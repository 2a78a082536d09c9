// A terminal design the paper does not have, added the way docs/architecture.md ("Adding a
// terminal design") says: one class, one registration and its parameter's row. It is the
// terminal penalty (P/2) |x_e(T)|^2 alone, without terminal rows (the quasi-infinite-horizon
// idea without its region). Linked into test_ocp_as_data, test_terminal_designs and the test
// build's second CLI (wmr-nmpc-cli-extended), it must reach the menus, the flags, the files,
// the logs and both solvers with no other edit.
#include "tests/terminal_penalty.hpp"

#include "core/model/unicycle.hpp"
#include "core/ocp/terminal_designs.hpp"
#include "core/settings/parameter.hpp"
#include "core/util/dual.hpp"

namespace {

using namespace wmr;

class TerminalPenalty final : public TerminalIngredient {
 public:
  explicit TerminalPenalty(double p) : p_(p) {}
  int rows() const override { return 0; }
  void bounds(double*, double*) const override {}
  void constraints(const State&, const ReferenceSample&, double*) const override {}
  void jacobian(const State&, const ReferenceSample&, int, int, TripletSink&) const override {}
  double cost(const State& x, const ReferenceSample& r) const override { return value(x(0), x(1), x(2), r); }
  void addCostGradient(const State& x, const ReferenceSample& r, double* g) const override {
    const auto c = value(ad::seed1<3>(x(0), 0), ad::seed1<3>(x(1), 1), ad::seed1<3>(x(2), 2), r);
    for (int i = 0; i < 3; ++i) g[i] += c.d[i];
  }
  bool curved() const override { return true; }
  void hessian(const State& x, const ReferenceSample& r, double sigma, const double*, int col0,
               TripletSink& out) const override {
    const auto c = value(ad::seed2<3>(x(0), 0), ad::seed2<3>(x(1), 1), ad::seed2<3>(x(2), 2), r);
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b <= a; ++b) out.add(col0 + a, col0 + b, sigma * ad::hessian(c, a, b));
  }

 private:
  template <class T>
  T value(const T& x, const T& y, const T& th, const ReferenceSample& r) const {
    const auto e = unicycle::error(x, y, th, r.x, r.y, r.theta);
    return 0.5 * p_ * (e.xe * e.xe + e.ye * e.ye + e.the * e.the);
  }
  double p_;
};

const TerminalDesign kPenalty = registerTerminalDesign(
    {.name = "penalty",
     .label = "Terminal penalty (P/2)|x_e(T)|^2 (test build)",
     .legend = "penalty P|x_e(T)|^2/2",
     .description = "terminal penalty (P/2)|x_e(T)|^2, no terminal constraint"},
    [](const ParameterValues& v) {
      const auto p = v.find("penalty_p");
      return std::make_shared<TerminalPenalty>(p == v.end() ? settings::parameter("penalty_p").initial : p->second);
    });

[[maybe_unused]] const settings::Parameter& kWeight = settings::registerParameter({
    .name = "penalty_p",
    .section = settings::Section::Controller,
    .range = limits::kWeight,
    .help = "the terminal penalty's weight P",
    .initial = 50.0,
    .design = kPenalty,
});

}  // namespace

namespace wmr::test {
TerminalDesign terminalPenalty() { return kPenalty; }
}  // namespace wmr::test
