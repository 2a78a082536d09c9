#pragma once
// The one place that says how the views draw: type size, line widths, marker sizes and the
// contrast of the colours, in the normal style and in presentation mode (a projector seen
// from the back of a room), and the one convention of the numbers they show. The views read
// it; none keeps a width or a size of its own for presentation.
#include <QColor>
#include <QLocale>
#include <QObject>

class QCustomPlot;
class QWidget;

namespace wmr::widgets {

struct ViewStyle {
  double fontScale = 1.0;    // type in every panel, times the desktop's
  double lineScale = 1.0;    // pens on the map and the plots
  double markerScale = 1.0;  // scatter markers: goal, predicted states, terminal state x(t+T)
  double minLineWidth = 0;   // px; a hairline vanishes on a projector
  bool highContrast = false;  // darker grid, design colours and fills that survive a projector

  static ViewStyle normal() { return {}; }
  static ViewStyle presentation() { return {1.45, 2.2, 1.8, 2.0, true}; }
};

// The style in force, and the signal the views follow when it changes.
class Theme : public QObject {
  Q_OBJECT
 public:
  static Theme& instance();
  const ViewStyle& style() const { return style_; }
  bool presentation() const { return presentation_; }
  void setPresentation(bool on);
  // A colour as the style shows it: the same hue, darker and fully saturated in high
  // contrast, so that the blue and orange of the designs keep apart on a washed-out screen.
  QColor color(const QColor& c) const;

 signals:
  void changed();

 private:
  ViewStyle style_;
  bool presentation_ = false;
};

// Numbers in every view as the fields take them and the files hold them: a point, no group
// separator shown or accepted, whatever the user's locale (docs/user-guide.md, "Numbers").
QLocale numberLocale();

// A plot that follows the theme and the number convention: its tick labels use
// numberLocale(), and its pens, markers and fonts take the current style before every
// replot (plottables added later included) and when the widget's font changes.
void followTheme(QCustomPlot* plot);

// A window's font for the current style: the desktop's, times fontScale.
void applyThemeFont(QWidget* window);

}  // namespace wmr::widgets
