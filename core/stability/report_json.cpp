#include "core/stability/report_json.hpp"

#include <nlohmann/json.hpp>

namespace wmr {

namespace {

json::Ordered check(const ConditionCheck& c) {
  return {{"lhs", c.lhs},           {"rhs", c.rhs},
                      {"margin", c.margin},     {"satisfied", c.satisfied},
                      {"tight", c.tight}};
}

json::Ordered interval(const Interval& iv) {
  if (iv.empty) return {{"empty", true}};
  return {{"empty", false}, {"lo", iv.lo}, {"hi", iv.hi}};
}

}  // namespace

json::Ordered toJson(const StabilityReport& r) {
  json::Ordered invalid = json::Ordered::array();
  for (const auto& s : r.invalid) invalid.push_back(s);
  json::Ordered o{{"valid", r.valid()}, {"invalid", std::move(invalid)}};
  if (r.valid()) {
    o["c17a"] = check(r.c17a);
    o["c17b"] = check(r.c17b);
    o["alpha_interval"] = interval(r.alphaInterval);
    o["beta_interval"] = interval(r.betaInterval);
  }
  o["satisfied"] = r.satisfied();
  o["summary"] = r.summary();
  return o;
}

json::Ordered toJson(const RegionMembership& m) {
  return {{"x_dominance", m.xDominance},   {"sign_product", m.signProduct},
                      {"x_dominates", m.xDominates},   {"sign_strict", m.signStrict},
                      {"sign_closed", m.signClosed},   {"inside_strict", m.insideStrict()},
                      {"inside_closed", m.insideClosed()}};
}

}  // namespace wmr
