// wmr-nmpc: the desktop app. Opens on the paper's forward parking to (2, 2, pi/2) with the
// two stabilizing designs side by side, ready to run with Space. The options open another
// scenario, pick the design and the speed, connect to a robot, and start at once (for demos
// and screenshots).
#include <QApplication>
#include <QCommandLineParser>
#include <QIcon>
#include <QMessageBox>
#include <QTimer>

#include <memory>

#include "app/gui/main_window.hpp"
#include "app/gui/robot_link.hpp"
#include "core/scenario/scenario_io.hpp"
#include "widgets/editors/controller_panel.hpp"

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setOrganizationName("WMR-NMPC Lab");
  QApplication::setApplicationName("wmr-nmpc");
  QApplication::setApplicationVersion(WMR_VERSION);
  QApplication::setWindowIcon(QIcon(":/icons/wmr-nmpc.png"));
  QGuiApplication::setDesktopFileName("org.wmrnmpclab.WmrNmpcLab");  // resources/linux

  QCommandLineParser cl;
  cl.setApplicationDescription("WMR-NMPC Lab: stabilizing NMPC for wheeled mobile robots");
  cl.addHelpOption();
  cl.addVersionOption();
  const QCommandLineOption scenario("scenario", "Catalogue name (forward-90, circle, ...) or scenario file.", "name");
  const QCommandLineOption design("design", "compare, equality, region or none.", "design");
  const QCommandLineOption speed("speed", "1, 2, 5, 10 or max.", "speed");
  const QCommandLineOption robot("robot", "Connect to a robot: tcp:HOST[:PORT] or serial:DEVICE[:BAUD].",
                                  "address");
  const QCommandLineOption run("run", "Start the run as soon as the window is up (with --robot: once connected).");
  const QCommandLineOption ipoptOptions("ipopt-options",
                                        "An Ipopt options file (\"name value\" lines) applied over the app's "
                                        "own options; ./ipopt.opt is never read.",
                                        "file");
  cl.addOptions({scenario, design, speed, robot, run, ipoptOptions});
  // A file opened from the desktop (Exec=wmr-nmpc %f in the .desktop entry).
  cl.addPositionalArgument("file", "A scenario file to open, as --scenario FILE.", "[file]");
  cl.process(app);
  const QStringList files = cl.positionalArguments();
  if (files.size() > 1 || (files.size() == 1 && cl.isSet(scenario))) cl.showHelp(64);
  const QString scenarioToOpen = files.isEmpty() ? cl.value(scenario) : files.first();

  wmr::gui::MainWindow w;
  try {
    if (!scenarioToOpen.isEmpty()) w.applyScenario(wmr::resolveScenario(scenarioToOpen.toStdString()));
  } catch (const std::exception& e) {
    QMessageBox::warning(&w, "wmr-nmpc", QString::fromUtf8(e.what()));
  }
  using wmr::widgets::DesignChoice;
  const QMap<QString, DesignChoice> designs = {{"compare", DesignChoice::Compare},
                                               {"equality", DesignChoice::Equality},
                                               {"region", DesignChoice::Region},
                                               {"none", DesignChoice::None}};
  if (cl.isSet(design)) {
    if (!designs.contains(cl.value(design))) cl.showHelp(64);
    w.controllerPanel()->setDesignChoice(designs.value(cl.value(design)));
  }
  const QStringList speeds = {"1", "2", "5", "10", "max"};
  if (cl.isSet(speed)) {
    if (!speeds.contains(cl.value(speed))) cl.showHelp(64);
    w.setSpeedIndex(int(speeds.indexOf(cl.value(speed))));
  }
  if (cl.isSet(ipoptOptions)) {
    wmr::SolverOptions o = w.currentSolverOptions();
    o.ipoptOptionsFile = cl.value(ipoptOptions).toStdString();
    w.controllerPanel()->setSolverOptions(o);  // checked like a typed name: Run stays off if bad
  }
  w.show();
  if (cl.isSet(robot)) {
    if (const QString e = w.connectToRobot(cl.value(robot)); !e.isEmpty()) {
      QMessageBox::warning(&w, "wmr-nmpc", e);
    } else if (cl.isSet(run)) {
      // Once, when the link is up; a failed connect leaves the window idle with the reason.
      auto* link = w.robotLink();
      auto once = std::make_shared<QMetaObject::Connection>();
      *once = QObject::connect(link, &wmr::gui::RobotLink::stateChanged, &w, [&w, link, once] {
        if (link->connecting()) return;
        QObject::disconnect(*once);
        if (link->connected()) w.run();
      });
    }
  } else if (cl.isSet(run)) {
    QTimer::singleShot(300, &w, &wmr::gui::MainWindow::run);
  }
  return app.exec();
}
