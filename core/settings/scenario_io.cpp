#include "core/settings/scenario_io.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "core/scenario/catalogue.hpp"
#include "core/scenario/limits.hpp"
#include "core/settings/json_reader.hpp"
#include "core/settings/parameter.hpp"
#include "core/settings/run_settings.hpp"
#include "core/util/json_io.hpp"
#include "core/util/regular_file.hpp"

#include <nlohmann/json.hpp>

namespace wmr {

namespace {

constexpr const char* kFormat = "wmr-nmpc-scenario";
// Version 2 holds each weight under its own name ("q11"), as the log, the flags and the
// studies spell it; version 1 (main until 2026-12) held the arrays "Q" and "R".
constexpr int kVersion = 2;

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

// The rows that version 1 held in its "Q" and "R" arrays.
bool isWeight(std::string_view name) {
  for (const char* w : {"q11", "q22", "q33", "r11", "r22"})
    if (name == w) return true;
  return false;
}

// The members of one file object that the table of parameters puts there. The built-in
// rows of the controller are required (the weights may be version 1's arrays instead); the
// bounds, and every registered row, keep their values where a file leaves them out.
void readSection(Reader& r, settings::Section section, Scenario& s, bool weightsInArrays) {
  RunSettings rs;
  rs.scenario = std::move(s);
  for (const settings::Parameter& p : settings::parameters()) {
    if (p.section != section) continue;
    if (auto why = p.whyNotFor(rs.scenario)) {  // another design's parameter
      if (r.optional(p.fileKey())) throw ScenarioError(r.field(p.fileKey()), *why);
      continue;
    }
    if (weightsInArrays && isWeight(p.name)) {
      if (r.optional(p.fileKey()))
        throw ScenarioError(r.field(p.fileKey()), "the weights are given twice, here and in Q and R");
      continue;
    }
    const bool required = section == settings::Section::Controller && p.get != nullptr;
    const double v = r.number(p.fileKey(), p.value(rs), required, p.range, p.integer);
    p.assign(rs, v);  // its range checked by number(); the run's size once all is read
  }
  s = std::move(rs.scenario);
}

json::Ordered writeSection(settings::Section section, const Scenario& s) {
  RunSettings rs;
  rs.scenario = s;
  json::Ordered o = json::Ordered::object();
  for (const settings::Parameter& p : settings::parameters()) {
    if (p.section != section || !p.appliesTo(s)) continue;
    if (p.integer) o[p.fileKey()] = std::llround(p.value(rs));
    else o[p.fileKey()] = p.value(rs);
  }
  return o;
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
  const double version = r.number("version", kVersion, false, limits::Range{1, 1e9}, true);
  if (version > kVersion)
    throw ScenarioError("version", "unsupported version " + settings::numberText(version) +
                                       " (this build reads versions 1 and 2)");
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
                          "unknown design \"" + design + "\" (expected " + terminalDesignNames() + ")");
    s.design = *d;
    // Version 1 (and a hand-written file that names no version) may hold Q and R as arrays;
    // Q and R must be positive definite (paper, after (7)).
    const bool arrays = c.optional("Q") || c.optional("R");
    if (arrays) {
      const auto q = Reader::numbers(c.required("Q"), "controller.Q", 3, limits::kWeight);
      const auto rr = Reader::numbers(c.required("R"), "controller.R", 2, limits::kWeight);
      s.weights = Weights{q[0], q[1], q[2], rr[0], rr[1]};
    }
    readSection(c, settings::Section::Controller, s, arrays);
    c.finish();
  }
  if (const json::Document* b = r.optional("bounds")) {
    Reader br(*b, "bounds");
    readSection(br, settings::Section::Bounds, s, false);
    br.finish();
  }
  if (s.duration < s.dt) throw ScenarioError("duration", "shorter than one step dt");
  if (auto e = limits::runSizeError(s)) throw ScenarioError("duration", *e);
  r.finish();
  return s;
}

std::string scenarioToJson(const Scenario& s) { return json::write(scenarioToDocument(s)) + "\n"; }

json::Ordered scenarioToDocument(const Scenario& s) {
  json::Ordered controller = {{"design", std::string(toString(s.design))}};
  controller.update(writeSection(settings::Section::Controller, s));
  return {
      {"format", kFormat},
      {"version", kVersion},
      {"name", s.name},
      {"description", s.description},
      {"reference", writeReference(s.reference)},
      {"start", writePose(s.start)},
      {"duration", s.duration},
      {"controller", controller},
      {"bounds", writeSection(settings::Section::Bounds, s)},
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
