#pragma once
// The settings a parameter study can sweep: every row of the table of parameters
// (core/settings/parameter.hpp), the built-in ones (Q, R of (13), alpha, beta of (15), N, dt,
// the goal and start, the bounds (21), the duration, the simulator's effects) and any that
// were registered. The CLI, the app, the lessons and the tests sweep the same things, under
// the names, units and ranges of that table.
#include <optional>
#include <string>
#include <string_view>

#include "core/settings/parameter.hpp"
#include "core/settings/run_settings.hpp"

namespace wmr::study {

// A parameter is a row of the table; its address names it.
using Param = const settings::Parameter*;
using ParamInfo = settings::Parameter;

inline const std::deque<settings::Parameter>& params() { return settings::parameters(); }
inline const ParamInfo& info(Param p) { return *p; }
// The row of that name; throws std::invalid_argument for a name the table does not hold
// (for names that are fixed in code: the lessons' N, a test's q22).
inline Param param(std::string_view name) { return &settings::parameter(name); }
// A value as the study's messages print it: six significant digits.
inline std::string number(double v) { return settings::messageNumber(v); }
// The parameter of that name or alias (case does not matter), or nothing.
inline std::optional<Param> findParam(std::string_view name) {
  if (const settings::Parameter* p = settings::findParameter(name)) return p;
  return std::nullopt;
}
// "dt, N, q11, ...": every name, for messages and help.
inline std::string paramNames() { return settings::parameterNames(); }

// What one grid point runs: a scenario and the simulator it runs on (the solver of a study is
// the study's, StudyConfig::solver).
using CellSettings = RunSettings;

// The value of p in these settings (what the base study has before a sweep).
inline double valueOf(const CellSettings& c, Param p) { return p->value(c); }
// Sets p to v. Returns what is wrong with v for p (outside the table's range, a goal heading
// for a tracking scenario, a run grown too large ...), nothing when v was set.
inline std::optional<std::string> apply(CellSettings& c, Param p, double v) { return p->apply(c, v); }

}  // namespace wmr::study
