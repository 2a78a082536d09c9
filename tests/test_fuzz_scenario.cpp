// A seeded fuzzer for scenario files: malformed and extreme files made from the catalogue's,
// a bounded number of cases. Invariants: the reader never crashes or hangs, refuses a bad
// file with a ScenarioError that names what is wrong (and never another exception), and
// every file it accepts is inside the limits of core/scenario/limits.hpp; a short closed loop
// on an accepted file only ever commands finite controls inside (21).
#include <QtTest>

#include <random>
#include <string>
#include <vector>

#include "core/experiment/runner.hpp"
#include "core/scenario/catalogue.hpp"
#include "core/scenario/limits.hpp"
#include "core/settings/scenario_io.hpp"
#include "core/simulation/simulator.hpp"

using namespace wmr;

namespace {

// Numbers a careless or hostile file might hold.
const std::vector<std::string> kExtremeNumbers = {
    "0",     "-0",       "1e308",  "-1e308", "1e-320", "1e999", "-1e999", "4294967296",
    "1e9",   "0.000001", "1e-300", "2000",   "2001",   "-1",    "0030",   "1.",
    ".5",    "1e",       "--1",    "+1",     "0x10",   "NaN",   "Infinity", "86400.0001",
    "1e6",   "1000001",  "1e4",    "10000.5", "3.5e7", "-100.1"};

const std::vector<std::string> kOtherValues = {
    "null", "true", "false", "\"\"", "\"x\"", "[]", "{}", "[1,2,3]", "{\"a\":1}", "\"\\u0000\"",
    "\"\xC3\x28\"", "\"\\ud800\"", "[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[1]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]"};

// Spans of the text that hold a number (one mutation target each).
std::vector<std::pair<size_t, size_t>> numberSpans(const std::string& t) {
  std::vector<std::pair<size_t, size_t>> out;
  bool inString = false;
  for (size_t i = 0; i < t.size(); ++i) {
    if (t[i] == '"' && (i == 0 || t[i - 1] != '\\')) inString = !inString;
    if (inString) continue;
    if (t[i] == '-' || (t[i] >= '0' && t[i] <= '9')) {
      size_t j = i;
      while (j < t.size() && std::string("+-.eE0123456789").find(t[j]) != std::string::npos) ++j;
      out.emplace_back(i, j - i);
      i = j;
    }
  }
  return out;
}

std::string mutate(std::string t, std::mt19937& rng) {
  std::uniform_int_distribution<int> op(0, 8);
  const auto pick = [&](size_t n) { return std::uniform_int_distribution<size_t>(0, n - 1)(rng); };
  const int rounds = 1 + int(pick(3));
  for (int r = 0; r < rounds && !t.empty(); ++r) {
    switch (op(rng)) {
      case 0: case 1: case 2: {  // a number becomes an extreme one
        const auto spans = numberSpans(t);
        if (spans.empty()) break;
        const auto [at, len] = spans[pick(spans.size())];
        t.replace(at, len, kExtremeNumbers[pick(kExtremeNumbers.size())]);
        break;
      }
      case 3: {  // a number becomes a value of another type
        const auto spans = numberSpans(t);
        if (spans.empty()) break;
        const auto [at, len] = spans[pick(spans.size())];
        t.replace(at, len, kOtherValues[pick(kOtherValues.size())]);
        break;
      }
      case 4: t.erase(pick(t.size()), 1 + pick(8)); break;            // bytes lost
      case 5: t.insert(pick(t.size()), 1, char(pick(256))); break;    // a byte of noise
      case 6: t.resize(pick(t.size())); break;                         // truncated
      case 7: {  // a member repeated or renamed
        const size_t q = t.find('"', pick(t.size()));
        if (q == std::string::npos) break;
        const size_t e = t.find('"', q + 1);
        if (e == std::string::npos) break;
        if (pick(2)) t.insert(q, t.substr(q, e - q + 1) + ": 1, ");
        else t.insert(q + 1, "x");
        break;
      }
      default: {  // a whole-file oddity
        const std::vector<std::string> odd = {"", "{", "}", "[]", "null", "{\"format\": 1}",
                                              std::string(3000, '['), std::string(1 << 12, ' ') + "{}"};
        t = odd[pick(odd.size())];
        break;
      }
    }
  }
  return t;
}

bool insideLimits(const Scenario& s) {
  namespace L = limits;
  const auto pose = [](const Pose& p) {
    return L::kPosition.contains(p.x) && L::kPosition.contains(p.y) && L::kAngle.contains(p.theta);
  };
  const Weights& w = s.weights;
  return pose(s.start) && (s.reference.kind != ReferenceKind::Parking || pose(s.reference.goal)) &&
         L::kDuration.contains(s.duration) && L::kDt.contains(s.dt) && L::kN.contains(s.N) &&
         L::kWeight.contains(w.q11) && L::kWeight.contains(w.q22) && L::kWeight.contains(w.q33) &&
         L::kWeight.contains(w.r11) && L::kWeight.contains(w.r22) && L::kGain.contains(s.gains.alpha) &&
         L::kGain.contains(s.gains.beta) && L::kVMin.contains(s.bounds.v_min) &&
         L::kVMax.contains(s.bounds.v_max) && L::kOmegaMin.contains(s.bounds.omega_min) &&
         L::kOmegaMax.contains(s.bounds.omega_max) && !L::runSizeError(s) && s.steps() >= 1;
}

}  // namespace

class TestFuzzScenario : public QObject {
  Q_OBJECT
 private slots:
  void malformedAndExtremeFiles() {
    std::mt19937 rng(20261216);
    std::vector<std::string> seeds;
    for (const Scenario& s : paperScenarios()) seeds.push_back(scenarioToJson(s));
    int accepted = 0, refused = 0, loopsRun = 0;
    const int cases = 3000;
    for (int i = 0; i < cases; ++i) {
      const std::string text = mutate(seeds[size_t(i) % seeds.size()], rng);
      Scenario s;
      try {
        s = scenarioFromJson(text);
      } catch (const ScenarioError& e) {
        ++refused;
        // What is wrong is said: a field, or a reason that points into the text.
        QVERIFY2(!e.reason.empty(), qPrintable(QString("case %1: an empty reason").arg(i)));
        continue;
      } catch (const std::exception& e) {
        QFAIL(qPrintable(QString("case %1: %2 instead of a ScenarioError").arg(i).arg(e.what())));
      }
      ++accepted;
      QVERIFY2(insideLimits(s), qPrintable(QString("case %1 accepted outside the limits:\n%2")
                                               .arg(i).arg(QString::fromStdString(text.substr(0, 600)))));
      // A few steps of the closed loop on what was accepted (small horizons only, to keep
      // the case count bounded in time): every control finite and inside (21).
      if (loopsRun < 60 && s.N <= 60) {
        ++loopsRun;
        s.duration = std::min(s.duration, 3 * s.dt);
        Simulator sim;
        RunSettings settings{.scenario = s};
        settings.solver.maxIterations = 30;
        ClosedLoopRunner runner(settings, sim);
        runner.run();
        for (const StepRecord& r : runner.records())
          QVERIFY2(r.u.allFinite() && s.bounds.contains(r.u),
                   qPrintable(QString("case %1, step %2: u = (%3, %4)").arg(i).arg(r.k).arg(r.u(0)).arg(r.u(1))));
      }
    }
    qInfo("%d cases: %d refused with a reason, %d accepted inside the limits, %d closed loops run",
          cases, refused, accepted, loopsRun);
    QVERIFY(refused > cases / 2);
    QVERIFY(accepted > 20);  // the fuzzer also makes valid files, not only garbage
  }
};

QTEST_APPLESS_MAIN(TestFuzzScenario)
#include "test_fuzz_scenario.moc"
