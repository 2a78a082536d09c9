#include "app/gui/settings_undo.hpp"

#include <QAbstractButton>
#include <QAbstractSpinBox>
#include <QComboBox>
#include <QEvent>
#include <QGroupBox>
#include <QKeyEvent>
#include <QLineEdit>
#include <QSignalBlocker>
#include <QStackedWidget>
#include <QUndoCommand>
#include <QUndoStack>
#include <algorithm>
#include <optional>

namespace wmr::gui {

namespace {

// A line edit's own undo would shadow the settings' one: Ctrl+Z and Ctrl+Shift+Z go to the
// window's Edit menu wherever the focus is.
class UndoKeysToWindow : public QObject {
 public:
  using QObject::QObject;
  bool eventFilter(QObject* o, QEvent* e) override {
    if (e->type() == QEvent::ShortcutOverride) {
      auto* k = static_cast<QKeyEvent*>(e);
      const QKeyCombination c = k->keyCombination();
      if (k->matches(QKeySequence::Undo) || k->matches(QKeySequence::Redo) ||
          c == QKeyCombination(Qt::ControlModifier | Qt::ShiftModifier, Qt::Key_Z)) {
        k->ignore();
        return true;
      }
    }
    return QObject::eventFilter(o, e);
  }
};

class EditCommand : public QUndoCommand {
 public:
  EditCommand(SettingsUndo* u, SettingsUndo::Snapshot before, SettingsUndo::Snapshot after,
              QVector<int> changed, const QString& text, bool mergeable)
      : QUndoCommand(text), u_(u), before_(std::move(before)), after_(std::move(after)),
        changed_(std::move(changed)), mergeable_(mergeable) {}
  int id() const override { return mergeable_ ? 1 : -1; }
  // Typing on into the same fields (or dragging the goal on) extends the last edit.
  bool mergeWith(const QUndoCommand* other) override {
    const auto* o = static_cast<const EditCommand*>(other);
    if (!o->mergeable_) return false;
    for (int i : o->changed_)
      if (!changed_.contains(i)) return false;
    after_ = o->after_;
    if (after_ == before_) setObsolete(true);
    return true;
  }
  void undo() override { u_->restore(before_); }
  void redo() override {
    if (first_) {  // pushed after the change happened: nothing to redo the first time
      first_ = false;
      return;
    }
    u_->restore(after_);
  }

 private:
  SettingsUndo* u_;
  SettingsUndo::Snapshot before_, after_;
  QVector<int> changed_;
  bool mergeable_;
  bool first_ = true;
};

bool isInnerEdit(const QWidget* w) {
  // The line edit inside a combo box or a spin box belongs to it.
  return qobject_cast<const QLineEdit*>(w) &&
         (qobject_cast<const QComboBox*>(w->parentWidget()) ||
          qobject_cast<const QAbstractSpinBox*>(w->parentWidget()));
}

}  // namespace

SettingsUndo::SettingsUndo(const std::vector<QWidget*>& panels, QObject* parent)
    : QObject(parent), stack_(new QUndoStack(this)) {
  auto* keys = new UndoKeysToWindow(this);
  for (QWidget* p : panels)
    for (QWidget* w : p->findChildren<QWidget*>()) {
      if (isInnerEdit(w)) continue;
      const auto* b = qobject_cast<QAbstractButton*>(w);
      const auto* g = qobject_cast<QGroupBox*>(w);
      if (qobject_cast<QLineEdit*>(w) || qobject_cast<QComboBox*>(w) ||
          qobject_cast<QStackedWidget*>(w) || (b && b->isCheckable()) || (g && g->isCheckable())) {
        widgets_.push_back(w);
        if (qobject_cast<QLineEdit*>(w)) w->installEventFilter(keys);
      }
    }
  current_ = snapshot();
}

SettingsUndo::Snapshot SettingsUndo::snapshot() const {
  Snapshot s;
  s.reserve(qsizetype(widgets_.size()));
  for (QWidget* w : widgets_) {
    if (auto* e = qobject_cast<QLineEdit*>(w)) s << e->text();
    // Values only: whether a widget is enabled is the window's to say (a run locks the
    // panels), so an undo after a run must never bring back the run's greyed state.
    else if (auto* c = qobject_cast<QComboBox*>(w)) s << c->currentIndex();
    else if (auto* k = qobject_cast<QStackedWidget*>(w)) s << k->currentIndex();
    else if (auto* b = qobject_cast<QAbstractButton*>(w)) s << b->isChecked();
    else if (auto* g = qobject_cast<QGroupBox*>(w)) s << g->isChecked();
    else s << QVariant();
  }
  return s;
}

QString SettingsUndo::describe(const QVector<int>& changed) const {
  QStringList names;
  for (int i : changed) {
    const QWidget* w = widgets_[std::size_t(i)];
    if (qobject_cast<const QStackedWidget*>(w)) continue;
    const QString n = w->objectName();
    if (!n.isEmpty() && !names.contains(n)) names << n;
  }
  if (names.isEmpty()) return tr("Edit settings");
  if (names.size() > 3) return tr("Edit %1 settings").arg(names.size());
  return tr("Edit %1").arg(names.join(", "));
}

void SettingsUndo::capture(const QString& text) {
  if (restoring_ || batch_ > 0) return;
  Snapshot now = snapshot();
  if (now == current_) return;
  QVector<int> changed;
  for (qsizetype i = 0; i < now.size(); ++i)
    if (now[i] != current_[i]) changed << int(i);
  const bool batch = !text.isEmpty();
  auto* cmd = new EditCommand(this, current_, now, changed, batch ? text : describe(changed), !batch);
  current_ = std::move(now);
  stack_->push(cmd);
}

void SettingsUndo::markClean() {
  current_ = snapshot();
  stack_->setClean();
}

void SettingsUndo::restore(const Snapshot& s) {
  restoring_ = true;
  const auto setChoices = [&](bool quiet) {
    for (std::size_t i = 0; i < widgets_.size(); ++i) {
      QWidget* w = widgets_[i];
      std::optional<QSignalBlocker> block;
      if (quiet) block.emplace(w);
      if (auto* c = qobject_cast<QComboBox*>(w)) {
        c->setCurrentIndex(s[qsizetype(i)].toInt());
      } else if (auto* k = qobject_cast<QStackedWidget*>(w)) {
        k->setCurrentIndex(s[qsizetype(i)].toInt());
      } else if (auto* b = qobject_cast<QAbstractButton*>(w)) {
        b->setChecked(s[qsizetype(i)].toBool());
      } else if (auto* g = qobject_cast<QGroupBox*>(w)) {
        g->setChecked(s[qsizetype(i)].toBool());
      }
    }
  };
  // Choices first (a design choice changes which fields count), then the fields as if
  // typed, so that each revalidates and its panel reports the change; a field's side
  // effects on the choices (a goal typed makes the preset "custom") are undone after.
  setChoices(false);
  for (std::size_t i = 0; i < widgets_.size(); ++i)
    if (auto* e = qobject_cast<QLineEdit*>(widgets_[i])) {
      const QString t = s[qsizetype(i)].toString();
      if (e->text() == t) continue;
      e->setText(t);
      emit e->textEdited(t);
    }
  setChoices(true);
  current_ = snapshot();
  restoring_ = false;
  emit restored();
}

}  // namespace wmr::gui
