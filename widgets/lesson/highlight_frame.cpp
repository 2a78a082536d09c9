#include "widgets/lesson/highlight_frame.hpp"

#include <QEvent>
#include <QPainter>
#include <algorithm>

#include "widgets/common/view_style.hpp"

namespace wmr::widgets {

HighlightFrame::HighlightFrame(QWidget* target) : QWidget(target), target_(target) {
  setObjectName("lessonHighlight");
  setAttribute(Qt::WA_TransparentForMouseEvents);
  setAttribute(Qt::WA_NoSystemBackground);
  setFocusPolicy(Qt::NoFocus);
  target->installEventFilter(this);
  setGeometry(target->rect());
  connect(&Theme::instance(), &Theme::changed, this, qOverload<>(&QWidget::update));
  raise();
  show();
}

bool HighlightFrame::eventFilter(QObject* o, QEvent* e) {
  if (o == target_ && (e->type() == QEvent::Resize || e->type() == QEvent::ChildAdded)) {
    setGeometry(target_->rect());
    raise();  // above children added since
  }
  return false;
}

void HighlightFrame::paintEvent(QPaintEvent*) {
  QPainter p(this);
  const double w = std::max(3.0, 3.0 * Theme::instance().style().lineScale);
  QPen pen(Theme::instance().color(color()), w);
  pen.setJoinStyle(Qt::MiterJoin);
  p.setPen(pen);
  p.setBrush(Qt::NoBrush);
  const double h = w / 2;
  p.drawRect(QRectF(rect()).adjusted(h, h, -h, -h));
}

}  // namespace wmr::widgets
