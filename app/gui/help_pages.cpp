#include "app/gui/help_pages.hpp"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>

#include "app/gui/help.hpp"

namespace wmr::gui {

const QStringList& helpPageFiles() {
  static const QStringList files = {
      "user-guide.md",      "theory.md",      "reproduction.md", "cli.md",
      "scenario-format.md", "parameters.md",  "log-format.md",   "robot.md",
      "protocol.md",        "performance.md", "reliability.md",  "architecture.md"};
  return files;
}

QString helpFilePath(const QString& relative) {
  const QString compiled = QStringLiteral(":/docs/") + relative;
  if (QFile::exists(compiled)) return compiled;
  const QString guide = userGuidePath();
  if (guide.isEmpty()) return {};
  const QString disk = QFileInfo(guide).dir().filePath(relative);
  return QFileInfo::exists(disk) ? disk : QString();
}

QString headingSlug(const QString& heading) {
  QString out;
  for (const QChar c : heading.toLower()) {
    if (c.isLetterOrNumber() || c == '-' || c == '_') out += c;
    else if (c == ' ') out += '-';
  }
  return out;
}

namespace {
// Calls `edit` on every line of `markdown` outside fenced code blocks (and not on the fences),
// and returns the text with the edited lines.
template <class Edit>
QString editProseLines(const QString& markdown, Edit edit) {
  QStringList lines = markdown.split('\n');
  bool fenced = false;
  for (QString& line : lines) {
    if (line.trimmed().startsWith(QLatin1String("```"))) {
      fenced = !fenced;
      continue;
    }
    if (!fenced) edit(line);
  }
  return lines.join('\n');
}
}  // namespace

QString linkPageMentions(const QString& markdown) {
  // Not inside `code`, not the target or text of a link already, not in a fenced block.
  static const QRegularExpression mention(
      R"((?<!\]\()(?<![\[/\w`.-])docs/([a-z][a-z0-9-]*\.md)(#[a-z0-9_-]+)?(?![\w`\]]))");
  return editProseLines(markdown, [](QString& line) {
    QString out;
    qsizetype from = 0;
    for (auto it = mention.globalMatch(line); it.hasNext();) {
      const auto m = it.next();
      // Inside an inline code span when an odd number of backticks precede it.
      if (line.left(m.capturedStart()).count('`') % 2 == 1) continue;
      if (!helpPageFiles().contains(m.captured(1))) continue;
      out += line.mid(from, m.capturedStart() - from);
      out += QStringLiteral("[%1](%2%3)").arg(m.captured(0), m.captured(1), m.captured(2));
      from = m.capturedEnd();
    }
    if (from > 0) line = out + line.mid(from);
  });
}

QString renderScripts(const QString& markdown) {
  // x_{k+1}, P_{k+1}ᵀ, μ^{1.5}: the braced forms the docs write for indices and powers.
  static const QRegularExpression script(R"(([_^])\{([^{}`\n]{1,24})\})");
  return editProseLines(markdown, [](QString& line) {
    if (!line.contains('{')) return;
    // Code spans stay as written: only the parts between them change.
    QStringList parts = line.split('`');
    for (qsizetype i = 0; i < parts.size(); i += 2)
      parts[i].replace(script, QStringLiteral("<\\1>\\2</\\1>"));
    line = parts.join('`');
    line.replace(QLatin1String("<_>"), QLatin1String("<sub>")).replace(QLatin1String("</_>"), QLatin1String("</sub>"));
    line.replace(QLatin1String("<^>"), QLatin1String("<sup>")).replace(QLatin1String("</^>"), QLatin1String("</sup>"));
  });
}

QString helpPageMarkdown(const QString& file) {
  const QString path = helpFilePath(file);
  QFile f(path);
  if (path.isEmpty() || !f.open(QIODevice::ReadOnly)) return {};
  return renderScripts(linkPageMentions(QString::fromUtf8(f.readAll())));
}

}  // namespace wmr::gui
