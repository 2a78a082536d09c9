// The CLI's signal watch (app/cli/interrupt.*) in this process: a signal reaches it whichever
// thread the kernel delivers it to, those that libraries started before the watch included
// (Open MPI's, on Debian 13, which SIGTERM once killed with its default action); a signal
// ignored before the watch stays ignored; the dispositions come back when it ends.
#include <QtTest>
#include <atomic>
#include <chrono>
#include <csignal>
#include <thread>
#include <unistd.h>

#include "app/cli/interrupt.hpp"

using wmr::cli::InterruptWatch;

namespace {

void (*handlerOf(int sig))(int) {
  struct sigaction now {};
  sigaction(sig, nullptr, &now);
  return now.sa_handler;
}

}  // namespace

class TestInterruptWatch : public QObject {
  Q_OBJECT
 private slots:
  void signalReachesTheWatchFromAThreadStartedBeforeIt() {
    std::atomic<bool> stop{false};
    // Started before the watch, with nothing blocked: a process-directed signal may go to it.
    std::thread early([&] {
      while (!stop) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    });
    std::atomic<int> got{0};
    {
      InterruptWatch watch;
      watch.onFirst([&](int sig) { got = sig; });
      const InterruptWatch::Forget forget(watch);
      ::kill(::getpid(), SIGTERM);
      QTRY_COMPARE_WITH_TIMEOUT(got.load(), SIGTERM, 5000);
      QCOMPARE(watch.signal(), SIGTERM);
      QCOMPARE(InterruptWatch::exitCode(watch.signal()), 143);
    }
    stop = true;
    early.join();
  }

  void ignoredSignalStaysIgnored() {
    std::signal(SIGINT, SIG_IGN);  // as nohup or a shell's background job leaves it
    {
      InterruptWatch watch;
      QVERIFY(handlerOf(SIGINT) == SIG_IGN);
      ::kill(::getpid(), SIGINT);
      QTest::qWait(300);
      QCOMPARE(watch.signal(), 0);
    }
    QVERIFY(handlerOf(SIGINT) == SIG_IGN);
    std::signal(SIGINT, SIG_DFL);
  }

  void dispositionsComeBackWhenTheWatchEnds() {
    // Qt Test has handlers of its own on some signals: whatever was there comes back.
    const auto term = handlerOf(SIGTERM), interrupt = handlerOf(SIGINT);
    {
      InterruptWatch watch;
      QVERIFY(handlerOf(SIGTERM) != term);
      QVERIFY(handlerOf(SIGINT) != interrupt);
    }
    QVERIFY(handlerOf(SIGTERM) == term);
    QVERIFY(handlerOf(SIGINT) == interrupt);
  }
};

QTEST_GUILESS_MAIN(TestInterruptWatch)
#include "test_interrupt_watch.moc"
