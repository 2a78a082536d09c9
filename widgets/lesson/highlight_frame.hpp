#pragma once
// A coloured frame over a panel or a plot that a lesson's step talks about: drawn on top of
// the widget, passing every mouse event through, following its size. It reads the style, so
// that presentation mode keeps it (thicker there, as the views' lines are).
#include <QColor>
#include <QPointer>
#include <QWidget>

namespace wmr::widgets {

class HighlightFrame : public QWidget {
  Q_OBJECT
 public:
  static QColor color() { return QColor(0xd8, 0x1b, 0x60); }  // apart from both designs' colours
  explicit HighlightFrame(QWidget* target);
  QWidget* target() const { return target_; }

 protected:
  bool eventFilter(QObject* o, QEvent* e) override;
  void paintEvent(QPaintEvent* e) override;

 private:
  QPointer<QWidget> target_;
};

}  // namespace wmr::widgets
