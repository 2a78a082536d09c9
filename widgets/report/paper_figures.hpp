#pragma once
// Figures like the paper's Figs. 2-5, rendered off screen with QCustomPlot from a
// reproduction of section V.
#include <QString>
#include <QStringList>

#include "core/experiment/reproduction.hpp"

namespace wmr::widgets {

// Writes fig2-forward.png, fig2-parallel.png (paths), fig3-controls.png (v and omega of the
// parking runs), fig4-tracking-paths.png and fig5-tracking-errors.png into `dir`. Returns
// the files written; throws std::runtime_error when one cannot be saved.
QStringList renderPaperFigures(const Reproduction& r, const QString& dir);

}  // namespace wmr::widgets
