// Guided lessons (lesson_dock.*) and driving by hand (hand_drive.*) in the window: their docks
// and the run that hand driving starts.
#include <QDockWidget>
#include <QStatusBar>
#include <QStyle>
#include <QToolBar>
#include <QToolButton>

#include "app/gui/hand_drive.hpp"
#include "app/gui/lesson_dock.hpp"
#include "app/gui/main_window.hpp"
#include "app/gui/robot_link.hpp"
#include "widgets/editors/controller_panel.hpp"

namespace wmr::gui {

void MainWindow::buildLessons() {
  drive_ = new HandDrive(this);
  lessons_ = new LessonDock(this);
  // The lesson beside the map, above the stability panel; the drive pad a tab beside the
  // controller, so that driving takes no room from the map.
  auto* dStab = findChild<QDockWidget*>("dock-stability");
  addDockWidget(Qt::RightDockWidgetArea, lessons_);
  splitDockWidget(lessons_, dStab, Qt::Vertical);
  tabifyDockWidget(findChild<QDockWidget*>("dock-simulator"), drive_->dock());
  lessons_->hide();
  drive_->dock()->hide();
}

// The Lessons menu as a button beside Run and the robot's: a student who opens the app sees
// where the lessons are without looking through the menus.
void MainWindow::buildLessonsToolBar() {
  auto* button = new QToolButton;
  button->setObjectName("lessonsButton");
  button->setText(tr("Lessons"));
  button->setIcon(style()->standardIcon(QStyle::SP_FileDialogInfoView));
  button->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  button->setPopupMode(QToolButton::InstantPopup);
  button->setMenu(lessons_->menu());
  button->setToolTip(tr("Guided lessons: the paper's argument as experiments to predict, run and check"));
  auto* tb = addToolBar(tr("Lessons"));
  tb->setObjectName("toolbar-lessons");
  tb->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  tb->addWidget(button);
  // A widget's button does not follow the toolbar's style by itself (fitToolBars sets it).
  connect(tb, &QToolBar::toolButtonStyleChanged, button, &QToolButton::setToolButtonStyle);
}

void MainWindow::buildLessonsLayout() {
  // A layout saved while a lesson was open would show an empty lesson panel.
  lessons_->hide();
  drive_->dock()->hide();
}

bool MainWindow::startDrivenRun(std::unique_ptr<Controller> controller, double duration) {
  if (session_->active() || !validationErrors().isEmpty()) return false;
  RunSettings s = currentRunSettings();
  s.scenario.duration = duration;
  updatePreview();
  RunOptions ro;
  ro.paced = true;
  ro.speed = 1.0;  // a person drives in real time, whatever the speed box says
  statusBar()->clearMessage();
  std::vector<std::unique_ptr<Controller>> controllers;
  controllers.push_back(std::move(controller));
  session_->start({s}, ro, currentPlant(), false, std::move(controllers));
  prepareViews({s.scenario.design});
  updateActions();
  return true;
}

}  // namespace wmr::gui
