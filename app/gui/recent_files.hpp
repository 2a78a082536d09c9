#pragma once
// File > Open recent: the last scenario files and run logs opened or saved, newest first,
// kept in QSettings ("recent/files") across sessions. A run log is told from a scenario by
// its extension (.csv).
#include <QObject>
#include <QStringList>

class QMenu;

namespace wmr::gui {

class RecentFiles : public QObject {
  Q_OBJECT
 public:
  static constexpr int kMax = 8;
  enum class Kind { Scenario, Run };
  static Kind kindOf(const QString& path);

  RecentFiles(QMenu* menu, QObject* parent);
  QStringList paths() const;  // newest first
  void add(const QString& path);
  void remove(const QString& path);
  void clear();
  QMenu* menu() const { return menu_; }

 signals:
  void openRequested(const QString& path, wmr::gui::RecentFiles::Kind kind);

 private:
  void save(const QStringList& paths);
  void rebuild();

  QMenu* menu_;
};

}  // namespace wmr::gui
