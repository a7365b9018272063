#include "port_tier.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace folar {

View shiftedView(const View& view, double dx, double dy) {
  View v = view;
  Projection& p = v.projection;
  // pixelDirection's right term is (nx aspect + shiftX) / focal with nx = 2 (px + 0.5) / W - 1, and
  // its up term (ny + shiftY) / focal with ny = 1 - 2 (py + 0.5) / H; toClip inverts both.
  p.shiftX += 2.0 * dx * p.aspect / p.width;
  p.shiftY -= 2.0 * dy / p.height;
  return v;
}

namespace {
std::vector<uint8_t> crossingsOf(const View& view, const LaserFrame& laser) {
  const Projection& p = view.projection;
  const Vec3d origin(laser.origin), along(laser.ez);  // ez: the laser's direction in world space
  const Vec3d fromLaser = Vec3d(p.camera.position) - origin;
  Projection corners[4];
  for (int k = 0; k < 4; ++k)
    corners[k] = shiftedView(view, k & 1 ? kRangeJitter : -kRangeJitter, k & 2 ? kRangeJitter : -kRangeJitter)
                     .projection;
  std::vector<uint8_t> out(size_t(p.width) * p.height, 0);
  for (int py = 0; py < p.height; ++py)
    for (int px = 0; px < p.width; ++px) {
      // The side of the laser's line a ray passes: the sign of (dir x along) . (eye - origin).
      int positive = 0, negative = 0;
      for (const Projection& c : corners) {
        const double side = dot(cross(c.pixelDirection(px, py), along), fromLaser);
        positive += side > 0, negative += side < 0;
      }
      out[size_t(py) * p.width + px] = positive < 4 && negative < 4;
    }
  return out;
}
}  // namespace

std::vector<uint8_t> laserCrossings(const std::vector<View>& views, const LaserFrame& laser) {
  std::vector<std::vector<uint8_t>> each;
  int width = 0;
  for (const View& v : views) each.push_back(crossingsOf(v, laser)), width += v.projection.width;
  const int height = views.empty() ? 0 : views[0].projection.height;
  std::vector<uint8_t> out(size_t(width) * height);
  for (int y = 0; y < height; ++y) {
    int x0 = 0;
    for (size_t k = 0; k < views.size(); ++k) {
      const int w = views[k].projection.width;
      std::copy_n(each[k].begin() + size_t(y) * w, w, out.begin() + size_t(y) * width + x0);
      x0 += w;
    }
  }
  return out;
}

PixelRanges rangeOf(const std::vector<ImageF>& samples) {
  if (samples.empty()) throw std::invalid_argument("no samples to take a range of");
  PixelRanges r{samples[0], samples[0]};
  for (const ImageF& s : samples) {
    if (s.width != r.lo.width || s.height != r.lo.height || s.channelNames != r.lo.channelNames)
      throw std::invalid_argument("range samples differ in size or channels");
    for (size_t c = 0; c < s.channels.size(); ++c)
      for (size_t i = 0; i < s.channels[c].size(); ++i) {
        const float v = s.channels[c][i];
        if (std::isnan(v))
          throw std::invalid_argument("a range sample is NaN in channel " + s.channelNames[c] + " at pixel " +
                                      std::to_string(i % s.width) + ", " + std::to_string(i / s.width));
        r.lo.channels[c][i] = std::min(r.lo.channels[c][i], v);
        r.hi.channels[c][i] = std::max(r.hi.channels[c][i], v);
      }
  }
  return r;
}

void unboundLaserCrossings(PixelRanges& ranges, const std::vector<uint8_t>& crossings, bool raw) {
  for (size_t c = 0; c < ranges.lo.channelNames.size(); ++c) {
    const std::string& name = ranges.lo.channelNames[c];
    if (raw && name != "G" && name != "B") continue;
    for (size_t i = 0; i < crossings.size() && i < ranges.lo.channels[c].size(); ++i)
      if (crossings[i]) ranges.lo.channels[c][i] = -INFINITY, ranges.hi.channels[c][i] = INFINITY;
  }
}

ImageF packRanges(const PixelRanges& ranges) {
  std::vector<std::string> names;
  for (const std::string& c : ranges.lo.channelNames) names.push_back(c + ".lo"), names.push_back(c + ".hi");
  ImageF out(ranges.lo.width, ranges.lo.height, names);
  for (size_t c = 0; c < ranges.lo.channels.size(); ++c) {
    out.channels[2 * c] = ranges.lo.channels[c];
    out.channels[2 * c + 1] = ranges.hi.channels[c];
  }
  return out;
}

PixelRanges unpackRanges(const ImageF& packed, const std::vector<std::string>& channels) {
  PixelRanges r{ImageF(packed.width, packed.height, channels), ImageF(packed.width, packed.height, channels)};
  for (size_t c = 0; c < channels.size(); ++c) {
    r.lo.channels[c] = packed.channel(channels[c] + ".lo");
    r.hi.channels[c] = packed.channel(channels[c] + ".hi");
  }
  return r;
}

namespace {

const std::vector<float>& channelOf(const ImageF& img, const std::string& name, const char* which) {
  const int c = img.channelIndex(name);
  if (c < 0) throw std::invalid_argument(std::string("the ") + which + " has no channel " + name);
  return img.channels[c];
}

// What the stage whose output differs most is, from the channels that fail.
std::string stageOf(const std::vector<TierChannel>& channels, bool raw) {
  auto fails = [&](const char* name) {
    for (const TierChannel& c : channels)
      if (c.name == name) return !c.pass;
    return false;
  };
  if (raw) {
    if (fails("R"))
      return "tau (R) differs: docs/method.md section 4 steps 1-4 (the ray and its offset, facet tracing, "
             "the "
             "ray-mapped lookups and their blend, tau = sigma R tau_n, the enclosing form's front share) or "
             "where "
             "the fragments land; L is made from tau, so mend tau first";
    if (fails("G") || fails("B"))
      return "tau agrees, L (G, and B = ln L) differs: docs/method.md section 4 steps 5-10 (laser space, the "
             "lit "
             "range and its cut at the eye and the background, the half-line, the distance to the laser, the "
             "ILSM's increase Q, the attenuation, the density at the lit point; section 8 for the plus "
             "variant)";
    return {};
  }
  if (fails("A"))
    return "alpha (A) differs: step 11's fog and laser alphas (aa from tau, ar from L), their blend back to "
           "front "
           "over the background plane, or tau and L themselves (check the raw image of the same scene)";
  if (fails("R") || fails("G") || fails("B"))
    return "the colour (R, G, B) differs where alpha agrees: step 11's colour terms (the fog and laser "
           "colours, "
           "the whitening (a L)^-b) or the background plane's colour";
  return {};
}

}  // namespace

TierResult judgePort(const ImageF& golden, const PixelRanges& ranges, const ImageF& port,
                     const PortTierMargins& margins, bool raw) {
  if (golden.width != port.width || golden.height != port.height)
    throw std::invalid_argument("images differ in size: " + std::to_string(golden.width) + "x" +
                                std::to_string(golden.height) + " and " + std::to_string(port.width) + "x" +
                                std::to_string(port.height));
  if (ranges.lo.width != golden.width || ranges.lo.height != golden.height)
    throw std::invalid_argument("the ranges differ in size from the golden image");
  TierResult result;
  const size_t n = size_t(golden.width) * golden.height;
  result.pixels = static_cast<int64_t>(n);
  std::vector<TierPixel> failing;
  auto peakOf = [](const std::vector<float>& v) {
    double peak = 0;
    for (float x : v)
      if (std::isfinite(x)) peak = std::max(peak, double(std::fabs(x)));
    return peak;
  };
  // The allowed interval of channel name at pixel i.
  // A bound that is infinite (a laser-crossing pixel's upper one) adds nothing to the other's margin.
  auto margin = [&](double lo, double hi, double peak) {
    if (!std::isfinite(lo) || !std::isfinite(hi))
      lo = hi = std::isfinite(lo) ? lo : std::isfinite(hi) ? hi : 0;
    return margins.rangeMargin * (hi - lo) + margins.relative * std::max(std::fabs(lo), std::fabs(hi)) +
           margins.absolute * peak;
  };
  const std::vector<float>& gLo = channelOf(ranges.lo, "G", "range");
  const std::vector<float>& gHi = channelOf(ranges.hi, "G", "range");
  const double gPeak = peakOf(channelOf(golden, "G", "golden image"));
  // R, G, B, A first (an OpenEXR file's channels come back in alphabetical order), then any other.
  std::vector<std::string> names;
  for (const char* n : {"R", "G", "B", "A"})
    if (golden.channelIndex(n) >= 0) names.push_back(n);
  for (const std::string& n : golden.channelNames)
    if (std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
  for (const std::string& name : names) {
    const std::vector<float>& ref = channelOf(golden, name, "golden image");
    const std::vector<float>& lo = channelOf(ranges.lo, name, "range");
    const std::vector<float>& hi = channelOf(ranges.hi, name, "range");
    const std::vector<float>& got = channelOf(port, name, "port's image");
    const std::vector<float>& gotG = channelOf(port, "G", "port's image");
    const bool lnL = raw && name == "B";
    const double peak = peakOf(ref);
    TierChannel ch;
    ch.name = name;
    for (size_t i = 0; i < n; ++i) {
      const double v = got[i];
      TierPixel p;
      p.x = int(i % golden.width), p.y = int(i / golden.width), p.channel = name;
      p.golden = ref[i], p.lo = lo[i], p.hi = hi[i], p.port = got[i];
      if (lnL) {
        // B = ln L is judged as the L it stands for, e^B, against L's interval (1e-6 relative more
        // for the logarithm's own rounding); its bounds are reported as ln of L's.
        const bool allowedMinusInf = v == -INFINITY && gotG[i] == 0.0f;
        if (std::isnan(v) || v == INFINITY || (std::isinf(v) && !allowedMinusInf)) {
          if (ch.nonFinite++ == 0) p.score = INFINITY, failing.push_back(p);
          continue;
        }
        const double m = margin(gLo[i], gHi[i], gPeak), l = std::exp(v);
        p.allowedLo = gLo[i] - m > 0 ? std::log(gLo[i] - m) : -INFINITY;
        p.allowedHi = gHi[i] + m > 0 ? std::log(gHi[i] + m) : -INFINITY;
        const double d = l < gLo[i] ? gLo[i] - l : l > gHi[i] ? l - gHi[i] : 0.0;
        const double tolerance = m + 1e-6 * std::max(double(gHi[i]), l);
        p.score = d == 0 ? 0.0 : tolerance > 0 ? d / tolerance : INFINITY;
      } else {
        if (!std::isfinite(v)) {
          if (ch.nonFinite++ == 0) p.score = INFINITY, failing.push_back(p);
          continue;
        }
        const double m = margin(lo[i], hi[i], peak);
        p.allowedLo = lo[i] - m, p.allowedHi = hi[i] + m;
        const double d = v < lo[i] ? lo[i] - v : v > hi[i] ? v - hi[i] : 0.0;
        p.score = d == 0 ? 0.0 : m > 0 ? d / m : INFINITY;
      }
      if (p.score > ch.worstScore) ch.worstScore = p.score, ch.worstPixel = p;
      if (p.score > 1) {
        ++ch.failing;
        failing.push_back(p);
      }
    }
    ch.pass = ch.nonFinite == 0 && ch.failing <= margins.allowedPixels;
    result.pass = result.pass && ch.pass;
    result.channels.push_back(ch);
  }
  const size_t keep = std::min<size_t>(failing.size(), 8);
  std::partial_sort(failing.begin(), failing.begin() + keep, failing.end(),
                    [](const TierPixel& a, const TierPixel& b) { return a.score > b.score; });
  result.worst.assign(failing.begin(), failing.begin() + keep);
  if (!result.pass) result.stage = stageOf(result.channels, raw);
  return result;
}

}  // namespace folar
