#pragma once
// Export of a finished run: the CSV log of each lane (writeCsvLog) and the plots as PNG and
// PDF. Both throw std::runtime_error naming the file that could not be written.
#include <QString>
#include <QStringList>
#include <qcustomplot.h>
#include <utility>
#include <vector>

namespace wmr::gui {

class RunSession;

// `path` for a single lane; "<stem>-<design>.csv" beside it for several lanes. Each log
// starts with its lane's metadata (docs/log-format.md).
QStringList exportCsv(const RunSession& session, const QString& path);

// Each plot as <dir>/<stem>-<name>.png and .pdf, at a size that reads well in a report,
// with `caption` (the run and its outcome, in the words of every output) above the plot, so
// that a figure of a failed run never passes for a result.
QStringList exportPlots(const std::vector<std::pair<QString, QCustomPlot*>>& plots,
                        const QString& dir, const QString& stem, const QString& caption = {});

}  // namespace wmr::gui
