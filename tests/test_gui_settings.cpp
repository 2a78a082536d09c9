// The app's settings file: QSettings through the JSON format of app/gui/settings_json
// (nlohmann-json underneath). What the window stores comes back as it was stored, the file
// is JSON a person can read, and a broken file is kept aside and reported, not lost.
#include <QFile>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

#include "app/gui/settings_json.hpp"

using wmr::gui::jsonSettingsFormat;

class TestGuiSettings : public QObject {
  Q_OBJECT
 private slots:
  void roundTrip() {
    QTemporaryDir dir;
    const QString path = dir.filePath("wmr-nmpc.json");
    QByteArray geometry;
    for (int i = 0; i < 256; ++i) geometry.append(char(i));  // every byte, NUL included
    {
      QSettings s(path, jsonSettingsFormat());
      s.setValue("window/geometry", geometry);
      s.setValue("run/speed", 3);
      s.setValue("files/dir", QString::fromUtf8("/home/\xC3\xBC" "ben/\xF0\x9F\x9A\x97"));
      s.setValue("robot/address", "tcp:127.0.0.1:8101");
      s.setValue("view/fit", true);
      s.setValue("plot/scale", 0.25);
      s.setValue("recent", QStringList{"a.json", "b.json"});
      s.sync();
      QCOMPARE(s.status(), QSettings::NoError);
    }
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QString text = QString::fromUtf8(f.readAll());
    QVERIFY2(text.contains("\"run/speed\": 3") && text.contains("\"robot/address\": \"tcp:127.0.0.1:8101\"") &&
                 text.contains("\"base64\"") && text.contains("\"recent\": [\"a.json\", \"b.json\"]"),
             qPrintable(text));
    QSettings back(path, jsonSettingsFormat());
    QCOMPARE(back.status(), QSettings::NoError);
    QCOMPARE(back.value("window/geometry").toByteArray(), geometry);
    QCOMPARE(back.value("run/speed").toInt(), 3);
    QCOMPARE(back.value("files/dir").toString(), QString::fromUtf8("/home/\xC3\xBC" "ben/\xF0\x9F\x9A\x97"));
    QCOMPARE(back.value("view/fit").toBool(), true);
    QCOMPARE(back.value("plot/scale").toDouble(), 0.25);
    QCOMPARE(back.value("recent").toStringList(), (QStringList{"a.json", "b.json"}));
  }

  // A file that is not the settings' JSON (hand-edited, a duplicate key, truncated): the
  // app starts with defaults, says why, and keeps the file as .broken.
  void brokenFileIsKept() {
    QTemporaryDir dir;
    const QString path = dir.filePath("wmr-nmpc.json");
    const QByteArray broken = "{\"run/speed\": 1, \"run/speed\": 2}";
    {
      QFile f(path);
      QVERIFY(f.open(QIODevice::WriteOnly));
      f.write(broken);
    }
    QTest::ignoreMessage(QtWarningMsg, QRegularExpression("duplicate member \"run/speed\""));
    QSettings s(path, jsonSettingsFormat());
    QCOMPARE(s.status(), QSettings::FormatError);
    QVERIFY(!s.contains("run/speed"));
    QFile kept(path + ".broken");
    QVERIFY(kept.open(QIODevice::ReadOnly));
    QCOMPARE(kept.readAll(), broken);
  }
};

QTEST_GUILESS_MAIN(TestGuiSettings)
#include "test_gui_settings.moc"
