#pragma once
// One time plot: named series over t, horizontal levels (bounds (21), the deadline dt),
// a view that scrolls with the run while it goes, and zoom, pan and a hover read-out of
// every series at the cursor's time once it is over.
#include <optional>

#include <qcustomplot.h>

namespace wmr::widgets {

class TimePlot : public QCustomPlot {
  Q_OBJECT
 public:
  TimePlot(const QString& title, const QString& yLabel, const QString& y2Label = {},
           QWidget* parent = nullptr);

  QCPGraph* addSeries(const QString& name, const QPen& pen, bool rightAxis = false);
  void addLevel(double y, const QPen& pen, const QString& label, bool rightAxis = false);
  void clearAll();  // series and levels

  // While running: the last `window` seconds up to `now`, values rescaled to what shows.
  void follow(double now, double window);
  // After a run: everything, with zoom, pan and the hover read-out.
  void fitAll();
  void setHoverEnabled(bool on);
  bool hoverEnabled() const { return hover_; }

  // "t = 3.30 s  x_e equality = 0.012 ..." for the series at time t (nearest sample).
  QString readoutAt(double t) const;
  bool readoutShown() const;
  QString title() const;  // the full title, whatever the width shows
  QString shownTitle() const;
  // Shorter forms of the title, longest first: a narrow plot shows the longest that fits
  // rather than a title cut at both ends.
  void setShortTitles(const QStringList& titles);
  // A log value axis, for times that span the solve (~1 ms) and the deadline (~300 ms).
  void setLogarithmic(bool on);

  // Scrubbing (time_plot_scrub.cpp): a solid line at the step shown; while seeking is on,
  // a click or a drag in the plot asks for the step at the cursor's time (Ctrl+drag pans).
  void setStepLine(std::optional<double> t);
  std::optional<double> stepLine() const;
  // A dashed vertical line at t: the step from which a paused run's edit took effect
  // (time_plot_events.cpp); cleared with the series.
  void addEventLine(double t);
  QVector<double> eventLines() const;
  void clearEventLines();
  void setSeeking(bool on) { seeking_ = on; }
  bool seeking() const { return seeking_; }

 signals:
  void seekRequested(double t);

 protected:
  void resizeEvent(QResizeEvent* e) override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  void leaveEvent(QEvent* e) override;
  bool event(QEvent* e) override;

 private:
  void onMouseMove(QMouseEvent* e);
  void rescaleValues(const QCPRange& keys);

  struct Level {
    double y;
    bool right;
    QCPItemStraightLine* line;
  };
  QCPTextElement* title_ = nullptr;
  QStringList titles_;  // the full title, then its shorter forms
  void fitTitle(int width);
  std::vector<Level> levels_;
  QCPItemStraightLine* cursor_ = nullptr;
  QCPItemText* readout_ = nullptr;
  bool hover_ = false;
  QCPItemStraightLine* stepLine_ = nullptr;  // made on first use
  std::vector<QCPItemStraightLine*> events_;
  bool seeking_ = false;
  bool seekDrag_ = false;
};

}  // namespace wmr::widgets
