// Figures through QCustomPlot, which renders through QWidget and so needs a QApplication;
// the off-screen platform needs no display.
#include <QApplication>

#include "app/cli/figures.hpp"
#include "widgets/report/paper_figures.hpp"

namespace wmr::cli {

std::string figuresUnavailable() { return {}; }

std::vector<std::string> renderFigures(const Reproduction& r, const std::string& dir) {
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  int qargc = 1;
  char name[] = "wmr-nmpc-cli";
  char* qargv[] = {name, nullptr};
  QApplication app(qargc, qargv);
  std::vector<std::string> files;
  for (const QString& f : widgets::renderPaperFigures(r, QString::fromStdString(dir)))
    files.push_back(f.toStdString());
  return files;
}

}  // namespace wmr::cli
