#pragma once
// Where the app finds lessons and keeps a student's progress. Lessons: next to the installed
// program (../share/wmr-nmpc-lab/lessons), in the build tree (build/lessons, where the build
// copies resources/lessons), or in the source tree's resources/lessons, the first that
// exists; an instructor's own lesson is opened from any folder. Progress: one JSON per
// lesson id in the user's application data folder (QStandardPaths::AppDataLocation).
#include <QString>
#include <QStringList>

namespace wmr::gui {

// The folder the shipped lessons are in; empty when none is found.
QString lessonsRoot();
// Every lesson folder under lessonsRoot(), in name order.
QStringList shippedLessons();
// The file a lesson's progress is saved in.
QString progressPath(const QString& lessonId);

}  // namespace wmr::gui
