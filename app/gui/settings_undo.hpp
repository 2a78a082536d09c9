#pragma once
// Undo and redo of setting edits (Edit menu, Ctrl+Z, Ctrl+Shift+Z): after every change of the
// settings panels a snapshot of their fields, choices and switches is compared with the
// last one, and the difference becomes a QUndoCommand. Keystrokes into the same fields
// merge into one command; a preset or a file, applied in a Batch, is one command. Undoing
// puts the fields back as if typed, so validation, Run and the live (17)-(18) checks
// follow. The stack's clean state is the last preset, file or save: the window's
// unsaved-changes mark.
#include <QObject>
#include <QVariant>
#include <QVector>
#include <vector>

class QUndoStack;
class QWidget;

namespace wmr::gui {

class SettingsUndo : public QObject {
  Q_OBJECT
 public:
  using Snapshot = QVector<QVariant>;

  SettingsUndo(const std::vector<QWidget*>& panels, QObject* parent);
  QUndoStack* stack() const { return stack_; }

  // A panel changed: records the difference since the last snapshot, if any.
  void capture(const QString& text = {});
  // The current settings are the saved ones (a file was loaded or saved, a preset picked).
  void markClean();
  bool restoring() const { return restoring_; }
  Snapshot snapshot() const;
  void restore(const Snapshot& s);

  // Changes made while a Batch lives become one command, named `text`.
  class Batch {
   public:
    Batch(SettingsUndo* u, QString text) : u_(u), text_(std::move(text)) { ++u_->batch_; }
    ~Batch() {
      if (--u_->batch_ == 0) u_->capture(text_);
    }
    Batch(const Batch&) = delete;
    Batch& operator=(const Batch&) = delete;

   private:
    SettingsUndo* u_;
    QString text_;
  };

 signals:
  // After an undo or a redo put the fields back.
  void restored();

 private:
  QString describe(const QVector<int>& changed) const;

  std::vector<QWidget*> widgets_;  // every field, choice and switch, in a fixed order
  QUndoStack* stack_;
  Snapshot current_;
  bool restoring_ = false;
  int batch_ = 0;
};

}  // namespace wmr::gui
