// Numbers in the user's locale: the app takes and shows the point everywhere, whatever the
// locale (docs/user-guide.md, "Numbers"), and says so when a decimal comma is typed. Run
// under de_DE (decimal comma) and en_US, through QLocale::setDefault, which is what Qt
// derives from LANG: the C library's locales need not be installed.
#include <QLabel>
#include <QLocale>
#include <QtTest>

#include "app/gui/main_window.hpp"
#include "widgets/editors/controller_panel.hpp"
#include "widgets/editors/experiment_panel.hpp"
#include "widgets/map/map_view.hpp"
#include "widgets/plots/time_plot.hpp"
#include "widgets/plots/time_plots_panel.hpp"

#include "tests/gui_test_support.hpp"

using namespace wmr;

class TestGuiLocale : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { test::isolateSettings(); }
  void cleanup() { QLocale::setDefault(QLocale::c()); }

  void locales_data() {
    QTest::addColumn<QString>("locale");
    QTest::newRow("de_DE") << "de_DE";
    QTest::newRow("en_US") << "en_US";
  }

  // Issue: under de_DE the plot axes read "0,5" while the fields and the metrics read 0.5.
  void plotsShowThePoint_data() { locales_data(); }
  void plotsShowThePoint() {
    QFETCH(QString, locale);
    QLocale::setDefault(QLocale(locale));
    QCOMPARE(QLocale().name(), locale);  // the default the views would follow
    gui::MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    // Every plot of the window: the map, the time plots, the region view, the study map.
    const QList<QCustomPlot*> plots = w.findChildren<QCustomPlot*>();
    QVERIFY(plots.size() >= 9);
    int fractional = 0;
    for (QCustomPlot* p : plots) {
      p->replot();
      for (QCPAxisRect* r : p->axisRects())
        for (QCPAxis* a : r->axes()) {
          if (!a->visible()) continue;
          for (const QString& label : a->tickVectorLabels()) {
            QVERIFY2(!label.contains(','), qPrintable(p->objectName() + ": " + label));
            if (label.contains('.')) ++fractional;
          }
        }
    }
    // The map's half metres and the error plots' small ticks: labels that would have shown
    // a decimal comma.
    QVERIFY2(fractional >= 4, qPrintable(QString::number(fractional)));
  }

  // Issue: typing "0,5" said only '"0,5" is not a number'.
  void aDecimalCommaIsNamed_data() { locales_data(); }
  void aDecimalCommaIsNamed() {
    QFETCH(QString, locale);
    QLocale::setDefault(QLocale(locale));
    gui::MainWindow w;
    auto* q33 = w.controllerPanel()->field("q33");
    test::typeInto(q33, "0,5");
    QVERIFY(!q33->valid());
    QVERIFY2(q33->error().contains("decimal comma: use a point, 0.5"), qPrintable(q33->error()));
    QVERIFY2(w.validationMessage().contains("use a point, 0.5"), qPrintable(w.validationMessage()));
    QVERIFY(!w.runAction()->isEnabled());
    // A group separator is refused, not read as a thousand where a German meant one.
    test::typeInto(q33, "1,000");
    QVERIFY2(!q33->valid() && q33->error().contains("use a point, 1.000"), qPrintable(q33->error()));
    test::typeInto(q33, "1,000.5");
    QVERIFY2(q33->error().contains("use a point for decimals and no separators"), qPrintable(q33->error()));
    // The point is the number, in either locale.
    test::typeInto(q33, "0.5");
    QVERIFY2(q33->valid(), qPrintable(q33->error()));
    QCOMPARE(w.currentScenario().weights.q33, 0.5);
    QVERIFY(w.runAction()->isEnabled());
  }
};

WMR_GUI_TEST_MAIN(TestGuiLocale)
#include "test_gui_locale.moc"
