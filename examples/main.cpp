// folar: command-line front end. Each subcommand (cli/commands.h) parses and validates its
// flags, then calls the libraries; nothing here computes anything the libraries do not.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>

#include "commands.h"

int main(int argc, char** argv) {
  CLI::App app{"folar: reference implementation of FOLAR (foggy-laser rendering on billboard particles)"};
  app.require_subcommand(1);
  folar::cli::DensitySliceCommand slice;
  folar::cli::PrecomputeCommand precompute;
  folar::cli::RenderCommand render;
  folar::cli::CompareCommand compare;
  folar::cli::ReproduceCommand reproduce;
  folar::cli::LutInfoCommand lutInfo;
  CLI::App* sliceCmd = slice.add(app);
  CLI::App* precomputeCmd = precompute.add(app);
  CLI::App* renderCmd = render.add(app);
  CLI::App* compareCmd = compare.add(app);
  CLI::App* reproduceCmd = reproduce.add(app);
  CLI::App* lutInfoCmd = lutInfo.add(app);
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
  } catch (const std::exception& e) {
    std::fprintf(stderr, "folar: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
