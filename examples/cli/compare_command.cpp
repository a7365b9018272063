// folar compare: OpenEXR images against a reference, with the thesis's normalised SSE
// (docs/method.md section 6) and OpenImageIO idiff's pass / warn / fail tiers, per channel; or a
// port's images against a golden set's manifest (--manifest).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_util.h"
#include "commands.h"
#include "errors.h"
#include "golden_set.h"
#include "image_compare.h"
#include "image_preview.h"
#include "output_files.h"
#include "port_tier.h"

namespace folar::cli {

namespace {

using nlohmann::json;

// A threshold flag's items: "0.004" (every channel) or "G=0.5" (one channel).
std::string checkThresholdItem(std::string& item) {
  const size_t eq = item.find('=');
  const std::string number = eq == std::string::npos ? item : item.substr(eq + 1);
  if (eq == 0 || (eq != std::string::npos && number.empty()))
    return "'" + item + "' is not NUMBER or CHANNEL=NUMBER";
  try {
    size_t used = 0;
    const double v = std::stod(number, &used);
    if (used != number.size() || !std::isfinite(v) || v < 0)
      return "'" + item + "': the threshold must be a finite number >= 0";
  } catch (...) {
    return "'" + item + "' is not NUMBER or CHANNEL=NUMBER";
  }
  return {};
}

void applyThreshold(const std::vector<std::string>& items, double ChannelThresholds::*field, Tolerance& tol) {
  for (const std::string& item : items) {
    const size_t eq = item.find('=');
    if (eq == std::string::npos) {
      tol.all.*field = std::stod(item);
      for (auto& [name, t] : tol.byChannel) t.*field = std::stod(item);
      continue;
    }
    const std::string channel = item.substr(0, eq);
    auto it = std::find_if(tol.byChannel.begin(), tol.byChannel.end(),
                           [&](const auto& kv) { return kv.first == channel; });
    if (it == tol.byChannel.end()) {
      tol.byChannel.emplace_back(channel, tol.all);
      it = tol.byChannel.end() - 1;
    }
    it->second.*field = std::stod(item.substr(eq + 1));
  }
}

// Exit codes: 0 pass, 1 warning, 2 failure, 3 size or channel mismatch, 4 file error.
constexpr int kMismatch = 3, kFileError = 4;

struct Outcome {
  int code = 0;
  json report;
};

// One image against its reference.
Outcome compareOne(const std::string& refPath, const std::string& imgPath, const std::string& channelList,
                   const Tolerance& tol, const CommonOptions& common, bool jsonOut, OutputFiles* outputs,
                   const std::string& diff, const std::string& heatmap) {
  Outcome o;
  o.report = {{"reference", refPath}, {"image", imgPath}};
  auto fail = [&](int code, const std::string& what) {
    (jsonOut ? std::cerr : std::cerr) << "folar compare: " << what << "\n";
    o.code = code;
    o.report["error"] = what;
    o.report["exit"] = code;
    return o;
  };
  ImageF a, b;
  try {
    a = readExr(refPath);
    b = readExr(imgPath);
  } catch (const std::exception& e) {
    return fail(kFileError, std::string("file error: ") + e.what());
  }
  std::vector<std::string> names;
  if (channelList.empty()) {
    names = a.channelNames;
    if (a.channelNames.size() != b.channelNames.size())
      return fail(kMismatch, "channel mismatch: " + std::to_string(a.channelNames.size()) + " and " +
                                 std::to_string(b.channelNames.size()) + " channels");
  } else {
    std::stringstream list(channelList);
    for (std::string item; std::getline(list, item, ',');) names.push_back(item);
  }
  Comparison stats;
  ToleranceResult verdict;
  try {
    stats = compareImages(a, b, names, tol.all.fail);
    verdict = judge(a, b, names, tol);
  } catch (const std::invalid_argument& e) {
    return fail(kMismatch, e.what());
  }
  std::ostream& log = common.info();
  const double pixels = double(a.width) * a.height;
  if (!jsonOut) log << refPath << " vs " << imgPath << ": " << a.width << "x" << a.height << "\n";
  o.report["width"] = a.width, o.report["height"] = a.height;
  json channels = json::array();
  for (size_t k = 0; k < names.size(); ++k) {
    const ChannelComparison& c = stats.channels[k];
    const ChannelVerdict& v = verdict.channels[k];
    const ChannelThresholds& t = tol.of(c.name);
    if (!jsonOut) {
      char line[512];
      std::snprintf(
          line, sizeof line,
          "  %-3s SSE %s (over %lld px)  RMSE %.6g  PSNR %.2f dB  mean abs %.6g  max abs %.6g at (%d, %d)  "
          "mean rel %.6g  SSIM %.5f  failing %lld (%.3f%%) warning %lld (%.3f%%)  %s\n",
          c.name.c_str(),
          c.sse.defined ? std::to_string(c.sse.value).c_str() : "undefined (constant channel)",
          static_cast<long long>(c.sse.count), c.rmse, c.psnr, c.meanAbs, c.maxAbs, c.maxX, c.maxY,
          c.meanRelative, c.ssim, static_cast<long long>(v.failing), 100.0 * v.failing / pixels,
          static_cast<long long>(v.warning), 100.0 * v.warning / pixels, verdictName(v.verdict));
      log << line;
      if (v.nonFinite)
        log << "  " << c.name << ": " << v.nonFinite
            << " value(s) not allowed to be non-finite (first: " << v.firstNonFinite << ")\n";
    }
    json cj = {{"name", c.name},
               {"sse", c.sse.defined ? json(c.sse.value) : json(nullptr)},
               {"ssePixels", c.sse.count},
               {"rmse", c.rmse},
               {"meanAbs", c.meanAbs},
               {"maxAbs", c.maxAbs},
               {"maxPixel", {c.maxX, c.maxY}},
               {"meanRelative", c.meanRelative},
               {"ssim", c.ssim},
               {"failing", v.failing},
               {"warning", v.warning},
               {"nonFinite", v.nonFinite},
               {"thresholds",
                {{"fail", t.fail},
                 {"failRelative", t.failRelative},
                 {"warn", t.warn},
                 {"warnRelative", t.warnRelative}}},
               {"verdict", verdictName(v.verdict)}};
    if (std::isfinite(t.hardFail)) cj["thresholds"]["hardFail"] = t.hardFail;
    if (v.nonFinite) cj["firstNonFinite"] = v.firstNonFinite;
    channels.push_back(cj);
  }
  o.report["channels"] = channels;
  if (outputs && (!diff.empty() || !heatmap.empty())) {
    try {
      ImageF d;
      const std::vector<unsigned char> heat = differenceHeatmap(a, b, names, &d);
      if (!diff.empty()) outputs->writeExr(diff, d, {{"folar.kind", "compare-diff"}});
      if (!heatmap.empty()) outputs->writePng(heatmap, a.width, a.height, 3, heat);
      outputs->commit();
    } catch (const std::exception& e) {
      return fail(kFileError, std::string("file error: ") + e.what());
    }
  }
  o.code = static_cast<int>(verdict.verdict);
  o.report["result"] = verdictName(verdict.verdict);
  o.report["exit"] = o.code;
  if (!jsonOut) log << verdictName(verdict.verdict) << "\n";
  return o;
}

// The tolerance of a manifest's "tiers" entry: {"fail": ..., "failpercent": ..., "channels": {"G": {...}}}.
Tolerance toleranceFrom(const json& tier) {
  Tolerance t;
  auto fill = [](const json& j, ChannelThresholds& c) {
    if (j.contains("fail")) c.fail = j["fail"];
    if (j.contains("failrelative")) c.failRelative = j["failrelative"];
    if (j.contains("warn")) c.warn = j["warn"];
    if (j.contains("warnrelative")) c.warnRelative = j["warnrelative"];
    if (j.contains("hardfail")) c.hardFail = j["hardfail"];
    if (j.contains("hardwarn")) c.hardWarn = j["hardwarn"];
  };
  fill(tier, t.all);
  if (tier.contains("failpercent")) t.failPercent = tier["failpercent"];
  if (tier.contains("warnpercent")) t.warnPercent = tier["warnpercent"];
  if (tier.contains("allowfailures")) t.allowFailures = tier["allowfailures"];
  if (tier.contains("channels"))
    for (auto it = tier["channels"].begin(); it != tier["channels"].end(); ++it) {
      ChannelThresholds c = t.all;
      fill(it.value(), c);
      t.byChannel.emplace_back(it.key(), c);
    }
  return t;
}

// What a channel of a golden image holds, for the messages.
const char* channelMeaning(const std::string& channel, bool raw) {
  if (channel == "R") return raw ? "tau" : "red";
  if (channel == "G") return raw ? "L" : "green";
  if (channel == "B") return raw ? "ln L" : "blue";
  if (channel == "A") return "alpha";
  return "";
}

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// One port image against its golden image and per-pixel ranges (the "ranges" kind of tier).
Outcome judgeOne(const std::string& goldenPath, const std::string& rangesPath, const std::string& imgPath,
                 const json& tier, bool raw, const CommonOptions& common, bool jsonOut) {
  Outcome o;
  o.report = {{"reference", goldenPath}, {"ranges", rangesPath}, {"image", imgPath}};
  auto fail = [&](int code, const std::string& what) {
    std::cerr << "folar compare: " << what << "\n";
    o.code = code;
    o.report["error"] = what;
    o.report["exit"] = code;
    return o;
  };
  ImageF golden, ranges, port;
  try {
    golden = readExr(goldenPath);
    ranges = readExr(rangesPath);
    port = readExr(imgPath);
  } catch (const std::exception& e) {
    return fail(kFileError, std::string("file error: ") + e.what());
  }
  PortTierMargins margins;
  margins.rangeMargin = tier.value("rangeMargin", 0.0);
  margins.relative = tier.value("relative", 0.0);
  margins.absolute = tier.value("absolute", 0.0);
  margins.allowedPixels = tier.value("allowedPixels", int64_t(0));
  TierResult r;
  try {
    r = judgePort(golden, unpackRanges(ranges, golden.channelNames), port, margins, raw);
  } catch (const std::invalid_argument& e) {
    return fail(kMismatch, e.what());
  }
  std::ostream& log = common.info();
  if (!jsonOut)
    log << goldenPath << " vs " << imgPath << ": " << golden.width << "x" << golden.height
        << ", port tier: each pixel within the range of the reference's fragments moved up to "
        << fmt(tier.value("jitter", 0.0)) << " pixel, give or take " << fmt(margins.rangeMargin)
        << " of the range + " << fmt(margins.relative) << " of the value + " << fmt(margins.absolute)
        << " of the channel's peak\n";
  json channels = json::array();
  for (const TierChannel& c : r.channels) {
    if (!jsonOut) {
      char line[256];
      std::snprintf(line, sizeof line, "  %-2s %-6s failing %lld (%.3f%%)  worst %.3g of the margin%s  %s\n",
                    c.name.c_str(), channelMeaning(c.name, raw), static_cast<long long>(c.failing),
                    100.0 * c.failing / r.pixels, c.worstScore,
                    c.nonFinite ? (", " + std::to_string(c.nonFinite) + " non-finite").c_str() : "",
                    c.pass ? "PASS" : "FAILURE");
      log << line;
    }
    channels.push_back({{"name", c.name},
                        {"failing", c.failing},
                        {"nonFinite", c.nonFinite},
                        {"worstScore", std::isfinite(c.worstScore) ? json(c.worstScore) : json("inf")},
                        {"verdict", c.pass ? "PASS" : "FAILURE"}});
  }
  json worst = json::array();
  if (!jsonOut && !r.worst.empty())
    log << "  worst pixels (golden, its range, what is allowed, the port's):\n";
  for (const TierPixel& p : r.worst) {
    const double rel = p.golden != 0 ? (double(p.port) - p.golden) / std::fabs(double(p.golden)) : 0.0;
    if (!jsonOut)
      log << "    (" << p.x << ", " << p.y << ") " << p.channel << " (" << channelMeaning(p.channel, raw)
          << "): golden " << fmt(p.golden) << ", range [" << fmt(p.lo) << ", " << fmt(p.hi) << "], allowed ["
          << fmt(p.allowedLo) << ", " << fmt(p.allowedHi) << "], port " << fmt(p.port)
          << (p.golden != 0 && std::isfinite(rel) ? " (" + fmt(100 * rel) + "% of the golden)" : "") << "\n";
    worst.push_back({{"x", p.x},
                     {"y", p.y},
                     {"channel", p.channel},
                     {"golden", p.golden},
                     {"lo", p.lo},
                     {"hi", p.hi},
                     {"port", std::isfinite(p.port) ? json(p.port) : json(fmt(p.port))},
                     {"score", std::isfinite(p.score) ? json(p.score) : json("inf")}});
  }
  if (!jsonOut && !r.stage.empty()) log << "  where to look: " << r.stage << "\n";
  o.report["width"] = golden.width, o.report["height"] = golden.height;
  o.report["channels"] = channels;
  o.report["worstPixels"] = worst;
  if (!r.stage.empty()) o.report["stage"] = r.stage;
  o.code = r.pass ? 0 : 2;
  o.report["result"] = r.pass ? "PASS" : "FAILURE";
  o.report["exit"] = o.code;
  if (!jsonOut) log << (r.pass ? "PASS" : "FAILURE") << "\n";
  return o;
}

}  // namespace

CLI::App* CompareCommand::add(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("compare",
                                     "Compare OpenEXR images with idiff's tiers (exit 0 pass, 1 warning, 2 "
                                     "failure, 3 mismatch, 4 file error)");
  cmd->add_option("IMAGES", images, "REFERENCE IMAGE, or with --manifest the images to check")->required();
  cmd->add_option("--channels", channels, "Comma-separated channels (default: all)");
  cmd->add_option("--manifest", manifest,
                  "A golden set's manifest.json: check each IMAGE against its golden file");
  cmd->add_option("--tier", tier, "With --manifest: the manifest's tolerance tier")->capture_default_str();
  cmd->add_option("--tables-dir", tablesDir,
                  "With --manifest: the folder of the tables the port rendered with, checked against the "
                  "manifest's data checksums (a set that ships its tables is checked without it)");
  const CLI::Validator item(checkThresholdItem, "NUMBER or CHANNEL=NUMBER");
  const char* perChannel = " (NUMBER, or CHANNEL=NUMBER for one channel; comma-separated)";
  cmd->add_option("--fail", fail,
                  std::string("Absolute difference over which a pixel fails (default 1e-6)") + perChannel)
      ->delimiter(',')
      ->check(item);
  cmd->add_option(
         "--failrelative", failRelative,
         std::string("Relative difference a failing pixel must also exceed (default 0)") + perChannel)
      ->delimiter(',')
      ->check(item);
  cmd->add_option("--warn", warn,
                  std::string("Absolute difference over which a pixel warns (default 1e-6)") + perChannel)
      ->delimiter(',')
      ->check(item);
  cmd->add_option(
         "--warnrelative", warnRelative,
         std::string("Relative difference a warning pixel must also exceed (default 0)") + perChannel)
      ->delimiter(',')
      ->check(item);
  cmd->add_option("--hardfail", hardFail,
                  std::string("Fail if any pixel differs by more (default inf)") + perChannel)
      ->delimiter(',')
      ->check(item);
  cmd->add_option("--hardwarn", hardWarn,
                  std::string("Warn if any pixel differs by more (default inf)") + perChannel)
      ->delimiter(',')
      ->check(item);
  cmd->add_option("--failpercent", failPercent, "Percent of pixels that may fail")
      ->check(finiteIn(0, 100))
      ->capture_default_str();
  cmd->add_option("--warnpercent", warnPercent, "Percent of pixels that may warn")
      ->check(finiteIn(0, 100))
      ->capture_default_str();
  cmd->add_option("--allowfailures", allowFailures, "Number of pixels that may fail by any amount")
      ->check(CLI::Range(int64_t(0), int64_t(1) << 40))
      ->capture_default_str();
  cmd->add_flag("--json", json, "Print the result as JSON on stdout instead of text");
  cmd->add_option("--diff", diff, "Write |A - B| per channel as OpenEXR");
  cmd->add_option("--heatmap", heatmap, "Write a PNG heat map of the largest difference");
  cmd->add_option("--preview", preview,
                  "The PNG written with the (last) IMAGE: refused (exit 4) unless both carry one render id");
  addCommonOptions(*cmd, common, false);
  return cmd;
}

int CompareCommand::run() const {
  Tolerance tol;
  applyThreshold(fail, &ChannelThresholds::fail, tol);
  applyThreshold(failRelative, &ChannelThresholds::failRelative, tol);
  applyThreshold(warn, &ChannelThresholds::warn, tol);
  applyThreshold(warnRelative, &ChannelThresholds::warnRelative, tol);
  applyThreshold(hardFail, &ChannelThresholds::hardFail, tol);
  applyThreshold(hardWarn, &ChannelThresholds::hardWarn, tol);
  tol.failPercent = failPercent, tol.warnPercent = warnPercent, tol.allowFailures = allowFailures;
  nlohmann::json out;
  int code = 0;
  // The image and its preview were renamed into place one by one: refused unless one render's.
  try {
    if (!preview.empty()) requireOneRender({images.back(), preview});
  } catch (const std::exception& e) {
    std::cerr << "folar compare: file error: " << e.what() << "\n";
    return kFileError;
  }
  if (manifest.empty()) {
    if (images.size() != 2) {
      std::cerr << "folar compare: give REFERENCE IMAGE (two images), or --manifest MANIFEST IMAGE...\n";
      return kMismatch;
    }
    // Outputs are checked against both inputs and each other before anything is read.
    OutputFiles outputs({images[0], images[1]});
    try {
      if (!diff.empty()) {
        requireExtension("--diff", diff, ".exr");
        outputs.claim("--diff", diff);
      }
      if (!heatmap.empty()) {
        requireExtension("--heatmap", heatmap, ".png");
        outputs.claim("--heatmap", heatmap);
      }
    } catch (const std::exception& e) {
      std::cerr << "folar compare: file error: " << e.what() << "\n";
      return kFileError;
    }
    const Outcome o = compareOne(images[0], images[1], channels, tol, common, json, &outputs, diff, heatmap);
    out = o.report;
    code = o.code;
  } else {
    if (!diff.empty() || !heatmap.empty()) {
      std::cerr << "folar compare: --diff and --heatmap compare two images; not with --manifest\n";
      return kMismatch;
    }
    GoldenManifest m;
    try {
      m = readManifest(manifest);
      if (!m.json.contains("tiers") || !m.json["tiers"].contains(tier))
        throw InputError(manifest + ": it has no tolerance tier \"" + tier + "\"");
    } catch (const std::exception& e) {
      std::cerr << "folar compare: file error: " << e.what() << "\n";
      return kFileError;
    }
    const nlohmann::json& tierJson = m.json["tiers"][tier];
    const Tolerance manifestTol = toleranceFrom(tierJson);
    std::map<std::string, bool> rawPassed, realisticPassed;
    SetVerifier verifier(m);
    out = {{"manifest", manifest}, {"tier", tier}, {"images", nlohmann::json::array()}};
    for (const std::string& image : images) {
      const std::string name = std::filesystem::path(image).filename().string();
      const nlohmann::json* entry = m.imageNamed(name);
      if (!entry) {
        std::cerr << "folar compare: " << image << ": no golden image called " << name << " in " << manifest
                  << "\n";
        out["images"].push_back({{"image", image}, {"error", "not in the manifest"}, {"exit", kMismatch}});
        code = std::max(code, kMismatch);
        continue;
      }
      // Every golden file this image is judged by, checked against the manifest first.
      const bool byRanges = tierJson.value("kind", "") == "ranges";
      std::string golden, ranges;
      try {
        golden = verifier.verified(entry->value("path", ""));
        if (byRanges) {
          if (!entry->contains("ranges"))
            throw InputError(manifest + ": " + entry->value("path", "") + " has no ranges for the tier");
          ranges = verifier.verified((*entry)["ranges"].get<std::string>());
        }
        if (entry->contains("tables"))
          for (const auto& t : (*entry)["tables"]) {
            const std::string table = t.get<std::string>();
            if (m.files.count("tables/" + table))
              verifier.verified("tables/" + table);
            else if (!tablesDir.empty() && !verifier.verifyTableIn(tablesDir, table))
              throw InputError(tablesDir + ": it has no " + table +
                               " (--tables-dir: the tables the port used)");
          }
      } catch (const std::exception& e) {
        std::cerr << "folar compare: file error: " << e.what() << "\n";
        out["images"].push_back({{"image", image}, {"error", e.what()}, {"exit", kFileError}});
        code = std::max(code, kFileError);
        continue;
      }
      const bool raw = entry->value("coloring", "raw") == "raw";
      const Outcome o = byRanges
                            ? judgeOne(golden, ranges, image, tierJson, raw, common, json)
                            : compareOne(golden, image, channels, manifestTol, common, json, nullptr, {}, {});
      out["images"].push_back(o.report);
      code = std::max(code, o.code);
      if (entry->value("method", "") == "folar")
        (raw ? rawPassed : realisticPassed)[(*entry)["scene"]] = o.code == 0;
    }
    // A scene whose raw image passes and whose realistic image fails: the coloring is where to look.
    for (const auto& [scene, passed] : realisticPassed)
      if (!passed && rawPassed.count(scene) && rawPassed[scene] && !json)
        common.info() << scene
                      << ": the raw image passes and the realistic one fails: look at step 11's "
                         "coloring (docs/method.md section 4) and the blend order, not at tau and L\n";
    out["exit"] = code;
  }
  if (json) std::cout << out.dump(2) << "\n";
  return code;
}

}  // namespace folar::cli
