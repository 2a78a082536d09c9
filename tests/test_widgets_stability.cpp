// The interval bar of the stability panel: it follows its input and reports picks.
#include <QSignalSpy>
#include <QtTest>

#include "core/scenario/catalogue.hpp"
#include "core/stability/conditions.hpp"
#include "widgets/stability/interval_bar.hpp"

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
};

QTEST_MAIN(TestWidgetsStability)
#include "test_widgets_stability.moc"
