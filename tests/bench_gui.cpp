// bench-gui: the desktop app fed by closed loops at full speed: frames per second of the
// views and the longest event-loop stall, one BENCH line per case (docs/performance.md);
// and a run log of 10^6 rows opened, its time and stalls.
// A benchmark, not a test (no CTest suite runs it): a time depends on the machine and is no
// verdict. It stops only when a run did not finish, since then there is nothing to measure.
// Usage: QT_QPA_PLATFORM=offscreen bench-gui [Qt Test options, e.g. a case's tag]
#include <QAction>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>
#include <algorithm>
#include <cstdio>

#include "app/gui/main_window.hpp"
#include "core/experiment/csv_log.hpp"
#include "core/scenario/catalogue.hpp"
#include "widgets/editors/controller_panel.hpp"
#include "widgets/editors/experiment_panel.hpp"
#include "widgets/editors/number_field.hpp"

#include "tests/gui_test_support.hpp"
#include "tests/synthetic_log.hpp"

using namespace wmr;

namespace {
struct Figures {
  int steps = 0;
  double seconds = 0.0;
  int frames = 0;
  double maxStallMs = 0.0;
  double p99StallMs = 0.0;
};

// A 1 ms timer: the gap between two of its ticks is how long the event loop was busy.
Figures measure(gui::MainWindow& w) {
  std::vector<double> gaps;
  QElapsedTimer clock;
  QTimer probe;
  probe.setTimerType(Qt::PreciseTimer);
  probe.setInterval(1);
  double last = 0.0;
  QObject::connect(&probe, &QTimer::timeout, [&] {
    const double now = clock.nsecsElapsed() / 1e6;
    gaps.push_back(now - last);
    last = now;
  });
  QSignalSpy done(w.session(), &gui::RunSession::finished);
  const int frames0 = w.session()->frames();
  clock.start();
  probe.start();
  w.runAction()->trigger();
  while (done.count() == 0 && clock.elapsed() < 600000) QTest::qWait(5);
  probe.stop();
  Figures f;
  f.seconds = clock.elapsed() / 1000.0;
  f.frames = w.session()->frames() - frames0;
  for (int i = 0; i < w.session()->laneCount(); ++i) f.steps += int(w.session()->records(i).size());
  std::sort(gaps.begin(), gaps.end());
  if (!gaps.empty()) {
    f.maxStallMs = gaps.back();
    f.p99StallMs = gaps[std::size_t(0.99 * (gaps.size() - 1))];
  }
  return f;
}
}  // namespace

class BenchGui : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { test::isolateSettings(); }

  void fullSpeedLoops_data() {
    QTest::addColumn<QString>("scenario");
    QTest::addColumn<int>("design");
    QTest::addColumn<double>("duration");
    QTest::newRow("eight 300 s, compare") << "eight" << widgets::DesignChoice::Compare.key() << 300.0;
    QTest::newRow("forward-90 300 s, compare") << "forward-90" << widgets::DesignChoice::Compare.key() << 300.0;
    QTest::newRow("eight 300 s, region") << "eight" << widgets::DesignChoice::Region.key() << 300.0;
  }

  void fullSpeedLoops() {
    QFETCH(QString, scenario);
    QFETCH(int, design);
    QFETCH(double, duration);
    gui::MainWindow w;
    w.resize(1600, 1000);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    Scenario s = *findScenario(scenario.toStdString());
    s.duration = duration;
    w.applyScenario(s);
    w.controllerPanel()->setDesignChoice(widgets::DesignChoice::fromKey(design));
    w.setSpeedIndex(4);  // as fast as possible
    const Figures f = measure(w);
    QVERIFY2(w.session()->state() == gui::RunSession::State::Finished, "the run did not finish");
    std::printf("BENCH %-28s steps %6d  wall %6.2f s  steps/s %7.0f  frames %5d  fps %5.1f  "
                "max stall %6.1f ms  p99 stall %5.1f ms  platform %s\n",
                qPrintable(QString(QTest::currentDataTag())), f.steps, f.seconds, f.steps / f.seconds,
                f.frames, f.frames / f.seconds, f.maxStallMs, f.p99StallMs,
                qPrintable(QGuiApplication::platformName()));
    std::fflush(stdout);
  }

  // File > Open run of a log of 10^6 rows without metadata (300 000 s at dt = 0.3 s): the
  // time until the run is on screen, and how long the event loop was busy at a stretch.
  void openLargeLog() {
    QTemporaryDir dir;
    const QString path = dir.filePath("large.csv");
    writeCsvLog(path.toStdString(), testing::syntheticRun(1000000, 0));
    gui::MainWindow w;
    w.resize(1600, 1000);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    std::vector<double> gaps;
    QElapsedTimer clock;
    QTimer probe;
    probe.setTimerType(Qt::PreciseTimer);
    probe.setInterval(1);
    double last = 0.0;
    QObject::connect(&probe, &QTimer::timeout, [&] {
      const double now = clock.nsecsElapsed() / 1e6;
      gaps.push_back(now - last);
      last = now;
    });
    clock.start();
    probe.start();
    QVERIFY(w.openRun({path}).isEmpty());
    while (w.session()->laneCount() == 0 || w.session()->records(0).size() < 1000000) {
      QVERIFY2(clock.elapsed() < 600000, "the log did not open");
      QTest::qWait(5);
    }
    const double seconds = clock.elapsed() / 1000.0;
    probe.stop();
    std::sort(gaps.begin(), gaps.end());
    std::printf("BENCH %-28s rows %7zu  bytes %10lld  open %6.2f s  max stall %7.1f ms  p99 stall %6.1f ms  "
                "duration field %s\n",
                "open 10^6-row log", w.session()->records(0).size(), static_cast<long long>(QFileInfo(path).size()),
                seconds, gaps.empty() ? 0.0 : gaps.back(), gaps.empty() ? 0.0 : gaps[std::size_t(0.99 * (gaps.size() - 1))],
                w.experimentPanel()->field("duration")->valid() ? "valid" : "INVALID");
    std::fflush(stdout);
  }
};

WMR_GUI_TEST_MAIN(BenchGui)
#include "bench_gui.moc"
