// The window on every screen and at every scale: from a 1024 x 600 netbook to a 3840 x 2160
// monitor, at QT_SCALE_FACTOR 1, 1.5 and 2 (a projector at 2 is a 960 x 540 screen), the
// window and every top-level control lie inside the screen's available area, dock tabs and
// titles and plot titles are whole, and at the default 1600 x 1000 nothing essential is
// behind a scroll. Presentation mode (View menu, Ctrl+Shift+P) is checked at the same sizes,
// and it is saved with the layout.
//
// A screen size and a scale are fixed when QGuiApplication starts, so each case runs this
// program again as a child ("probe") with its own screen: the offscreen platform takes a
// JSON file of screens, QT_QPA_PLATFORM=offscreen:configfile=FILE (Qt 6.4 on Debian 12 and
// 6.8 on Debian 13 read the same keys: name, x, y, width, height, logicalDpi), and Qt applies
// QT_SCALE_FACTOR over it. The child prints the screen it got, so that a platform that
// ignored the file fails the case instead of passing it on its default 800 x 800 screen.
#include <QAbstractButton>
#include <QAction>
#include <QComboBox>
#include <QDockWidget>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QProcess>
#include <QScreen>
#include <QScrollArea>
#include <QScrollBar>
#include <QSettings>
#include <QStatusBar>
#include <QTabBar>
#include <QTemporaryDir>
#include <QToolBar>
#include <QtTest>
#include <cmath>
#include <iostream>

#include "app/gui/main_window.hpp"
#include "app/gui/study_dock.hpp"
#include "widgets/common/view_style.hpp"
#include "widgets/editors/experiment_panel.hpp"
#include "widgets/map/map_view.hpp"
#include "widgets/metrics/metrics_table.hpp"
#include "widgets/plots/time_plot.hpp"
#include "widgets/plots/time_plots_panel.hpp"
#include "widgets/study/study_map.hpp"
#include "widgets/study/study_panel.hpp"

#include "tests/gui_test_support.hpp"

using namespace wmr;

namespace {

constexpr const char* kProbe = "WMR_GEOMETRY_PROBE";  // "presentation" or "normal"

QString rectText(const QRect& r) {
  return QString("%1 x %2 at (%3, %4)").arg(r.width()).arg(r.height()).arg(r.x()).arg(r.y());
}

QRect globalRect(const QWidget* w) { return QRect(w->mapToGlobal(QPoint(0, 0)), w->size()); }

// On screen: shown, not behind another dock's tab, not scrolled out of its panel.
bool onScreen(const QWidget* w) { return w->isVisible() && !w->visibleRegion().isEmpty(); }

// What a user of this screen could not see or reach, one line each.
QStringList problems(gui::MainWindow& w, bool atDefaultSize) {
  QStringList out;
  const QRect avail = w.screen()->availableGeometry();
  if (!avail.contains(w.frameGeometry()))
    out << "window " + rectText(w.frameGeometry()) + " outside the screen " + rectText(avail);
  // Every top-level control inside the screen.
  QList<QWidget*> controls{w.menuBar(), w.statusBar(), w.centralWidget()};
  for (QToolBar* t : w.findChildren<QToolBar*>()) controls << t;
  for (QDockWidget* d : w.findChildren<QDockWidget*>()) controls << d;
  for (QWidget* c : controls)
    if (onScreen(c) && !avail.contains(globalRect(c)))
      out << c->objectName() + " " + rectText(globalRect(c)) + " outside the screen";
  // The map keeps a share of the window that shows the robot and its horizon: at scale 2 on
  // 1920 x 1080 the side panels and the plots once left it 340 x 120 px. (Below 800 x 450
  // the bars alone need most of the window.)
  const QSize window = w.size(), mapSize = w.centralWidget()->size();
  if ((window.width() >= 800 && mapSize.width() < std::min(440, window.width() * 40 / 100)) ||
      (window.height() >= 450 && mapSize.height() < std::min(230, window.height() * 25 / 100)))
    out << QString("map squeezed to %1 x %2 px in a %3 x %4 window")
               .arg(mapSize.width()).arg(mapSize.height()).arg(window.width()).arg(window.height());
  // A dock on screen keeps room to show its content (it scrolls if short), and its title.
  for (QDockWidget* d : w.findChildren<QDockWidget*>()) {
    if (!onScreen(d) || d->isFloating()) continue;
    const QWidget* content = d->widget();
    if (content && (content->height() < 40 || content->width() < 80))
      out << d->objectName() + " content squeezed to " + rectText(QRect(QPoint(), content->size()));
    const QStyle* st = d->style();
    const int buttons = 2 * (st->pixelMetric(QStyle::PM_SmallIconSize, nullptr, d) +
                             2 * st->pixelMetric(QStyle::PM_DockWidgetTitleBarButtonMargin, nullptr, d));
    const int need = d->fontMetrics().horizontalAdvance(d->windowTitle()) + buttons +
                     2 * st->pixelMetric(QStyle::PM_DockWidgetTitleMargin, nullptr, d);
    if (d->width() < need)
      out << QString("%1 title \"%2\" cut: %3 px of %4").arg(d->objectName(), d->windowTitle()).arg(d->width()).arg(need);
  }
  // The tabs of stacked docks show their whole titles.
  for (QTabBar* bar : w.findChildren<QTabBar*>()) {
    if (!onScreen(bar) || bar->parentWidget() != &w) continue;
    for (int i = 0; i < bar->count(); ++i)
      if (bar->tabRect(i).width() < bar->fontMetrics().horizontalAdvance(bar->tabText(i)))
        out << QString("tab \"%1\" elided (%2 px)").arg(bar->tabText(i)).arg(bar->tabRect(i).width());
  }
  // Labels, buttons and choices on screen are never squeezed below what their text needs
  // (inside a panel that scrolls they cannot be; elsewhere they could).
  for (QWidget* c : w.findChildren<QWidget*>()) {
    if (!onScreen(c) || w.statusBar()->isAncestorOf(c)) continue;
    const auto* label = qobject_cast<QLabel*>(c);
    const auto* button = qobject_cast<QAbstractButton*>(c);
    // Words, not icons: a dock's float and close buttons and a tab bar's arrows are the
    // style's to size.
    const bool text = (label && !label->wordWrap() && !label->text().isEmpty()) ||
                      (button && !button->text().isEmpty()) || qobject_cast<QComboBox*>(c);
    if (text && c->width() + 1 < c->minimumSizeHint().width())
      out << QString("%1 \"%2\" cut: %3 px of %4")
                 .arg(c->metaObject()->className(),
                      label ? label->text().left(30) : c->objectName())
                 .arg(c->width())
                 .arg(c->minimumSizeHint().width());
  }
  // From a projector at scale 2 (960 px) up, every toolbar button and the speed box are in
  // the row, none behind the toolbar's "»" (MainWindow::fitToolBars drops texts first).
  if (w.width() >= 900)
    for (QToolBar* t : w.findChildren<QToolBar*>()) {
      if (w.toolBarArea(t) != Qt::TopToolBarArea || t->isHidden()) continue;
      for (QAction* a : t->actions()) {
        QWidget* b = t->widgetForAction(a);
        if (b && !a->isSeparator() && !b->isVisible())
          out << QString("%1: \"%2\" behind the toolbar's extension").arg(t->objectName(), a->text().isEmpty() ? QString(b->metaObject()->className()) : a->text());
      }
    }
  for (widgets::TimePlot* p : w.timePlots()->plots()) {
    const auto* title = qobject_cast<QCPTextElement*>(p->plotLayout()->element(0, 0));
    if (onScreen(p) && title && QFontMetrics(title->font()).horizontalAdvance(p->shownTitle()) > p->width())
      out << p->objectName() + " title \"" + p->shownTitle() + "\" wider than the plot";
  }
  if (!atDefaultSize) return out;
  // At 1600 x 1000 nothing essential waits behind a scroll: the experiment's duration and
  // Load/Save, the controller's fields, every row of Table I.
  for (QDockWidget* d : w.findChildren<QDockWidget*>()) {
    auto* area = qobject_cast<QScrollArea*>(d->widget());
    if (!area || !onScreen(d) || d->objectName() == "dock-plots") continue;
    if (area->verticalScrollBar()->maximum() > 0 || area->horizontalScrollBar()->maximum() > 0)
      out << QString("%1 scrolls by %2 x %3 px at the default size")
                 .arg(d->objectName())
                 .arg(area->horizontalScrollBar()->maximum())
                 .arg(area->verticalScrollBar()->maximum());
  }
  // Table I, raised as at the end of a run when it shares its side as a tab.
  if (auto* d = w.findChild<QDockWidget*>("dock-metrics")) d->raise();
  QTest::qWait(50);
  if (const auto* m = w.metricsTable(); !onScreen(m) || m->verticalScrollBar()->maximum() > 0)
    out << QString("Metrics rows hidden (scroll %1)").arg(m->verticalScrollBar()->maximum());
  // The Study dock, raised, is wide enough for its map and its title.
  w.studyDock()->raise();
  QTest::qWait(50);
  const widgets::StudyMap* map = w.studyDock()->findChild<widgets::StudyMap*>();
  if (!map || !onScreen(map) || map->width() < 300)
    out << QString("Study map %1 px wide").arg(map ? map->width() : 0);
  else if (const auto* t = qobject_cast<QCPTextElement*>(map->plotLayout()->element(0, 0))) {
    for (const QString& line : t->text().split('\n'))
      if (QFontMetrics(t->font()).horizontalAdvance(line) > map->width())
        out << "Study map title \"" + line + "\" cut";
  }
  return out;
}

// The child: one screen, one window, its problems on stdout.
int probe(int argc, char** argv) {
  QApplication app(argc, argv);
  test::isolateSettings();
  QSettings().clear();  // the first start's layout, not a saved one
  const bool presentation = qgetenv(kProbe) == "presentation";
  int status = 0;
  {
    gui::MainWindow w;
    if (presentation) w.setPresentation(true);
    w.show();
    if (!QTest::qWaitForWindowExposed(&w)) return 3;
    QTest::qWait(300);  // the deferred fit and unclip after the first show
    const QRect avail = w.screen()->availableGeometry();
    std::cout << "screen " << avail.width() << " " << avail.height() << "\n";
    if (qEnvironmentVariableIsSet("WMR_GEOMETRY_DEBUG")) {
      const auto dump = [](const QWidget* x) {
        std::cerr << x->metaObject()->className() << " " << x->objectName().toStdString() << " min "
                  << x->minimumSizeHint().width() << "x" << x->minimumSizeHint().height() << " minSize "
                  << x->minimumSize().width() << "x" << x->minimumSize().height() << " size " << x->width()
                  << "x" << x->height() << "\n";
      };
      dump(&w);
      dump(w.centralWidget());
      for (QDockWidget* d : w.findChildren<QDockWidget*>()) dump(d), dump(d->widget());
      for (QToolBar* t : w.findChildren<QToolBar*>()) dump(t);
      dump(w.statusBar());
      dump(w.menuBar());
    }
    const QRect s = w.screen()->geometry();
    const bool atDefault = !presentation && s.size() == QSize(1600, 1000);
    for (const QString& p : problems(w, atDefault)) std::cout << "problem: " << p.toStdString() << "\n";
    std::cout.flush();
    status = 0;
  }
  return status;
}

}  // namespace

class TestGuiGeometry : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;

 private slots:
  void initTestCase() {
    test::isolateSettings();
    QVERIFY(dir_.isValid());
  }

  // Issue: at QT_SCALE_FACTOR=2 on 1920 x 1080 the window opened 1920 x 1192 (status bar and
  // step slider off screen) with tabs reading "Experim…"; at 1600 x 1000 the experiment's
  // duration and Load/Save were behind a scroll, the lower Metrics rows hidden and the
  // Study map about 70 px wide with its title cut.
  void windowFitsEveryScreen_data() {
    QTest::addColumn<int>("width");
    QTest::addColumn<int>("height");
    QTest::addColumn<double>("scale");
    QTest::addColumn<bool>("presentation");
    const QList<QSize> sizes{{1024, 600}, {1280, 800}, {1366, 768}, {1600, 1000}, {1920, 1080}, {3840, 2160}};
    for (const QSize& s : sizes)
      for (double scale : {1.0, 1.5, 2.0})
        QTest::addRow("%dx%d@%g", s.width(), s.height(), scale) << s.width() << s.height() << scale << false;
    // A projector, a laptop and the default size, in presentation mode.
    QTest::addRow("1920x1080@2 presentation") << 1920 << 1080 << 2.0 << true;
    QTest::addRow("1366x768@1 presentation") << 1366 << 768 << 1.0 << true;
    QTest::addRow("1600x1000@1 presentation") << 1600 << 1000 << 1.0 << true;
  }
  void windowFitsEveryScreen() {
    QFETCH(int, width);
    QFETCH(int, height);
    QFETCH(double, scale);
    QFETCH(bool, presentation);
    const QString config = dir_.filePath(QString("screen-%1x%2.json").arg(width).arg(height));
    QJsonObject screen{{"name", "probe"}, {"x", 0},       {"y", 0},
                       {"width", width},  {"height", height}, {"logicalDpi", 96}, {"logicalBaseDpi", 96}};
    QFile f(config);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(QJsonDocument(QJsonObject{{"screens", QJsonArray{screen}}}).toJson());
    f.close();

    QProcess child;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("QT_QPA_PLATFORM", "offscreen:configfile=" + config);
    env.insert("QT_SCALE_FACTOR", QString::number(scale));
    env.insert(kProbe, presentation ? "presentation" : "normal");
    child.setProcessEnvironment(env);
    child.start(QCoreApplication::applicationFilePath(), {});
    QVERIFY(child.waitForFinished(120000));
    const QString err = QString::fromUtf8(child.readAllStandardError());
    QVERIFY2(child.exitStatus() == QProcess::NormalExit && child.exitCode() == 0, qPrintable(err));
    const QStringList lines = QString::fromUtf8(child.readAllStandardOutput()).split('\n', Qt::SkipEmptyParts);
    QVERIFY2(!lines.isEmpty() && lines.front().startsWith("screen "), qPrintable(lines.join('\n') + err));
    // The screen the child had: the file's, in logical pixels.
    const QStringList got = lines.front().split(' ');
    QCOMPARE(got.size(), 3);
    QVERIFY2(std::abs(got[1].toInt() - width / scale) <= 1 && std::abs(got[2].toInt() - height / scale) <= 1,
             qPrintable(lines.front()));
    const QStringList found = lines.mid(1);
    QVERIFY2(found.isEmpty(), qPrintable("\n" + found.join('\n')));
  }

  // Presentation mode: in the View menu with its shortcut; larger type in the panels,
  // thicker lines and larger markers on the map; kept with the layout for the next start.
  void presentationModeIsSavedWithTheLayout() {
    QSettings().clear();
    double normalFont = 0, normalLine = 0, normalMarker = 0;
    {
      gui::MainWindow w;
      w.show();
      QVERIFY(QTest::qWaitForWindowExposed(&w));
      QAction* act = w.presentationAction();
      QVERIFY(act && act->isCheckable() && !act->isChecked());
      QCOMPARE(act->shortcut(), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_P));
      bool inViewMenu = false;
      for (QAction* m : w.menuBar()->actions())
        if (m->menu() && m->text().remove('&') == "View") inViewMenu = m->menu()->actions().contains(act);
      QVERIFY(inViewMenu);
      const auto widest = [&w](const QString& what) {
        // The widest pen and the largest marker of the map's curves.
        double best = 0;
        for (int i = 0; i < w.mapView()->plottableCount(); ++i) {
          auto* c = qobject_cast<QCPCurve*>(w.mapView()->plottable(i));
          if (!c) continue;
          best = std::max(best, what == "pen" ? c->pen().widthF() : c->scatterStyle().size());
        }
        return best;
      };
      w.mapView()->replot();
      normalFont = w.experimentPanel()->font().pointSizeF();
      normalLine = widest("pen");
      normalMarker = widest("marker");
      w.activateWindow();
      QVERIFY(QTest::qWaitForWindowActive(&w));
      QTest::keySequence(&w, act->shortcut());
      QVERIFY(act->isChecked());
      QVERIFY(w.presentation());
      w.mapView()->replot();
      QVERIFY2(w.experimentPanel()->font().pointSizeF() >= 1.3 * normalFont,
               qPrintable(QString::number(w.experimentPanel()->font().pointSizeF())));
      QVERIFY2(w.mapView()->xAxis->tickLabelFont().pointSizeF() >= 1.3 * normalFont,
               qPrintable(QString::number(w.mapView()->xAxis->tickLabelFont().pointSizeF())));
      QVERIFY(widest("pen") >= 2 * normalLine);
      QVERIFY(widest("marker") >= 1.5 * normalMarker);
      w.close();  // saves the layout
    }
    {
      gui::MainWindow w;  // the next start
      QVERIFY(w.presentation());
      QVERIFY(w.presentationAction()->isChecked());
      QVERIFY(w.experimentPanel()->font().pointSizeF() >= 1.3 * normalFont);
      // And back: the same type and lines as before, however often it was switched.
      w.setPresentation(false);
      w.setPresentation(true);
      w.setPresentation(false);
      w.mapView()->replot();
      QCOMPARE(w.experimentPanel()->font().pointSizeF(), normalFont);
      double line = 0;
      for (int i = 0; i < w.mapView()->plottableCount(); ++i)
        line = std::max(line, w.mapView()->plottable(i)->pen().widthF());
      QCOMPARE(line, normalLine);
      w.close();
    }
    QCOMPARE(QSettings().value("window/presentation").toBool(), false);
  }
};

int main(int argc, char** argv) {
  if (qEnvironmentVariableIsSet(kProbe)) return probe(argc, argv);
  QApplication app(argc, argv);
  int status = 0;
  {
    TestGuiGeometry tc;
    QTEST_SET_MAIN_SOURCE_PATH
    status = QTest::qExec(&tc, argc, argv);
  }
  QThreadPool::globalInstance()->waitForDone();
  return status;
}

#include "test_gui_geometry.moc"
