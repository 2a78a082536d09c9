#pragma once
// Shared by the GUI suites.
#include <QCoreApplication>
#include <QtTest>

#include <QStandardPaths>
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
