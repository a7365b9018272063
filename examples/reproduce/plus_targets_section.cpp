// Report section: FOLAR's plus variant (docs/method.md section 8) against its design targets,
// evaluated from this run's numbers (plus_targets.h): the SSE of groups 1-3 at sigma 1 against the
// converged march (section "Normalised SSE") and the failure map's view directions (section "Where
// each method fails"), the plus variant against the thesis variant with its default settings.
#include <sstream>

#include "plus_targets.h"
#include "study_context.h"
#include "study_util.h"

namespace folar::study {

Section plusTargetsSection(StudyContext& c) {
  const Findings& f = c.findings;
  PlusMeasurements m;
  std::string missing;
  for (int g = 0; g < 3; ++g) {
    const std::string name = "group" + std::to_string(g + 1) + "-sigma1";
    if (!f.sseConverged.count(name) || !f.sseConvergedPlus.count(name)) {
      missing += (missing.empty() ? "" : ", ") + name;
      continue;
    }
    m.thesisL[g] = f.sseConverged.at(name)[1], m.thesisLnL[g] = f.sseConverged.at(name)[2];
    m.plusL[g] = f.sseConvergedPlus.at(name)[1], m.plusLnL[g] = f.sseConvergedPlus.at(name)[2];
    if (f.referenceStepOf.count(name))
      m.referenceL[g] = f.referenceStepOf.at(name)[1], m.referenceLnL[g] = f.referenceStepOf.at(name)[2];
  }
  if (f.viewMap.count(kFolarLabel) && f.viewMap.count(kPlusLabel)) {
    const MapSummary &t = f.viewMap.at(kFolarLabel), &p = f.viewMap.at(kPlusLabel);
    m.thesisMapMedianL = t.medianL, m.plusMapMedianL = p.medianL;
    m.thesisMapP90L = t.p90L, m.plusMapP90L = p.p90L;
  }
  const std::vector<Target> targets = plusTargets(m);
  std::ostringstream table, csv;
  table << "| # | target | thesis variant | plus variant | plus / thesis | plus is | criterion | met? | "
           "reference's own | "
           "order resolved? |\n"
           "| ---: | --- | ---: | ---: | ---: | --- | --- | --- | ---: | --- |\n";
  csv << "target,thesis,plus,ratio,bound,met,reference_half_step,resolved\n";
  int k = 0;
  for (const Target& t : targets) {
    const double r = targetRatio(t);
    table << "| " << ++k << " | " << t.measure << " | " << num(t.thesis, "%.4g") << " | "
          << num(t.plus, "%.4g") << " | " << num(r, "%.3g") << " | " << comparedWord(t.thesis, t.plus)
          << " | " << criterionWords(t.bound) << " | " << (targetMet(t) ? "**met**" : "**not met**") << " | "
          << num(t.referenceError, "%.2g") << " | " << (resolution(t).empty() ? "n/a" : resolution(t))
          << " |\n";
    csv << t.measure << "," << num(t.thesis, "%.6g") << "," << num(t.plus, "%.6g") << "," << num(r, "%.6g")
        << "," << fmt(t.bound, "%g") << "," << (targetMet(t) ? 1 : 0) << "," << num(t.referenceError, "%.6g")
        << "," << (resolution(t).empty() ? "n/a" : resolution(t)) << "\n";
  }
  std::ostringstream md;
  md << "## The plus variant against its targets\n\nFOLAR's plus variant (docs/method.md section 8, "
     << "`\"folar\": {\"variant\": \"plus\"}`) against its thesis variant (default settings), both against "
        "the converged "
     << "march (step " << c.options.convergedStep
     << "): SSE(L) and SSE(ln L) of Groups 1 and 3 at most half the thesis "
     << "variant's and of Group 2 no higher (the groups' sigma-1 scenes at " << c.size
     << "^2, section \"Normalised SSE\"); "
     << "the median and 90th-percentile SSE(L) over the failure map's "
     << (f.viewMap.count(kPlusLabel) ? f.viewMap.at(kPlusLabel).cases : 0)
     << " view directions at most half (section \"Where each method fails\"). Every number below is this "
        "run's; "
     << "`plus_targets.csv`. \"Reference's own\": the converged march's SSE of the same measure against a "
        "march at half its step (section \"Limitations\"); SSE is a squared distance between normalised "
        "images, "
        "so each variant's distance to an exact march can differ from its distance to this one by up to the "
        "root of that, and which variant is closer is resolved only where |sqrt(plus) - sqrt(thesis)| "
        "exceeds "
        "twice that root.\n\n"
     << (missing.empty() ? std::string()
                         : "Not measured in this run (missing from the scenes folder): " + missing + ".\n\n")
     << table.str() << "\n"
     << plusVerdict(targets) << "\n";
  return {md.str() + "\n", {{"plus_targets.csv", csv.str()}}, {}};
}

}  // namespace folar::study
