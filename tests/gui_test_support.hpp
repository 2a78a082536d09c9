#pragma once
// Shared by the GUI suites.
#include <QCoreApplication>
#include <QtTest>

#include <QApplication>
#include <QStandardPaths>
#include <QThreadPool>
#include "widgets/editors/number_field.hpp"

// Typing as a user does, and settings that never touch the user's own.
namespace wmr::test {

// Replaces the field's text by keystrokes, so textEdited() fires as it does for a user.
inline void typeInto(widgets::NumberField* f, const QString& text) {
  QVERIFY(f != nullptr);
  f->setFocus();
  f->selectAll();
  if (text.isEmpty()) QTest::keyClick(f, Qt::Key_Backspace);
  else QTest::keyClicks(f, text);
  QCOMPARE(f->text(), text);
}

inline void isolateSettings() {
  QStandardPaths::setTestModeEnabled(true);
  QCoreApplication::setOrganizationName("wmr-nmpc-tests");
  QCoreApplication::setApplicationName("wmr-nmpc-tests");
}

}  // namespace wmr::test

// QTEST_MAIN, with Qt's global thread pool emptied before the program exits. Qt 6 converts
// and scales large images (the plots' exports, the heat map) on that pool, whose idle threads
// expire 30 s after their last task; one expiring while LeakSanitizer stops every thread at
// exit crashed the sanitizer's tracer ("Tracer caught signal 11") in a loaded CI run.
#define WMR_GUI_TEST_MAIN(TestObject)                 \
  int main(int argc, char** argv) {                   \
    QApplication app(argc, argv);                     \
    app.setAttribute(Qt::AA_Use96Dpi, true);          \
    int status = 0;                                   \
    {                                                 \
      TestObject tc;                                  \
      QTEST_SET_MAIN_SOURCE_PATH                      \
      status = QTest::qExec(&tc, argc, argv);         \
    }                                                 \
    QThreadPool::globalInstance()->waitForDone();     \
    return status;                                    \
  }
