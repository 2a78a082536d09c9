// The pieces that let a study run anywhere and survive a crash: a cell's result as one line
// and back to the last bit, the journal (its header, a torn last line, another study's
// journal refused), the local transport running each point once, a Study resumed from a
// journal equal to one uninterrupted, cells of more than two axes, the Latin hypercube and
// the slice that explains most of a metric.
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>
#include <sstream>
#include <fstream>
#include <mutex>
#include <set>

#include "core/experiment/study/cell_codec.hpp"
#include "core/experiment/study/journal.hpp"
#include "core/experiment/study/point_pool.hpp"
#include "core/experiment/study/robustness.hpp"
#include "core/experiment/study/study.hpp"
#include "core/experiment/study/study_io.hpp"
#include "core/experiment/study/study_slice.hpp"
#include "core/scenario/catalogue.hpp"

using namespace wmr;
using namespace wmr::study;

namespace {

StudyConfig config(std::vector<const char*> axes, double duration = 3.0) {
  StudyConfig c;
  c.base.scenario = *findScenario("forward-90");
  c.base.scenario.design = TerminalDesign::Region;
  c.base.scenario.duration = duration;
  for (const char* a : axes) c.axes.push_back(parseAxis(a));
  return c;
}

std::string csvOf(const StudyConfig& c, const std::vector<CellResult>& cells, bool timing = true) {
  std::ostringstream os;
  writeCsv(os, c, cells, timing);
  return os.str();
}

}  // namespace

class TestStudyPoints : public QObject {
  Q_OBJECT
 private slots:
  // A cell through its line gives the same table, timing columns included.
  void cellLineIsExact() {
    const StudyConfig c = config({"alpha=2,5"});
    const Study st(c, 1);
    std::vector<CellResult> direct, decoded;
    for (int i = 0; i < c.cells(); ++i) {
      direct.push_back(st.runCell(i, {}));
      CellResult r;
      r.index = i;
      r.column = i;
      decodeCell(c, encodeCell(direct.back()), r);
      decoded.push_back(r);
    }
    QVERIFY(direct[0].done && direct[0].lanes[0].run.steps > 0);
    QCOMPARE(csvOf(c, decoded), csvOf(c, direct));
    QCOMPARE(decoded[1].lanes[0].conditions.c17a.margin, direct[1].lanes[0].conditions.c17a.margin);
    CellResult broken;
    broken.index = 0;
    QVERIFY_THROWS_EXCEPTION(StudyError, decodeCell(c, "M 1 0 0", broken));
  }

  void journalKeepsWhatFinished() {
    QTemporaryDir dir;
    const std::string path = dir.filePath("j").toStdString();
    {
      Journal j(path, "abc", false);
      j.append(3, "three");
      j.append(1, "one");
    }
    {
      std::ofstream torn(path, std::ios::app);
      torn << "7 sev";  // the line being written when the process died
    }
    {
      Journal j(path, "abc", true);
      QCOMPARE(j.done().size(), std::size_t(2));
      QCOMPARE(j.done().at(3), std::string("three"));
      j.append(7, "seven");
    }
    Journal again(path, "abc", true);
    QCOMPARE(again.done().size(), std::size_t(3));
    QCOMPARE(again.done().at(7), std::string("seven"));
    QVERIFY_THROWS_EXCEPTION(StudyError, Journal(path, "abd", true));
    Journal fresh(path, "abd", false);  // not resumed: a new journal
    QVERIFY(fresh.done().empty());
  }

  void localTransportRunsEachPointOnce() {
    LocalTransport t(3);
    std::vector<int> todo;
    for (int i = 0; i < 50; i += 2) todo.push_back(i);
    std::multiset<int> seen;
    t.run(todo, [](int i, std::stop_token) { return std::optional<std::string>(std::to_string(i * i)); },
          [&](int i, const std::string& p) {
            QCOMPARE(p, std::to_string(i * i));
            seen.insert(i);
          },
          {});
    QCOMPARE(seen, std::multiset<int>(todo.begin(), todo.end()));
    // A stopped point is dropped, and a stop before the start runs nothing.
    std::stop_source stop;
    stop.request_stop();
    int calls = 0;
    t.run(todo, [&](int, std::stop_token) { ++calls; return std::optional<std::string>("x"); },
          [](int, const std::string&) {}, stop.get_token());
    QCOMPARE(calls, 0);
  }

  // A study cancelled midway and resumed from its journal: the same table as one that ran
  // through, the resumed cells not run again.
  void resumedStudyEqualsUninterrupted() {
    const StudyConfig c = config({"alpha=2,4,6", "q22=0.5,1", "r11=0.1,0.2"});
    QCOMPARE(c.cells(), 12);
    const std::string whole = csvOf(c, Study(c, 2).run(), false);
    QTemporaryDir dir;
    const std::string path = dir.filePath("j").toStdString();
    const std::string identity = fingerprintOf(studyIdentity(c));
    {
      Study st(c, 1);
      Journal j(path, identity, false);
      st.run([&](const CellResult&, const StudyProgress& p) {
        if (p.done == 5) st.cancel();
      }, {nullptr, &j});
    }
    Journal j(path, identity, true);
    QCOMPARE(j.done().size(), std::size_t(5));
    Study st(c, 2);
    int ran = 0;
    std::vector<StudyProgress> seen;
    const std::vector<CellResult> cells = st.run([&](const CellResult&, const StudyProgress& p) {
      ++ran;
      seen.push_back(p);
    }, {nullptr, &j});
    QCOMPARE(ran, 7);
    QCOMPARE(seen.front().resumed, 5);
    QCOMPARE(seen.back().done, 12);
    QCOMPARE(csvOf(c, cells, false), whole);
    // Another study's identity differs.
    QVERIFY(studyIdentity(config({"alpha=2,4,6", "q22=0.5,1", "r11=0.1,0.3"})) != studyIdentity(c));
  }

  void cellsOfThreeAxes() {
    const StudyConfig c = config({"alpha=2,4", "q22=0.5,1,2", "r11=0.1,0.2"});
    QCOMPARE(c.cells(), 12);
    QCOMPARE(c.valuesAt(0), (std::vector<double>{2, 0.5, 0.1}));
    QCOMPARE(c.valuesAt(1), (std::vector<double>{4, 0.5, 0.1}));
    QCOMPARE(c.valuesAt(2), (std::vector<double>{2, 1, 0.1}));
    QCOMPARE(c.valuesAt(11), (std::vector<double>{4, 2, 0.2}));
    QCOMPARE(c.cell(11).scenario.weights.r11, 0.2);
    StudyConfig big = config({"q11=1:2:100", "q22=1:2:100", "q33=1:2:100"});
    QVERIFY_THROWS_EXCEPTION(StudyError, validate(big));
  }

  void latinHypercubeStrata() {
    const std::vector<StudyAxis> axes{parseAxis("alpha=1:9:2"), parseAxis("N=10,20,30,40")};
    const auto points = latinHypercube(axes, 8, 42);
    QCOMPARE(points.size(), std::size_t(8));
    std::set<int> strata;
    std::multiset<double> horizons;
    for (const auto& p : points) {
      strata.insert(int((p[0] - 1.0) / 8.0 * 8.0));
      horizons.insert(p[1]);
    }
    QCOMPARE(strata.size(), std::size_t(8));  // one point per eighth of alpha's range
    for (double n : {10.0, 20.0, 30.0, 40.0}) QCOMPARE(int(horizons.count(n)), 2);  // each value twice
    QCOMPARE(latinHypercube(axes, 8, 42), points);
    QVERIFY(latinHypercube(axes, 8, 43) != points);
  }

  // The slice's pair is the one the metric depends on; its cells are the grid's.
  void sliceThatExplainsMost() {
    const StudyConfig c = config({"r22=0.1,0.2", "N=10,30", "q33=1,2"}, 3.0);
    StudyConfig equality = c;
    equality.base.scenario.design = TerminalDesign::Equality;
    const std::vector<CellResult> cells = Study(equality, 2).run();
    const Slice s = defaultSlice(equality, cells, *findMetric("e_mm"), 0);
    QVERIFY2(s.a == 1 || s.b == 1, "the horizon decides whether the equality reaches the goal");
    const std::vector<CellResult> slice = sliceCells(equality, cells, s);
    QCOMPARE(int(slice.size()), 4);
    for (const CellResult& r : slice) QVERIFY(r.done);
  }

  void robustnessStartsAreSeeded() {
    RobustnessConfig c;
    c.base = *findScenario("forward-90");
    c.starts = 50;
    c.region = StartRegion::Ring;
    c.inner = 1.0;
    c.outer = 2.0;
    const std::vector<Pose> a = robustnessStarts(c);
    for (const Pose& p : a) {
      const double r = std::hypot(p.x - c.base.reference.goal.x, p.y - c.base.reference.goal.y);
      QVERIFY(r >= 1.0 && r <= 2.0);
      QVERIFY(p.theta >= -M_PI && p.theta < M_PI);
    }
    c.seed = 2;
    QVERIFY(robustnessStarts(c)[0].x != a[0].x);
    RobustnessLoop l;
    l.verdict = RunVerdict::CompletedWithFailedSolves;
    l.failedSteps = 3;
    l.finalError = 0.1 + 1e-17;
    l.gamma = 1.0 / 3.0;
    const RobustnessLoop back = decodeLoop(encodeLoop(l));
    QCOMPARE(back.finalError, l.finalError);
    QCOMPARE(back.gamma, l.gamma);
    QCOMPARE(back.failedSteps, 3);
    QCOMPARE(int(back.verdict), int(l.verdict));
  }
};

QTEST_GUILESS_MAIN(TestStudyPoints)
#include "test_study_points.moc"
