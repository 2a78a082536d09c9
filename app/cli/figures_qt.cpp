// Figures through QCustomPlot, which renders through QWidget and so needs a QApplication;
// the off-screen platform needs no display.
#include <QApplication>
#include <cmath>

#include "app/cli/figures.hpp"
#include "widgets/report/paper_figures.hpp"
#include "widgets/study/robustness_map.hpp"
#include "widgets/study/study_map.hpp"

namespace wmr::cli {

std::string figuresUnavailable() { return {}; }

namespace {
// QCustomPlot renders through QWidget and needs a QApplication, for as long as it draws.
struct Application {
  // The off-screen platform unless the user chose one, set before the application exists.
  bool platform = qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM") ? qputenv("QT_QPA_PLATFORM", "offscreen") : true;
  int argc = 1;
  char name[13] = "wmr-nmpc-cli";
  char* argv[2] = {name, nullptr};
  QApplication app{argc, argv};
};
}  // namespace

void renderStudyMap(const study::StudyConfig& c, const std::vector<study::CellResult>& cells,
                    const std::string& metric, int lane, const std::string& path) {
  Application app;
  widgets::StudyMap map;
  map.resize(900, 700);
  // A widget never shown gets its resize event only when shown: the plot's own size now, so
  // that the ticks are chosen for the axes' real length.
  map.setViewport(QRect(0, 0, 900, 700));
  map.setStudy(c);
  map.setMetric(QString::fromStdString(metric));
  map.setLane(lane);
  map.setCells(cells);
  map.replot();  // lays the plot out, so that the ticks fit the axes' length
  map.refresh();
  map.replot();
  if (!map.savePng(QString::fromStdString(path), 900, 700))
    throw std::runtime_error("cannot save " + path);
}

void renderRobustnessMap(const study::RobustnessConfig& c, const std::vector<Pose>& starts,
                         const std::vector<std::optional<study::RobustnessLoop>>& loops, const std::string& path) {
  Application app;
  const int n = c.combinations(), columns = n <= 3 ? n : int(std::ceil(std::sqrt(double(n))));
  const int rows = (n + columns - 1) / columns;
  if (!widgets::saveRobustnessMap(c, starts, loops, QString::fromStdString(path), 560 * columns, 560 * rows))
    throw std::runtime_error("cannot save " + path);
}

std::vector<std::string> renderFigures(const Reproduction& r, const std::string& dir) {
  Application app;
  std::vector<std::string> files;
  for (const QString& f : widgets::renderPaperFigures(r, QString::fromStdString(dir)))
    files.push_back(f.toStdString());
  return files;
}

}  // namespace wmr::cli
