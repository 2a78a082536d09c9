#pragma once
// The help inside the app (F1, Help > User guide): the user guide, the theory and the other
// docs (help_pages.*) rendered by Qt's Markdown reader with their screenshots, with a
// contents tree of every page and its sections, a search over all pages, links between
// them and back/forward. F1 opens it at the section of the panel that has the focus.
#include <QDialog>
#include <QString>
#include <vector>

class QLineEdit;
class QListWidget;
class QPushButton;
class QTextBrowser;
class QTextDocument;
class QTreeWidget;
class QWidget;

namespace wmr::gui {

class HelpBrowser : public QDialog {
  Q_OBJECT
 public:
  explicit HelpBrowser(QWidget* parent = nullptr);
  ~HelpBrowser() override;

  // Opens `page` (a file of helpPageFiles()) at the heading that reads `heading` or has that
  // slug (any level), at the top for none; false, and nothing changes, when there is neither.
  bool open(const QString& page, const QString& heading = {});
  // The user guide at `heading` (what F1 asks for).
  bool showSection(const QString& heading) { return open(QStringLiteral("user-guide.md"), heading); }
  QString page() const { return page_; }
  // The heading last opened; empty at the top of a page.
  QString section() const { return section_; }
  QTextBrowser* browser() const { return browser_; }
  QTreeWidget* contents() const { return tree_; }
  QLineEdit* searchField() const { return search_; }
  QListWidget* results() const { return results_; }
  // Headings of the page shown, in order.
  QStringList headings() const;

  // Every block of every page that contains `term` (case-insensitive), listed in results()
  // as "page title › section: text"; returns how many.
  int search(const QString& term);

  bool canGoBack() const { return at_ > 0; }
  bool canGoForward() const { return at_ + 1 < int(history_.size()); }
  void back();
  void forward();

 protected:
  void resizeEvent(QResizeEvent* e) override;

 private:
  struct Place {
    QString page, heading;
  };
  struct Page {
    QString file, title;
    QTextDocument* doc = nullptr;  // rendered once, without images: headings and search
  };
  void follow(const QUrl& url);
  bool go(const Place& p, bool record);
  bool scrollTo(const QString& heading);
  void buildContents();
  void updateButtons();
  void openResult(int row);
  // Screenshots as wide as the page, not as wide as the screen they were taken on.
  void fitImages();
  const Page* pageOf(const QString& file) const;

  QTextBrowser* browser_ = nullptr;
  QTreeWidget* tree_ = nullptr;
  QLineEdit* search_ = nullptr;
  QListWidget* results_ = nullptr;
  QPushButton* back_ = nullptr;
  QPushButton* forward_ = nullptr;
  std::vector<Page> pages_;
  std::vector<Place> history_;
  int at_ = -1;
  QString page_, section_, term_;
};

// The guide's section about the panel `w` is part of (the map, a dock, the scrub bar);
// empty for none.
QString helpSectionFor(const QWidget* w);

}  // namespace wmr::gui
