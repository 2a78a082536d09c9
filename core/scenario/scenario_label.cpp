#include "core/scenario/scenario_label.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/scenario/catalogue.hpp"

namespace wmr {

namespace {

constexpr const char* kCustomPrefix = "custom-";

bool same(double a, double b) {
  return a == b || std::abs(a - b) <= 1e-9 * std::max({1.0, std::abs(a), std::abs(b)});
}

bool samePose(const Pose& a, const Pose& b) { return same(a.x, b.x) && same(a.y, b.y) && same(a.theta, b.theta); }

bool sameSinusoid(const SinusoidParams& a, const SinusoidParams& b) {
  return same(a.cx, b.cx) && same(a.ax, b.ax) && same(a.wx, b.wx) && same(a.px, b.px) && same(a.cy, b.cy) &&
         same(a.ay, b.ay) && same(a.wy, b.wy) && same(a.py, b.py);
}

// Four significant digits, and no "-0" for a value that is zero but for rounding.
std::string number(double v) {
  if (std::abs(v) < 5e-10) v = 0.0;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

std::string pose(const Pose& p) {
  std::string out(1, '(');
  out += number(p.x);
  out += " m, ";
  out += number(p.y);
  out += " m, ";
  out += number(p.theta * 180.0 / std::numbers::pi);
  out += " deg)";
  return out;
}

std::string task(const Scenario& s) {
  switch (s.reference.kind) {
    case ReferenceKind::Parking: return std::string("parking to ").append(pose(s.reference.goal));
    case ReferenceKind::Circle: return "tracking of the circle (19)";
    case ReferenceKind::Eight: return "tracking of the figure eight (20)";
    case ReferenceKind::Sinusoid: return "tracking of a sinusoidal path (2)";
  }
  return std::string("parking to ").append(pose(s.reference.goal));
}

}  // namespace

std::vector<std::string> contentDifferences(const Scenario& a, const Scenario& b) {
  std::vector<std::string> out;
  const ReferenceSpec &ra = a.reference, &rb = b.reference;
  if (ra.kind != rb.kind) out.push_back("reference");
  else if (ra.kind == ReferenceKind::Parking && !samePose(ra.goal, rb.goal)) out.push_back("goal");
  else if (ra.kind != ReferenceKind::Parking && !sameSinusoid(ra.sinusoid, rb.sinusoid)) out.push_back("path");
  if (!samePose(a.start, b.start)) out.push_back("start");
  if (!same(a.dt, b.dt)) out.push_back("dt");
  if (a.N != b.N) out.push_back("N");
  const Weights &wa = a.weights, &wb = b.weights;
  if (!same(wa.q11, wb.q11) || !same(wa.q22, wb.q22) || !same(wa.q33, wb.q33)) out.push_back("Q");
  if (!same(wa.r11, wb.r11) || !same(wa.r22, wb.r22)) out.push_back("R");
  if (!same(a.gains.alpha, b.gains.alpha)) out.push_back("alpha");
  if (!same(a.gains.beta, b.gains.beta)) out.push_back("beta");
  const InputBounds &ba = a.bounds, &bb = b.bounds;
  if (!same(ba.v_min, bb.v_min) || !same(ba.v_max, bb.v_max) || !same(ba.omega_min, bb.omega_min) ||
      !same(ba.omega_max, bb.omega_max))
    out.push_back("bounds");
  return out;
}

const Scenario* catalogueOrigin(const Scenario& s) {
  std::string_view name = s.name;
  if (name.rfind(kCustomPrefix, 0) == 0) name.remove_prefix(std::string_view(kCustomPrefix).size());
  for (const Scenario& c : paperScenarios())
    if (c.name == name) return &c;
  return nullptr;
}

Scenario labelledByContent(Scenario s) {
  const Scenario* origin = catalogueOrigin(s);
  if (!origin) return s;
  for (const Scenario& c : paperScenarios()) {
    if (!sameContent(s, c)) continue;
    s.name = c.name;
    s.description = c.description;
    return s;
  }
  std::string changed;
  for (const std::string& d : contentDifferences(s, *origin)) changed += (changed.empty() ? "" : ", ") + d;
  std::string what = task(s);
  if (!samePose(s.start, origin->start)) what.append(" starting at ").append(pose(s.start));
  s.name = kCustomPrefix + origin->name;
  s.description = "Custom " + what + ", from " + origin->name + " (changed: " + changed + ")";
  return s;
}

}  // namespace wmr
