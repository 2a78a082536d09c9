// The window on any screen at any scale, and presentation mode. The window opens inside the
// screen's available area (a projector at QT_SCALE_FACTOR=2 is a 960 x 540 screen), the
// dock tabs keep their whole titles and scroll instead, and presentation mode (View menu,
// Ctrl+Shift+P) restyles every panel and view through widgets/common/view_style.hpp.
#include <QAction>
#include <QChildEvent>
#include <QDockWidget>
#include <QGuiApplication>
#include <QHeaderView>
#include <QMenuBar>
#include <QStatusBar>
#include <QToolBar>
#include <QScreen>
#include <QSettings>
#include <QTabBar>
#include <QTimer>
#include <algorithm>

#include "app/gui/main_window.hpp"
#include "widgets/common/view_style.hpp"
#include "widgets/editors/controller_panel.hpp"
#include "widgets/editors/experiment_panel.hpp"
#include "widgets/editors/simulator_panel.hpp"
#include "widgets/map/map_view.hpp"
#include "widgets/metrics/metrics_table.hpp"
#include "widgets/stability/stability_panel.hpp"

namespace wmr::gui {

using widgets::Theme;

// The first start's layout, from what the panels need and what the window has: two panels
// share a side when both fit its height, each at its own height; otherwise they are tabs,
// each with the whole height (a 1280 x 800 laptop, a projector at scale 2).
void MainWindow::arrangeDocks() {
  const auto dock = [this](const char* name) { return findChild<QDockWidget*>(name); };
  QDockWidget *dExp = dock("dock-experiment"), *dCtl = dock("dock-controller"),
              *dSim = dock("dock-simulator"), *dStab = dock("dock-stability"),
              *dMet = dock("dock-metrics"), *dPlots = dock("dock-plots");
  int room = height() - menuBar()->sizeHint().height() - statusBar()->sizeHint().height();
  for (QToolBar* t : findChildren<QToolBar*>())
    if (toolBarArea(t) == Qt::TopToolBarArea || toolBarArea(t) == Qt::BottomToolBarArea)
      room -= t->sizeHint().height();
  const int title = dExp->fontMetrics().height() + 10;  // a dock's title bar
  const int tabs = fontMetrics().height() + 16;         // the tab bar of stacked docks
  const int frame = 4;

  const int exp = experiment_->sizeHint().height() + title + frame;
  const int ctl = std::max(controller_->sizeHint().height(), simulator_->sizeHint().height()) +
                  title + tabs + frame;
  if (exp + ctl <= room) {
    resizeDocks({dExp, dCtl}, {exp, room - exp}, Qt::Vertical);
  } else {
    // The controller in front: the weights are what a session tunes.
    tabifyDockWidget(dExp, dCtl);
    tabifyDockWidget(dCtl, dSim);
    dCtl->raise();
  }
  const int stab = stability_->sizeHint().height() + title + frame;
  const int met = metrics_->horizontalHeader()->sizeHint().height() + metrics_->verticalHeader()->length() +
                  2 * metrics_->frameWidth() + title + frame;
  if (stab + met <= room) {
    resizeDocks({dStab, dMet}, {room - met, met}, Qt::Vertical);
  } else {
    // Stability in front; the metrics are raised at the end of a run (onFinished).
    tabifyDockWidget(dStab, dMet);
    dStab->raise();
  }
  // Side panels in proportion to the window, so that the map and the plots keep room; the
  // left one never narrower than the controller's fields (a 1024 px screen cut them) where
  // the window has the width, never more than 400 px.
  // In presentation mode the map comes first: the robot and its horizon are what the room
  // looks at, and the panels' larger type scrolls.
  const int w = width();
  if (presentation()) {
    resizeDocks({dExp, dStab}, {w * 24 / 100, w * 24 / 100}, Qt::Horizontal);
    resizeDocks({dPlots}, {room * 30 / 100}, Qt::Vertical);
    return;
  }
  const int fields = controller_->minimumSizeHint().width() + 24;
  const int left = std::min(std::clamp(w * 28 / 100, fields, 400), w * 36 / 100);
  const int right = std::min(430, w * 31 / 100);
  keepMapRoom();
  fitToolBars();
  if (w >= 800 && w - left - right < map_->minimumWidth()) {
    // Too narrow for panels on both sides (a projector at scale 2 is 960 px wide): the
    // stability and metrics panels join the left side's tabs, and the map keeps the rest.
    tabifyDockWidget(dSim, dStab);
    tabifyDockWidget(dStab, dMet);
    dCtl->raise();
    resizeDocks({dExp}, {left}, Qt::Horizontal);
  } else {
    resizeDocks({dExp, dStab}, {left, right}, Qt::Horizontal);
  }
  resizeDocks({dPlots}, {std::min(400, room * 42 / 100)}, Qt::Vertical);
}

// The map is what the app is about: panels that grow to show their content (unclipDocks)
// or a user's dragging stop at this share of the window, and scroll instead. It follows
// the window's size, so a smaller window can still shrink; on a netbook at scale 2 (512 x
// 300) the toolbars and the status bar need what there is, and the map takes what is left.
void MainWindow::keepMapRoom() {
  const QSize own = widgets::MapView::kOwnMinimum;
  map_->setMinimumSize(width() >= 800 ? std::max(own.width(), std::min(480, width() * 45 / 100)) : own.width(),
                       height() >= 450 ? std::max(own.height(), std::min(260, height() * 30 / 100)) : own.height());
}

// A projector at scale 2 is 960 px wide: with their texts, Run's, the robot's and the Lessons
// toolbars do not fit in a row, and Qt hides the speed box and Disconnect behind "»". The
// robot's and the lessons' buttons then show their icons only (their tooltips still name them).
void MainWindow::fitToolBars() {
  auto* run = findChild<QToolBar*>("toolbar-run");
  QList<QToolBar*> compact = {findChild<QToolBar*>("toolbar-robot"), findChild<QToolBar*>("toolbar-lessons")};
  if (!run || compact.contains(nullptr)) return;
  for (QToolBar* t : compact) t->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  int need = run->sizeHint().width();
  for (QToolBar* t : compact) need += t->sizeHint().width();
  if (need > width())
    for (QToolBar* t : compact) t->setToolButtonStyle(Qt::ToolButtonIconOnly);
}

void MainWindow::buildViewSupport() {
  presentationAct_ = new QAction(tr("&Presentation mode"), this);
  presentationAct_->setObjectName("presentationAction");
  presentationAct_->setCheckable(true);
  // F11 is full screen in many desktops; this one is free everywhere.
  presentationAct_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_P));
  presentationAct_->setToolTip(tr("Larger type in every panel, thicker lines and larger markers "
                                  "on the map and the plots, darker colours: for a projector"));
  addAction(presentationAct_);
  connect(presentationAct_, &QAction::toggled, this, &MainWindow::setPresentation);
}

bool MainWindow::presentation() const { return Theme::instance().presentation(); }

void MainWindow::setPresentation(bool on) {
  {
    const QSignalBlocker block(presentationAct_);
    presentationAct_->setChecked(on);
  }
  // The style is the process's, the type each window's own (a second window starts from
  // the settings the first saved).
  const bool changed = on != Theme::instance().presentation();
  Theme::instance().setPresentation(on);
  widgets::applyThemeFont(this);
  // The designs' colours are taken when a run's views are made: an idle window shows the
  // new ones at once, a run keeps its own until the next.
  if (changed && session_->state() == RunSession::State::Idle) resetRun();
  // The panels laid out anew for the new type: the map large in presentation mode.
  if (changed) QTimer::singleShot(0, this, [this] {
    fitToScreen();
    arrangeDocks();
    if (!presentation()) unclipDocks();
  });
}

QSize MainWindow::firstSize() const {
  const QScreen* s = QGuiApplication::primaryScreen();
  return s ? QSize(1600, 1000).boundedTo(s->availableGeometry().size()) : QSize(1600, 1000);
}

// Inside the available area, frame included: the first start's size fills a small screen,
// and the frame's title bar would push the status bar and the step slider off it. A size
// the user (or a saved geometry, which Qt fits to the screen itself) set is kept; a window
// off the screen is moved onto it.
void MainWindow::fitToScreen() {
  const QScreen* s = screen();
  if (!s || isMaximized() || isFullScreen()) return;
  const QRect avail = s->availableGeometry();
  const QRect frame = frameGeometry(), inner = geometry();
  const QMargins margins(inner.left() - frame.left(), inner.top() - frame.top(),
                         frame.right() - inner.right(), frame.bottom() - inner.bottom());
  const QSize room = avail.size().shrunkBy(margins);
  if (size() == firstSize() && (width() > room.width() || height() > room.height()))
    resize(size().boundedTo(room));
  const QRect f = frameGeometry();
  const int x = std::clamp(f.x(), avail.left(), std::max(avail.left(), avail.right() + 1 - f.width()));
  const int y = std::clamp(f.y(), avail.top(), std::max(avail.top(), avail.bottom() + 1 - f.height()));
  if (x != f.x() || y != f.y()) move(x, y);
}

// The tab bars of stacked docks are the main window's children, made when docks first
// stack: their titles are never elided ("Experim…"); a bar too short scrolls.
void MainWindow::childEvent(QChildEvent* e) {
  QMainWindow::childEvent(e);
  if (!e->polished()) return;
  if (auto* bar = qobject_cast<QTabBar*>(e->child())) {
    bar->setElideMode(Qt::ElideNone);
    bar->setUsesScrollButtons(true);
  }
}

}  // namespace wmr::gui
