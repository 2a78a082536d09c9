#pragma once
// Shared by the suites that drive the main window: a run started as a user starts it, at
// full speed, and waited for until it ends.
#include <QSignalSpy>
#include <QtTest>

#include "app/gui/main_window.hpp"
#include "app/gui/run_session.hpp"

namespace wmr::test {

// The speed box's last entry: unpaced.
inline constexpr int kFullSpeed = 4;

inline bool finished(const gui::MainWindow& w) { return w.session()->state() == gui::RunSession::State::Finished; }

// Run (the toolbar action) at full speed until the run session reports the end.
inline void runToEnd(gui::MainWindow& w) {
  QSignalSpy done(w.session(), &gui::RunSession::finished);
  w.setSpeedIndex(kFullSpeed);
  QVERIFY(w.runAction()->isEnabled());
  w.runAction()->trigger();
  QVERIFY(w.session()->active() || finished(w));
  QTRY_VERIFY_WITH_TIMEOUT(done.count() == 1, 120000);
  QVERIFY(finished(w));
}

}  // namespace wmr::test
