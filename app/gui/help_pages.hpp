#pragma once
// The documents the built-in help shows (docs/*.md): which, in what order, and their text
// as the viewer renders it. Every page is compiled into the resources
// (resources/wmr-nmpc.qrc) so that the help opens offline, from the build tree and installed
// alike; a page or image that is not is read from the docs folder beside the program.
#include <QString>
#include <QStringList>

namespace wmr::gui {

// File names under docs/, the user guide first and the theory second.
const QStringList& helpPageFiles();

// The page's Markdown with its plain mentions of another page ("docs/theory.md") made links
// (theory.md), so that a student can follow them; empty when the page is nowhere.
QString helpPageMarkdown(const QString& file);

// Where a page or image named relative to docs/ is: ":/docs/..." when compiled in, else the
// docs folder beside the program; empty when neither has it.
QString helpFilePath(const QString& relative);

// GitHub's anchor of a heading: lower case, spaces to dashes, punctuation dropped, so that
// the docs' own links (theory.md#stability-conditions-1618--corestabilityconditions) work
// here as on the web.
QString headingSlug(const QString& heading);

// Plain "docs/NAME.md" mentions outside code and links turned into Markdown links.
QString linkPageMentions(const QString& markdown);

// The docs' braced indices and powers (x_{k+1}, μ^{1.5}) outside code set as subscripts and
// superscripts, so that the equations read as equations.
QString renderScripts(const QString& markdown);

}  // namespace wmr::gui
