// The shipped lessons driven to their ends through core, headless, as a student would go:
// every setup applied, every step's settings run, every question answered right and wrong
// (the right choice found by evaluating, exactly one), every check made to fail and to pass
// by settings this file states per lesson, the last step reached and reported. Then the CLI's
// `lesson check` on each (exit 0) and on a broken copy (exit 65, file and field named), and
// a lesson written only as files in a temporary folder, loaded, run and checked.
#include <QDir>
#include <QTemporaryDir>
#include <QtTest>
#include <filesystem>
#include <map>
#include <set>

#include "core/lesson/evaluate.hpp"
#include "core/lesson/lane.hpp"
#include "core/lesson/lesson_io.hpp"
#include "core/lesson/progress.hpp"
#include "core/util/json_io.hpp"
#include "tests/cli_process.hpp"
#include "tests/lesson_fixture.hpp"

#include <nlohmann/json.hpp>

using namespace wmr;
using namespace wmr::lesson;
using study::Param;

namespace {

using Settings = std::vector<std::pair<Param, double>>;

// A check's task, done (pass) and not done (fail), as changes to the step's own settings.
struct Solution {
  Settings pass, fail;
};

// Every check of every shipped lesson, by "lesson-id/step-id".
const std::map<std::string, Solution>& solutions() {
  static const std::map<std::string, Solution> table = {
#include "tests/lessons_solutions.inc"
  };
  return table;
}

const std::vector<std::string> kLessons = {
    "01-robot-and-error", "02-why-terminal-ingredients", "03-terminal-equality", "04-terminal-region",
    "05-removing-the-stall", "06-tracking", "07-real-robot", "08-real-time"};

std::string root() { return WMR_LESSON_DIR; }

void set(LessonState& s, const Settings& changes) {
  s.current = s.atStepStart;
  for (const auto& [p, v] : changes) {
    const auto refused = study::apply(s.current, p, v);
    if (refused) throw std::runtime_error("test table: " + *refused);
  }
}

Verdict checkAfter(LessonState& s, const Check& c, const Settings& changes) {
  set(s, changes);
  if (c.passWhen->needsRun()) runCurrent(s);
  return evaluate(*c.passWhen, s);
}

}  // namespace

class TestLessonsShipped : public QObject {
  Q_OBJECT

 private slots:
  void theEightLessonsShip() {
    std::vector<std::string> names;
    for (const auto& f : lessonFolders(root())) names.push_back(f.filename().string());
    QCOMPARE(names, kLessons);
  }

  void eachLessonDrivenToItsEnd_data() {
    QTest::addColumn<QString>("folder");
    for (const std::string& n : kLessons) QTest::newRow(n.c_str()) << QString::fromStdString(root() + "/" + n);
  }
  void eachLessonDrivenToItsEnd() {
    QFETCH(QString, folder);
    const Lesson l = loadLesson(folder.toStdString());
    QVERIFY2(l.steps.size() >= 3 && l.steps.size() <= 6, "a lesson has 3 to 6 steps");
    LessonState s;
    Progress p = startProgress(l);
    int questions = 0, checks = 0;
    for (std::size_t i = 0; i < l.steps.size(); ++i) {
      const Step& step = l.steps[i];
      const std::string where = l.id + "/" + step.id;
      p.step = int(i);
      applySetup(step.setup, s);
      QVERIFY2(!step.text.empty(), where.c_str());
      if (step.question) {
        ++questions;
        const Question& q = *step.question;
        // Before a run of these settings no answer counts.
        if (!ranCurrent(s))
          for (int k = 0; k < int(q.choices.size()); ++k) QVERIFY(!checkChoice(q, k, s).correct);
        runCurrent(s);
        StepProgress& sp = p.steps[i];
        sp.answered = true;
        if (q.kind == Question::Kind::Choice) {
          int right = -1, count = 0;
          for (std::size_t k = 0; k < q.choices.size(); ++k)
            if (evaluate(*q.choices[k].correctIf, s).holds) {
              right = int(k);
              ++count;
            }
          QVERIFY2(count == 1, (where + ": " + std::to_string(count) + " choices right").c_str());
          for (int k = 0; k < int(q.choices.size()); ++k)
            QVERIFY2(checkChoice(q, k, s).correct == (k == right), (where + " choice " + std::to_string(k)).c_str());
          sp.choice = right;
        } else {
          const double v = numberAnswer(q, s);
          QVERIFY2(checkNumber(q, v, s).correct, where.c_str());
          QVERIFY2(!checkNumber(q, v + 2 * q.tolerance + 1, s).correct, where.c_str());
          QVERIFY2(!checkNumber(q, v - 2 * q.tolerance - 1, s).correct, where.c_str());
          sp.number = v;
        }
        sp.correct = true;
      }
      if (step.check) {
        ++checks;
        const auto known = solutions().find(where);
        QVERIFY2(known != solutions().end(), ("no solution stated for " + where).c_str());
        const Verdict no = checkAfter(s, *step.check, known->second.fail);
        QVERIFY2(!no.holds, (where + " passes undone: " + no.why).c_str());
        const Verdict yes = checkAfter(s, *step.check, known->second.pass);
        QVERIFY2(yes.holds, (where + " fails done: " + yes.why).c_str());
        p.steps[i].checkPassed = true;
        p.steps[i].tries = 2;
        s.current = s.atStepStart;  // the next step starts from this one's setup, as lesson check does
      }
    }
    QVERIFY2(questions > 0 && checks > 0, "each lesson asks and checks");
    QCOMPARE(p.step, int(l.steps.size()) - 1);
    const std::string report = reportMarkdown(l, p, "test");
    for (const Step& step : l.steps) QVERIFY(report.find(step.title) != std::string::npos);
    QVERIFY(report.find(" answers right, ") != std::string::npos);
    // Progress survives its file.
    QCOMPARE(progressFromJson(toJson(p), l).steps.size(), l.steps.size());
  }

  // Every entry of the table belongs to a shipped check: none is left over from a rename.
  void theSolutionsNameShippedChecks() {
    std::set<std::string> shipped;
    for (const auto& f : lessonFolders(root())) {
      const Lesson l = loadLesson(f);
      for (const Step& s : l.steps)
        if (s.check) shipped.insert(l.id + "/" + s.id);
    }
    for (const auto& [where, sol] : solutions()) QVERIFY2(shipped.count(where), where.c_str());
  }

  void theCliChecksEachLesson() {
    for (const std::string& n : kLessons) {
      const test::Result r = test::cli({"lesson", "check", QString::fromStdString(root() + "/" + n)});
      QVERIFY2(r.code == 0, qPrintable(QString::fromStdString(n) + ": " + r.err));
      QVERIFY(r.out.contains("well formed"));
      QVERIFY(r.out.contains("choice 1: "));
    }
    const test::Result list = test::cli({"lesson", "list", QString::fromStdString(root())});
    QCOMPARE(list.code, 0);
    for (const std::string& n : kLessons) QVERIFY(list.out.contains(QString::fromStdString(n)));
  }

  void theCliRefusesABrokenCopy() {
    QTemporaryDir dir;
    const std::filesystem::path copy = std::filesystem::path(dir.path().toStdString()) / "broken";
    std::filesystem::copy(root() + "/" + kLessons[2], copy, std::filesystem::copy_options::recursive);
    QFile f(QString::fromStdString((copy / "lesson.json").string()));
    QVERIFY(f.open(QIODevice::ReadOnly));
    json::Document doc = json::parse(f.readAll().toStdString());
    f.close();
    doc["steps"][0]["setup"]["scenario"] = "nowhere";
    QVERIFY(test::writeFile(f.fileName(), doc.dump(2)));
    const test::Result r = test::cli({"lesson", "check", QString::fromStdString(copy.string())});
    QCOMPARE(r.code, 65);
    QVERIFY2(r.err.contains(f.fileName() + ": steps[0].setup.scenario: no catalogue scenario 'nowhere'"), qPrintable(r.err));
    // A condition that cannot be evaluated on the step's run is an error too: a compare step's
    // metric that names no lane.
    QVERIFY(test::writeLesson(dir.path() + "/ambiguous",
                              test::replaced(test::kLessonJson, "\"design\": \"region\"", "\"compare\": true")));
    const test::Result a = test::cli({"lesson", "check", dir.path() + "/ambiguous"});
    QCOMPARE(a.code, 65);
    QVERIFY2(a.err.contains("lesson.json: steps[0].question.choices[0].correct_if.design: the run has 2 lanes"),
             qPrintable(a.err));
  }

  void aLessonWrittenAsFilesLoadsRunsAndChecks() {
    QTemporaryDir dir;
    QVERIFY(test::writeLesson(dir.path()));
    const Lesson l = loadLesson(dir.path().toStdString());
    LessonState s;
    applySetup(l.steps[0].setup, s);
    QCOMPARE(s.current.scenario.N, 12);
    QVERIFY(s.current.scenario.design == TerminalDesign::Region);
    runCurrent(s);
    QCOMPARE(s.lastRun.size(), std::size_t(1));
    QCOMPARE(s.lastRun[0].metrics.run.steps, 20);  // 6 s at dt = 0.3 s
    const Question& q = *l.steps[0].question;
    const bool atGoal = checkChoice(q, 0, s).correct;
    QVERIFY(atGoal != checkChoice(q, 1, s).correct);
    const Check& c = *l.steps[0].check;
    QVERIFY(evaluate(*c.passWhen, s).holds);  // the paper's parking weights meet (17b), R as given
    s.current.scenario.weights.r22 = 2.0;
    const Verdict v = evaluate(*c.passWhen, s);
    QVERIFY(!v.holds);
    QVERIFY2(v.why.find("(17b) fails") == 0, v.why.c_str());
    const test::Result r = test::cli({"lesson", "check", dir.path()});
    QVERIFY2(r.code == 0, qPrintable(r.err));
  }

  // minimal: holds at the smallest value only, from runs core makes itself.
  void minimalHoldsAtTheSmallestValueOnly() {
    const auto c = std::make_shared<Condition>();
    c->kind = Condition::Kind::Minimal;
    c->param = study::param("N");
    c->step = 1;
    auto failures = std::make_shared<Condition>();
    failures->kind = Condition::Kind::Metric;
    failures->metric = "failures";
    failures->cmp = Compare::AtMost;
    failures->bound = 0;
    c->children = {failures};
    LessonState s;
    Setup setup;
    setup.scenario = "forward-90";
    setup.design = TerminalDesign::Equality;
    setup.duration = 3;
    applySetup(setup, s);
    const double n = 17;  // forward-90's shortest feasible horizon: every solve fails up to N = 16
    QVERIFY(!study::apply(s.current, study::param("N"), n));
    const Verdict at = evaluate(*c, s);
    QVERIFY2(at.holds, at.why.c_str());
    QVERIFY(!study::apply(s.current, study::param("N"), n + 1));
    const Verdict above = evaluate(*c, s);
    QVERIFY2(!above.holds && above.why.find("not the smallest") == 0, above.why.c_str());
    QVERIFY(!study::apply(s.current, study::param("N"), n - 1));
    QVERIFY(!evaluate(*c, s).holds);
  }
};

QTEST_GUILESS_MAIN(TestLessonsShipped)
#include "test_lessons_shipped.moc"
