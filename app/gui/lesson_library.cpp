#include "app/gui/lesson_library.hpp"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QStandardPaths>

#include "core/lesson/lesson_io.hpp"

namespace wmr::gui {

QString lessonsRoot() {
  const QString exe = QCoreApplication::applicationDirPath();
  QStringList candidates = {
      exe + "/../share/wmr-nmpc-lab/lessons",  // installed: <prefix>/bin/wmr-nmpc
      exe + "/../lessons",                     // <build>/app/wmr-nmpc, <build>/tests/test_*
  };
  const QString env = qEnvironmentVariable("WMR_SOURCE_DIR");
  if (!env.isEmpty()) candidates << env + "/resources/lessons";
#ifdef WMR_SOURCE_DIR
  candidates << QStringLiteral(WMR_SOURCE_DIR) + "/resources/lessons";  // the source tree
#endif
  for (const QString& c : candidates)
    if (QFileInfo(c).isDir()) return QFileInfo(c).canonicalFilePath();
  return {};
}

QStringList shippedLessons() {
  QStringList out;
  const QString root = lessonsRoot();
  if (root.isEmpty()) return out;
  for (const auto& p : lesson::lessonFolders(root.toStdString())) out << QString::fromStdString(p.string());
  return out;
}

QString progressPath(const QString& lessonId) {
  const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/lessons";
  // The id is the lesson's own text: only what is safe in a file name goes into it.
  QString name;
  for (const QChar c : lessonId) name += c.isLetterOrNumber() || c == '-' || c == '_' || c == '.' ? c : QChar('_');
  if (name.isEmpty() || name.startsWith('.')) name.prepend("lesson");
  return dir + "/" + name + ".json";
}

}  // namespace wmr::gui
