// folar reproduce: the thesis's study into a report (examples/reproduce/).
#include <iostream>

#include "cli_util.h"
#include "commands.h"
#include "data_files.h"
#include "errors.h"
#include "parallel.h"

namespace folar::cli {

namespace {
std::string searchedData() {
  std::string list;
  for (const std::string& d : dataDirectories()) list += (list.empty() ? "" : ", ") + d;
  return list.empty() ? "no data folder exists" : list;
}
}  // namespace

ReproduceCommand::ReproduceCommand() {
  study.out = "folar-report";
  study.scenesDir = findDataFile("scenes");
  study.tablesDir = defaultCacheDir();
  study.plotScript = findDataFile("plot_study.py");
  if (study.plotScript.empty()) study.plotScript = findDataFile("reproduce/plot_study.py");
}

CLI::App* ReproduceCommand::add(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "reproduce", "The thesis's study: its claims against both methods, report.md and report.html");
  cmd->add_option("--out", study.out, "Report folder")->capture_default_str();
  cmd->add_option("--scenes", study.scenesDir, "Folder of the thesis's scene files")->capture_default_str();
  plotScriptOption = cmd->add_option("--plot-script", study.plotScript,
                                     "Chart script (python3 + matplotlib); \"\" for no charts")
                         ->capture_default_str();
  cmd->add_option("--tables-dir", study.tablesDir, "Lookup-table cache folder")->capture_default_str();
  cmd->add_option("--size", study.size, "Render width and height")
      ->check(CLI::Range(8, 4096))
      ->capture_default_str();
  cmd->add_option("--budget", study.budgetSeconds, "Seconds for the timing sweeps")
      ->check(finiteIn(0, 36000))
      ->capture_default_str();
  cmd->add_option("--converged-step", study.convergedStep, "Step of the converged ray-march")
      ->check(finiteIn(1e-4, 0.01))
      ->capture_default_str();
  cmd->add_option("--map-directions", study.mapDirections, "Failure map: view directions")
      ->check(CLI::Range(0, 100000))
      ->capture_default_str();
  cmd->add_option("--timing-frames", study.timingFrames, "Frames per timing (median, min, max)")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_option("--map-size", study.mapSize, "Failure map: image size")
      ->check(CLI::Range(4, 1024))
      ->capture_default_str();
  cmd->add_flag("--full", study.full, "The thesis's sizes (512^2 renders, sweeps to 3000^2; longer)");
  cmd->add_option("--raymap-res", study.tables.raymap, "Ray-mapped texture resolution")
      ->check(rangeOf(limits::kRaymapResolution))
      ->capture_default_str();
  cmd->add_option("--lsm-res", study.tables.lsm, "LSM resolution")
      ->check(rangeOf(limits::kLsmResolution))
      ->capture_default_str();
  cmd->add_option("--ilsm-res", study.tables.ilsm, "ILSM resolution")
      ->check(rangeOf(limits::kIlsmResolution))
      ->capture_default_str();
  addThreadsOption(*cmd, threads);
  addCommonOptions(*cmd, common, true);
  return cmd;
}

int ReproduceCommand::run() {
  study.threads = resolveThreads(threads);
  common.applyIsa();
  if (study.scenesDir.empty())
    throw InputError("the thesis's scene files were not found (searched " + searchedData() +
                     "); give --scenes DIR");
  if (study.plotScript.empty() && plotScriptOption->count() == 0)
    throw InputError("the report's chart script plot_study.py was not found (searched " + searchedData() +
                     "); give --plot-script FILE, or --plot-script \"\" for a report without charts");
  checkTableFolder(study.tablesDir, "--tables-dir");
  runStudy(study, common.info());
  return 0;
}

}  // namespace folar::cli
