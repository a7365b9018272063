// The design targets of FOLAR's plus variant (docs/method.md section 8) against its thesis
// variant, evaluated from a run's numbers: SSE(L) and SSE(ln L) against the converged march at
// most half the thesis variant's on Groups 1 and 3, no higher on Group 2, and the failure map's
// median and 90th-percentile SSE(L) over the view directions at most half. Pure functions of the
// numbers (no rendering), so that a test can give them numbers that meet the targets and numbers
// that miss them; plus_targets_section.cpp feeds them the study's measurements.
#pragma once

#include <cmath>
#include <string>
#include <vector>

namespace folar::study {

// One target: the plus variant's measure at most `bound` times the thesis variant's.
struct Target {
  std::string measure;  // what is compared, e.g. "Group 1 SSE(L)"
  double thesis = NAN, plus = NAN;
  double bound = 1;  // met when plus <= bound * thesis
  // The converged march's own SSE of the same measure against a march at half its step (the
  // groups' targets; NaN where not measured): a difference between the variants below it is not
  // resolved by the reference.
  double referenceError = NAN;
};

// Whether the reference resolves which variant is closer. The normalised SSE is the squared
// distance between unit vectors, so by the triangle inequality a variant's distance to an exact
// reference differs from its distance to this one by at most sqrt(referenceError): the order is
// "resolved" when |sqrt(plus) - sqrt(thesis)| > 2 sqrt(referenceError), else "not resolved"; ""
// when a number is not finite. (referenceError itself is measured against half the step, not an
// exact march.)
std::string resolution(const Target& t);

// Met when both numbers are finite and plus <= bound * thesis; an undefined measure is not met.
bool targetMet(const Target& t);

// plus / thesis; NaN when either is not finite or thesis is 0 (then +inf when plus > 0, 1 when plus is 0).
double targetRatio(const Target& t);

// How plus compares with thesis: "lower", "higher", "equal", or "undefined" when either is not finite.
const char* comparedWord(double thesis, double plus);

// The criterion in words: "at most half the thesis variant's" for bound 0.5, "no higher than the
// thesis variant's" for 1, else "at most B times the thesis variant's".
std::string criterionWords(double bound);

// What the targets read: groups 1, 2, 3 (index 0-2) at sigma 1 against the converged march, and
// the view map's statistics of SSE(L) against the converged march.
struct PlusMeasurements {
  double thesisL[3] = {NAN, NAN, NAN}, plusL[3] = {NAN, NAN, NAN};
  double thesisLnL[3] = {NAN, NAN, NAN}, plusLnL[3] = {NAN, NAN, NAN};
  double thesisMapMedianL = NAN, plusMapMedianL = NAN, thesisMapP90L = NAN, plusMapP90L = NAN;
  double referenceL[3] = {NAN, NAN, NAN}, referenceLnL[3] = {NAN, NAN, NAN};  // see Target::referenceError
};

// The plus variant's eight targets, in order: Group 1 SSE(L), SSE(ln L); Group 2 SSE(L), SSE(ln L)
// (bound 1); Group 3 SSE(L), SSE(ln L); the view map's median and 90th-percentile SSE(L) (bound 0.5
// unless said).
std::vector<Target> plusTargets(const PlusMeasurements& m);

// Whether every target is met.
bool allTargetsMet(const std::vector<Target>& targets);

// The verdict line: met or not met, its criterion (every target) and the measured counts and
// ratios; a missed target is named with its numbers and, where the reference's own error is known,
// whether the reference resolves the difference.
std::string plusVerdict(const std::vector<Target>& targets);

}  // namespace folar::study
