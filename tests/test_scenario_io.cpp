// Scenario files: every catalogued scenario round-trips, and broken files say which
// field is wrong and why.
#include <QTemporaryDir>
#include <functional>
#include <numbers>
#include <QtTest>

#include "core/scenario/catalogue.hpp"
#include "core/scenario/limits.hpp"
#include "core/settings/scenario_io.hpp"
#include "core/scenario/scenario_label.hpp"

using namespace wmr;

namespace {

bool same(const Scenario& a, const Scenario& b) {
  const auto& w = a.weights;
  const auto& v = b.weights;
  return a.name == b.name && a.description == b.description &&
         a.reference.kind == b.reference.kind && a.reference.goal.x == b.reference.goal.x &&
         a.reference.goal.y == b.reference.goal.y &&
         a.reference.goal.theta == b.reference.goal.theta &&
         a.reference.sinusoid.ax == b.reference.sinusoid.ax &&
         a.reference.sinusoid.wy == b.reference.sinusoid.wy && a.start.x == b.start.x &&
         a.start.theta == b.start.theta && a.duration == b.duration && a.design == b.design &&
         a.dt == b.dt && a.N == b.N && w.q11 == v.q11 && w.q22 == v.q22 && w.q33 == v.q33 &&
         w.r11 == v.r11 && w.r22 == v.r22 && a.gains.alpha == b.gains.alpha &&
         a.gains.beta == b.gains.beta && a.bounds.v_min == b.bounds.v_min &&
         a.bounds.omega_max == b.bounds.omega_max;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto p = text.find(from);
  if (p == std::string::npos) throw std::runtime_error("test fixture: '" + from + "' not found");
  return text.replace(p, from.size(), to);
}

}  // namespace

class TestScenarioIo : public QObject {
  Q_OBJECT
 private slots:
  void catalogueHasPaperExperiments() {
    QCOMPARE(int(paperScenarios().size()), 10);
    const Scenario p = *findScenario("parallel-270");
    QCOMPARE(p.reference.goal.x, 0.0);
    QCOMPARE(p.reference.goal.y, 2.0);
    QVERIFY(std::abs(p.reference.goal.theta - 3 * M_PI / 2) < 1e-12);
    QCOMPARE(p.dt, 0.3);
    QCOMPARE(p.N, 30);
    const Scenario e = *findScenario("eight");
    QCOMPARE(e.duration, 45.0);
    QCOMPARE(e.dt, 0.2);
    QCOMPARE(e.weights.r22, 0.125);
    QCOMPARE(e.gains.beta, 8.0);
    QVERIFY(!findScenario("forward-45"));
  }

  void roundTripEveryScenario() {
    QTemporaryDir dir;
    for (const auto& s : paperScenarios()) {
      const Scenario back = scenarioFromJson(scenarioToJson(s));
      QVERIFY2(same(s, back), s.name.c_str());
      const std::string path = dir.filePath(QString::fromStdString(s.name + ".json")).toStdString();
      saveScenarioFile(s, path);
      QVERIFY2(same(s, loadScenarioFile(path)), s.name.c_str());
      QVERIFY(same(s, resolveScenario(path)));
    }
  }

  // Every catalogue scenario with each limited value at the ends of its range (limits.hpp)
  // saves and loads back unchanged: the table the app's fields use is the one the reader
  // uses. Just beyond an end, the file is refused with the field and the range named.
  void edgeValuesRoundTrip() {
    QTemporaryDir dir;
    struct Edge {
      const char* field;
      const limits::Range* range;
      std::function<double&(Scenario&)> at;
    };
    const std::vector<Edge> edges{
        {"controller.dt", &limits::kDt, [](Scenario& s) -> double& { return s.dt; }},
        {"controller.q22", &limits::kWeight, [](Scenario& s) -> double& { return s.weights.q22; }},
        {"controller.r11", &limits::kWeight, [](Scenario& s) -> double& { return s.weights.r11; }},
        {"controller.alpha", &limits::kGain, [](Scenario& s) -> double& { return s.gains.alpha; }},
        {"controller.beta", &limits::kGain, [](Scenario& s) -> double& { return s.gains.beta; }},
        {"start.x", &limits::kPosition, [](Scenario& s) -> double& { return s.start.x; }},
        {"start.theta", &limits::kAngle, [](Scenario& s) -> double& { return s.start.theta; }},
        {"bounds.v_max", &limits::kVMax, [](Scenario& s) -> double& { return s.bounds.v_max; }},
        {"bounds.omega_min", &limits::kOmegaMin, [](Scenario& s) -> double& { return s.bounds.omega_min; }},
    };
    for (const Scenario& base : paperScenarios()) {
      for (const Edge& e : edges) {
        const limits::Range& r = *e.range;
        for (double v : {r.loOpen ? r.lo + 1e-9 * std::max(1.0, std::abs(r.lo)) : r.lo, r.hi}) {
          Scenario s = base;
          e.at(s) = v;
          const std::string path = dir.filePath("edge.json").toStdString();
          saveScenarioFile(s, path);
          Scenario back;
          try {
            back = loadScenarioFile(path);
          } catch (const ScenarioError& err) {
            QFAIL(qPrintable(QString("%1 %2 = %3: %4").arg(base.name.c_str(), e.field).arg(v).arg(err.what())));
          }
          QVERIFY2(same(s, back), qPrintable(QString("%1 %2 = %3").arg(base.name.c_str(), e.field).arg(v)));
        }
        Scenario s = base;
        e.at(s) = r.hi * (1 + 1e-12) + 1e-9;  // just beyond the top: refused by name
        try {
          scenarioFromJson(scenarioToJson(s));
          QFAIL(qPrintable(QString("%1 above its range was accepted").arg(e.field)));
        } catch (const ScenarioError& err) {
          QCOMPARE(QString::fromStdString(err.field), QString(e.field));
          QVERIFY2(QString::fromStdString(err.reason).contains(QString::fromStdString(r.text())), err.what());
        }
      }
      // N at both ends, and the longest run the limits allow.
      for (int N : {1, 2000}) {
        Scenario s = base;
        s.N = N;
        s.duration = std::min(limits::kDuration.hi, s.dt * std::floor(limits::kMaxHorizonSteps / N));
        if (auto size = limits::runSizeError(s)) s.duration = s.dt * 1000;
        QVERIFY2(!limits::runSizeError(s), base.name.c_str());
        QVERIFY(same(s, scenarioFromJson(scenarioToJson(s))));
      }
    }
  }

  // A value beyond the limits is refused with all of its digits: 1000001 is not "1e+06".
  void outOfRangeMessageShowsTheValue() {
    Scenario s = *findScenario("forward-90");
    s.gains.alpha = 1000001;
    try {
      scenarioFromJson(scenarioToJson(s));
      QFAIL("accepted");
    } catch (const ScenarioError& e) {
      QVERIFY2(QString(e.what()).contains("1000001 is not in [0, 1000000]"), e.what());
    }
  }

  // Runs too long to mean anything are refused with the limit named, also from a file
  // that is otherwise valid.
  void runSizeIsLimited() {
    Scenario s = *findScenario("forward-90");
    s.dt = 0.001;
    s.duration = 86400;  // 86.4 million steps
    auto e = limits::runSizeError(s);
    QVERIFY(e && e->find("steps per run") != std::string::npos);
    QVERIFY_THROWS_EXCEPTION(ScenarioError, scenarioFromJson(scenarioToJson(s)));
    s.dt = 0.1;
    s.duration = 80000;  // 800 000 steps, but N x steps = 2.4e7 ... with N = 2000: too much
    s.N = 2000;
    e = limits::runSizeError(s);
    QVERIFY(e && e->find("N x steps") != std::string::npos);
    s.N = 30;
    QVERIFY(!limits::runSizeError(s));
    QCOMPARE(s.steps(), 800000);
    s.dt = 1e-300;  // no overflow in the conversion, whatever the inputs
    QVERIFY(s.steps() > 0);
    QVERIFY(limits::runSizeError(s));
  }

  void brokenFiles_data() {
    QTest::addColumn<QString>("from");
    QTest::addColumn<QString>("to");
    QTest::addColumn<QString>("field");
    QTest::addColumn<QString>("reason");
    QTest::newRow("negative weight") << "\"q11\": 1," << "\"q11\": -1,"
                                     << "controller.q11" << "out of range";
    QTest::newRow("string weight") << "\"alpha\": 4" << "\"alpha\": \"four\""
                                   << "controller.alpha" << "must be a number";
    QTest::newRow("unknown design") << "\"equality\"" << "\"terminal\""
                                    << "controller.design" << "unknown design";
    QTest::newRow("fractional N") << "\"N\": 30" << "\"N\": 30.5" << "controller.N"
                                  << "whole number";
    QTest::newRow("unknown member") << "\"duration\"" << "\"durration\": 1, \"duration\"" << "durration"
                                    << "unknown member";
    // Each object's reader: the check used to throw from its destructor, which leaked the
    // object being returned with g++ 12 (core/settings/json_reader.hpp).
    QTest::newRow("controller member") << "\"alpha\": 4" << "\"alfa\": 4, \"alpha\": 4" << "controller.alfa"
                                       << "unknown member";
    QTest::newRow("bounds member") << "\"v_min\"" << "\"vmin\": 0, \"v_min\"" << "bounds.vmin" << "unknown member";
    QTest::newRow("start member") << "\"start\": {" << "\"start\": {\"z\": 0, " << "start.z" << "unknown member";
    QTest::newRow("reference member") << "\"type\": \"parking\"" << "\"type\": \"parking\", \"speed\": 1"
                                      << "reference.speed" << "unknown member";
    // Version 1's arrays, still read (tests/data/main-2026-12): checked as before, and never
    // beside the weights' own members.
    QTest::newRow("short Q") << "\"q11\": 1," << "\"Q\": [1, 1], \"R\": [1, 1], \"q11\": 1," << "controller.Q"
                             << "must have 3 entries";
    QTest::newRow("negative R") << "\"q11\": 1," << "\"Q\": [1, 1, 1], \"R\": [1, -1], \"q11\": 1,"
                                << "controller.R[1]" << "out of range";
    QTest::newRow("weights twice") << "\"q11\": 1," << "\"Q\": [1, 1, 0.2], \"R\": [0.125, 0.8], \"q11\": 1,"
                                   << "controller.q11" << "given twice";
    QTest::newRow("positive v_min") << "\"v_min\": -0.25" << "\"v_min\": 0.25" << "bounds.v_min"
                                    << "out of range";
    QTest::newRow("syntax") << "\"name\":" << "\"name\" " << "" << "line";
    QTest::newRow("leading zeros") << "\"N\": 30" << "\"N\": 0030" << "" << "leading zero";
    QTest::newRow("lone surrogate") << "\"name\": \"" << "\"name\": \"\\uD83D" << "" << "surrogate";
  }
  void brokenFiles() {
    QFETCH(QString, from);
    QFETCH(QString, to);
    QFETCH(QString, field);
    QFETCH(QString, reason);
    const std::string good = scenarioToJson(*findScenario("forward-0"));
    const std::string bad = replaced(good, from.toStdString(), to.toStdString());
    try {
      scenarioFromJson(bad);
      QFAIL("a broken file was accepted");
    } catch (const ScenarioError& e) {
      QCOMPARE(QString::fromStdString(e.field), field);
      QVERIFY2(QString::fromStdString(e.reason).contains(reason), e.what());
    }
  }

  // Strings: UTF-8 passes through, \u escapes become UTF-8, surrogate pairs one character.
  void unicodeNames() {
    Scenario s = *findScenario("forward-90");
    std::string text = scenarioToJson(s);
    text = replaced(text, "\"name\": \"forward-90\"", "\"name\": \"Parken \\u00fcben \\ud83d\\ude97 \xC3\xA4\"");
    QCOMPARE(scenarioFromJson(text).name, std::string("Parken \xC3\xBC" "ben \xF0\x9F\x9A\x97 \xC3\xA4"));
  }

  // Written and read back: characters beyond the BMP (a surrogate pair in \u form on the
  // way in) are UTF-8 in the file, one character each, and survive a save and a load.
  void surrogatePairsRoundTrip() {
    Scenario s = *findScenario("eight");
    std::string text = replaced(scenarioToJson(s), "\"name\": \"eight\"", "\"name\": \"\\uD83D\\uDE97 \\ud834\\udd1e\"");
    const Scenario read = scenarioFromJson(text);
    QCOMPARE(read.name, std::string("\xF0\x9F\x9A\x97 \xF0\x9D\x84\x9E"));
    const std::string written = scenarioToJson(read);
    QVERIFY2(written.find("\"name\": \"\xF0\x9F\x9A\x97 \xF0\x9D\x84\x9E\"") != std::string::npos, written.c_str());
    QCOMPARE(scenarioFromJson(written).name, read.name);
    // A high surrogate followed by anything but a low one is not a character.
    QVERIFY_THROWS_EXCEPTION(ScenarioError, scenarioFromJson(replaced(text, "\\uDE97", "\\u0041")));
  }

  // What nlohmann-json would accept but a scenario file must not: each refused with where
  // (the JSON path, or the line and column) and why.
  void strictJson_data() {
    QTest::addColumn<QString>("from");
    QTest::addColumn<QString>("to");
    QTest::addColumn<QString>("field");
    QTest::addColumn<QString>("reason");
    QTest::newRow("duplicate, nested") << "\"N\": 30" << "\"N\": 30, \"N\": 31" << "controller.N"
                                       << "duplicate member \"N\"";
    QTest::newRow("duplicate, top") << "\"duration\"" << "\"start\": 1, \"duration\"" << "start"
                                    << "duplicate member \"start\"";
    QTest::newRow("NaN") << "\"alpha\": 4" << "\"alpha\": NaN" << "" << "line";
    QTest::newRow("huge number") << "\"alpha\": 4" << "\"alpha\": 1e999" << "" << "1e999";
    QTest::newRow("trailing garbage") << "\"format\"" << "\"format\"" << "" << "end of input";
    QTest::newRow("comment") << "\"format\"" << "/* c */ \"format\"" << "" << "line";
  }
  void strictJson() {
    QFETCH(QString, from);
    QFETCH(QString, to);
    QFETCH(QString, field);
    QFETCH(QString, reason);
    std::string bad = replaced(scenarioToJson(*findScenario("forward-90")), from.toStdString(), to.toStdString());
    if (QByteArray(QTest::currentDataTag()) == "trailing garbage") bad += " {\"more\": 1}";
    try {
      scenarioFromJson(bad);
      QFAIL("accepted");
    } catch (const ScenarioError& e) {
      QCOMPARE(QString::fromStdString(e.field), field);
      QVERIFY2(QString::fromStdString(e.reason).contains(reason), e.what());
    }
  }

  // A NUL byte ended nlohmann's input silently: the text after it, whatever it was, was never
  // read. Refused, with the line and column, wherever it stands.
  void nulBytesAreRefused_data() {
    QTest::addColumn<QString>("after");
    QTest::addColumn<QString>("where");
    QTest::newRow("inside a string") << "\"description\": \"" << "line 5, column 19";
    QTest::newRow("after the document") << "" << "";
  }
  void nulBytesAreRefused() {
    QFETCH(QString, after);
    QFETCH(QString, where);
    std::string text = scenarioToJson(*findScenario("forward-90"));
    if (after.isEmpty()) text += std::string(1, '\0') + "{\"anything\": [";
    else text.insert(text.find(after.toStdString()) + std::size_t(after.size()), std::string(1, '\0'));
    try {
      scenarioFromJson(text);
      QFAIL("accepted");
    } catch (const ScenarioError& e) {
      QVERIFY2(QString(e.what()).contains("NUL byte"), e.what());
      if (!where.isEmpty()) QVERIFY2(QString(e.what()).contains(where), e.what());
    }
  }

  // A name is one line of printable text: "\u0000" in a name wrote a log that the app then
  // refused. Refused with the field named; a description keeps its tabs and line breaks.
  void controlCharactersInNamesAreRefused_data() {
    QTest::addColumn<QString>("escape");
    QTest::newRow("NUL") << "\\u0000";
    QTest::newRow("newline") << "\\n";
    QTest::newRow("escape") << "\\u001b";
    QTest::newRow("DEL") << "\\u007f";
  }
  void controlCharactersInNamesAreRefused() {
    QFETCH(QString, escape);
    const std::string text = scenarioToJson(*findScenario("forward-90"));
    try {
      scenarioFromJson(replaced(text, "\"name\": \"forward-90\"", "\"name\": \"forward" + escape.toStdString() + "90\""));
      QFAIL("accepted");
    } catch (const ScenarioError& e) {
      QCOMPARE(e.field, std::string("name"));
      QVERIFY2(QString(e.what()).contains("control character U+00") && QString(e.what()).contains("byte 8"), e.what());
    }
    const std::string described = replaced(text, "\"description\": \"", "\"description\": \"two\\nlines\\tand a tab; ");
    QVERIFY(scenarioFromJson(described).description.find("two\nlines\tand") == 0);
    QVERIFY_THROWS_EXCEPTION(ScenarioError, scenarioFromJson(replaced(text, "\"description\": \"", "\"description\": \"\\u0000")));
  }

  // Nesting is bounded (64 levels), so that a hostile file cannot exhaust the stack.
  void deepNestingIsRefused() {
    const std::string deep = "{\"name\": " + std::string(100000, '[') + std::string(100000, ']') + "}";
    try {
      scenarioFromJson(deep);
      QFAIL("accepted");
    } catch (const ScenarioError& e) {
      QVERIFY2(QString(e.what()).contains("nested deeper than 64"), e.what());
      QVERIFY2(QString::fromStdString(e.field).startsWith("name[0][0]"), e.what());
    }
  }

  // A general sinusoid has no defaults: every parameter must be given, the phases too
  // (docs/scenario-format.md).
  void sinusoidNeedsEveryParameter() {
    std::string text = scenarioToJson(*findScenario("circle"));
    text = replaced(text, "\"type\": \"circle\"", "\"type\": \"sinusoid\"");
    QCOMPARE(int(scenarioFromJson(text).reference.kind), int(ReferenceKind::Sinusoid));
    const auto at = text.find("\"px\": ");
    QVERIFY(at != std::string::npos);
    const auto end = text.find(',', at);
    const std::string without = text.substr(0, at) + text.substr(end + 1);
    try {
      scenarioFromJson(without);
      QFAIL("a sinusoid without px was accepted");
    } catch (const ScenarioError& e) {
      QCOMPARE(QString::fromStdString(e.field), QString("reference.px"));
    }
  }

  // Bytes that are not UTF-8 are refused (QString would repair them, so std::string here).
  void invalidUtf8IsRefused() {
    const std::string good = scenarioToJson(*findScenario("forward-0"));
    for (const std::string bad : {"\xC3\x28", "\xC0\xAF", "\xED\xA0\x80", "\xF5\x80\x80\x80", "\xE2\x82"}) {
      const std::string text = replaced(good, "\"name\": \"forward-0", "\"name\": \"forward-0" + bad);
      try {
        scenarioFromJson(text);
        QFAIL("invalid UTF-8 was accepted");
      } catch (const ScenarioError& e) {
        QVERIFY2(QString(e.what()).contains("invalid UTF-8"), e.what());
      }
    }
  }

  // Many members are parsed in linear time (each checked against the others through a
  // set), and a duplicate among them is still found.
  void manyMembers() {
    std::string text = "{";
    for (int i = 0; i < 100000; ++i) text += "\"k" + std::to_string(i) + "\": " + std::to_string(i) + ",";
    text += "\"k5\": 1}";
    try {
      scenarioFromJson(text);
      QFAIL("accepted");
    } catch (const ScenarioError& e) {
      QVERIFY2(QString(e.what()).contains("duplicate member \"k5\""), e.what());
    }
  }

  // Not a scenario file: a folder, an endless device, a huge file.
  void notAScenarioFile() {
    QTemporaryDir dir;
    try {
      loadScenarioFile(dir.path().toStdString());
      QFAIL("a directory was read");
    } catch (const ScenarioError& e) {
      QVERIFY2(QString(e.what()).contains("is a directory"), e.what());
    }
    try {
      loadScenarioFile("/dev/zero");
      QFAIL("/dev/zero was read");
    } catch (const ScenarioError& e) {
      // A device is no file (it never ends): refused before a byte is read.
      QVERIFY2(QString(e.what()).contains("is a character device, not a file"), e.what());
    }
  }

  // A goal dragged to (1, 1) and saved was still "forward-90, paper Table I".
  void namesFollowTheContent() {
    // The catalogue as it is keeps its names and descriptions, whatever the design.
    for (const Scenario& c : paperScenarios()) {
      for (const TerminalDesign d : {TerminalDesign::Equality, TerminalDesign::Region, TerminalDesign::None}) {
        Scenario s = c;
        s.design = d;
        s.duration = 4.5;  // how long it is watched is not what it is
        const Scenario l = labelledByContent(s);
        QCOMPARE(l.name, c.name);
        QCOMPARE(l.description, c.description);
        QVERIFY(l.design == d);
      }
    }
    Scenario moved = *findScenario("forward-90");
    moved.reference.goal = Pose{1.0, 1.0, std::numbers::pi / 2};
    Scenario l = labelledByContent(moved);
    QCOMPARE(l.name, std::string("custom-forward-90"));
    QCOMPARE(l.description, std::string("Custom parking to (1 m, 1 m, 90 deg), from forward-90 (changed: goal)"));
    // Saved and read again, and changed once more: still named from forward-90.
    Scenario again = scenarioFromJson(scenarioToJson(l));
    QCOMPARE(labelledByContent(again).name, l.name);
    again.N = 12;
    again.weights.q22 = 3.0;
    again.start = Pose{0.5, 0.0, 0.0};
    QCOMPARE(labelledByContent(again).description,
             std::string("Custom parking to (1 m, 1 m, 90 deg) starting at (0.5 m, 0 m, 0 deg), from forward-90 "
                         "(changed: goal, start, N, Q)"));
    // Back to the catalogue's content: the catalogue's name, from whichever entry it is.
    again = l;
    again.reference.goal = findScenario("forward-90")->reference.goal;
    QCOMPARE(labelledByContent(again).name, std::string("forward-90"));
    again.reference.goal = Pose{2.0, 2.0, 180.0 * (std::numbers::pi / 180.0)};  // as the field types it
    QCOMPARE(labelledByContent(again).name, std::string("forward-180"));
    QCOMPARE(labelledByContent(again).description, findScenario("forward-180")->description);
    // Tracking: the path and the controller's settings.
    Scenario circle = *findScenario("circle");
    circle.gains.beta = 7.98999;
    QCOMPARE(labelledByContent(circle).description,
             std::string("Custom tracking of the circle (19), from circle (changed: beta)"));
    circle.reference.kind = ReferenceKind::Sinusoid;
    QCOMPARE(labelledByContent(circle).name, std::string("custom-circle"));
    QVERIFY(labelledByContent(circle).description.find("(changed: reference, beta)") != std::string::npos);
    // A user's own name is the user's.
    Scenario mine = moved;
    mine.name = "my-garage";
    mine.description = "into the garage";
    QCOMPARE(labelledByContent(mine).name, mine.name);
    QCOMPARE(labelledByContent(mine).description, mine.description);
    QVERIFY(!catalogueOrigin(mine));
    QCOMPARE(catalogueOrigin(l)->name, std::string("forward-90"));
  }

  void missingFileAndUnknownName() {
    QVERIFY_THROWS_EXCEPTION(ScenarioError, loadScenarioFile("/nonexistent/x.json"));
    try {
      resolveScenario("forward-45");
      QFAIL("unknown name accepted");
    } catch (const ScenarioError& e) {
      QVERIFY(QString(e.what()).contains("forward-90"));  // lists the catalogue
    }
  }
};

QTEST_GUILESS_MAIN(TestScenarioIo)
#include "test_scenario_io.moc"
