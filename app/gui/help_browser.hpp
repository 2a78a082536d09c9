#pragma once
// The user guide inside the app (F1, Help > User guide): docs/user-guide.md rendered by Qt's
// Markdown reader with its screenshots, both compiled into the program's resources
// (resources/wmr-nmpc.qrc), so it works from the build tree and installed alike. F1 opens
// it at the section of the panel that has the focus.
#include <QDialog>
#include <QString>

class QTextBrowser;
class QWidget;

namespace wmr::gui {

class HelpBrowser : public QDialog {
  Q_OBJECT
 public:
  explicit HelpBrowser(QWidget* parent = nullptr);

  // Scrolls to the heading that reads `heading` (any level); false when there is none.
  bool showSection(const QString& heading);
  // The heading last shown by showSection(); empty at the top.
  QString section() const { return section_; }
  QTextBrowser* browser() const { return browser_; }
  // Headings of the guide, in order.
  QStringList headings() const;

 protected:
  void resizeEvent(QResizeEvent* e) override;

 private:
  void follow(const QUrl& url);
  // Screenshots as wide as the page, not as wide as the screen they were taken on.
  void fitImages();

  QTextBrowser* browser_;
  QString section_;
};

// The guide's section about the panel `w` is part of (the map, a dock, the scrub bar);
// empty for none.
QString helpSectionFor(const QWidget* w);

}  // namespace wmr::gui
