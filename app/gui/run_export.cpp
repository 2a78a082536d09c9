#include "app/gui/run_export.hpp"

#include <QDir>
#include <QFileInfo>
#include <stdexcept>

#include "app/gui/run_session.hpp"
#include "core/experiment/csv_log.hpp"
#include "core/experiment/run_metadata.hpp"
#include "core/util/version.hpp"

namespace wmr::gui {

QStringList exportCsv(const RunSession& session, const QString& path) {
  QStringList written;
  const QFileInfo fi(path);
  for (int i = 0; i < session.laneCount(); ++i) {
    const Scenario& s = session.scenario(i);
    QString file = path;
    if (session.laneCount() > 1) {
      const QString suffix = fi.suffix().isEmpty() ? QStringLiteral("csv") : fi.suffix();
      file = fi.dir().filePath(fi.completeBaseName() + "-" +
                               QString::fromUtf8(toString(s.design).data()) + "." + suffix);
    }
    RunDescription d = session.description(i);
    d.app = "wmr-nmpc";
    d.version = kVersion;
    writeCsvLog(file.toStdString(), session.records(i), runMetadata(d));
    written << file;
  }
  return written;
}

QStringList exportPlots(const std::vector<std::pair<QString, QCustomPlot*>>& plots,
                        const QString& dir, const QString& stem, const QString& caption) {
  QStringList written;
  if (!QDir().mkpath(dir)) throw std::runtime_error("cannot create " + dir.toStdString());
  for (const auto& [name, plot] : plots) {
    // The map keeps its shape; the time plots are wide.
    const bool square = name == "map" || name == "region";
    const int w = square ? 900 : 1000, h = square ? 800 : 450;
    const QString base = QDir(dir).filePath(stem + "-" + name);
    // A file has room for the legend that a small cell on screen hides.
    const bool legend = plot->legend->visible();
    plot->legend->setVisible(true);
    QCPTextElement* title = nullptr;
    if (!caption.isEmpty()) {
      plot->plotLayout()->insertRow(0);
      title = new QCPTextElement(plot, caption, QFont(plot->font().family(), 10));
      plot->plotLayout()->addElement(0, 0, title);
    }
    const bool png = plot->savePng(base + ".png", w, h, 1.0, -1, 96);
    const bool pdf = plot->savePdf(base + ".pdf", w, h);
    plot->legend->setVisible(legend);
    if (title) {
      plot->plotLayout()->remove(title);  // deletes it
      plot->plotLayout()->simplify();
    }
    plot->replot(QCustomPlot::rpQueuedReplot);
    if (!png) throw std::runtime_error("cannot write " + (base + ".png").toStdString());
    if (!pdf) throw std::runtime_error("cannot write " + (base + ".pdf").toStdString());
    written << base + ".png" << base + ".pdf";
  }
  return written;
}

}  // namespace wmr::gui
