#include "image_compare.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "errors.h"

namespace folar {

NormalisedSse normalisedSse(const std::vector<float>& a, const std::vector<float>& b,
                            const std::vector<uint8_t>& mask) {
  auto use = [&](size_t i) { return mask.empty() || mask[i]; };
  double sumA = 0, sumB = 0;
  int64_t n = 0;
  for (size_t i = 0; i < a.size(); ++i)
    if (use(i)) sumA += a[i], sumB += b[i], ++n;
  if (n == 0) return {false, 0, 0};
  const double meanA = sumA / n, meanB = sumB / n;
  double ssA = 0, ssB = 0;
  for (size_t i = 0; i < a.size(); ++i)
    if (use(i)) ssA += (a[i] - meanA) * (a[i] - meanA), ssB += (b[i] - meanB) * (b[i] - meanB);
  if (!(ssA > 0) || !(ssB > 0)) return {false, 0, n};
  const double na = std::sqrt(ssA), nb = std::sqrt(ssB);
  double sse = 0;
  for (size_t i = 0; i < a.size(); ++i)
    if (use(i)) {
      const double d = (a[i] - meanA) / na - (b[i] - meanB) / nb;
      sse += d * d;
    }
  return {true, sse, n};
}

double blockSsim(const std::vector<float>& a, const std::vector<float>& b, const std::vector<uint8_t>& mask,
                 int width, int height) {
  double lo = INFINITY, hi = -INFINITY;
  for (size_t i = 0; i < a.size(); ++i)
    if (mask.empty() || mask[i]) lo = std::min(lo, double(a[i])), hi = std::max(hi, double(a[i]));
  const double range = hi > lo ? hi - lo : 1.0;
  const double c1 = (0.01 * range) * (0.01 * range), c2 = (0.03 * range) * (0.03 * range);
  double total = 0;
  int blocks = 0;
  for (int by = 0; by < height; by += 8)
    for (int bx = 0; bx < width; bx += 8) {
      double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
      int n = 0;
      for (int y = by; y < std::min(height, by + 8); ++y)
        for (int x = bx; x < std::min(width, bx + 8); ++x) {
          const size_t i = size_t(y) * width + x;
          if (!mask.empty() && !mask[i]) continue;
          sa += a[i], sb += b[i], saa += double(a[i]) * a[i], sbb += double(b[i]) * b[i],
              sab += double(a[i]) * b[i];
          ++n;
        }
      if (n == 0) continue;
      const double ma = sa / n, mb = sb / n;
      const double va = std::max(0.0, saa / n - ma * ma), vb = std::max(0.0, sbb / n - mb * mb),
                   cov = sab / n - ma * mb;
      total += ((2 * ma * mb + c1) * (2 * cov + c2)) / ((ma * ma + mb * mb + c1) * (va + vb + c2));
      ++blocks;
    }
  return blocks ? total / blocks : 1.0;
}

Comparison compareImages(const ImageF& a, const ImageF& b, const std::vector<std::string>& channels,
                         double threshold) {
  if (a.width != b.width || a.height != b.height)
    throw InputError("images differ in size: " + std::to_string(a.width) + "x" + std::to_string(a.height) +
                     " and " + std::to_string(b.width) + "x" + std::to_string(b.height));
  Comparison result;
  const size_t n = size_t(a.width) * a.height;
  const int ga = a.channelIndex("G"), gb = b.channelIndex("G");
  for (const std::string& name : channels) {
    const int ca = a.channelIndex(name), cb = b.channelIndex(name);
    if (ca < 0 || cb < 0)
      throw InputError("channel '" + name + "' is missing in " + (ca < 0 ? "the first" : "the second") +
                       " image");
    const std::vector<float>&va = a.channels[ca], &vb = b.channels[cb];
    // ln L (channel B next to an L channel G): -inf allowed where L = 0; compared where both L > 0.
    const bool lnL = name == "B" && ga >= 0 && gb >= 0;
    std::vector<uint8_t> mask(n, 1);
    for (size_t i = 0; i < n; ++i) {
      for (int side = 0; side < 2; ++side) {
        const float v = side ? vb[i] : va[i];
        const bool allowed = lnL && v == -INFINITY && (side ? b.channels[gb][i] : a.channels[ga][i]) == 0.0f;
        if (!std::isfinite(v) && !allowed) {
          if (result.nonFinite++ == 0)
            result.firstNonFinite = std::string(side ? "second" : "first") + " image, channel " + name +
                                    ", pixel (" + std::to_string(i % a.width) + ", " +
                                    std::to_string(i / a.width) + ")";
        }
        if (!std::isfinite(v)) mask[i] = 0;
      }
      if (lnL && !(a.channels[ga][i] > 0 && b.channels[gb][i] > 0)) mask[i] = 0;
    }
    ChannelComparison c;
    c.name = name;
    c.sse = normalisedSse(va, vb, mask);
    double sumSq = 0, sumAbs = 0, sumRel = 0, peak = 0;
    for (size_t i = 0; i < n; ++i)
      if (mask[i]) peak = std::max(peak, std::fabs(double(va[i])));
    for (size_t i = 0; i < n; ++i) {
      if (!mask[i]) continue;
      const double d = std::fabs(double(va[i]) - vb[i]);
      sumSq += d * d, sumAbs += d, ++c.compared;
      sumRel += d / std::max(std::fabs(double(va[i])), 1e-6 * peak + 1e-30);
      if (d > c.maxAbs) c.maxAbs = d, c.maxX = int(i % a.width), c.maxY = int(i / a.width);
      c.overThreshold += d > threshold;
    }
    if (c.compared) {
      c.rmse = std::sqrt(sumSq / c.compared);
      c.meanAbs = sumAbs / c.compared;
      c.meanRelative = sumRel / c.compared;
      c.psnr = c.rmse > 0 ? 20 * std::log10((peak > 0 ? peak : 1.0) / c.rmse) : INFINITY;
    }
    c.ssim = blockSsim(va, vb, mask, a.width, a.height);
    result.channels.push_back(c);
  }
  return result;
}

const ChannelThresholds& Tolerance::of(const std::string& channel) const {
  for (const auto& [name, t] : byChannel)
    if (name == channel) return t;
  return all;
}

const char* verdictName(Verdict v) {
  return v == Verdict::Pass ? "PASS" : v == Verdict::Warning ? "WARNING" : "FAILURE";
}

ToleranceResult judge(const ImageF& a, const ImageF& b, const std::vector<std::string>& channels,
                      const Tolerance& tol) {
  if (a.width != b.width || a.height != b.height)
    throw InputError("images differ in size: " + std::to_string(a.width) + "x" + std::to_string(a.height) +
                     " and " + std::to_string(b.width) + "x" + std::to_string(b.height));
  ToleranceResult result;
  const size_t n = size_t(a.width) * a.height;
  result.pixels = static_cast<int64_t>(n);
  const int ga = a.channelIndex("G"), gb = b.channelIndex("G");
  const double allowedByPercentFail = tol.failPercent / 100.0 * double(n),
               allowedByPercentWarn = tol.warnPercent / 100.0 * double(n);
  for (const std::string& name : channels) {
    const int ca = a.channelIndex(name), cb = b.channelIndex(name);
    if (ca < 0 || cb < 0)
      throw InputError("channel '" + name + "' is missing in " + (ca < 0 ? "the first" : "the second") +
                       " image");
    const ChannelThresholds& t = tol.of(name);
    const bool lnL = name == "B" && ga >= 0 && gb >= 0;
    ChannelVerdict c;
    c.name = name;
    for (size_t i = 0; i < n; ++i) {
      const float va = a.channels[ca][i], vb = b.channels[cb][i];
      // ln L may be -inf exactly where its image's L is 0.
      const bool okA = std::isfinite(va) || (lnL && va == -INFINITY && a.channels[ga][i] == 0.0f);
      const bool okB = std::isfinite(vb) || (lnL && vb == -INFINITY && b.channels[gb][i] == 0.0f);
      if (!okA || !okB) {
        if (c.nonFinite++ == 0) {
          char buf[96];
          std::snprintf(buf, sizeof buf, "%s image, pixel (%d, %d): %g", okA ? "second" : "first",
                        int(i % a.width), int(i / a.width), double(okA ? vb : va));
          c.firstNonFinite = buf;
        }
        continue;
      }
      if (va == vb) continue;                               // also both -inf
      const double d = std::fabs(double(va) - double(vb));  // +inf when only one is -inf
      const double m = std::max(std::fabs(double(va)), std::fabs(double(vb)));
      const double rel = m > 0 ? d / m : 0;
      if (d > c.maxError) c.maxError = d, c.maxX = int(i % a.width), c.maxY = int(i / a.width);
      c.failing += d > t.fail && rel > t.failRelative;
      c.warning += d > t.warn && rel > t.warnRelative;
      c.overHardFail += d > t.hardFail;
      c.overHardWarn += d > t.hardWarn;
    }
    const double allowedFail = std::max(double(tol.allowFailures), allowedByPercentFail);
    const double allowedWarn = std::max(double(tol.allowFailures), allowedByPercentWarn);
    if (c.nonFinite > 0 || double(c.failing) > allowedFail || c.overHardFail > tol.allowFailures)
      c.verdict = Verdict::Failure;
    else if (double(c.warning) > allowedWarn || c.overHardWarn > tol.allowFailures)
      c.verdict = Verdict::Warning;
    result.verdict = std::max(result.verdict, c.verdict);
    result.channels.push_back(c);
  }
  return result;
}

}  // namespace folar
