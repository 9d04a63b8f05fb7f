// The `whirl` commands: option parsing per command and printing, nothing else (the work is in
// the kernel libraries). ~400 lines: one parser per command plus the one place library
// exceptions become the one-line error; split per command if a command adds options.
#include "Commands.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <new>
#include <sstream>

#include <boost/program_options.hpp>

#include "Progress.hpp"
#include "whirl/core/Error.hpp"
#include "whirl/study/Listing.hpp"
#include "whirl/io/deck/Convert.hpp"
#include "whirl/io/deck/DeckReader.hpp"
#include "whirl/plugin/Registry.hpp"
#include "whirl/report/Report.hpp"
#include "whirl/study/DeckRun.hpp"
#include "whirl/study/RunToFolder.hpp"
#include "whirl/study/compare/Compare.hpp"

namespace whirl::app {

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace {

const char* kUsage =
    "usage: whirl run MODEL.toml [-c STUDY.ini] [--set section.key=value]... [-o DIR]\n"
    "                            [--units us|si] [--plugin-dir DIR]... [--layout whirl|report]\n"
    "                            [--figures] [--report] [--gnuplot PATH]\n"
    "       whirl compare MODEL.toml [-c STUDY.ini] --vary section.key=v1,v2,...  [--vary ...]\n"
    "                     [--reference section.key=v]... | [--exact FILE]  [--set section.key=value]...\n"
    "                     [--only TEXT]... [-o DIR]\n"
    "       whirl run DECK [options as above]     (a card deck of AFAPL-TR-78-6: *.deck, or Card 1 first)\n"
    "       whirl convert DECK [-o MODEL.toml] [--force]   (writes MODEL.toml and MODEL.ini)\n"
    "       whirl convert MODEL.toml... [-c STUDY.ini] --to deck [-o OUT.deck] [--force]\n"
    "       whirl report RESULTS_DIR [-o report.html] [--gnuplot PATH] [--pdf]\n"
    "       whirl plugins [--markdown] [--plugin-dir DIR]...\n"
    "       whirl analyses [NAME] [--markdown] [--plugin-dir DIR]...   (every analysis and its study keys)\n"
    "       whirl help [COMMAND] | COMMAND --help | --version\n";

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// What the command line is doing, for the message of an exception that names no place
/// (std::bad_alloc, a library's exception): the input it works on and the step.
struct Activity {
  std::string place = "whirl";
  std::string doing = "starting";
};

/// A message on one line: line breaks become "; ".
std::string oneLine(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  for (auto at = text.find('\n'); at != std::string::npos; at = text.find('\n', at)) text.replace(at, 1, "; ");
  return text;
}

/// One sub-command: its usage line, options and positional arguments.
struct Command {
  const char* name;
  const char* usage;
  const char* summary;
  po::options_description options;
  po::positional_options_description positional;
};

std::vector<std::string> many(const po::variables_map& vm, const char* name) {
  return vm.count(name) ? vm[name].as<std::vector<std::string>>() : std::vector<std::string>{};
}
std::string one(const po::variables_map& vm, const char* name) {
  return vm.count(name) ? vm[name].as<std::string>() : std::string();
}

Command runCommand() {
  Command c{"run", "whirl run MODEL|DECK [options]",
            "Runs the analyses of a model's study (or a card deck of AFAPL-TR-78-6): the report on stdout, "
            "CSV and JSON results in the output folder.",
            po::options_description("options"), {}};
  c.options.add_options()("model", po::value<std::string>(), "model file (TOML) or deck")(
      "study,c", po::value<std::string>(), "study file (INI; default: study.ini beside the model)")(
      "set", po::value<std::vector<std::string>>()->composing(), "override section.key=value (repeatable)")(
      "output,o", po::value<std::string>()->default_value("whirl-out"), "output folder")(
      "units", po::value<std::string>(), "report units: us or si (default: the model's)")(
      "plugin-dir", po::value<std::vector<std::string>>()->composing(), "extra plugin folder (repeatable)")(
      "layout", po::value<std::string>()->default_value("whirl"),
      "printout: whirl, or report (the seed report's numbered items 1.0-22.0; groups of at most 11 points)")(
      "figures", po::bool_switch(), "draw the figures into DIR/figures (gnuplot)")(
      "report", po::bool_switch(), "write DIR/report.html (with the figures)")(
      "gnuplot", po::value<std::string>()->default_value("gnuplot"), "gnuplot executable");
  c.positional.add("model", 1);
  return c;
}

Command compareCommand() {
  Command c{"compare", "whirl compare MODEL [-c STUDY.ini] --vary KEY=V1,V2,... [options]",
            "Runs the study under every combination of the varied settings and tabulates every result quantity "
            "against the reference (the most refined combination, --reference, or --exact values).",
            po::options_description("options"), {}};
  c.options.add_options()("model", po::value<std::string>(), "model file")("study,c", po::value<std::string>(), "study file (INI)")(
      "vary", po::value<std::vector<std::string>>()->composing(), "section.key=v1,v2,... (coarse to fine; repeatable)")(
      "reference", po::value<std::vector<std::string>>()->composing(), "section.key=value of the reference")(
      "exact", po::value<std::string>(), "file of exact values (quantity id,value)")(
      "set", po::value<std::vector<std::string>>()->composing(), "override section.key=value in every run")(
      "only", po::value<std::vector<std::string>>()->composing(), "tabulate only quantities whose id contains this text")(
      "output,o", po::value<std::string>()->default_value("whirl-compare"), "output folder")(
      "units", po::value<std::string>(), "report units: us or si")(
      "plugin-dir", po::value<std::vector<std::string>>()->composing(), "extra plugin folder");
  c.positional.add("model", 1);
  return c;
}

Command convertCommand() {
  Command c{"convert", "whirl convert DECK [-o MODEL.toml] [--force] | whirl convert MODEL.toml... [-c STUDY.ini] --to deck [-o OUT.deck] [--force]",
            "Converts a card deck into Whirl model and study files (one pair per part), or Whirl models into a deck. "
            "An input file is never overwritten; an existing output file only with --force.",
            po::options_description("options"), {}};
  c.options.add_options()("input", po::value<std::vector<std::string>>()->composing(), "deck, or model files")(
      "output,o", po::value<std::string>(), "output file")("to", po::value<std::string>(), "deck or whirl")(
      "study,c", po::value<std::string>(), "study of a single model")(
      "set", po::value<std::vector<std::string>>()->composing(), "study override")(
      "force", po::bool_switch(), "overwrite existing output files (never an input file)");
  c.positional.add("input", -1);
  return c;
}

Command reportCommand() {
  Command c{"report", "whirl report RESULTS_DIR [-o report.html] [--gnuplot PATH] [--pdf]",
            "Draws the figures of a results folder and writes one self-contained HTML report.",
            po::options_description("options"), {}};
  c.options.add_options()("results", po::value<std::string>(), "results folder written by whirl run -o")(
      "output,o", po::value<std::string>(), "report file (default RESULTS_DIR/report.html)")(
      "gnuplot", po::value<std::string>()->default_value("gnuplot"), "gnuplot executable (name on PATH or path)")(
      "pdf", po::bool_switch(), "also write PDF figures")("plugin-dir", po::value<std::vector<std::string>>()->composing(),
                                                          "extra plugin folder (analyses of plugins)");
  c.positional.add("results", 1);
  return c;
}

Command listCommand(bool analyses) {
  Command c{analyses ? "analyses" : "plugins", analyses ? "whirl analyses [NAME] [--markdown] [--plugin-dir DIR]..." : "whirl plugins [--markdown] [--plugin-dir DIR]...",
            analyses ? "Lists every analysis (or one) with its study keys: type, default, unit, range, meaning; and its tables; "
                       "then the shared study sections."
                     : "Lists every plugin with its parameters: type, default, unit, range, meaning; and the file it came from.",
            po::options_description("options"), {}};
  if (analyses) c.options.add_options()("name", po::value<std::string>(), "one analysis or shared section");
  c.options.add_options()("plugin-dir", po::value<std::vector<std::string>>()->composing(), "extra plugin folder")(
      "markdown", po::bool_switch(), "write the reference document (docs/reference/) instead");
  if (analyses) c.positional.add("name", 1);
  return c;
}

Command commandNamed(const std::string& name) {
  if (name == "run") return runCommand();
  if (name == "compare") return compareCommand();
  if (name == "convert") return convertCommand();
  if (name == "report") return reportCommand();
  if (name == "plugins" || name == "analyses") return listCommand(name == "analyses");
  throw UsageError("unknown command '" + name + "'; valid: run, compare, convert, report, plugins, analyses, help");
}

/// The command's options plus --help.
po::options_description withHelp(const Command& c) {
  po::options_description all = c.options;
  all.add_options()("help,h", "this help");
  return all;
}

void printHelp(const Command& c, std::ostream& out) {
  out << "usage: " << c.usage << "\n\n" << c.summary << "\n\n" << withHelp(c);
}

/// Parses `args` for `c`; nullopt when --help was asked (its usage then went to `out`).
std::optional<po::variables_map> parse(Command& c, const std::vector<std::string>& args, std::ostream& out) {
  const po::options_description all = withHelp(c);
  po::variables_map vm;
  try {
    po::store(po::command_line_parser(args).options(all).positional(c.positional).run(), vm);
    po::notify(vm);
  } catch (const po::error& e) {
    throw UsageError(std::string("whirl ") + c.name + ": " + e.what());
  }
  if (vm.count("help")) {
    printHelp(c, out);
    return std::nullopt;
  }
  return vm;
}

void loadPlugins(Registry& registry, const po::variables_map& vm) { loadRegistry(registry, many(vm, "plugin-dir")); }

StudyOptions studyOptions(const po::variables_map& vm) {
  StudyOptions o;
  o.model_path = one(vm, "model");
  o.study_path = one(vm, "study");
  o.overrides = many(vm, "set");
  if (vm.count("units")) {
    o.output_units = one(vm, "units");
    Units::parse(o.output_units);
  }
  return o;
}

int run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err, Activity& now) {
  Command c = runCommand();
  const auto vm = parse(c, args, out);
  if (!vm) return 0;
  if (!vm->count("model")) throw UsageError("whirl run needs a model file");
  Registry registry;  // first: owns the plugin libraries, destroyed last
  now.doing = "loading the plugins";
  loadPlugins(registry, *vm);
  StudyOptions o = studyOptions(*vm);
  o.output_dir = one(*vm, "output");
  now.place = o.model_path;
  now.doing = "running its study with 'whirl run' (results into " + o.output_dir + ")";
  const std::string layout = one(*vm, "layout");
  const bool deck_input = deck::looksLikeDeck(o.model_path);
  const bool figures = (*vm)["figures"].as<bool>() || (*vm)["report"].as<bool>();
  TerminalProgress progress;
  Results results;
  if (deck_input || deck::isReportLayout(layout)) deck::runLegacy(registry, o, deck_input, layout, out, progress, &err);
  else results = runToFolder(registry, o, out, progress, &err);
  if (!figures) return 0;
  now.doing = "drawing the figures of " + o.output_dir;
  report::ReportRequest rq{o.output_dir, (*vm)["report"].as<bool>() ? o.output_dir + "/report.html" : "", {}};
  rq.gnuplot.executable = one(*vm, "gnuplot");
  if (deck_input || deck::isReportLayout(layout)) return report::drawResultsFolder(registry, rq, out, err);
  return report::drawResults(registry, results, rq, out, err);
}

int compare(const std::vector<std::string>& args, std::ostream& out, std::ostream& err, Activity& now) {
  Command c = compareCommand();
  const auto vm = parse(c, args, out);
  if (!vm) return 0;
  if (!vm->count("model")) throw InputError("whirl compare needs a model file");
  compare::CompareOptions o;
  o.run = studyOptions(*vm);
  for (const auto& v : many(*vm, "vary")) o.axes.push_back(compare::parseAxis(v));
  o.reference = many(*vm, "reference");
  o.exact_file = one(*vm, "exact");
  o.output_dir = one(*vm, "output");
  o.only = many(*vm, "only");
  now.place = o.run.model_path;
  now.doing = "comparing its runs with 'whirl compare' (into " + o.output_dir + ")";
  Registry registry;
  loadPlugins(registry, *vm);
  // on stderr, and only when stdout is a terminal too: a redirected report stays quiet
  TerminalProgress progress(isatty(STDOUT_FILENO) != 0);
  return compare::runComparison(registry, o, out, progress, &err);
}

int convert(const std::vector<std::string>& args, std::ostream& out, Activity& now) {
  Command c = convertCommand();
  const auto vm = parse(c, args, out);
  if (!vm) return 0;
  if (!vm->count("input"))
    throw InputError("whirl convert needs an input: whirl convert DECK -o MODEL.toml | whirl convert MODEL.toml... --to deck -o OUT.deck");
  const auto inputs = many(*vm, "input");
  now.place = inputs.front();
  now.doing = "converting it with 'whirl convert'";
  const bool from_deck = deck::looksLikeDeck(inputs.front());
  const std::string to = vm->count("to") ? one(*vm, "to") : (from_deck ? "whirl" : "deck");
  if (to != "whirl" && to != "deck") throw InputError("whirl convert --to '" + to + "'; valid: deck, whirl");
  if (to == "whirl") {
    if (!from_deck || inputs.size() != 1)
      throw InputError("whirl convert --to whirl needs one deck (a .deck file or a file whose first line is Card 1)");
    const std::string model = vm->count("output") ? one(*vm, "output") : fs::path(inputs.front()).replace_extension(".toml").string();
    const auto parts = deck::convertDeck(inputs.front(), model, (*vm)["force"].as<bool>());
    for (const auto& p : parts) {
      out << "wrote " << p.model << " and " << p.study << " (speed groups";
      for (int g : p.groups) out << " " << g;
      out << ")\n";
    }
    if (parts.size() > 1)
      out << "(the speed groups have different bearing data, and a Whirl model has one set of bearings: run each part, "
             "or run the deck itself with 'whirl run " << inputs.front() << "')\n";
    return 0;
  }
  if (from_deck) throw InputError("whirl convert --to deck needs Whirl model files, not a deck ('" + inputs.front() + "')");
  Registry registry;
  loadRegistry(registry, {});
  std::vector<std::string> read = inputs;  // the models and the studies convertToDeck reads
  for (const auto& m : inputs) read.push_back(deck::studyOf(m, one(*vm, "study")));
  if (vm->count("output")) deck::checkOutputFile(one(*vm, "output"), read, (*vm)["force"].as<bool>());
  const std::string text = deck::convertToDeck(inputs, one(*vm, "study"), many(*vm, "set"), registry);
  if (vm->count("output")) {
    deck::writeTextFile(one(*vm, "output"), text);
    out << "wrote " << one(*vm, "output") << "\n";
  } else {
    out << text;
  }
  return 0;
}

int reportFolder(const std::vector<std::string>& args, std::ostream& out, std::ostream& err, Activity& now) {
  Command c = reportCommand();
  const auto vm = parse(c, args, out);
  if (!vm) return 0;
  if (!vm->count("results"))
    throw InputError("whirl report needs a results folder; usage: whirl report RESULTS_DIR [-o report.html]");
  report::ReportRequest rq;
  rq.results_dir = one(*vm, "results");
  rq.html_path = vm->count("output") ? one(*vm, "output") : (fs::path(rq.results_dir) / "report.html").string();
  rq.gnuplot.executable = one(*vm, "gnuplot");
  rq.gnuplot.pdf = (*vm)["pdf"].as<bool>();
  now.place = rq.results_dir;
  now.doing = "drawing its figures and writing " + rq.html_path + " with 'whirl report'";
  Registry registry;
  loadPlugins(registry, *vm);
  return report::drawResultsFolder(registry, rq, out, err);
}

int list(bool analyses, const std::vector<std::string>& args, std::ostream& out) {
  Command c = listCommand(analyses);
  const auto vm = parse(c, args, out);
  if (!vm) return 0;
  Registry registry;
  loadPlugins(registry, *vm);
  const ListingFormat format = (*vm)["markdown"].as<bool>() ? ListingFormat::Markdown : ListingFormat::Text;
  if (analyses) listAnalyses(registry, out, one(*vm, "name"), format);
  else listPlugins(registry, out, format);
  return 0;
}

int help(const std::vector<std::string>& rest, std::ostream& out) {
  if (rest.empty()) {
    out << kUsage;
    return 0;
  }
  Command c = commandNamed(rest.front());
  printHelp(c, out);
  return 0;
}

int dispatch(const std::vector<std::string>& args, std::ostream& out, std::ostream& err, Activity& now) {
  if (args.empty()) throw UsageError("no command given");
  const std::string cmd = args.front();
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  now.place = "whirl " + cmd;
  now.doing = "running 'whirl " + cmd + "'";
  if (cmd == "--help" || cmd == "-h" || cmd == "help") return help(rest, out);
  if (cmd == "--version") {
    out << "whirl " << WHIRL_VERSION << " (kernel ABI " << kKernelAbiVersion << ")\n";
    return 0;
  }
  if (cmd == "run") return run(rest, out, err, now);
  if (cmd == "compare") return compare(rest, out, err, now);
  if (cmd == "convert") return convert(rest, out, now);
  if (cmd == "report") return reportFolder(rest, out, err, now);
  if (cmd == "plugins" || cmd == "analyses") return list(cmd == "analyses", rest, out);
  commandNamed(cmd);  // throws: unknown command
  return 2;
}

}  // namespace

int runCommandLine(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  Activity now;
  const auto fail = [&](const std::string& place, const std::string& message) {
    err << "whirl: error: " << place << ": " << oneLine(message) << "\n";
    return 1;
  };
  try {
    const int code = dispatch(args, out, err, now);
    errno = 0;
    out.flush();
    if (!out)  // the report went nowhere (stdout on a full disk, a closed pipe): not a success
      return fail("standard output", std::string("the report could not be written") +
                                         (errno ? std::string(": ") + std::strerror(errno) : std::string()));
    return code;
  } catch (const UsageError& e) {
    err << "whirl: " << e.what() << "\n" << kUsage;
    return 2;
  } catch (const Error& e) {
    err << "whirl: error: " << oneLine(e.what()) << "\n";
    return 1;
  } catch (const std::bad_alloc&) {
    return fail(now.place, "memory was exhausted (std::bad_alloc) while " + now.doing);
  } catch (const fs::filesystem_error& e) {
    // "filesystem error: cannot create directories: Not a directory [out/x]" -> at out/x
    std::string what = e.what();
    const std::string prefix = "filesystem error: ";
    if (what.rfind(prefix, 0) == 0) what = what.substr(prefix.size());
    const std::string path = e.path1().string();
    if (!path.empty()) {
      const auto at = what.rfind(" [" + path + "]");
      if (at != std::string::npos) what = what.substr(0, at);
    }
    return fail(path.empty() ? now.place : path, what + " (while " + now.doing + ")");
  } catch (const std::exception& e) {
    return fail(now.place, std::string(e.what()) + " (while " + now.doing + ")");
  } catch (...) {
    return fail(now.place, "an exception that is not a std::exception was thrown while " + now.doing);
  }
}

}  // namespace whirl::app
