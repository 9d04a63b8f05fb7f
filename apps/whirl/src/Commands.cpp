#include "Commands.hpp"

#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>

#include <boost/program_options.hpp>

#include "whirl/io/Listing.hpp"
#include "Study.hpp"
#include "compare/CompareCommand.hpp"
#include "deck/DeckCommands.hpp"
#include "deck/DeckReader.hpp"
#include "figures/ReportCommand.hpp"
#include "whirl/core/Error.hpp"
#include "whirl/plugin/Registry.hpp"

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
    "       whirl convert DECK [-o MODEL.toml]    (writes MODEL.toml and MODEL.ini)\n"
    "       whirl convert MODEL.toml... [-c STUDY.ini] --to deck [-o OUT.deck]\n"
    "       whirl report RESULTS_DIR [-o report.html] [--gnuplot PATH] [--pdf]\n"
    "       whirl plugins [--plugin-dir DIR]...\n"
    "       whirl analyses [NAME] [--plugin-dir DIR]...   (every analysis and its study keys)\n"
    "       whirl --version | --help\n";

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

void loadPlugins(Registry& registry, const std::vector<std::string>& dirs) { loadRegistry(registry, dirs); }

int run(const std::vector<std::string>& args, std::ostream& out) {
  po::options_description opts("whirl run");
  opts.add_options()
      ("model", po::value<std::string>(), "model file (TOML)")
      ("study,c", po::value<std::string>(), "study file (INI)")
      ("set", po::value<std::vector<std::string>>()->composing(), "override section.key=value")
      ("output,o", po::value<std::string>()->default_value("whirl-out"), "output folder")
      ("units", po::value<std::string>(), "report units: us or si")
      ("plugin-dir", po::value<std::vector<std::string>>()->composing(), "extra plugin folder")
      ("layout", po::value<std::string>()->default_value("whirl"), "printout: whirl or report")
      ("figures", po::bool_switch(), "draw the figures into DIR/figures (gnuplot)")
      ("report", po::bool_switch(), "write DIR/report.html (with the figures)")
      ("gnuplot", po::value<std::string>()->default_value("gnuplot"), "gnuplot executable");
  po::positional_options_description pos;
  pos.add("model", 1);
  po::variables_map vm;
  try {
    po::store(po::command_line_parser(args).options(opts).positional(pos).run(), vm);
    po::notify(vm);
  } catch (const po::error& e) {
    throw UsageError(e.what());
  }
  if (!vm.count("model")) throw UsageError("whirl run needs a model file");
  Registry registry;  // first: owns the plugin libraries, destroyed last
  loadPlugins(registry, vm.count("plugin-dir") ? vm["plugin-dir"].as<std::vector<std::string>>()
                                               : std::vector<std::string>{});
  RunOptions ro;
  ro.model_path = vm["model"].as<std::string>();
  if (vm.count("study")) ro.study_path = vm["study"].as<std::string>();
  if (vm.count("set")) ro.overrides = vm["set"].as<std::vector<std::string>>();
  ro.output_dir = vm["output"].as<std::string>();
  if (vm.count("units")) {
    ro.output_units = vm["units"].as<std::string>();
    Units::parse(ro.output_units);
  }
  const std::string layout = vm["layout"].as<std::string>();
  const bool deck_input = deck::looksLikeDeck(ro.model_path);
  if (deck_input || deck::isReportLayout(layout)) deck::runLegacy(registry, ro, deck_input, layout, out);
  else runStudy(registry, ro, out);
  if (!vm["figures"].as<bool>() && !vm["report"].as<bool>()) return 0;
  ReportRequest rq{ro.output_dir, vm["report"].as<bool>() ? ro.output_dir + "/report.html" : "", {}};
  rq.gnuplot.executable = vm["gnuplot"].as<std::string>();
  return drawResults(rq, out, std::cerr);
}

int plugins(const std::vector<std::string>& args, std::ostream& out) {
  po::options_description opts("whirl plugins");
  opts.add_options()("plugin-dir", po::value<std::vector<std::string>>()->composing(), "extra plugin folder");
  po::variables_map vm;
  try {
    po::store(po::command_line_parser(args).options(opts).run(), vm);
    po::notify(vm);
  } catch (const po::error& e) {
    throw UsageError(e.what());
  }
  Registry registry;
  loadPlugins(registry, vm.count("plugin-dir") ? vm["plugin-dir"].as<std::vector<std::string>>()
                                               : std::vector<std::string>{});
  listPlugins(registry, out);
  return 0;
}

int analyses(const std::vector<std::string>& args, std::ostream& out) {
  po::options_description opts("whirl analyses");
  opts.add_options()("name", po::value<std::string>(), "one analysis")(
      "plugin-dir", po::value<std::vector<std::string>>()->composing(), "extra plugin folder");
  po::positional_options_description pos;
  pos.add("name", 1);
  po::variables_map vm;
  try {
    po::store(po::command_line_parser(args).options(opts).positional(pos).run(), vm);
    po::notify(vm);
  } catch (const po::error& e) {
    throw UsageError(e.what());
  }
  Registry registry;
  loadPlugins(registry, vm.count("plugin-dir") ? vm["plugin-dir"].as<std::vector<std::string>>()
                                               : std::vector<std::string>{});
  listAnalyses(registry, out, vm.count("name") ? vm["name"].as<std::string>() : "");
  return 0;
}

}  // namespace

int runCommandLine(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  try {
    if (args.empty()) throw UsageError("no command given");
    const std::string cmd = args.front();
    const std::vector<std::string> rest(args.begin() + 1, args.end());
    if (cmd == "--help" || cmd == "-h" || cmd == "help") {
      out << kUsage;
      return 0;
    }
    if (cmd == "--version") {
      out << "whirl " << WHIRL_VERSION << " (kernel ABI " << kKernelAbiVersion << ")\n";
      return 0;
    }
    if (cmd == "run") return run(rest, out);
    if (cmd == "plugins") return plugins(rest, out);
    if (cmd == "analyses") return analyses(rest, out);
    if (cmd == "compare") return compareCommand(rest, out, loadPlugins);
    if (cmd == "convert") {
      Registry registry;
      loadPlugins(registry, {});
      return deck::convertCommand(rest, registry, out);
    }
    if (cmd == "report") return reportCommand(rest, out, err);
    throw UsageError("unknown command '" + cmd + "'; valid: run, compare, convert, plugins, analyses, report");
  } catch (const UsageError& e) {
    err << "whirl: " << e.what() << "\n" << kUsage;
    return 2;
  } catch (const Error& e) {
    err << "whirl: error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    err << "whirl: error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace whirl::app
