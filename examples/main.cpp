// folar: command-line front end. Each subcommand (cli/commands.h) parses and validates its
// flags, then calls the libraries; nothing here computes anything the libraries do not.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <string>

#include "commands.h"
#include "isa.h"
#include "printable.h"
#include "version.h"

int main(int argc, char** argv) {
  // Line-buffered standard output: a log redirected to a file holds every finished line even when
  // the run is interrupted (Ctrl-C) or killed.
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  CLI::App app{"folar: reference implementation of FOLAR (foggy-laser rendering on billboard particles)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", [] {
    std::string sets;
    for (folar::Isa isa : folar::supportedIsas())
      sets += std::string(sets.empty() ? "" : ", ") + folar::isaName(isa);
    return std::string("folar ") + folar::kFolarVersion + " (" + folar::kFolarCommit +
           ")\ninstruction sets: " + sets + " (auto: " + folar::isaName(folar::bestIsa()) + ")";
  });
  folar::cli::DensitySliceCommand slice;
  folar::cli::PrecomputeCommand precompute;
  folar::cli::RenderCommand render;
  folar::cli::CompareCommand compare;
  folar::cli::ReproduceCommand reproduce;
  folar::cli::LutInfoCommand lutInfo;
  folar::cli::GoldenCommand golden;
  CLI::App* sliceCmd = slice.add(app);
  CLI::App* precomputeCmd = precompute.add(app);
  CLI::App* renderCmd = render.add(app);
  CLI::App* compareCmd = compare.add(app);
  CLI::App* reproduceCmd = reproduce.add(app);
  CLI::App* lutInfoCmd = lutInfo.add(app);
  CLI::App* goldenCmd = golden.add(app);
  // A mistyped command gets the list of commands, not CLI11's "argument was not expected".
  if (argc > 1 && argv[1][0] != '-') {
    bool known = false;
    std::string names;
    for (const CLI::App* sub : app.get_subcommands({})) {
      known = known || sub->get_name() == argv[1];
      names += (names.empty() ? "" : ", ") + sub->get_name();
    }
    if (!known) {
      std::fprintf(stderr, "folar: unknown command '%s'; the commands are %s (folar COMMAND --help)\n",
                   argv[1], names.c_str());
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    if (*sliceCmd) return slice.run();
    if (*precomputeCmd) return precompute.run();
    if (*lutInfoCmd) return lutInfo.run();
    if (*renderCmd) return render.run();
    if (*compareCmd) return compare.run();
    if (*reproduceCmd) return reproduce.run();
    if (*goldenCmd) return golden.run();
  } catch (const std::exception& e) {
    // Messages quote files, headers and flags: escaped and cut (core/printable.h) before printing.
    std::fprintf(stderr, "folar: error: %s\n",
                 folar::printable(e.what(), folar::kMessageBytes, true).c_str());
    return 1;
  }
  return 0;
}
