// The help a student navigates: a contents tree of every page and section, a search over all
// pages, links between the guide, the theory and the other docs with back and forward, F1 on
// every panel at its section, the pages compiled in; and the texts on screen and in the help
// that name an equation cite the one docs/theory.md gives.
#include <QAbstractButton>
#include <QAction>
#include <QComboBox>
#include <QDockWidget>
#include <QFile>
#include <QGroupBox>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QRegularExpression>
#include <QScrollBar>
#include <QTableWidget>
#include <QTextBlock>
#include <QTextBrowser>
#include <QTextFragment>
#include <QToolBar>
#include <QTreeWidget>
#include <QtTest>

#include "app/gui/help_browser.hpp"
#include "app/gui/help_pages.hpp"
#include "app/gui/main_window.hpp"
#include "tests/gui_test_support.hpp"

using namespace wmr;

namespace {

QString sourceDoc(const QString& file) {
  QFile f(QStringLiteral(WMR_SOURCE_DIR_FOR_TESTS "/docs/") + file);
  return f.open(QIODevice::ReadOnly) ? QString::fromUtf8(f.readAll()) : QString();
}

// Every text a user can read on the widgets of `root`: labels, buttons, titles, items,
// headers, actions, and all their tooltips.
QStringList textsOf(const QWidget* root) {
  QStringList out;
  QList<const QWidget*> all{root};
  for (const QWidget* w : root->findChildren<QWidget*>()) all << w;
  for (const QWidget* w : all) {
    out << w->toolTip() << w->whatsThis();
    if (auto* l = qobject_cast<const QLabel*>(w)) out << l->text();
    if (auto* b = qobject_cast<const QAbstractButton*>(w)) out << b->text();
    if (auto* g = qobject_cast<const QGroupBox*>(w)) out << g->title();
    if (auto* d = qobject_cast<const QDockWidget*>(w)) out << d->windowTitle();
    if (auto* c = qobject_cast<const QComboBox*>(w))
      for (int i = 0; i < c->count(); ++i) out << c->itemText(i) << c->itemData(i, Qt::ToolTipRole).toString();
    if (auto* t = qobject_cast<const QTableWidget*>(w)) {
      for (int i = 0; i < t->rowCount(); ++i)
        if (auto* h = t->verticalHeaderItem(i)) out << h->text() << h->toolTip();
      for (int i = 0; i < t->columnCount(); ++i)
        if (auto* h = t->horizontalHeaderItem(i)) out << h->text() << h->toolTip();
      for (int r = 0; r < t->rowCount(); ++r)
        for (int c = 0; c < t->columnCount(); ++c)
          if (auto* it = t->item(r, c)) out << it->text() << it->toolTip();
    }
    for (const QAction* a : w->actions()) out << a->text() << a->toolTip() << a->statusTip();
  }
  out.removeAll(QString());
  return out;
}

// A phrase and the equations it may cite, from docs/theory.md: "terminal cost (12)",
// "terminal controller (15)". A citation right after the phrase ("(10), (12), (18)",
// "(8)-(9)") must include one of them.
struct Citation {
  const char* phrase;
  QList<int> equations;
};
const Citation kCitations[] = {
    {"terminal cost", {12}},
    {"terminal controller", {15}},
    {"stage cost", {7, 13}},
    {"terminal region", {18, 10}},
    {"terminal equality", {8, 9}},
    {"error state", {3}},
    {"error dynamics", {4}},
    {"unicycle", {1}},
    {"input bounds", {21}},
    {"input saturation", {21}},
    {"bounds", {21}},
    {"circle", {19}},
    {"eight", {20}},
    {"gains? of", {15}},
    {"weights", {13}},
    {"horizon", {7}},
    {"lineari[sz]ation", {5}},
    {"reference (?:robot|trajectory)", {2}},
    {"admissible gains of", {15}},
};

// What is false whatever it cites: alpha and beta are the terminal controller's gains (15)
// and never enter the optimisation, whose terminal cost (12) is 1/2 x_e(T)' x_e(T).
const char* const kFalseClaims[] = {
    R"((alpha|beta|α|β)[^.\n]{0,80}\b(used by|used in|enter|of) the terminal cost)",
    R"(gains? of the terminal cost)",
    R"(terminal cost[^.\n]{0,30}\b(uses?|with) (alpha|beta|α|β))",
};

QStringList wrongCitations(const QString& where, const QString& text) {
  QStringList out;
  static const QRegularExpression group(R"(^\s*\((\d+)[a-z]?\)((?:\s*(?:,|-|–|and|or)\s*\(\d+[a-z]?\))*))");
  static const QRegularExpression number(R"(\((\d+)[a-z]?\))");
  for (const Citation& c : kCitations) {
    const QRegularExpression phrase(QStringLiteral("\\b%1\\b").arg(c.phrase),
                                    QRegularExpression::CaseInsensitiveOption);
    for (auto it = phrase.globalMatch(text); it.hasNext();) {
      const auto m = it.next();
      const auto cited = group.match(text.mid(m.capturedEnd()));
      if (!cited.hasMatch()) continue;
      QList<int> numbers;
      for (auto n = number.globalMatch(cited.captured(0)); n.hasNext();) numbers << n.next().captured(1).toInt();
      const bool ok = std::any_of(numbers.begin(), numbers.end(), [&](int n) { return c.equations.contains(n); });
      if (!ok) out << QStringLiteral("%1: \"%2%3\"").arg(where, m.captured(0), cited.captured(0));
    }
  }
  for (const char* claim : kFalseClaims) {
    const QRegularExpression re(claim, QRegularExpression::CaseInsensitiveOption);
    for (auto it = re.globalMatch(text); it.hasNext();) out << where + ": \"" + it.next().captured(0) + "\"";
  }
  return out;
}

// The fragment of the browser's document that links to `href`, or -1.
int linkPosition(const QTextBrowser* b, const QString& href) {
  for (QTextBlock bl = b->document()->begin(); bl.isValid(); bl = bl.next())
    for (auto it = bl.begin(); !it.atEnd(); ++it)
      if (it.fragment().charFormat().anchorHref() == href) return it.fragment().position() + 1;
  return -1;
}

}  // namespace

class TestGuiHelp : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { test::isolateSettings(); }

  // "Contents" only scrolled to the top of the guide: there was no contents list.
  void contentsTreeListsEveryPageAndSection() {
    gui::HelpBrowser h;
    h.show();
    QVERIFY(QTest::qWaitForWindowExposed(&h));
    QTreeWidget* tree = h.contents();
    QCOMPARE(tree->topLevelItemCount(), int(gui::helpPageFiles().size()));
    for (int i = 0; i < tree->topLevelItemCount(); ++i) {
      const QString file = gui::helpPageFiles()[i];
      const QString title = sourceDoc(file).section('\n', 0, 0).mid(2);
      QCOMPARE(tree->topLevelItem(i)->text(0), title);
      // Every "## " heading of the page is a child, in order.
      QStringList expected;
      // (and a "### " before the first "## ", which has no other parent).
      bool anyLevel2 = false;
      for (const QString& line : sourceDoc(file).split('\n')) {
        if (line.startsWith("## ")) anyLevel2 = true, expected << line.mid(3);
        if (line.startsWith("### ") && !anyLevel2) expected << line.mid(4);
      }
      QTreeWidgetItem* page = tree->topLevelItem(i);
      QCOMPARE(page->childCount(), expected.size());
      for (int k = 0; k < expected.size(); ++k)
        QCOMPARE(page->child(k)->text(0), expected[k].remove('`'));
    }
    // A click on a section opens its page there.
    QTreeWidgetItem* theory = tree->topLevelItem(1);
    theory->setExpanded(true);
    QTreeWidgetItem* conditions = nullptr;
    for (int k = 0; k < theory->childCount(); ++k)
      if (theory->child(k)->text(0).startsWith("Stability conditions")) conditions = theory->child(k);
    QVERIFY(conditions);
    tree->scrollToItem(conditions);
    QTest::mouseClick(tree->viewport(), Qt::LeftButton, {}, tree->visualItemRect(conditions).center());
    QCOMPARE(h.page(), QString("theory.md"));
    QCOMPARE(h.section(), conditions->text(0));
    QCOMPARE(h.browser()->textCursor().block().text(), conditions->text(0));
    QVERIFY(h.browser()->verticalScrollBar()->value() > 0);
  }

  void searchFindsATermInEveryPage() {
    gui::HelpBrowser h;
    h.show();
    QVERIFY(QTest::qWaitForWindowExposed(&h));
    QLineEdit* field = h.searchField();
    field->setFocus();
    QTest::keyClicks(field, "marching squares");
    QTest::keyClick(field, Qt::Key_Return);
    QListWidget* results = h.results();
    QVERIFY(results->isVisible());
    QVERIFY(results->count() >= 1);
    QListWidgetItem* hit = results->item(0);
    QVERIFY2(hit->text().startsWith("Architecture"), qPrintable(hit->text()));
    QTest::mouseClick(results->viewport(), Qt::LeftButton, {}, results->visualItemRect(hit).center());
    QCOMPARE(h.page(), QString("architecture.md"));
    QCOMPARE(h.browser()->textCursor().selectedText().toLower(), QString("marching squares"));
    // A term in several pages: the theory and the guide both name "admissible".
    QVERIFY(h.search("admissible") > 2);
    QStringList pages;
    for (int i = 0; i < h.results()->count(); ++i) pages << h.results()->item(i)->text().section(" › ", 0, 0);
    QVERIFY(pages.contains("The theory as implemented"));
    QVERIFY(pages.contains("WMR-NMPC Lab — user guide"));
    QCOMPARE(h.search("no such words anywhere"), 0);
    QVERIFY(h.results()->item(0)->text().startsWith("No page contains"));
  }

  // References to docs/theory.md were plain text; a link now opens the page, and Back returns.
  void linkNavigatesAndBackReturns() {
    gui::HelpBrowser h;
    h.resize(1100, 760);
    h.show();
    QVERIFY(QTest::qWaitForWindowExposed(&h));
    QVERIFY(h.showSection("Controller panel"));
    QTextBrowser* b = h.browser();
    const int at = linkPosition(b, "theory.md");
    QVERIFY2(at > 0, "the guide's mention of docs/theory.md is no link");
    QTextCursor c(b->document());
    c.setPosition(at);
    b->setTextCursor(c);
    b->ensureCursorVisible();
    const QPoint p = b->cursorRect(c).center() + QPoint(2, 0);
    QTest::mouseClick(b->viewport(), Qt::LeftButton, {}, p);
    QCOMPARE(h.page(), QString("theory.md"));
    QVERIFY(h.canGoBack());
    QTest::mouseClick(h.findChild<QPushButton*>("helpBack"), Qt::LeftButton);
    QCOMPARE(h.page(), QString("user-guide.md"));
    QCOMPARE(h.section(), QString("Controller panel"));
    QVERIFY(h.canGoForward());
    QTest::mouseClick(h.findChild<QPushButton*>("helpForward"), Qt::LeftButton);
    QCOMPARE(h.page(), QString("theory.md"));
    // A link with a section: GitHub's anchor of a heading on another page.
    QVERIFY(h.open("robot.md"));
    const int toProtocol = linkPosition(b, "protocol.md");
    QVERIFY(toProtocol > 0);
    QVERIFY(h.open("theory.md", gui::headingSlug("Stability conditions (16)-(18) — core/stability/conditions.*")));
    QVERIFY(h.section().startsWith("Stability conditions"));
  }

  // F1 opened nothing for the Study dock or the robot toolbar; every panel has its section.
  void f1OnEveryPanelOpensItsSection() {
    gui::MainWindow w;
    w.resize(1600, 1000);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    const QList<QPair<QString, QString>> expected = {
        {"dock-experiment", "Experiment panel"}, {"dock-controller", "Controller panel"},
        {"dock-simulator", "Simulator panel"},   {"dock-stability", "Stability panel"},
        {"dock-plots", "Time plots"},            {"dock-metrics", "Metrics"},
        {"dock-study", "Parameter studies (the Study dock)"},
        {"dock-lesson", "Guided lessons"},      {"dock-drive", "Driving by hand"},
        {"toolbar-run", "Running"},              {"toolbar-scrub", "Scrubbing a run"},
        {"toolbar-robot", "Connect to a robot"}, {"toolbar-lessons", "Guided lessons"}, {"mapView", "Map"}};
    QStringList panels;
    for (const QDockWidget* d : w.findChildren<QDockWidget*>()) panels << d->objectName();
    for (const QToolBar* t : w.findChildren<QToolBar*>()) panels << t->objectName();
    for (const QString& name : panels) {
      const bool listed = std::any_of(expected.begin(), expected.end(), [&](const auto& e) { return e.first == name; });
      QVERIFY2(listed, qPrintable(name + " has no section in this test"));
    }
    for (const auto& [name, heading] : expected) {
      QWidget* panel = w.findChild<QWidget*>(name);
      QVERIFY2(panel, qPrintable(name));
      if (auto* d = qobject_cast<QDockWidget*>(panel)) {
        d->show();
        d->raise();
      }
      QWidget* target = panel;
      for (QWidget* c : panel->findChildren<QWidget*>())
        if (c->focusPolicy() != Qt::NoFocus && c->isEnabled()) {
          target = c;
          break;
        }
      target->setFocus();
      w.activateWindow();
      QTest::keyClick(target, Qt::Key_F1);
      gui::HelpBrowser* h = w.helpBrowser();
      QVERIFY2(h && h->isVisible(), qPrintable(name));
      QCOMPARE(h->page(), QString("user-guide.md"));
      QVERIFY2(h->section() == heading, qPrintable(name + ": " + h->section() + " instead of " + heading));
      QCOMPARE(h->browser()->textCursor().block().text(), heading);
    }
  }

  // Offline: every page of the help is compiled in, as in docs/, with every image it shows.
  void everyPageAndImageIsCompiledIn() {
    gui::HelpBrowser h;
    static const QRegularExpression image(R"(!\[[^\]]*\]\(([^)]+)\))");
    int images = 0;
    for (const QString& file : gui::helpPageFiles()) {
      QFile f(":/docs/" + file);
      QVERIFY2(f.open(QIODevice::ReadOnly), qPrintable(file + " is not in resources/wmr-nmpc.qrc"));
      QCOMPARE(QString::fromUtf8(f.readAll()), sourceDoc(file));
      QVERIFY(h.open(file));
      for (auto m = image.globalMatch(sourceDoc(file)); m.hasNext();) {
        const QString path = m.next().captured(1);
        QVERIFY2(QFile::exists(":/docs/" + path), qPrintable(path + " is not in resources/wmr-nmpc.qrc"));
        QVERIFY2(!h.browser()->document()->resource(QTextDocument::ImageResource, QUrl(path)).isNull(), qPrintable(path));
        ++images;
      }
    }
    QVERIFY(images >= 18);
  }

  // The tooltip on alpha and beta said "used by the terminal cost (12)": every text that
  // names an equation on screen and in the help cites the one docs/theory.md gives.
  void textsCiteTheRightEquations() {
    // The rules catch what they should.
    QVERIFY(!wrongCitations("rule", "alpha and beta of the terminal controller (15), used by the terminal cost (12).").isEmpty());
    QVERIFY(!wrongCitations("rule", "the terminal cost (15)").isEmpty());
    QVERIFY(wrongCitations("rule", "terminal region + terminal cost (10), (12), (18)").isEmpty());
    gui::MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QStringList wrong;
    const QStringList texts = textsOf(&w);
    QVERIFY(texts.size() > 100);
    for (const QString& t : texts) wrong << wrongCitations("on screen", t);
    for (const QString& file : gui::helpPageFiles()) wrong << wrongCitations(file, sourceDoc(file));
    QVERIFY2(wrong.isEmpty(), qPrintable(wrong.join('\n')));
  }
};

WMR_GUI_TEST_MAIN(TestGuiHelp)
#include "test_gui_help.moc"
