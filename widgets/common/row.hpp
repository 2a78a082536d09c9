#pragma once
// Several editors side by side in one form row, without extra margins.
#include <QHBoxLayout>
#include <QWidget>
#include <initializer_list>

namespace wmr::widgets {

inline QWidget* row(std::initializer_list<QWidget*> ws) {
  auto* w = new QWidget;
  auto* l = new QHBoxLayout(w);
  l->setContentsMargins(0, 0, 0, 0);
  for (QWidget* x : ws) l->addWidget(x);
  return w;
}

}  // namespace wmr::widgets
