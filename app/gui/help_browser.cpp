#include "app/gui/help_browser.hpp"

#include <QAbstractTextDocumentLayout>
#include <QDesktopServices>
#include <QFile>
#include <QHBoxLayout>
#include <QImage>
#include <QKeySequence>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPixmap>
#include <QPushButton>
#include <QScrollBar>
#include <QShortcut>
#include <QSplitter>
#include <QTextBlock>
#include <QTextBrowser>
#include <QTextCursor>
#include <QTextDocument>
#include <QTextFragment>
#include <QTextImageFormat>
#include <QTreeWidget>
#include <QTreeWidgetItemIterator>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "app/gui/help_pages.hpp"

namespace wmr::gui {

namespace {

constexpr int kPageRole = Qt::UserRole;
constexpr int kHeadingRole = Qt::UserRole + 1;
constexpr int kMaxResults = 300;

// Images named relative to docs/ ("screenshots/x.png", "figures/y.png") come from the
// resources or the docs folder, whichever page shows them.
class HelpText : public QTextBrowser {
 public:
  QVariant loadResource(int type, const QUrl& name) override {
    if (type == QTextDocument::ImageResource && name.isRelative()) {
      const QString path = helpFilePath(name.path());
      if (!path.isEmpty()) {
        const QImage img(path);
        if (!img.isNull()) return img;
      }
    }
    return QTextBrowser::loadResource(type, name);
  }
};

bool matches(const QTextBlock& b, const QString& heading) {
  return b.text().compare(heading, Qt::CaseInsensitive) == 0 || headingSlug(b.text()) == heading;
}

}  // namespace

HelpBrowser::HelpBrowser(QWidget* parent) : QDialog(parent) {
  setObjectName("helpBrowser");
  setWindowTitle(tr("WMR-NMPC Lab — help"));
  setWindowFlag(Qt::WindowContextHelpButtonHint, false);
  setModal(false);
  resize(1180, 780);
  auto* l = new QVBoxLayout(this);
  l->setContentsMargins(4, 4, 4, 4);
  auto* bar = new QHBoxLayout;
  back_ = new QPushButton(tr("◀ Back"));
  back_->setObjectName("helpBack");
  back_->setToolTip(tr("Back (Alt+Left)"));
  forward_ = new QPushButton(tr("Forward ▶"));
  forward_->setObjectName("helpForward");
  forward_->setToolTip(tr("Forward (Alt+Right)"));
  auto* top = new QPushButton(tr("Contents"));
  top->setObjectName("helpContentsButton");
  top->setToolTip(tr("The contents of every page, and the top of this one"));
  search_ = new QLineEdit;
  search_->setObjectName("helpSearch");
  search_->setPlaceholderText(tr("Search all pages (Ctrl+F)"));
  search_->setClearButtonEnabled(true);
  bar->addWidget(back_);
  bar->addWidget(forward_);
  bar->addWidget(top);
  bar->addSpacing(12);
  bar->addWidget(search_, 1);
  l->addLayout(bar);

  auto* split = new QSplitter;
  auto* side = new QSplitter(Qt::Vertical);
  tree_ = new QTreeWidget;
  tree_->setObjectName("helpContents");
  tree_->setHeaderLabel(tr("Contents"));
  results_ = new QListWidget;
  results_->setObjectName("helpResults");
  results_->setWordWrap(true);
  results_->hide();
  side->addWidget(tree_);
  side->addWidget(results_);
  browser_ = new HelpText;
  browser_->setObjectName("helpText");
  browser_->setOpenLinks(false);
  split->addWidget(side);
  split->addWidget(browser_);
  split->setStretchFactor(1, 1);
  split->setSizes({300, 860});
  l->addWidget(split, 1);

  connect(back_, &QPushButton::clicked, this, &HelpBrowser::back);
  connect(forward_, &QPushButton::clicked, this, &HelpBrowser::forward);
  connect(top, &QPushButton::clicked, this, [this] {
    results_->hide();
    tree_->show();
    open(page_.isEmpty() ? helpPageFiles().front() : page_);
  });
  connect(new QShortcut(QKeySequence::Back, this), &QShortcut::activated, this, &HelpBrowser::back);
  connect(new QShortcut(QKeySequence::Forward, this), &QShortcut::activated, this, &HelpBrowser::forward);
  connect(new QShortcut(QKeySequence::Find, this), &QShortcut::activated, this, [this] {
    search_->setFocus();
    search_->selectAll();
  });
  connect(search_, &QLineEdit::returnPressed, this, [this] { search(search_->text()); });
  connect(search_, &QLineEdit::textChanged, this, [this](const QString& t) {
    if (t.trimmed().isEmpty()) results_->hide();
  });
  connect(results_, &QListWidget::itemActivated, this,
          [this](QListWidgetItem* it) { openResult(results_->row(it)); });
  connect(results_, &QListWidget::itemClicked, this,
          [this](QListWidgetItem* it) { openResult(results_->row(it)); });
  connect(tree_, &QTreeWidget::itemClicked, this, [this](QTreeWidgetItem* it) {
    open(it->data(0, kPageRole).toString(), it->data(0, kHeadingRole).toString());
  });
  connect(browser_, &QTextBrowser::anchorClicked, this, &HelpBrowser::follow);

  for (const QString& file : helpPageFiles()) {
    const QString md = helpPageMarkdown(file);
    if (md.isEmpty()) continue;
    Page p{file, file, new QTextDocument(this)};
    p.doc->setMarkdown(md);
    for (QTextBlock b = p.doc->begin(); b.isValid(); b = b.next())
      if (b.blockFormat().headingLevel() == 1) {
        p.title = b.text();
        break;
      }
    pages_.push_back(p);
  }
  buildContents();
  if (pages_.empty())
    browser_->setPlainText(tr("The documents (docs/*.md) are neither compiled in nor beside the program."));
  else
    go({pages_.front().file, {}}, true);
}

HelpBrowser::~HelpBrowser() = default;

const HelpBrowser::Page* HelpBrowser::pageOf(const QString& file) const {
  for (const Page& p : pages_)
    if (p.file == file) return &p;
  return nullptr;
}

void HelpBrowser::buildContents() {
  tree_->clear();
  for (const Page& p : pages_) {
    auto* root = new QTreeWidgetItem(tree_, {p.title});
    root->setData(0, kPageRole, p.file);
    QTreeWidgetItem* parents[4] = {root, root, root, root};
    for (QTextBlock b = p.doc->begin(); b.isValid(); b = b.next()) {
      const int level = b.blockFormat().headingLevel();
      if (level < 2 || level > 3) continue;
      auto* it = new QTreeWidgetItem(parents[level - 2], {b.text()});
      it->setData(0, kPageRole, p.file);
      it->setData(0, kHeadingRole, b.text());
      it->setToolTip(0, b.text());
      parents[level - 1] = it;
      if (level == 2) parents[2] = it;
    }
  }
  if (tree_->topLevelItemCount() > 0) tree_->topLevelItem(0)->setExpanded(true);
  if (tree_->topLevelItemCount() > 1) tree_->topLevelItem(1)->setExpanded(true);
}

bool HelpBrowser::open(const QString& page, const QString& heading) { return go({page, heading}, true); }

bool HelpBrowser::go(const Place& place, bool record) {
  const Page* p = pageOf(place.page);
  if (!p) return false;
  if (!place.heading.isEmpty()) {
    bool found = false;
    for (QTextBlock b = p->doc->begin(); b.isValid() && !found; b = b.next())
      found = b.blockFormat().headingLevel() > 0 && matches(b, place.heading);
    if (!found) return false;
  }
  if (place.page != page_) {
    browser_->setMarkdown(helpPageMarkdown(place.page));
    page_ = place.page;
    setWindowTitle(tr("WMR-NMPC Lab — help: %1").arg(p->title));
    fitImages();
  }
  if (record) {
    if (at_ >= 0 && history_[at_].page == place.page && history_[at_].heading == place.heading) {
      // The same place again (F1 twice): no new step back.
    } else {
      history_.resize(at_ + 1);
      history_.push_back(place);
      at_ = int(history_.size()) - 1;
    }
  }
  scrollTo(place.heading);
  updateButtons();
  // The contents follow: the page's or the section's entry selected.
  for (int i = 0; i < tree_->topLevelItemCount(); ++i) {
    QTreeWidgetItem* root = tree_->topLevelItem(i);
    if (root->data(0, kPageRole).toString() != page_) continue;
    QTreeWidgetItem* at = root;
    for (QTreeWidgetItemIterator it(root); *it && (*it == root || (*it)->parent()); ++it) {
      if ((*it)->data(0, kPageRole).toString() != page_) break;
      if (!section_.isEmpty() && (*it)->text(0) == section_) at = *it;
    }
    tree_->setCurrentItem(at);
    tree_->scrollToItem(at);
  }
  return true;
}

bool HelpBrowser::scrollTo(const QString& heading) {
  QTextDocument* doc = browser_->document();
  if (heading.isEmpty()) {
    section_.clear();
    browser_->moveCursor(QTextCursor::Start);
    browser_->verticalScrollBar()->setValue(0);
    return true;
  }
  for (QTextBlock b = doc->begin(); b.isValid(); b = b.next()) {
    if (b.blockFormat().headingLevel() == 0 || !matches(b, heading)) continue;
    section_ = b.text();
    browser_->setTextCursor(QTextCursor(b));
    // The heading at the top of the view, not merely somewhere in it.
    const int y = int(doc->documentLayout()->blockBoundingRect(b).top());
    browser_->verticalScrollBar()->setValue(y);
    return true;
  }
  return false;
}

void HelpBrowser::updateButtons() {
  back_->setEnabled(canGoBack());
  forward_->setEnabled(canGoForward());
}

void HelpBrowser::back() {
  if (!canGoBack()) return;
  --at_;
  go(history_[at_], false);
}

void HelpBrowser::forward() {
  if (!canGoForward()) return;
  ++at_;
  go(history_[at_], false);
}

void HelpBrowser::resizeEvent(QResizeEvent* e) {
  QDialog::resizeEvent(e);
  fitImages();
  if (!section_.isEmpty()) scrollTo(section_);
}

void HelpBrowser::fitImages() {
  QTextDocument* doc = browser_->document();
  const int page = std::max(240, browser_->viewport()->width() - 30);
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

int HelpBrowser::search(const QString& term) {
  results_->clear();
  term_ = term.trimmed();
  if (term_.isEmpty()) {
    results_->hide();
    return 0;
  }
  int n = 0;
  for (const Page& p : pages_) {
    QString heading;
    for (QTextBlock b = p.doc->begin(); b.isValid() && n < kMaxResults; b = b.next()) {
      if (b.blockFormat().headingLevel() > 1) heading = b.text();
      const qsizetype at = b.text().indexOf(term_, 0, Qt::CaseInsensitive);
      if (at < 0) continue;
      const QString text = b.text();
      const qsizetype from = std::max<qsizetype>(0, at - 40);
      QString snippet = text.mid(from, 120).simplified();
      if (from > 0) snippet.prepend(QStringLiteral("…"));
      auto* it = new QListWidgetItem(
          QStringLiteral("%1 › %2\n%3").arg(p.title, heading.isEmpty() ? tr("top") : heading, snippet));
      it->setData(kPageRole, p.file);
      it->setData(kHeadingRole, heading);
      results_->addItem(it);
      ++n;
    }
  }
  if (n == 0) results_->addItem(tr("No page contains \"%1\".").arg(term_));
  results_->show();
  return n;
}

void HelpBrowser::openResult(int row) {
  QListWidgetItem* it = results_->item(row);
  if (!it || it->data(kPageRole).toString().isEmpty()) return;
  if (!open(it->data(kPageRole).toString(), it->data(kHeadingRole).toString())) return;
  // The first match after the section's heading, selected.
  const QTextCursor hit = browser_->document()->find(term_, browser_->textCursor());
  if (!hit.isNull()) {
    browser_->setTextCursor(hit);
    browser_->ensureCursorVisible();
  }
}

void HelpBrowser::follow(const QUrl& url) {
  if (url.scheme() == "http" || url.scheme() == "https" || url.scheme() == "mailto") {
    QDesktopServices::openUrl(url);
    return;
  }
  const QString path = url.path();
  if (path.isEmpty() && url.hasFragment()) {
    open(page_, url.fragment());
    return;
  }
  const QString file = path.section('/', -1);
  if (pageOf(file)) {
    if (!open(file, url.fragment())) open(file);
    return;
  }
  // Any other file beside the docs (a figure, a source file): the desktop's viewer.
  const QString disk = helpFilePath(path);
  if (!disk.isEmpty() && !disk.startsWith(':')) QDesktopServices::openUrl(QUrl::fromLocalFile(disk));
}

QString helpSectionFor(const QWidget* w) {
  static const QList<QPair<QString, QString>> byName = {
      {"dock-experiment", "Experiment panel"}, {"dock-controller", "Controller panel"},
      {"dock-simulator", "Simulator panel"},   {"dock-stability", "Stability panel"},
      {"dock-plots", "Time plots"},            {"dock-metrics", "Metrics"},
      {"dock-study", "Parameter studies (the Study dock)"},
      {"dock-lesson", "Guided lessons"},      {"dock-drive", "Driving by hand"},
      {"mapView", "Map"},                      {"toolbar-scrub", "Scrubbing a run"},
      {"toolbar-run", "Running"},             {"toolbar-robot", "Connect to a robot"},
      {"toolbar-lessons", "Guided lessons"}};
  for (const QWidget* p = w; p; p = p->parentWidget())
    for (const auto& [name, heading] : byName)
      if (p->objectName() == name) return heading;
  return {};
}

}  // namespace wmr::gui
