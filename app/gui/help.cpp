#include "app/gui/help.hpp"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QMessageBox>

namespace wmr::gui {

QString userGuidePath() {
  const QString exe = QCoreApplication::applicationDirPath();
  QStringList candidates = {
      exe + "/../../docs/user-guide.md",          // <build>/app/wmr-nmpc
      exe + "/../docs/user-guide.md",
  };
#ifdef WMR_DOCDIR_FROM_BINDIR
  candidates << exe + "/" WMR_DOCDIR_FROM_BINDIR "/user-guide.md";  // installed (cmake/Install.cmake)
#endif
  const QString env = qEnvironmentVariable("WMR_SOURCE_DIR");
  if (!env.isEmpty()) candidates << env + "/docs/user-guide.md";
#ifdef WMR_SOURCE_DIR
  candidates << QStringLiteral(WMR_SOURCE_DIR) + "/docs/user-guide.md";  // the source tree
#endif
  for (const QString& c : candidates)
    if (QFileInfo::exists(c)) return QFileInfo(c).canonicalFilePath();
  return {};
}

void showAbout(QWidget* parent) {
  QMessageBox::about(
      parent, QObject::tr("About WMR-NMPC Lab"),
      QObject::tr("<h3>WMR-NMPC Lab %1</h3>"
                  "<p>Learn, tune and run stabilizing nonlinear MPC on wheeled mobile robots.</p>"
                  "<p>Implements <i>Comparison of Stabilizing NMPC Designs for Wheeled Mobile "
                  "Robots: an Experimental Study</i>: the unicycle error model (1)-(5), the "
                  "terminal-equality design (8)-(9), the terminal-region design with terminal "
                  "cost (10)-(18), and the paper's parking and tracking experiments.</p>"
                  "<p>NLP solvers: Ipopt, and the project's structured Riccati interior point "
                  "method with its real-time iteration. Plots: QCustomPlot. Toolkit: Qt %2.</p>")
          .arg(QCoreApplication::applicationVersion(), QString::fromLatin1(qVersion())));
}

}  // namespace wmr::gui
