// The robot from the window's side: Robot menu and toolbar, the status line, connecting
// and disconnecting, and what a run on a robot may not do (two designs at once).
#include <QAction>
#include <algorithm>
#include <QSettings>
#include <QStatusBar>
#include <QStyle>
#include <QToolBar>

#include "app/gui/main_window.hpp"
#include "app/gui/robot_dialog.hpp"
#include "app/gui/robot_link.hpp"
#include "app/gui/robot_status_line.hpp"
#include "widgets/editors/controller_panel.hpp"

namespace wmr::gui {

using namespace wmr::widgets;

void MainWindow::buildRobotActions() {
  QStyle* st = style();
  connectAct_ = new QAction(st->standardIcon(QStyle::SP_DriveNetIcon), tr("Connect to robot…"), this);
  connectAct_->setObjectName("connectRobotAction");
  connectAct_->setToolTip(tr("Run on a Pioneer robot, pioneer-emu, MobileSim or AMRISim instead of "
                             "the embedded simulator (TCP host and port, or a serial port)"));
  disconnectAct_ = new QAction(st->standardIcon(QStyle::SP_DialogCloseButton), tr("Disconnect"), this);
  disconnectAct_->setObjectName("disconnectRobotAction");
  disconnectAct_->setToolTip(tr("Stop the robot, close the link; runs go to the simulator again"));
  connect(connectAct_, &QAction::triggered, this, &MainWindow::connectRobotDialog);
  connect(disconnectAct_, &QAction::triggered, this, &MainWindow::disconnectRobot);

  auto* tb = addToolBar(tr("Robot"));
  tb->setObjectName("toolbar-robot");
  tb->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  tb->addActions({connectAct_, disconnectAct_});

  robotStatus_ = new RobotStatusLine(robot_);
  statusBar()->addPermanentWidget(robotStatus_);
  connect(robot_, &RobotLink::stateChanged, this, &MainWindow::onRobotStateChanged);
  connect(robot_, &RobotLink::connectFailed, this, [this](const QString& why) {
    statusBar()->showMessage(tr("Cannot connect to the robot: %1").arg(why), 15000);
  });
}

void MainWindow::connectRobotDialog() {
  if (session_->active()) return;  // a run's plant cannot change under it
  QSettings settings;
  RobotConnectDialog d(settings.value("robot/address").toString(), this);
  RobotTiming t;
  t.packetGrid = settings.value("robot/packetGrid", true).toBool();
  t.delay = RobotTiming::Delay(std::clamp(settings.value("robot/delayMode", 0).toInt(), 0, 2));
  t.fixedDelay = std::clamp(settings.value("robot/delay", 0.2).toDouble(), 0.0, 2.0);
  d.setTiming(t);
  const QString measured = settings.value("robot/measuredDelay").toString();
  d.setMeasuredDelay(measured.isEmpty() ? tr("not measured yet") : measured);
  if (d.exec() != QDialog::Accepted) return;
  t = d.timing();
  settings.setValue("robot/packetGrid", t.packetGrid);
  settings.setValue("robot/delayMode", int(t.delay));
  settings.setValue("robot/delay", t.fixedDelay);
  connectToRobot(d.address(), t);
}

QString MainWindow::connectToRobot(const QString& address, const RobotTiming& timing) {
  if (session_->active()) return tr("a run is going on; stop it before connecting");
  const QString error = robot_->connectTo(address, timing);
  if (!error.isEmpty()) {
    statusBar()->showMessage(tr("Cannot connect to the robot: %1").arg(error), 15000);
    return error;
  }
  QSettings().setValue("robot/address", address);
  return {};
}

void MainWindow::disconnectRobot() {
  if (robot_->connected()) session_->stop();  // the robot stops before the link goes
  robot_->disconnectRobot();
}

QStringList MainWindow::robotErrors() const {
  QStringList e;
  if (robot_->connecting()) e << tr("connecting to the robot; runs wait until it answers");
  if (robot_->active() && controller_->designChoice() == DesignChoice::Compare)
    e << tr("compare mode runs two designs side by side, each on its own plant, and a robot "
            "is one plant: pick one design (%1) in the Controller panel")
             .arg(QString::fromStdString(terminalDesignNames()));
  return e;
}

void MainWindow::onRobotStateChanged() {
  // The dialog shows the last measured delay the next time it opens.
  if (const auto c = robot_->connection())
    if (const auto d = c->measuredDelay())
      QSettings().setValue("robot/measuredDelay", tr("%1 ms at %2").arg(*d * 1000.0, 0, 'f', 0)
                                                     .arg(QString::fromStdString(c->endpoint().describe())));
  updateActions();
}

}  // namespace wmr::gui
