// wmr-nmpc: the desktop app. Opens on the paper's forward parking to (2, 2, pi/2) with the
// two stabilizing designs side by side, ready to run with Space. The options open another
// scenario, pick the design and the speed, connect to a robot, and start at once (for demos
// and screenshots). The command line is read before QApplication exists, so that --help,
// --version and a bad option need no display.
#include <CLI/CLI.hpp>
#include <QApplication>
#include <QIcon>
#include <QMessageBox>
#include <QScreen>
#include <QThreadPool>
#include <QTimer>

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/common/command_line.hpp"
#include "app/common/exit_codes.hpp"
#include "app/gui/help_browser.hpp"
#include "app/gui/lesson_dock.hpp"
#include "app/gui/main_window.hpp"
#include "app/gui/robot_link.hpp"
#include "app/gui/settings_json.hpp"
#include "core/settings/scenario_document.hpp"
#include "core/settings/scenario_io.hpp"
#include "core/util/version.hpp"
#include "widgets/editors/controller_panel.hpp"

namespace {

using wmr::widgets::DesignChoice;

// The speed box's entries, in its order.
const std::vector<std::string> kSpeeds = {"1", "2", "5", "10", "max"};

struct Arguments {
  std::string file, scenario, design, speed, robot, ipoptOptions, screenshot, helpPage, lesson;
  double screenshotDelay = 2.0;
  int lessonStep = 0, lessonAnswer = 0;  // 1-based; 0: none given
  bool run = false, presentation = false;
};

void define(CLI::App& app, Arguments& a) {
  app.add_option("--scenario", a.scenario, "catalogue name (forward-90, circle, ...) or scenario file")
      ->type_name("NAME");
  // A file opened from the desktop: Exec=wmr-nmpc %f (resources/linux/*.desktop).
  app.add_option("file", a.file, "a scenario file to open, as --scenario FILE (what a desktop passes)")
      ->type_name("FILE");
  std::vector<std::string> designs{"compare"};
  for (const wmr::TerminalDesign d : wmr::terminalDesigns()) designs.emplace_back(wmr::toString(d));
  std::string names;
  for (const std::string& d : designs) names += (names.empty() ? "" : "|") + d;
  app.add_option("--design", a.design, "the design(s) to run (default compare)")
      ->type_name(names)
      ->check(CLI::IsMember(designs).description(""));
  app.add_option("--speed", a.speed, "times real time (default 1)")
      ->type_name("1|2|5|10|max")
      ->check(CLI::IsMember(kSpeeds).description(""));
  app.add_option("--robot", a.robot, "connect to a robot: tcp:HOST[:PORT] or serial:DEVICE[:BAUD]")
      ->type_name("ADDRESS");
  app.add_flag("--run", a.run, "start the run as soon as the window is up (with --robot: once connected)");
  app.add_option("--ipopt-options", a.ipoptOptions,
                 "an Ipopt options file (\"name value\" lines) applied over the\n"
                 "app's own options; ./ipopt.opt is never read")
      ->type_name("FILE");
  app.add_option("--help-page", a.helpPage,
                 "open the help at a page of its contents and, after '#', the heading of\n"
                 "that title or GitHub anchor (user-guide.md#presentation-mode)")
      ->type_name("PAGE[#HEADING]");
  app.add_flag("--presentation", a.presentation,
               "start in presentation mode (View > Presentation mode, Ctrl+Shift+P)");
  app.add_option("--lesson", a.lesson, "open the lesson in DIR (a folder with lesson.json) at the step\n"
                                        "its saved progress left")
      ->type_name("DIR");
  app.add_option("--lesson-step", a.lessonStep, "with --lesson: go to step K (1 is the first)")
      ->type_name("K")
      ->check(CLI::Range(1, 1000).description(""));
  app.add_option("--lesson-answer", a.lessonAnswer, "with --lesson: answer the step's question with choice K\n"
                                                    "(1 is the first) before any run")
      ->type_name("K")
      ->check(CLI::Range(1, 100).description(""));
  // scripts/screenshots.sh makes the user guide's screenshots with these.
  app.add_option("--screenshot", a.screenshot,
                 "write a PNG of the whole screen once the window has settled, then quit")
      ->type_name("FILE");
  app.add_option("--screenshot-delay", a.screenshotDelay,
                 "seconds from the window's first show to --screenshot (default 2)")
      ->type_name("SECONDS")
      ->check(CLI::Range(0.0, 600.0).description(""));
}

constexpr const char* kHeadless =
    "wmr-nmpc: the desktop app needs a display (X11 or Wayland).\n"
    "  Headless, use the command-line tool: wmr-nmpc-cli --help (run, reproduce, sweep, ...);\n"
    "  or run the app off screen: QT_QPA_PLATFORM=offscreen wmr-nmpc ...\n";

// Neither a display nor a platform chosen: Qt would abort (134), and Open MPI, loaded with
// Debian 13's MUMPS, would add a crash dump to its message. Said plainly instead.
bool noDisplay() {
  const auto set = [](const char* name) {
    const char* v = std::getenv(name);
    return v && *v;
  };
  return !set("QT_QPA_PLATFORM") && !set("DISPLAY") && !set("WAYLAND_DISPLAY");
}

// A display named but unreachable (or a platform plugin that does not load) ends in Qt's
// qFatal while QApplication is made: the same advice and exit 69, without abort()'s dump.
void onPlatformFailure(QtMsgType type, const QMessageLogContext&, const QString& message) {
  std::cerr << message.toStdString() << "\n";
  if (type == QtFatalMsg) {
    std::cerr << kHeadless;
    std::cerr.flush();
    std::_Exit(wmr::exitcode::kNoDisplay);
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cl("the desktop app of WMR-NMPC Lab: stabilizing NMPC for wheeled mobile robots", "wmr-nmpc");
  wmr::cli::Program program(
      cl, {"stabilizing NMPC for wheeled mobile robots, the desktop app",
           "Opens on the paper's forward parking to (2, 2, pi/2) with the terminal-equality and "
           "the terminal-region designs side by side; F5 runs. Q, R, alpha and beta are edited "
           "with the stability conditions (17a), (17b) and the admissible intervals updated as "
           "you type; a run shows the predicted terminal error in region (18). The app drives the "
           "embedded simulator or a Pioneer 3-AT (Robot menu, or --robot).\n\n"
           "The app needs a display (X11 or Wayland): without one it says so and exits 69. "
           "Headless, use wmr-nmpc-cli, or run the app off screen with QT_QPA_PLATFORM=offscreen.",
           "wmr-nmpc-cli(1), pioneer-emu(1); the user guide in " + wmr::cli::installedDocs() +
               "/user-guide.md (also under Help, User guide)",
           {{wmr::cli::installedScenarios(),
             "the example scenario files, NAME.wmr.json, each opened as FILE or with File, Open "
             "scenario; a desktop opens a *.wmr.json file with the app (its desktop entry passes "
             "the file as FILE)"},
            {wmr::cli::installedDocs(), "the documentation, the user guide among it"},
            {"$XDG_CONFIG_HOME/WMR-NMPC Lab/wmr-nmpc.json",
             "the app's settings (default XDG_CONFIG_HOME: ~/.config)"}},
           {{"0", "the window was closed"},
            {"64", "usage error: an unknown option, a value out of range, FILE and --scenario both"},
            {"65", "data error: FILE or --scenario is no catalogue name and no valid scenario file, "
                   "or --lesson DIR is no valid lesson"},
            {"69", "no display: neither DISPLAY nor WAYLAND_DISPLAY is set (and no QT_QPA_PLATFORM), "
                   "or the display cannot be opened"}}});
  Arguments args;
  define(cl, args);
  if (const int code = program.parse(argc, argv); code >= 0) return code;
  if (!args.file.empty() && !args.scenario.empty())
    return program.usageError(cl, "a scenario file or --scenario, not both");
  if (!args.file.empty()) args.scenario = args.file;
  if ((args.lessonStep || args.lessonAnswer) && args.lesson.empty())
    return program.usageError(cl, "--lesson-step and --lesson-answer need --lesson DIR");
  // A scenario is resolved before the window, so that a typo is said where it was typed.
  std::optional<wmr::ScenarioDocument> scenario;
  if (!args.scenario.empty()) {
    try {
      scenario = wmr::resolveScenarioDocument(args.scenario);
    } catch (const wmr::ScenarioError& e) {
      std::cerr << "wmr-nmpc: scenario error: " << e.what() << "\n";
      return wmr::exitcode::kDataError;
    }
  }

  if (noDisplay()) {
    std::cerr << kHeadless;
    return wmr::exitcode::kNoDisplay;
  }
  const QtMessageHandler before = qInstallMessageHandler(onPlatformFailure);
  QApplication app(argc, argv);
  qInstallMessageHandler(before);
  QApplication::setOrganizationName("WMR-NMPC Lab");
  QApplication::setApplicationName("wmr-nmpc");
  QApplication::setApplicationVersion(wmr::kVersion);
  QApplication::setWindowIcon(QIcon(":/icons/wmr-nmpc.png"));
  QGuiApplication::setDesktopFileName("org.wmrnmpclab.WmrNmpcLab");  // resources/linux
  wmr::gui::useJsonSettings();

  wmr::gui::MainWindow w;
  // A file opens as File > Open would (its design and settings); a catalogue name changes the
  // scenario only, and the design stays the window's (compare, unless --design says).
  if (scenario && wmr::isCatalogueName(args.scenario)) w.applyScenario(scenario->scenario);
  else if (scenario) w.applyScenarioDocument(*scenario);
  if (!args.design.empty()) w.controllerPanel()->setDesignChoice(*DesignChoice::parse(args.design));
  if (!args.speed.empty())
    w.setSpeedIndex(int(std::find(kSpeeds.begin(), kSpeeds.end(), args.speed) - kSpeeds.begin()));
  if (!args.ipoptOptions.empty()) {
    wmr::SolverSettings o = w.currentSolverOptions();
    o.ipopt.optionsFile = args.ipoptOptions;
    w.controllerPanel()->setSolverOptions(o);  // checked like a typed name: Run stays off if bad
  }
  if (args.presentation) w.setPresentation(true);
  w.show();
  if (!args.lesson.empty()) {
    // A malformed lesson is said as a scenario is, with its file, field and reason.
    if (const QString e = w.lessonDock()->openLesson(QString::fromStdString(args.lesson)); !e.isEmpty()) {
      std::cerr << "wmr-nmpc: lesson error: " << e.toStdString() << "\n";
      return wmr::exitcode::kDataError;
    }
    if (args.lessonStep) w.lessonDock()->goToStep(args.lessonStep - 1);
    if (args.lessonAnswer) w.lessonDock()->answerChoice(args.lessonAnswer - 1);
  }
  if (!args.helpPage.empty()) {
    const QString at = QString::fromStdString(args.helpPage);
    const qsizetype hash = at.indexOf('#');
    w.showHelp();
    if (!w.helpBrowser()->open(at.left(hash), hash < 0 ? QString() : at.mid(hash + 1))) {
      std::cerr << "wmr-nmpc: --help-page: no page '" << at.left(hash).toStdString()
                << "' with that heading in the help (its pages: Help > User guide)\n";
      return wmr::exitcode::kUsage;
    }
  }
  if (!args.screenshot.empty()) {
    const QString path = QString::fromStdString(args.screenshot);
    QTimer::singleShot(int(args.screenshotDelay * 1000), &w, [&w, path] {
      const QPixmap shot = w.screen()->grabWindow(0);
      if (shot.isNull() || !shot.save(path, "PNG")) {
        std::cerr << "wmr-nmpc: cannot write the screenshot " << path.toStdString() << "\n";
        QApplication::exit(wmr::exitcode::kFailure);
        return;
      }
      w.close();
    });
  }
  if (!args.robot.empty()) {
    if (const QString e = w.connectToRobot(QString::fromStdString(args.robot)); !e.isEmpty()) {
      QMessageBox::warning(&w, "wmr-nmpc", e);
    } else if (args.run) {
      // Once, when the link is up; a failed connect leaves the window idle with the reason.
      auto* link = w.robotLink();
      auto once = std::make_shared<QMetaObject::Connection>();
      *once = QObject::connect(link, &wmr::gui::RobotLink::stateChanged, &w, [&w, link, once] {
        if (link->connecting()) return;
        QObject::disconnect(*once);
        if (link->connected()) w.run();
      });
    }
  } else if (args.run) {
    QTimer::singleShot(300, &w, &wmr::gui::MainWindow::run);
  }
  const int status = app.exec();
  // No thread of Qt's global pool (image conversions) may still be expiring while the
  // program's static objects go.
  QThreadPool::globalInstance()->waitForDone();
  return status;
}
