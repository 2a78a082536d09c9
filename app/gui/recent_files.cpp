#include "app/gui/recent_files.hpp"

#include <QDir>
#include <QFileInfo>
#include <QMenu>
#include <QSettings>

namespace wmr::gui {

namespace {
constexpr const char* kKey = "recent/files";
}

RecentFiles::Kind RecentFiles::kindOf(const QString& path) {
  return path.endsWith(".csv", Qt::CaseInsensitive) ? Kind::Run : Kind::Scenario;
}

RecentFiles::RecentFiles(QMenu* menu, QObject* parent) : QObject(parent), menu_(menu) {
  menu_->setObjectName("recentMenu");
  rebuild();
}

QStringList RecentFiles::paths() const { return QSettings().value(kKey).toStringList(); }

void RecentFiles::save(const QStringList& paths) {
  QSettings().setValue(kKey, paths.mid(0, kMax));
  rebuild();
}

void RecentFiles::add(const QString& path) {
  const QString abs = QFileInfo(path).absoluteFilePath();
  QStringList p = paths();
  p.removeAll(abs);
  p.prepend(abs);
  save(p);
}

void RecentFiles::remove(const QString& path) {
  QStringList p = paths();
  p.removeAll(QFileInfo(path).absoluteFilePath());
  save(p);
}

void RecentFiles::clear() { save({}); }

void RecentFiles::rebuild() {
  // Later, not now: rebuild() may run inside one of these actions' triggered().
  for (QAction* a : menu_->actions()) {
    menu_->removeAction(a);
    a->deleteLater();
  }
  const QStringList p = paths();
  for (int i = 0; i < p.size(); ++i) {
    const QString& path = p[i];
    const Kind kind = kindOf(path);
    // "&1 forward-90.json (scenario)": a digit to pick it by keyboard, the folder in the tooltip.
    QAction* a = menu_->addAction(tr("&%1 %2 (%3)")
                                      .arg(i + 1)
                                      .arg(QFileInfo(path).fileName(),
                                           kind == Kind::Run ? tr("run") : tr("scenario")));
    a->setData(path);
    a->setToolTip(QDir::toNativeSeparators(path));
    a->setStatusTip(QDir::toNativeSeparators(path));
    connect(a, &QAction::triggered, this, [this, path, kind] { emit openRequested(path, kind); });
  }
  if (!p.isEmpty()) menu_->addSeparator();
  QAction* clearAct = menu_->addAction(tr("Clear list"), this, &RecentFiles::clear);
  clearAct->setEnabled(!p.isEmpty());
  menu_->setEnabled(true);
}

}  // namespace wmr::gui
