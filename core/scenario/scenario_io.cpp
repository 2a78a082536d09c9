#include "core/scenario/scenario_io.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "core/scenario/catalogue.hpp"
#include "core/scenario/json_reader.hpp"
#include "core/scenario/limits.hpp"
#include "core/util/json_io.hpp"
#include "core/util/regular_file.hpp"

#include <nlohmann/json.hpp>

namespace wmr {

namespace {

constexpr const char* kFormat = "wmr-nmpc-scenario";
constexpr int kVersion = 1;

using Reader = JsonObjectReader;

Pose readPose(const json::Document& v, const std::string& path) {
  Reader r(v, path);
  Pose p;
  p.x = r.number("x", 0, true, limits::kPosition);
  p.y = r.number("y", 0, true, limits::kPosition);
  p.theta = r.number("theta", 0, true, limits::kAngle);
  r.finish();
  return p;
}

json::Ordered writePose(const Pose& p) {
  return {{"x", p.x}, {"y", p.y}, {"theta", p.theta}};
}

ReferenceSpec readReference(const json::Document& v, const std::string& path) {
  Reader r(v, path);
  ReferenceSpec spec;
  const std::string type = r.string("type", "", true);
  if (type == "parking") {
    spec.kind = ReferenceKind::Parking;
    spec.goal = readPose(r.required("goal"), r.field("goal"));
    r.finish();
    return spec;
  }
  if (type == "circle") {
    spec.kind = ReferenceKind::Circle;
    spec.sinusoid = SinusoidParams::circle19();
  } else if (type == "eight") {
    spec.kind = ReferenceKind::Eight;
    spec.sinusoid = SinusoidParams::eight20();
  } else if (type == "sinusoid") {
    spec.kind = ReferenceKind::Sinusoid;
  } else {
    throw ScenarioError(r.field("type"), "unknown reference type \"" + type +
                                             "\" (expected parking, circle, eight or sinusoid)");
  }
  // Each parameter may be given; circle and eight default to (19) and (20).
  const bool all = spec.kind == ReferenceKind::Sinusoid;
  SinusoidParams& p = spec.sinusoid;
  p.cx = r.number("cx", p.cx, all, limits::kPosition);
  p.ax = r.number("ax", p.ax, all, limits::kPosition);
  p.wx = r.number("wx", p.wx, all, limits::kFrequency);
  p.px = r.number("px", p.px, all, limits::kAngle);
  p.cy = r.number("cy", p.cy, all, limits::kPosition);
  p.ay = r.number("ay", p.ay, all, limits::kPosition);
  p.wy = r.number("wy", p.wy, all, limits::kFrequency);
  p.py = r.number("py", p.py, all, limits::kAngle);
  if (p.ax * p.wx == 0.0 && p.ay * p.wy == 0.0)
    throw ScenarioError(path, "the trajectory does not move (ax*wx and ay*wy are both 0)");
  r.finish();
  return spec;
}

json::Ordered writeReference(const ReferenceSpec& spec) {
  if (spec.kind == ReferenceKind::Parking) return {{"type", "parking"}, {"goal", writePose(spec.goal)}};
  const SinusoidParams& p = spec.sinusoid;
  return {{"type", std::string(toString(spec.kind))},
                      {"cx", p.cx}, {"ax", p.ax}, {"wx", p.wx}, {"px", p.px},
                      {"cy", p.cy}, {"ay", p.ay}, {"wy", p.wy}, {"py", p.py}};
}

// A name is one line of text: it heads the log's metadata, the app's title and file names,
// where a control character (a NUL above all, which the log's reader refuses) would break
// them. A description may hold tabs and line breaks (the log writes them as spaces).
void refuseControlCharacters(const char* field, const std::string& text, bool allowLineBreaks) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (allowLineBreaks && (c == '\t' || c == '\n' || c == '\r')) continue;
    if (c < 0x20 || c == 0x7f) {
      char code[8];
      std::snprintf(code, sizeof code, "U+%04X", unsigned(c));
      throw ScenarioError(field, std::string("holds the control character ") + code + " at byte " +
                                     std::to_string(i + 1) + (allowLineBreaks ? "" : ": a name is one line of printable text"));
    }
  }
}

}  // namespace

json::Document parseScenarioText(const std::string& text) {
  try {
    return json::parse(text);
  } catch (const json::ParseError& e) {
    throw ScenarioError(e.path, e.reason);
  }
}

Scenario scenarioFromJson(const std::string& text) { return scenarioFromDocument(parseScenarioText(text), {}); }

Scenario scenarioFromDocument(const json::Document& doc, const std::vector<std::string>& sections) {
  Scenario s;
  Reader r(doc, "");
  for (const std::string& section : sections) r.leave(section);
  const std::string format = r.string("format", kFormat, false);
  if (format != kFormat)
    throw ScenarioError("format", "expected \"" + std::string(kFormat) + "\", got \"" + format + "\"");
  const double version = r.number("version", kVersion, false, limits::Range{1, 1e9});
  if (version != kVersion)
    throw ScenarioError("version", "unsupported version " + std::to_string(version) +
                                       " (this build reads version 1)");
  s.name = r.string("name", "", true);
  if (s.name.empty()) throw ScenarioError("name", "must not be empty");
  refuseControlCharacters("name", s.name, false);
  s.description = r.string("description", "", false);
  refuseControlCharacters("description", s.description, true);
  s.reference = readReference(r.required("reference"), "reference");
  s.start = readPose(r.required("start"), "start");
  s.duration = r.number("duration", 30, true, limits::kDuration);

  {
    Reader c(r.required("controller"), "controller");
    const std::string design = c.string("design", "equality", false);
    const auto d = parseTerminalDesign(design);
    if (!d)
      throw ScenarioError("controller.design",
                          "unknown design \"" + design + "\" (expected equality, region or none)");
    s.design = *d;
    s.dt = c.number("dt", 0.3, true, limits::kDt);
    s.N = static_cast<int>(c.number("N", 30, true, limits::kN, true));
    // Q and R must be positive definite (paper, after (7)).
    const auto q = Reader::numbers(c.required("Q"), "controller.Q", 3, limits::kWeight);
    const auto rr = Reader::numbers(c.required("R"), "controller.R", 2, limits::kWeight);
    s.weights = Weights{q[0], q[1], q[2], rr[0], rr[1]};
    s.gains.alpha = c.number("alpha", 0, true, limits::kGain);
    s.gains.beta = c.number("beta", 0, true, limits::kGain);
    c.finish();
  }
  if (const json::Document* b = r.optional("bounds")) {
    Reader br(*b, "bounds");
    InputBounds& bo = s.bounds;
    bo.vMin = br.number("v_min", bo.vMin, true, limits::kVMin);
    bo.vMax = br.number("v_max", bo.vMax, true, limits::kVMax);
    bo.omegaMin = br.number("omega_min", bo.omegaMin, true, limits::kOmegaMin);
    bo.omegaMax = br.number("omega_max", bo.omegaMax, true, limits::kOmegaMax);
    br.finish();
  }
  if (s.duration < s.dt) throw ScenarioError("duration", "shorter than one step dt");
  if (auto e = limits::runSizeError(s)) throw ScenarioError("duration", *e);
  r.finish();
  return s;
}

std::string scenarioToJson(const Scenario& s) { return json::write(scenarioToDocument(s)) + "\n"; }

json::Ordered scenarioToDocument(const Scenario& s) {
  const Weights& w = s.weights;
  return {
      {"format", kFormat},
      {"version", kVersion},
      {"name", s.name},
      {"description", s.description},
      {"reference", writeReference(s.reference)},
      {"start", writePose(s.start)},
      {"duration", s.duration},
      {"controller", json::Ordered{{"design", std::string(toString(s.design))},
                                  {"dt", s.dt},
                                  {"N", s.N},
                                  {"Q", json::Ordered::array({w.q11, w.q22, w.q33})},
                                  {"R", json::Ordered::array({w.r11, w.r22})},
                                  {"alpha", s.gains.alpha},
                                  {"beta", s.gains.beta}}},
      {"bounds", json::Ordered{{"v_min", s.bounds.vMin},
                              {"v_max", s.bounds.vMax},
                              {"omega_min", s.bounds.omegaMin},
                              {"omega_max", s.bounds.omegaMax}}},
  };
}

std::string readScenarioText(const std::string& path) {
  // A scenario is a few hundred bytes: anything far larger (or endless, as /dev/zero) is
  // not one, and is refused after its first MiB.
  constexpr std::size_t kMaxBytes = 1 << 20;
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw ScenarioError("", path + " is a directory, not a scenario file");
  if (const std::string why = notARegularFile(path); !why.empty()) throw ScenarioError("", why);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError("", "cannot open scenario file " + path);
  // Read at most one byte more than allowed: a pipe or a device has no size to ask for.
  std::string text(kMaxBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMaxBytes)
    throw ScenarioError("", path + " is larger than the 1 MiB a scenario file may have");
  return text;
}

Scenario loadScenarioFile(const std::string& path) {
  const std::string text = readScenarioText(path);
  try {
    return scenarioFromJson(text);
  } catch (const ScenarioError& e) {
    throw ScenarioError(e.field, e.reason, path);
  }
}

void saveScenarioFile(const Scenario& s, const std::string& path) { writeScenarioText(scenarioToJson(s), path); }

void writeScenarioText(const std::string& text, const std::string& path) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw ScenarioError("", "cannot write scenario file " + path);
  out << text;
  if (!out) throw ScenarioError("", "error while writing " + path);
}

bool isCatalogueName(const std::string& nameOrPath) {
  if (findScenario(nameOrPath)) return true;
  if (nameOrPath.find('/') == std::string::npos && nameOrPath.find(".json") == std::string::npos) {
    std::string names;
    for (const auto& s : paperScenarios()) names += (names.empty() ? "" : ", ") + s.name;
    throw ScenarioError("", "no scenario named \"" + nameOrPath + "\" (catalogue: " + names +
                                "; or give a .json file)");
  }
  return false;
}

Scenario resolveScenario(const std::string& nameOrPath) {
  return isCatalogueName(nameOrPath) ? *findScenario(nameOrPath) : loadScenarioFile(nameOrPath);
}

}  // namespace wmr
