#include "plus_targets.h"

#include <algorithm>
#include <limits>

#include "study_util.h"

namespace folar::study {

bool targetMet(const Target& t) {
  return std::isfinite(t.thesis) && std::isfinite(t.plus) && t.plus <= t.bound * t.thesis;
}

double targetRatio(const Target& t) {
  if (!std::isfinite(t.thesis) || !std::isfinite(t.plus)) return NAN;
  if (t.thesis == 0) return t.plus == 0 ? 1.0 : std::numeric_limits<double>::infinity();
  return t.plus / t.thesis;
}

const char* comparedWord(double thesis, double plus) {
  if (!std::isfinite(thesis) || !std::isfinite(plus)) return "undefined";
  return plus < thesis ? "lower" : plus > thesis ? "higher" : "equal";
}

std::string criterionWords(double bound) {
  if (bound == 0.5) return "at most half the thesis variant's";
  if (bound == 1) return "no higher than the thesis variant's";
  return "at most " + fmt(bound, "%g") + " times the thesis variant's";
}

std::vector<Target> plusTargets(const PlusMeasurements& m) {
  std::vector<Target> t;
  for (int g = 0; g < 3; ++g) {
    const double bound = g == 1 ? 1.0 : 0.5;  // Group 2: no worse; Groups 1 and 3: halved
    const std::string group = "Group " + std::to_string(g + 1);
    t.push_back({group + " SSE(L)", m.thesisL[g], m.plusL[g], bound, m.referenceL[g]});
    t.push_back({group + " SSE(ln L)", m.thesisLnL[g], m.plusLnL[g], bound, m.referenceLnL[g]});
  }
  t.push_back({"failure map median SSE(L)", m.thesisMapMedianL, m.plusMapMedianL, 0.5});
  t.push_back({"failure map 90th-percentile SSE(L)", m.thesisMapP90L, m.plusMapP90L, 0.5});
  return t;
}

std::string resolution(const Target& t) {
  if (!std::isfinite(t.thesis) || !std::isfinite(t.plus) || !std::isfinite(t.referenceError)) return "";
  if (t.thesis < 0 || t.plus < 0 || t.referenceError < 0) return "";
  return std::fabs(std::sqrt(t.plus) - std::sqrt(t.thesis)) > 2 * std::sqrt(t.referenceError)
             ? "resolved"
             : "not resolved";
}

bool allTargetsMet(const std::vector<Target>& targets) {
  return !targets.empty() &&
         std::all_of(targets.begin(), targets.end(), [](const Target& t) { return targetMet(t); });
}

std::string plusVerdict(const std::vector<Target>& targets) {
  int met = 0;
  double lo = INFINITY, hi = -INFINITY;
  std::string missed;
  for (const Target& t : targets) {
    const double r = targetRatio(t);
    if (std::isfinite(r)) lo = std::min(lo, r), hi = std::max(hi, r);
    if (targetMet(t)) {
      ++met;
      continue;
    }
    missed += (missed.empty() ? "" : "; ") + t.measure + " (plus " + num(t.plus, "%.4g") + ", thesis " +
              num(t.thesis, "%.4g") +
              (std::isfinite(r) ? ", " + fmt(r, "%.3g") + " times" : std::string(", ratio undefined")) +
              "; criterion: " + criterionWords(t.bound) + ")";
    if (!resolution(t).empty())
      missed += std::string(resolution(t) == "resolved" ? ", resolved" : ", not resolved") +
                " by the reference: |sqrt(plus) - sqrt(thesis)| " +
                num(std::fabs(std::sqrt(t.plus) - std::sqrt(t.thesis)), "%.4g") +
                " against twice the root of the converged march's own " + num(t.referenceError, "%.4g") +
                " (against half its step)";
  }
  const bool all = allTargetsMet(targets);
  std::string out = std::string("**Verdict: the plus variant's targets are ") + (all ? "met" : "not met") +
                    "** (criterion: all " + std::to_string(targets.size()) +
                    " targets met; measured: " + std::to_string(met) + " of " +
                    std::to_string(targets.size()) + " met";
  if (std::isfinite(lo)) out += ", plus / thesis from " + fmt(lo, "%.3g") + " to " + fmt(hi, "%.3g");
  out += ")";
  if (!missed.empty()) out += "; missed: " + missed;
  return out + ".";
}

}  // namespace folar::study
