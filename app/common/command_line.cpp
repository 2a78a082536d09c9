#include "app/common/command_line.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string_view>

#include "app/common/exit_codes.hpp"
#include "core/util/version.hpp"

namespace wmr::cli {

namespace {

bool hidden(const CLI::Option* o) { return o->get_group().empty(); }

// " --scenario NAME [options]" after the program's and the verbs' names.
std::string synopsisTail(const CLI::App& app) {
  std::string out;
  bool others = false;
  for (const CLI::Option* o : app.get_options()) {
    if (hidden(o) || !o->nonpositional()) continue;
    if (!o->get_required()) {
      others = true;
      continue;
    }
    out += " " + o->get_name();
    if (o->get_type_size() != 0) out += " " + o->get_type_name();
  }
  if (!app.get_subcommands({}).empty()) out += " VERB";
  if (others) out += " [options]";
  for (const CLI::Option* o : app.get_options()) {
    if (hidden(o) || o->nonpositional()) continue;
    out += o->get_required() ? " " + o->get_type_name() : " [" + o->get_type_name() + "]";
  }
  return out;
}

// The positional arguments, as "Arguments:" in the help and ARGUMENTS in the man page.
std::vector<const CLI::Option*> positionals(const CLI::App& app) {
  std::vector<const CLI::Option*> out;
  for (const CLI::Option* o : app.get_options())
    if (!hidden(o) && !o->nonpositional()) out.push_back(o);
  return out;
}

// The help as the project's programs have always printed it: the usage line first, then
// what the command does, its options, and for a program with verbs one synopsis per verb.
class HelpFormatter : public CLI::Formatter {
 public:
  HelpFormatter() { column_width(30); }
  std::string make_usage(const CLI::App* app, std::string name) const override {
    return "usage: " + name + synopsisTail(*app) + "\n";
  }
  std::string make_subcommands(const CLI::App* app, CLI::AppFormatMode) const override {
    std::string out;
    for (const CLI::App* sub : app->get_subcommands({})) {
      if (out.empty()) out = "\nVerbs:\n";
      out += "  " + synopsis(*sub) + "\n      " + sub->get_description() + "\n";
    }
    return out;
  }
  std::string make_help(const CLI::App* app, std::string name, CLI::AppFormatMode mode) const override {
    if (mode == CLI::AppFormatMode::Sub) return make_expanded(app);
    std::string out = make_usage(app, name);
    if (!app->get_description().empty()) out += "  " + app->get_description() + "\n";
    if (const auto args = positionals(*app); !args.empty()) {
      out += "\nArguments:\n";
      for (const CLI::Option* o : args) {
        std::string line = "  " + o->get_type_name();
        line.resize(std::max<std::size_t>(line.size() + 2, 30), ' ');
        out += line + o->get_description() + "\n";
      }
    }
    out += make_groups(app, mode) + make_subcommands(app, mode);
    if (const std::string footer = app->get_footer(); !footer.empty()) out += "\n" + footer + "\n";
    // CLI11's groups end with a blank line of their own: one blank line between parts.
    for (std::size_t at; (at = out.find("\n\n\n")) != std::string::npos;) out.erase(at, 1);
    return out;
  }
};

// The deepest verb the parser entered, or the program itself.
const CLI::App& selected(const CLI::App& app) {
  for (const CLI::App* sub : app.get_subcommands({}))
    if (sub->parsed()) return selected(*sub);
  return app;
}

// CLI11's messages where the project's say more: which option is unknown, what a stray
// argument is, that a flag takes no value.
std::string message(CLI::App& app, const CLI::ParseError& e) {
  const std::string what = e.what();
  if (dynamic_cast<const CLI::ExtrasError*>(&e)) {
    const std::vector<std::string> extras = app.remaining(true);
    if (!extras.empty()) {
      const std::string& x = extras.front();
      if (x == "--") return "'--' ends no option list here: every argument is an --option";
      if (x.rfind("-", 0) == 0) return "unknown option " + x.substr(0, x.find('='));
      if (&selected(app) == &app && !app.get_subcommands({}).empty())
        return "unknown verb '" + x + "' (try --help)";
      return "unexpected argument '" + x + "'";
    }
  }
  if (const auto at = what.find(" was given a disallowed flag override"); at != std::string::npos) {
    std::string name = what.substr(0, at);
    if (name.rfind("-", 0) != 0) name = "--" + name;
    return name + " takes no value";
  }
  return what;
}

void forEachApp(CLI::App& app, const std::function<void(CLI::App&)>& f) {
  f(app);
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) forEachApp(*sub, f);
}

// roff text: backslashes and minus signs escaped, no line starting with a control character.
std::string roff(const std::string& text) {
  std::string out;
  bool lineStart = true;
  for (const char c : text) {
    if (lineStart && (c == '.' || c == '\'')) out += "\\&";
    if (c == '\\') out += "\\e";
    else if (c == '-') out += "\\-";
    else out += c;
    lineStart = c == '\n';
  }
  return out;
}

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

// As the help lists them: group by group, each under its heading.
void manOptions(std::ostream& os, const CLI::App& app, const CLI::Formatter& f) {
  for (const std::string& group : app.get_groups()) {
    if (group.empty()) continue;
    bool heading = false;
    for (const CLI::Option* o : app.get_options()) {
      if (o->get_group() != group || !o->nonpositional()) continue;
      if (!heading) os << ".PP\n" << roff(group) << ":\n";
      heading = true;
      os << ".TP\n\\fB" << roff(f.make_option_name(o, false) + f.make_option_opts(o)) << "\\fR\n";
      const std::string desc = f.make_option_desc(o);
      os << (desc.empty() ? std::string() : roff(desc) + "\n");
    }
  }
}

void manParagraphs(std::ostream& os, const std::string& text) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) os << (line.empty() ? std::string(".PP") : roff(line)) << "\n";
}

}  // namespace

std::string synopsis(const CLI::App& app) { return app.get_name() + synopsisTail(app); }

// The install dirs, from cmake/Install.cmake.
#if !defined(WMR_INSTALL_DOCDIR) || !defined(WMR_INSTALL_SCENARIO_DIR) || !defined(WMR_INSTALL_LESSON_DIR)
#error "WMR_INSTALL_DOCDIR, WMR_INSTALL_SCENARIO_DIR and WMR_INSTALL_LESSON_DIR come from cmake/Install.cmake"
#endif
std::string installedDocs() { return WMR_INSTALL_DOCDIR; }
std::string installedScenarios() { return WMR_INSTALL_SCENARIO_DIR; }
std::string installedLessons() { return WMR_INSTALL_LESSON_DIR; }

Program::Program(CLI::App& app, ManInfo man) : app_(app), man_(std::move(man)) {
  app_.formatter(std::make_shared<HelpFormatter>());
  app_.set_version_flag("--version", app_.get_name() + " " + kVersion, "print the version and exit");
  app_.set_help_flag("-h,--help", "print this help and exit");
  // Hidden (no group): the build makes the man page with it (app/CMakeLists.txt).
  app_.add_option("--write-man", manFile_, "write the man page to FILE")->group("");
}

int Program::usageError(const CLI::App& at, const std::string& message) const {
  std::string chain = at.get_name();
  for (const CLI::App* p = at.get_parent(); p; p = p->get_parent()) chain = p->get_name() + " " + chain;
  std::cerr << chain << ": " << message << "\nusage: " << chain << synopsisTail(at) << "\n";
  return exitcode::kUsage;
}

int Program::parse(int argc, char** argv) {
  forEachApp(app_, [](CLI::App& a) {
    // --json=1 is a mistake, not a way of saying --json.
    for (CLI::Option* o : a.get_options())
      if (o->get_expected_max() == 0) o->disable_flag_override();
  });
  // CLI11 answers --help before it looks at a stray argument, so that `VERB --help` of an
  // unknown verb printed the main usage and exited 0: a verb is checked first.
  const auto verbs = app_.get_subcommands([](CLI::App*) { return true; });
  if (!verbs.empty()) {
    for (int i = 1; i < argc; ++i) {
      const std::string_view arg = argv[i];
      if (arg == "--write-man") {
        ++i;  // its value
        continue;
      }
      if (arg.empty() || arg.front() == '-') continue;
      const bool known = std::any_of(verbs.begin(), verbs.end(),
                                     [&](const CLI::App* v) { return v->get_name() == arg; });
      if (!known) return usageError(app_, "unknown verb '" + std::string(arg) + "' (try --help)");
      break;  // the arguments after the verb are the verb's
    }
  }
  try {
    app_.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app_.exit(e);  // --help, --version: stdout, 0
  } catch (const CLI::ParseError& e) {
    return usageError(selected(app_), message(app_, e));
  }
  // CLI11 takes "--" for the start of positional arguments, which no program here has:
  // it would be dropped silently.
  if (std::find(argv + 1, argv + argc, std::string_view("--")) != argv + argc)
    return usageError(selected(app_), "'--' ends no option list here: every argument is an --option");
  if (!manFile_.empty()) {
    std::ofstream out(manFile_, std::ios::trunc);
    out << manPage(app_, man_);
    out.close();
    if (!out) {
      std::cerr << app_.get_name() << ": cannot write " << manFile_ << "\n";
      return exitcode::kFailure;
    }
    return exitcode::kOk;
  }
  return -1;
}

std::string manPage(const CLI::App& app, const ManInfo& man) {
  const CLI::Formatter f = HelpFormatter();
  std::ostringstream os;
  const std::string name = app.get_name();
  os << ".\\\" Generated by `" << name << " --write-man` from the definitions of its options\n"
     << ".\\\" (app/common/command_line.cpp): edit those, not this file.\n"
     << ".TH \"" << roff(upper(name)) << "\" \"1\" \"\" \"WMR-NMPC Lab " << kVersion
     << "\" \"User Commands\"\n"
     << ".SH NAME\n" << roff(name) << " \\- " << roff(man.summary) << "\n"
     << ".SH SYNOPSIS\n.B " << roff(name) << "\n" << roff(synopsisTail(app).substr(1)) << "\n"
     << ".SH DESCRIPTION\n";
  manParagraphs(os, app.get_description() + (man.description.empty() ? "" : "\n\n" + man.description));
  if (const auto args = positionals(app); !args.empty()) {
    os << ".SH ARGUMENTS\n";
    for (const CLI::Option* o : args)
      os << ".TP\n\\fI" << roff(o->get_type_name()) << "\\fR\n" << roff(o->get_description()) << "\n";
  }
  os << ".SH OPTIONS\n";
  manOptions(os, app, f);
  const auto verbs = app.get_subcommands({});
  if (!verbs.empty()) {
    os << ".SH VERBS\n";
    for (const CLI::App* v : verbs) {
      // The marker lets tests/test_cli.cpp compare this section with `VERB --help`.
      os << ".\\\" verb: " << v->get_name() << "\n"
         << ".SS \"" << roff(name + " " + synopsis(*v)) << "\"\n" << roff(v->get_description()) << "\n";
      manOptions(os, *v, f);
      if (const std::string footer = v->get_footer(); !footer.empty()) {
        os << ".PP\n";
        manParagraphs(os, footer);
      }
    }
  }
  if (const std::string footer = app.get_footer(); !footer.empty()) {
    os << ".SH NOTES\n";
    manParagraphs(os, footer);
  }
  if (!man.files.empty()) {
    os << ".SH FILES\n";
    for (const ManEntry& f : man.files) os << ".TP\n.I " << roff(f.what) << "\n" << roff(f.meaning) << "\n";
  }
  os << ".SH \"EXIT STATUS\"\n";
  if (man.exits.empty())
    for (const auto& e : exitcode::kTable) os << ".TP\n.B " << e.code << "\n" << roff(e.meaning) << "\n";
  for (const ManEntry& e : man.exits) os << ".TP\n.B " << e.what << "\n" << roff(e.meaning) << "\n";
  if (!man.seeAlso.empty()) os << ".SH \"SEE ALSO\"\n" << roff(man.seeAlso) << "\n";
  return os.str();
}

}  // namespace wmr::cli
