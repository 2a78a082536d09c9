#include "app/gui/help_browser.hpp"

#include <QAbstractTextDocumentLayout>
#include <QDesktopServices>
#include <QDir>
#include <QImage>
#include <QPixmap>
#include <QTextCursor>
#include <QTextFragment>
#include <QTextImageFormat>
#include <algorithm>
#include <cmath>
#include <vector>
#include <QDockWidget>
#include <QFile>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QPushButton>
#include <QScrollBar>
#include <QTextBlock>
#include <QTextBrowser>
#include <QToolBar>
#include <QVBoxLayout>

#include "app/gui/help.hpp"

namespace wmr::gui {

namespace {

// GitHub's anchors: lower case, spaces to dashes, punctuation dropped; so that the guide's
// own links (#scrubbing-a-run) work here as they do on the web.
QString slug(const QString& heading) {
  QString out;
  for (const QChar c : heading.toLower()) {
    if (c.isLetterOrNumber() || c == '-' || c == '_') out += c;
    else if (c == ' ') out += '-';
  }
  return out;
}

}  // namespace

HelpBrowser::HelpBrowser(QWidget* parent) : QDialog(parent) {
  setObjectName("helpBrowser");
  setWindowTitle(tr("WMR-NMPC Lab — user guide"));
  setWindowFlag(Qt::WindowContextHelpButtonHint, false);
  setModal(false);
  resize(900, 760);
  auto* l = new QVBoxLayout(this);
  l->setContentsMargins(4, 4, 4, 4);
  auto* bar = new QHBoxLayout;
  auto* back = new QPushButton(tr("Back"));
  auto* top = new QPushButton(tr("Contents"));
  bar->addWidget(back);
  bar->addWidget(top);
  bar->addStretch(1);
  l->addLayout(bar);
  browser_ = new QTextBrowser;
  browser_->setObjectName("helpText");
  browser_->setOpenLinks(false);
  l->addWidget(browser_, 1);
  connect(back, &QPushButton::clicked, browser_, &QTextBrowser::backward);
  connect(top, &QPushButton::clicked, this, [this] { showSection({}); });
  connect(browser_, &QTextBrowser::anchorClicked, this, &HelpBrowser::follow);

  // The copy compiled in; the one beside the program when a build has none.
  QUrl source(QStringLiteral("qrc:/docs/user-guide.md"));
  if (!QFile::exists(QStringLiteral(":/docs/user-guide.md"))) {
    const QString path = userGuidePath();
    source = path.isEmpty() ? QUrl() : QUrl::fromLocalFile(path);
  }
  if (source.isEmpty())
    browser_->setPlainText(tr("docs/user-guide.md is neither compiled in nor beside the program."));
  else
    browser_->setSource(source, QTextDocument::MarkdownResource);
  fitImages();
}

void HelpBrowser::resizeEvent(QResizeEvent* e) {
  QDialog::resizeEvent(e);
  fitImages();
  if (!section_.isEmpty()) showSection(section_);
}

void HelpBrowser::fitImages() {
  QTextDocument* doc = browser_->document();
  const int page = std::max(240, std::max(browser_->viewport()->width(), width() - 60) - 30);
  struct Image {
    int from, length;
    QTextImageFormat format;
  };
  std::vector<Image> images;
  for (QTextBlock b = doc->begin(); b.isValid(); b = b.next())
    for (auto it = b.begin(); !it.atEnd(); ++it) {
      const QTextFragment f = it.fragment();
      if (f.charFormat().isImageFormat())
        images.push_back({f.position(), f.length(), f.charFormat().toImageFormat()});
    }
  for (Image& im : images) {
    const QVariant data = doc->resource(QTextDocument::ImageResource, QUrl(im.format.name()));
    QImage img = data.value<QImage>();
    if (img.isNull() && data.canConvert<QPixmap>()) img = data.value<QPixmap>().toImage();
    if (img.isNull()) img = QImage::fromData(data.toByteArray());
    if (img.isNull() || img.width() <= 0) continue;
    const double w = std::min<double>(page, img.width());
    if (std::abs(im.format.width() - w) < 1.0) continue;
    im.format.setWidth(w);
    im.format.setHeight(w * img.height() / img.width());
    QTextCursor c(doc);
    c.setPosition(im.from);
    c.setPosition(im.from + im.length, QTextCursor::KeepAnchor);
    c.setCharFormat(im.format);
  }
}

QStringList HelpBrowser::headings() const {
  QStringList out;
  for (QTextBlock b = browser_->document()->begin(); b.isValid(); b = b.next())
    if (b.blockFormat().headingLevel() > 0) out << b.text();
  return out;
}

bool HelpBrowser::showSection(const QString& heading) {
  QTextDocument* doc = browser_->document();
  if (heading.isEmpty()) {
    section_.clear();
    browser_->moveCursor(QTextCursor::Start);
    browser_->verticalScrollBar()->setValue(0);
    return true;
  }
  for (QTextBlock b = doc->begin(); b.isValid(); b = b.next()) {
    if (b.blockFormat().headingLevel() == 0) continue;
    if (b.text().compare(heading, Qt::CaseInsensitive) != 0 && slug(b.text()) != heading) continue;
    section_ = b.text();
    QTextCursor c(b);
    browser_->setTextCursor(c);
    // The heading at the top of the view, not merely somewhere in it.
    doc->documentLayout();  // lays out the document, if it was not yet
    const int y = int(doc->documentLayout()->blockBoundingRect(b).top());
    browser_->verticalScrollBar()->setValue(y);
    return true;
  }
  return false;
}

void HelpBrowser::follow(const QUrl& url) {
  if (url.scheme().isEmpty() && url.path().isEmpty() && url.hasFragment()) {
    showSection(url.fragment());
    return;
  }
  if (url.scheme() == "http" || url.scheme() == "https" || url.scheme() == "mailto") {
    QDesktopServices::openUrl(url);
    return;
  }
  // Another file of docs/: the desktop's viewer, from the source tree when there is one.
  const QString guide = userGuidePath();
  if (!guide.isEmpty()) {
    const QString path = QFileInfo(guide).dir().filePath(url.path());
    if (QFileInfo::exists(path)) QDesktopServices::openUrl(QUrl::fromLocalFile(path));
  }
}

QString helpSectionFor(const QWidget* w) {
  static const QList<QPair<QString, QString>> byName = {
      {"dock-experiment", "Experiment panel"}, {"dock-controller", "Controller panel"},
      {"dock-simulator", "Simulator panel"},   {"dock-stability", "Stability panel"},
      {"dock-plots", "Time plots"},            {"dock-metrics", "Metrics"},
      {"mapView", "Map"},                      {"toolbar-scrub", "Scrubbing a run"},
      {"toolbar-run", "Running"}};
  for (const QWidget* p = w; p; p = p->parentWidget())
    for (const auto& [name, heading] : byName)
      if (p->objectName() == name) return heading;
  return {};
}

}  // namespace wmr::gui
