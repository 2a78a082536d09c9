#pragma once
// The command-line programs run as a user runs them: one process, its exit code (-1 when it
// crashed or did not end in time) and what it printed. Shared by the suites that drive the
// CLI; each defines WMR_CLI, the path of wmr-nmpc-cli, from CMake.
#include <QProcess>
#include <QProcessEnvironment>
#include <QString>
#include <QStringList>

namespace wmr::test {

struct Result {
  int code = -1;
  QString out, err;
};

inline Result runProgram(const QString& program, const QStringList& args,
                         const QProcessEnvironment& env = QProcessEnvironment::systemEnvironment(),
                         const QString& workingDir = {}) {
  QProcess p;
  p.setProcessEnvironment(env);
  if (!workingDir.isEmpty()) p.setWorkingDirectory(workingDir);
  p.start(program, args);
  Result r;
  if (!p.waitForFinished(600000)) return r;
  r.code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
  r.out = QString::fromUtf8(p.readAllStandardOutput());
  r.err = QString::fromUtf8(p.readAllStandardError());
  return r;
}

#ifdef WMR_CLI
inline Result cli(const QStringList& args) { return runProgram(QStringLiteral(WMR_CLI), args); }
#endif

}  // namespace wmr::test
