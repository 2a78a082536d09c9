// Lessons in core without a closed loop: the strict reader (every field, every reason, with
// the file's name), each condition node both ways on a state made by hand, the answers, the
// setups, progress and its report. The lessons' runs are tests/test_lessons_shipped.cpp's.
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>
#include <filesystem>

#include "core/lesson/condition_io.hpp"
#include "core/lesson/evaluate.hpp"
#include "core/lesson/lesson_io.hpp"
#include "core/lesson/progress.hpp"
#include "core/scenario/catalogue.hpp"
#include "tests/lesson_fixture.hpp"

#include <nlohmann/json.hpp>

using namespace wmr;
using namespace wmr::lesson;
using wmr::test::replaced;

namespace {

ConditionPtr cond(const std::string& text) { return readCondition(json::parse(text), "c"); }

// A finished run of `s` by hand: final error (x_e, y_e, theta_e), one lane per design.
LessonState ranState(const Scenario& sc, std::vector<std::pair<TerminalDesign, ErrorState>> lanes) {
  LessonState s;
  s.current.scenario = sc;
  s.atStepStart = s.current;
  s.lastRunSettings = s.current;
  for (const auto& [d, e] : lanes) {
    study::CellMetrics m;
    m.design = d;
    m.run.finalError = e;
    m.run.finalPositionError = std::hypot(e(0), e(1));
    m.conditions = checkStability(sc.weights, sc.gains);
    s.lastRun.push_back({d, m});
  }
  return s;
}

LessonState regionStall() {
  return ranState(*findScenario("forward-90"), {{TerminalDesign::Region, ErrorState(0.012, 0.0, 0.0)}});
}

}  // namespace

class TestLesson : public QObject {
  Q_OBJECT

 private slots:
  void loadsALessonWrittenAsFiles() {
    QTemporaryDir dir;
    QVERIFY(test::writeLesson(dir.path()));
    const Lesson l = loadLesson(dir.path().toStdString());
    QCOMPARE(l.id, std::string("tiny"));
    QCOMPARE(l.steps.size(), std::size_t(1));
    const Step& s = l.steps[0];
    QVERIFY(s.text.find("The robot parks.") != std::string::npos);
    QCOMPARE(*s.setup.scenario, std::string("forward-90"));
    QVERIFY(*s.setup.design == TerminalDesign::Region);
    QCOMPARE(s.setup.params.size(), std::size_t(1));
    QVERIFY(s.setup.params[0].first == study::param("N"));
    QCOMPARE(s.setup.params[0].second, 12.0);
    QCOMPARE(*s.setup.duration, 6.0);
    QCOMPARE(s.setup.highlight, (std::vector<std::string>{"map", "stability"}));
    QVERIFY(s.question && s.question->kind == Question::Kind::Choice);
    QCOMPARE(s.question->choices.size(), std::size_t(2));
    QVERIFY(s.check && s.check->hints.size() == 1);
    QCOMPARE(l.images.size(), std::size_t(1));
  }

  void refusesWithFileFieldAndReason_data() {
    QTest::addColumn<QString>("from");
    QTest::addColumn<QString>("to");
    QTest::addColumn<QString>("field");
    QTest::addColumn<QString>("reason");
    auto row = [](const char* name, const char* from, const char* to, const char* field, const char* reason) {
      QTest::newRow(name) << from << to << field << reason;
    };
    row("format", "\"wmr-nmpc-lesson/1\"", "\"wmr-nmpc-lesson/2\"", "format", "expected \"wmr-nmpc-lesson/1\"");
    row("unknown member", "\"summary\"", "\"sumary\": \"x\", \"summary\"", "sumary", "unknown member");
    row("title type", "\"A tiny lesson\"", "7", "title", "must be a string, got number");
    row("id characters", "\"id\": \"tiny\"", "\"id\": \"Tiny Lesson\"", "id", "may hold only a-z");
    row("no steps", "\"steps\": [", "\"steps\": [], \"x\": [", "steps", "must hold 1 to 50 steps");
    row("step without title", "\"title\": \"Park\", ", "", "steps[0].title", "missing");
    row("text missing", "01-park.md", "02-none.md", "steps[0].text", "no file '02-none.md'");
    row("text leaves folder", "01-park.md", "../01-park.md", "steps[0].text", "leaves the lesson's folder");
    row("text absolute", "01-park.md", "/etc/hostname", "steps[0].text", "is an absolute path");
    row("text directory", "01-park.md", "img", "steps[0].text", "is a directory");
    row("scenario first", "\"scenario\": \"forward-90\", ", "", "steps[0].setup.scenario", "missing: the first step");
    row("scenario unknown", "forward-90", "forward-91", "steps[0].setup.scenario", "no catalogue scenario 'forward-91'");
    row("design unknown", "\"design\": \"region\"", "\"design\": \"regio\"", "steps[0].setup.design", "unknown design 'regio'");
    row("compare and design", "\"design\": \"region\"", "\"design\": \"region\", \"compare\": true",
        "steps[0].setup.design", "leave design out");
    row("compare type", "\"design\": \"region\"", "\"compare\": 1", "steps[0].setup.compare", "must be true or false");
    row("param unknown", "{\"N\": 12}", "{\"M\": 12}", "steps[0].setup.params.M", "unknown parameter 'M'");
    row("param type", "{\"N\": 12}", "{\"N\": \"12\"}", "steps[0].setup.params.N", "must be a number, got string");
    row("solver unknown", "\"duration\": 6", "\"duration\": 6, \"solver\": \"acados\"", "steps[0].setup.solver",
        "unknown solver 'acados'");
    row("rti on ipopt", "\"duration\": 6", "\"duration\": 6, \"solver\": \"ipopt\", \"real_time_iteration\": true",
        "steps[0].setup.real_time_iteration", "the riccati solver's");
    row("duration range", "\"duration\": 6", "\"duration\": -1", "steps[0].setup.duration", "out of range");
    row("highlight unknown", "\"stability\"]", "\"stabilty\"]", "steps[0].setup.highlight[1]", "unknown id 'stabilty'");
    row("setup member", "\"duration\": 6", "\"duration\": 6, \"speed\": 2", "steps[0].setup.speed", "unknown member");
    // One per object that a reader checks: each used to throw from the reader's destructor,
    // which leaked the object being returned with g++ 12 (core/settings/json_reader.hpp).
    row("step member", "\"title\": \"Park\",", "\"title\": \"Park\", \"titel\": \"x\",", "steps[0].titel",
        "unknown member");
    row("question member", "\"prompt\": \"Where", "\"promt\": 1, \"prompt\": \"Where",
        "steps[0].question.promt", "unknown member");
    row("choice member", "{\"text\": \"at the goal\",", "{\"text\": \"at the goal\", \"right\": true,",
        "steps[0].question.choices[0].right", "unknown member");
    row("check member", "\"task\": \"Keep R.\",", "\"task\": \"Keep R.\", \"tsk\": 1,", "steps[0].check.tsk",
        "unknown member");
    row("condition member", "{\"stability\": \"17b\", \"holds\": true}",
        "{\"stability\": \"17b\", \"holds\": true, \"hold\": true}", "steps[0].check.pass_when.all[0].hold",
        "unknown member");
    row("minimal member", "{\"stability\": \"17b\", \"holds\": true}",
        "{\"minimal\": {\"param\": \"N\", \"holds\": {\"ran\": true}, \"stop\": 3}}",
        "steps[0].check.pass_when.all[0].minimal.stop", "unknown member");
    row("question kind", "\"choices\"", "\"choice\"", "steps[0].question", "exactly one of choices and number");
    row("one choice", "{\"text\": \"at the goal\", \"correct_if\": {\"metric\": \"e_mm\", \"below\": 1}},", "",
        "steps[0].question.choices", "at least two choices");
    row("choice condition", "\"correct_if\": {\"metric\": \"e_mm\", \"below\": 1}", "\"if\": 1",
        "steps[0].question.choices[0].correct_if", "missing");
    row("explanation", "\"explanation\": \"The region design stops inside (18).\"", "\"explanation\": \"\"",
        "steps[0].question.explanation", "must not be empty");
    row("metric unknown", "\"metric\": \"e_mm\", \"below\": 1", "\"metric\": \"e_m\", \"below\": 1",
        "steps[0].question.choices[0].correct_if.metric", "unknown metric 'e_m' (known: e_mm,");
    row("no bound", "\"metric\": \"e_mm\", \"below\": 1", "\"metric\": \"e_mm\"", "steps[0].question.choices[0].correct_if",
        "needs a bound");
    row("two bounds", "\"below\": 1}", "\"below\": 1, \"above\": 0}", "steps[0].question.choices[0].correct_if",
        "more than one bound");
    row("bound type", "\"below\": 1}", "\"below\": \"1\"}", "steps[0].question.choices[0].correct_if.below",
        "must be a number");
    row("no condition", "{\"stability\": \"17b\", \"holds\": true}", "{\"holds\": true}", "steps[0].check.pass_when.all[0]",
        "names no condition");
    row("two conditions", "{\"stability\": \"17b\", \"holds\": true}", "{\"stability\": \"17b\", \"ran\": true}",
        "steps[0].check.pass_when.all[0]", "names two conditions");
    row("stability unknown", "\"17b\"", "\"17c\"", "steps[0].check.pass_when.all[0].stability", "unknown condition '17c'");
    row("unchanged empty", "[\"r11\", \"r22\"]", "[]", "steps[0].check.pass_when.all[1].unchanged",
        "at least one parameter");
    row("unchanged name", "[\"r11\", \"r22\"]", "[\"r11\", \"r33\"]", "steps[0].check.pass_when.all[1].unchanged[1]",
        "unknown parameter 'r33'");
    row("all empty", "{\"all\": [{\"stability\"", "{\"all\": [], \"x\": [{\"stability\"", "steps[0].check.pass_when.all",
        "at least one condition");
    row("minimal on settings", "{\"stability\": \"17b\", \"holds\": true}",
        "{\"minimal\": {\"param\": \"N\", \"holds\": {\"param\": \"N\", \"at_most\": 3}}}",
        "steps[0].check.pass_when.all[0].minimal.holds", "must be a condition on a run");
    row("minimal whole step", "{\"stability\": \"17b\", \"holds\": true}",
        "{\"minimal\": {\"param\": \"N\", \"step\": 0.5, \"holds\": {\"ran\": true}}}",
        "steps[0].check.pass_when.all[0].minimal.step", "whole number");
    row("pass_when missing", "\"pass_when\"", "\"passes\"", "steps[0].check.pass_when", "missing");
    row("hints type", "[\"Look at (17b).\"]", "[3]", "steps[0].check.hints[0]", "must be a string, got number");
    row("duplicate member", "\"id\": \"tiny\",", "\"id\": \"tiny\", \"id\": \"tiny\",", "",
        "duplicate member \"id\"");
    row("syntax", "\"summary\": \"One step\",", "\"summary\": \"One step\"", "", "line ");
  }
  void refusesWithFileFieldAndReason() {
    QFETCH(QString, from);
    QFETCH(QString, to);
    QFETCH(QString, field);
    QFETCH(QString, reason);
    QTemporaryDir dir;
    QVERIFY(test::writeLesson(dir.path(), replaced(test::kLessonJson, from.toStdString(), to.toStdString())));
    const std::string file = (std::filesystem::path(dir.path().toStdString()) / "lesson.json").string();
    try {
      loadLesson(dir.path().toStdString());
      QFAIL("loaded");
    } catch (const LessonError& e) {
      QCOMPARE(QString::fromStdString(e.file), QString::fromStdString(file));
      if (!field.isEmpty()) QCOMPARE(QString::fromStdString(e.field), field);
      QVERIFY2(QString::fromStdString(e.reason).contains(reason), e.what());
      QVERIFY2(std::string(e.what()).rfind(file + ": ", 0) == 0, e.what());
    }
  }

  void refusesBadFiles() {
    auto error = [](const QString& d) -> QString {
      try {
        loadLesson(d.toStdString());
      } catch (const LessonError& e) {
        return QString::fromStdString(e.what());
      }
      return {};
    };
    QTemporaryDir dir;
    QVERIFY(test::writeLesson(dir.path()));
    // An image the text names must exist.
    QVERIFY(QFile::remove(dir.path() + "/img/goal.png"));
    QVERIFY2(error(dir.path()).contains("steps[0].text: image: no file 'img/goal.png'"), qPrintable(error(dir.path())));
    // A text past its size limit.
    QVERIFY(test::writeLesson(dir.path()));
    QVERIFY(test::writeFile(dir.path() + "/01-park.md", std::string(kMaxTextBytes + 1, 'a')));
    QVERIFY(error(dir.path()).contains("steps[0].text: 01-park.md is larger than the 256 KiB"));
    // A link that resolves outside the folder.
    QTemporaryDir outside;
    QVERIFY(test::writeFile(outside.path() + "/secret.md", "# not the lesson's\n"));
    QVERIFY(QFile::remove(dir.path() + "/01-park.md"));
    QVERIFY(QFile::link(outside.path() + "/secret.md", dir.path() + "/01-park.md"));
    QVERIFY2(error(dir.path()).contains("steps[0].text: '01-park.md' resolves outside the lesson's folder"),
             qPrintable(error(dir.path())));
    // No manifest, no folder.
    QTemporaryDir empty;
    QVERIFY(error(empty.path()).endsWith("lesson.json: missing: a lesson folder holds lesson.json"));
    QVERIFY(error(empty.path() + "/none").endsWith("none: no such lesson folder"));
  }

  void refusesARepeatedStepId() {
    QTemporaryDir dir;
    std::string twice = test::kLessonJson;
    const std::string step = R"({ "id": "park", "title": "Again", "text": "01-park.md" })";
    twice = replaced(twice, "\n  ]\n}", ",\n    " + step + "\n  ]\n}");
    QVERIFY(test::writeLesson(dir.path(), twice));
    try {
      loadLesson(dir.path().toStdString());
      QFAIL("loaded");
    } catch (const LessonError& e) {
      QCOMPARE(e.field, std::string("steps[1].id"));
      QVERIFY(e.reason.find("earlier step") != std::string::npos);
    }
  }

  void listsLessonFoldersInNameOrder() {
    QTemporaryDir root;
    QVERIFY(test::writeLesson(root.path() + "/02-b"));
    QVERIFY(test::writeLesson(root.path() + "/01-a"));
    QVERIFY(QDir().mkpath(root.path() + "/03-no-manifest"));
    const auto folders = lessonFolders(root.path().toStdString());
    QCOMPARE(folders.size(), std::size_t(2));
    QCOMPARE(folders[0].filename().string(), std::string("01-a"));
    QCOMPARE(folders[1].filename().string(), std::string("02-b"));
    QVERIFY(lessonFolders(root.path().toStdString() + "/none").empty());
  }

  void appliesASetup() {
    study::CellSettings before;
    before.scenario = *findScenario("circle");
    before.simulator.noise = true;
    Setup s;
    s.scenario = "forward-90";
    s.design = TerminalDesign::None;
    s.duration = 12;
    s.params = {{study::param("N"), 7}, {study::param("q33"), 0.5}};
    const study::CellSettings after = applySetup(s, before);
    QCOMPARE(after.scenario.name, std::string("forward-90"));
    QVERIFY(after.scenario.design == TerminalDesign::None);
    QCOMPARE(after.scenario.N, 7);
    QCOMPARE(after.scenario.weights.q33, 0.5);
    QCOMPARE(after.scenario.duration, 12.0);
    QVERIFY(!after.simulator.noise);  // a named scenario starts on a simulator without effects
    // Without a scenario the settings carry on.
    Setup more;
    more.params = {{study::param("noise"), 0.01}};
    const study::CellSettings on = applySetup(more, after);
    QCOMPARE(on.scenario.N, 7);
    QVERIFY(on.simulator.noise);
    // A value apply() refuses names the field.
    Setup bad;
    bad.params = {{study::param("N"), 0}};
    try {
      applySetup(bad, after);
      QFAIL("applied");
    } catch (const LessonError& e) {
      QCOMPARE(e.field, std::string("setup.params.N"));
      QVERIFY(e.reason.find("outside") != std::string::npos);
    }
    // The state's form: solver, compare, the step's start.
    LessonState st;
    st.current = after;
    Setup rti;
    rti.solver = SolverKind::Riccati;
    rti.realTimeIteration = true;
    rti.compare = true;
    rti.params = {{study::param("r11"), 0.2}};
    applySetup(rti, st);
    QVERIFY(st.compare && st.current.solver.riccati.realTimeIteration);
    QVERIFY(st.current.solver.solver == SolverKind::Riccati);
    QCOMPARE(st.atStepStart.scenario.weights.r11, 0.2);
    Setup ipopt;
    ipopt.solver = SolverKind::Ipopt;
    applySetup(ipopt, st);
    QVERIFY(!st.compare && !st.current.solver.riccati.realTimeIteration);
  }

  void metricConditionBothWays() {
    const LessonState s = regionStall();
    const Verdict no = evaluate(*cond(R"({"metric": "e_mm", "below": 10})"), s);
    QVERIFY(!no.holds);
    QCOMPARE(no.why, std::string("final |e| = 12 mm, not below 10 mm"));
    const Verdict yes = evaluate(*cond(R"({"metric": "e_mm", "below": 20})"), s);
    QVERIFY(yes.holds);
    QCOMPARE(yes.why, std::string("final |e| = 12 mm, below 20 mm"));
    QVERIFY(evaluate(*cond(R"({"metric": "xe_mm", "above": 0})"), s).holds);
    QVERIFY(!evaluate(*cond(R"({"metric": "xe_mm", "at_most": 11.9})"), s).holds);
    QVERIFY(evaluate(*cond(R"({"metric": "xe_mm", "at_least": 11.99})"), s).holds);
    // No run, and a run of other settings.
    LessonState none = s;
    none.lastRun.clear();
    QCOMPARE(evaluate(*cond(R"({"metric": "e_mm", "below": 20})"), none).why, std::string("no run yet"));
    LessonState moved = s;
    moved.current.scenario.N = 20;
    const Verdict stale = evaluate(*cond(R"({"metric": "e_mm", "below": 20})"), moved);
    QVERIFY(!stale.holds);
    QCOMPARE(stale.why, std::string("the settings changed since the last run"));
    QVERIFY(evaluate(*cond(R"({"metric": "e_mm", "below": 20, "any_run": true})"), moved).holds);
  }

  void metricConditionPicksTheLane() {
    const LessonState s = ranState(*findScenario("forward-90"), {{TerminalDesign::Equality, ErrorState(0, 0, 0)},
                                                                  {TerminalDesign::Region, ErrorState(-0.02, 0, 0)}});
    QVERIFY(evaluate(*cond(R"({"metric": "e_mm", "design": "equality", "below": 1})"), s).holds);
    const Verdict r = evaluate(*cond(R"({"metric": "xe_mm", "design": "region", "below": 0})"), s);
    QVERIFY(r.holds);
    QCOMPARE(r.why, std::string("final x_e (region design) = -20 mm, below 0 mm"));
    // Two lanes and no design: the lesson must say which.
    QVERIFY_THROWS_EXCEPTION(LessonError, evaluate(*cond(R"({"metric": "e_mm", "below": 1})"), s));
    const LessonState one = regionStall();
    const Verdict missing = evaluate(*cond(R"({"metric": "e_mm", "design": "equality", "below": 1})"), one);
    QVERIFY(!missing.holds);
    QCOMPARE(missing.why, std::string("the last run has no equality design"));
  }

  void paramConditionBothWays() {
    const LessonState s = regionStall();  // N = 30
    QVERIFY(evaluate(*cond(R"({"param": "N", "at_most": 30})"), s).holds);
    const Verdict v = evaluate(*cond(R"({"param": "N", "below": 30})"), s);
    QVERIFY(!v.holds);
    QCOMPARE(v.why, std::string("N = 30 steps, not below 30 steps"));
  }

  void stabilityConditionBothWays() {
    LessonState s = regionStall();  // the parking weights: (17a) and (17b) hold with equality
    QVERIFY(evaluate(*cond(R"({"stability": "17a"})"), s).holds);
    QVERIFY(evaluate(*cond(R"({"stability": "17b", "holds": true})"), s).holds);
    QVERIFY(!evaluate(*cond(R"({"stability": "17b", "holds": false})"), s).holds);
    s.current.scenario = *findScenario("circle");  // (17b) misses by 0.01 (docs/theory.md)
    const Verdict b = evaluate(*cond(R"({"stability": "17b"})"), s);
    QVERIFY(!b.holds);
    QVERIFY2(b.why.find("(17b) fails") == 0 && b.why.find("margin -0.01") != std::string::npos, b.why.c_str());
    QVERIFY(evaluate(*cond(R"({"stability": "17b", "holds": false})"), s).holds);
    QVERIFY(evaluate(*cond(R"({"stability": "17a"})"), s).holds);
  }

  void unchangedAndChangedOnlyBothWays() {
    LessonState s = regionStall();
    const auto unchanged = cond(R"({"unchanged": ["r11", "r22"]})");
    const auto onlyQ = cond(R"({"changed_only": ["q11", "q22", "q33"]})");
    QVERIFY(evaluate(*unchanged, s).holds);
    QVERIFY(evaluate(*onlyQ, s).holds);
    s.current.scenario.weights.q33 = 0.5;
    QVERIFY(evaluate(*unchanged, s).holds);
    QVERIFY(evaluate(*onlyQ, s).holds);
    s.current.scenario.weights.r22 = 0.4;
    const Verdict u = evaluate(*unchanged, s);
    QVERIFY(!u.holds);
    QCOMPARE(u.why, std::string("changed: r22 0.8 -> 0.4"));
    const Verdict o = evaluate(*onlyQ, s);
    QVERIFY(!o.holds);
    QCOMPARE(o.why, std::string("changed outside what the task allows: r22 0.8 -> 0.4"));
  }

  void ranAndTheTreeBothWays() {
    LessonState s = regionStall();
    QVERIFY(evaluate(*cond(R"({"ran": true})"), s).holds);
    QVERIFY(!evaluate(*cond(R"({"ran": false})"), s).holds);
    const auto both = cond(R"({"all": [{"ran": true}, {"metric": "e_mm", "below": 10}]})");
    const auto either = cond(R"({"any": [{"param": "N", "below": 5}, {"metric": "e_mm", "below": 20}]})");
    const auto neither = cond(R"({"any": [{"param": "N", "below": 5}, {"metric": "e_mm", "below": 10}]})");
    QVERIFY(!evaluate(*both, s).holds);
    QCOMPARE(evaluate(*both, s).why, std::string("final |e| = 12 mm, not below 10 mm"));
    QVERIFY(evaluate(*either, s).holds);
    const Verdict n = evaluate(*neither, s);
    QVERIFY(!n.holds);
    QVERIFY(n.why.rfind("none holds: N = 30 steps, not below 5 steps; ", 0) == 0);
    QVERIFY(evaluate(*cond(R"({"not": {"metric": "e_mm", "below": 10}})"), s).holds);
    QVERIFY(!evaluate(*cond(R"({"not": {"ran": true}})"), s).holds);
    s.current.scenario.N = 20;
    QVERIFY(!evaluate(*cond(R"({"ran": true})"), s).holds);
    QVERIFY(evaluate(*cond(R"({"ran": false})"), s).holds);
    QVERIFY(evaluate(*both, LessonState{}).why == "no run yet");
  }

  // A yes-or-no metric reads as yes or no with what the condition asks, never as "= 1".
  void yesOrNoMetricsSayYesOrNo() {
    LessonState s = regionStall();
    const ConditionPtr atRest = cond(R"({"metric": "at_rest", "at_least": 1})");
    const Verdict moving = evaluate(*atRest, s);
    QVERIFY(!moving.holds);
    QCOMPARE(moving.why, std::string("at rest at the end: no (asked: yes)"));
    s.lastRun.front().metrics.atRest = true;
    const Verdict still = evaluate(*atRest, s);
    QVERIFY(still.holds);
    QCOMPARE(still.why, std::string("at rest at the end: yes (asked: yes)"));
    QCOMPARE(evaluate(*cond(R"({"metric": "at_rest", "below": 1})"), s).why,
             std::string("at rest at the end: yes (asked: no)"));
    // A bound that yes and no both meet says the number.
    QCOMPARE(evaluate(*cond(R"({"metric": "at_rest", "at_least": 0})"), s).why,
             std::string("at rest at the end (1 yes, 0 no) = 1, at least 0"));
  }

  void answersBothWays() {
    QTemporaryDir dir;
    QVERIFY(test::writeLesson(dir.path()));
    const Question q = *loadLesson(dir.path().toStdString()).steps[0].question;
    const LessonState s = regionStall();
    QVERIFY(!checkChoice(q, 0, s).correct);
    const AnswerResult right = checkChoice(q, 1, s);
    QVERIFY(right.correct);
    QCOMPARE(right.why, std::string("final |e| = 12 mm, at least 1 mm"));
    QVERIFY(!checkChoice(q, 2, s).correct);
    LessonState moved = s;
    moved.current.scenario.N = 5;
    QVERIFY(checkChoice(q, 1, moved).why.find("no run of the current settings") == 0);

    Question n;
    n.kind = Question::Kind::Number;
    n.metric = "xe_mm";
    n.tolerance = 0.5;
    QCOMPARE(numberAnswer(n, s), 12.0);
    QVERIFY(checkNumber(n, 12.4, s).correct);
    const AnswerResult off = checkNumber(n, 13, s);
    QVERIFY(!off.correct);
    QCOMPARE(off.why, std::string("the run gave final x_e = 12 mm; 13 is off by 1 mm, more than 0.5 mm"));
    QVERIFY(!checkNumber(n, std::nan(""), s).correct);
    QVERIFY(!checkNumber(n, 12, moved).correct);
  }

  void progressRoundTripsAndIsStrict() {
    QTemporaryDir dir;
    QVERIFY(test::writeLesson(dir.path()));
    const Lesson l = loadLesson(dir.path().toStdString());
    Progress p = startProgress(l);
    p.steps[0].choice = 1;
    p.steps[0].answered = p.steps[0].correct = true;
    p.steps[0].checkPassed = true;
    p.steps[0].tries = 2;
    const Progress back = progressFromJson(toJson(p), l);
    QCOMPARE(back.lessonId, std::string("tiny"));
    QCOMPARE(*back.steps[0].choice, 1);
    QVERIFY(back.steps[0].correct && back.steps[0].checkPassed);
    QCOMPARE(back.steps[0].tries, 2);
    auto refused = [&](const std::string& text) -> std::string {
      try {
        progressFromJson(text, l);
      } catch (const LessonError& e) {
        return e.what();
      }
      return "";
    };
    const std::string good = toJson(p);
    QVERIFY(refused(replaced(good, "\"tiny\"", "\"other\"")).find("lesson: is 'other'") == 0);
    QVERIFY(refused(replaced(good, "\"choice\": 1", "\"choice\": 2")).find("steps[0].choice: out of range") == 0);
    QVERIFY(refused(replaced(good, "\"tries\": 2", "\"tries\": 2, \"x\": 1")).find("steps[0].x: unknown member") == 0);
    QVERIFY(refused(replaced(good, "\"step\": 0", "\"step\": 1")).find("step: out of range") == 0);
    QVERIFY(refused(replaced(good, "\"tries\": 2", "\"tries\": true")).find("steps[0].tries: must be a number") == 0);
    QVERIFY(refused("{").find("line ") != std::string::npos);

    const std::string report = reportMarkdown(l, p, "Ada");
    QVERIFY(report.find("# A tiny lesson") == 0);
    QVERIFY(report.find("Student: Ada") != std::string::npos);
    QVERIFY(report.find("- Answer: short of it (right)") != std::string::npos);
    QVERIFY(report.find("- Check: passed after 2 tries") != std::string::npos);
    QVERIFY(report.find("1 of 1 answers right, 1 of 1 checks passed.") != std::string::npos);
  }
};

QTEST_GUILESS_MAIN(TestLesson)
#include "test_lesson.moc"
