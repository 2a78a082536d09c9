// The interval bar of the stability panel: it follows its input and reports picks.
#include <QLabel>
#include <QSignalSpy>
#include <QtTest>

#include "tests/gui_test_support.hpp"

#include "core/scenario/catalogue.hpp"
#include "core/stability/conditions.hpp"
#include "widgets/stability/interval_bar.hpp"
#include "widgets/stability/stability_panel.hpp"

using namespace wmr;

class TestWidgetsStability : public QObject {
  Q_OBJECT
 private slots:
  void barFollowsReport() {
    widgets::IntervalBar bar;
    bar.resize(300, 34);
    const Scenario s = *findScenario("circle");
    const StabilityReport r = checkStability(s.weights, s.gains);
    bar.setInterval(r.betaInterval.empty, r.betaInterval.lo, r.betaInterval.hi);
    bar.setValue(s.gains.beta);
    QVERIFY(!bar.valueInside());  // beta = 8 misses (17b)
    bar.setValue(r.betaInterval.nearest(8.0));
    QVERIFY(bar.valueInside());
    QSignalSpy picked(&bar, &widgets::IntervalBar::valuePicked);
    bar.show();
    QTest::mouseClick(&bar, Qt::LeftButton, {}, QPoint(150, 17));
    QCOMPARE(picked.count(), 1);
    QVERIFY(picked.first().first().toDouble() > 0.0);
    const QImage img = bar.grab().toImage();
    QVERIFY(!img.isNull());
  }

  // Issue: with q22 empty the table said "invalid input" while the bars kept the intervals
  // of the last valid weights, and a click on them still suggested a gain.
  void invalidInputClearsTheBars() {
    widgets::StabilityPanel panel;
    const Scenario s = *findScenario("forward-90");
    panel.setReport(checkStability(s.weights, s.gains), s.gains);
    auto* alpha = panel.findChild<widgets::IntervalBar*>("alphaBar");
    auto* beta = panel.findChild<widgets::IntervalBar*>("betaBar");
    QVERIFY(alpha && beta && alpha->known() && beta->known());
    panel.setInvalid({"q22: empty"});
    QVERIFY(!alpha->known() && !beta->known());
    QVERIFY(!alpha->valueInside());
    QSignalSpy picked(&panel, &widgets::StabilityPanel::alphaSuggested);
    panel.resize(400, 600);
    panel.show();
    QTest::mouseClick(alpha, Qt::LeftButton, {}, QPoint(alpha->width() / 2, alpha->height() / 2));
    QCOMPARE(picked.count(), 0);
    const QStringList texts = [&] {
      QStringList t;
      for (auto* l : panel.findChildren<QLabel*>()) t << l->text();
      return t;
    }();
    QVERIFY2(!texts.join('|').contains("admissible ["), qPrintable(texts.join('|')));
    // Valid input again: the intervals come back.
    panel.setReport(checkStability(s.weights, s.gains), s.gains);
    QVERIFY(alpha->known() && alpha->valueInside());
  }
};

WMR_GUI_TEST_MAIN(TestWidgetsStability)
#include "test_widgets_stability.moc"
