#include "core/stability/report_json.hpp"

namespace wmr {

namespace {

json::Value check(const ConditionCheck& c) {
  return json::Object{{"lhs", c.lhs},           {"rhs", c.rhs},
                      {"margin", c.margin},     {"satisfied", c.satisfied},
                      {"tight", c.tight}};
}

json::Value interval(const Interval& iv) {
  if (iv.empty) return json::Object{{"empty", true}};
  return json::Object{{"empty", false}, {"lo", iv.lo}, {"hi", iv.hi}};
}

}  // namespace

json::Value toJson(const StabilityReport& r) {
  json::Array invalid;
  for (const auto& s : r.invalid) invalid.emplace_back(s);
  json::Object o{{"valid", r.valid()}, {"invalid", std::move(invalid)}};
  if (r.valid()) {
    o.emplace_back("c17a", check(r.c17a));
    o.emplace_back("c17b", check(r.c17b));
    o.emplace_back("alpha_interval", interval(r.alphaInterval));
    o.emplace_back("beta_interval", interval(r.betaInterval));
  }
  o.emplace_back("satisfied", r.satisfied());
  o.emplace_back("summary", r.summary());
  return o;
}

json::Value toJson(const RegionMembership& m) {
  return json::Object{{"x_dominance", m.xDominance},   {"sign_product", m.signProduct},
                      {"x_dominates", m.xDominates},   {"sign_strict", m.signStrict},
                      {"sign_closed", m.signClosed},   {"inside_strict", m.insideStrict()},
                      {"inside_closed", m.insideClosed()}};
}

}  // namespace wmr
