#include "study_analysis.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "view.h"

namespace folar::study {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// I' = (I - mean) / sqrt(sum (I - mean)^2) over the pixels where both images are finite;
// false if either channel is constant there.
bool normalisedPair(const std::vector<float>& a, const std::vector<float>& b, std::vector<double>& na,
                    std::vector<double>& nb, std::vector<uint8_t>& used) {
  const size_t n = a.size();
  used.assign(n, 0);
  double sa = 0, sb = 0;
  int64_t count = 0;
  for (size_t i = 0; i < n; ++i)
    if (std::isfinite(a[i]) && std::isfinite(b[i])) used[i] = 1, sa += a[i], sb += b[i], ++count;
  if (count == 0) return false;
  const double ma = sa / count, mb = sb / count;
  double qa = 0, qb = 0;
  for (size_t i = 0; i < n; ++i)
    if (used[i]) qa += (a[i] - ma) * (a[i] - ma), qb += (b[i] - mb) * (b[i] - mb);
  if (!(qa > 0) || !(qb > 0)) return false;
  const double ra = std::sqrt(qa), rb = std::sqrt(qb);
  na.assign(n, 0), nb.assign(n, 0);
  for (size_t i = 0; i < n; ++i)
    if (used[i]) na[i] = (a[i] - ma) / ra, nb[i] = (b[i] - mb) / rb;
  return true;
}

void heatColor(double t, unsigned char* rgb) {
  t = std::clamp(t, 0.0, 1.0);
  const double r = std::min(1.0, 3 * t), g = std::clamp(3 * t - 1, 0.0, 1.0),
               b = std::clamp(3 * t - 2, 0.0, 1.0);
  rgb[0] = static_cast<unsigned char>(std::lround(255 * r));
  rgb[1] = static_cast<unsigned char>(std::lround(255 * g));
  rgb[2] = static_cast<unsigned char>(std::lround(255 * b));
}

}  // namespace

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const double at = p * (v.size() - 1);
  const size_t i = static_cast<size_t>(at);
  return i + 1 < v.size() ? v[i] + (at - i) * (v[i + 1] - v[i]) : v.back();
}

PixelGeometry pixelGeometry(const Scene& scene) {
  const View view = monoView(scene);
  const Projection& p = view.projection;
  PixelGeometry g;
  g.width = p.width, g.height = p.height;
  const size_t n = static_cast<size_t>(p.width) * p.height;
  g.distance.assign(n, static_cast<float>(kInf));
  g.laserZ.assign(n, 0);
  g.inside.assign(n, 0);
  g.attenuationExp.assign(n, 0);
  g.sine.assign(n, 0);
  const Vec3d eye(p.camera.position), origin(scene.laser.origin), z(scene.laser.ez);
  for (int py = 0; py < p.height; ++py)
    for (int px = 0; px < p.width; ++px) {
      const size_t i = static_cast<size_t>(py) * p.width + px;
      const Vec3d w = p.pixelDirection(px, py);
      const Vec3d r = eye - origin;
      const double b = dot(w, z), d = dot(w, r), e = dot(z, r), denom = 1 - b * b;
      const Vec3d cr = cross(w, z);
      g.sine[i] = static_cast<float>(length(cr));
      // The ray's parameter nearest the laser line (parallel rays: every point is equally near).
      const double tNear = denom > 1e-12 ? (b * e - d) / denom : NAN;
      double best = kInf;
      for (const Particle& part : scene.particles) {
        const Vec3d oc = eye - Vec3d(part.center);
        const double radius = 0.5 * part.size, half = dot(oc, w), c = dot(oc, oc) - radius * radius;
        const double disc = half * half - c;
        if (disc <= 0) continue;
        const double t0 = std::max(0.0, -half - std::sqrt(disc)), t1 = -half + std::sqrt(disc);
        if (t1 <= 0) continue;
        const bool on = std::isnan(tNear) || (tNear >= t0 && tNear <= t1);
        const double t = std::isnan(tNear) ? t0 : std::clamp(tNear, t0, t1);
        const Vec3d q = r + w * t;
        const double along = dot(q, z);
        const double dist = length(q - z * along);
        if (dist < best) {
          best = dist;
          g.distance[i] = static_cast<float>(dist);
          g.laserZ[i] = static_cast<float>(along);
          g.attenuationExp[i] = static_cast<float>(scene.sigma * ((std::isnan(tNear) ? t0 : tNear) - t0));
        }
        if (on) g.inside[i] = 1;
      }
    }
  return g;
}

BeamMetrics beamMetrics(const ImageF& raw, const PixelGeometry& g) {
  BeamMetrics m;
  const std::vector<float>& tau = raw.channels[0];
  const std::vector<float>& L = raw.channels[1];
  const size_t n = L.size();
  std::vector<std::pair<double, double>> byDistance;
  double tauSum = 0, outside = 0;
  int64_t tauCount = 0;
  for (size_t i = 0; i < n; ++i) {
    if (!std::isfinite(g.distance[i])) continue;
    tauSum += tau[i], ++tauCount;
    if (!(L[i] > 0) || !std::isfinite(L[i])) continue;
    byDistance.emplace_back(g.distance[i], L[i]);
    m.totalL += L[i];
    if (!g.inside[i]) outside += L[i];
  }
  m.meanTau = tauCount ? tauSum / tauCount : NAN;
  {
    std::vector<double> lit;
    for (const auto& [dist, l] : byDistance) lit.push_back(l);
    const double level = kGlowLevel * percentile(lit, 0.99);
    int64_t glow = 0, printed = 0;
    for (size_t i = 0; i < n; ++i)
      if (std::isfinite(g.distance[i]) && std::isfinite(L[i]))
        glow += L[i] >= level && L[i] > 0, printed += L[i] >= 1;
    m.glowShare = tauCount ? double(glow) / tauCount : NAN;
    m.printedShare = tauCount ? double(printed) / tauCount : NAN;
  }
  m.shareOutside = m.totalL > 0 ? outside / m.totalL : NAN;
  std::sort(byDistance.begin(), byDistance.end());
  double acc = 0;
  m.halfLightDistance = NAN;
  for (const auto& [dist, l] : byDistance)
    if ((acc += l) >= 0.5 * m.totalL) {
      m.halfLightDistance = dist;
      break;
    }
  // The brightest 2% of the lit pixels: their principal axes.
  std::vector<std::pair<float, size_t>> lit;
  for (size_t i = 0; i < n; ++i)
    if (L[i] > 0 && std::isfinite(L[i])) lit.emplace_back(L[i], i);
  std::sort(lit.begin(), lit.end(), [](const auto& a, const auto& b) {
    return a.first > b.first || (a.first == b.first && a.second < b.second);
  });
  const size_t top = std::max<size_t>(3, lit.size() / 50);
  if (lit.size() >= 3) {
    double mx = 0, my = 0;
    const size_t k = std::min(top, lit.size());
    for (size_t j = 0; j < k; ++j) mx += lit[j].second % g.width, my += lit[j].second / g.width;
    mx /= k, my /= k;
    double sxx = 0, syy = 0, sxy = 0;
    for (size_t j = 0; j < k; ++j) {
      const double x = lit[j].second % g.width - mx, y = lit[j].second / g.width - my;
      sxx += x * x, syy += y * y, sxy += x * y;
    }
    const double tr = sxx + syy, det = sxx * syy - sxy * sxy,
                 disc = std::sqrt(std::max(0.0, tr * tr / 4 - det));
    const double l1 = tr / 2 + disc, l2 = tr / 2 - disc;
    m.elongated = l1 > 0 && l1 >= 9 * std::max(l2, 0.0);
    const double angle = 0.5 * std::atan2(2 * sxy, sxx - syy);
    m.axisDeg = std::fmod(angle * 180 / std::numbers::pi + 180, 180.0);
    std::vector<double> along;
    for (size_t j = 0; j < k; ++j)
      along.push_back((lit[j].second % g.width - mx) * std::cos(angle) +
                      (lit[j].second / g.width - my) * std::sin(angle));
    m.lengthPx = percentile(along, 0.95) - percentile(along, 0.05);
  }
  // L along the laser: pixels whose chord passes within kBeamCore, binned by laser z over the
  // range the geometry gives (the same bins for every method).
  double zLo = kInf, zHi = -kInf;
  for (size_t i = 0; i < n; ++i)
    if (g.distance[i] < kBeamCore && g.laserZ[i] >= 0)
      zLo = std::min(zLo, double(g.laserZ[i])), zHi = std::max(zHi, double(g.laserZ[i]));
  if (zHi > zLo) {
    m.profile.assign(kProfileBins, 0);
    for (size_t i = 0; i < n; ++i)
      if (g.distance[i] < kBeamCore && g.laserZ[i] >= 0 && std::isfinite(L[i])) {
        const int bin =
            std::min(kProfileBins - 1, static_cast<int>((g.laserZ[i] - zLo) / (zHi - zLo) * kProfileBins));
        m.profile[bin] += L[i];
      }
  }
  return m;
}

double correlation(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size() || a.size() < 2) return NAN;
  double ma = 0, mb = 0;
  for (size_t i = 0; i < a.size(); ++i) ma += a[i], mb += b[i];
  ma /= a.size(), mb /= b.size();
  double sab = 0, saa = 0, sbb = 0;
  for (size_t i = 0; i < a.size(); ++i)
    sab += (a[i] - ma) * (b[i] - mb), saa += (a[i] - ma) * (a[i] - ma), sbb += (b[i] - mb) * (b[i] - mb);
  return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : NAN;
}

double sseShare(const ImageF& reference, const ImageF& image, int c, const std::vector<uint8_t>& mask) {
  std::vector<double> na, nb;
  std::vector<uint8_t> used;
  if (!normalisedPair(reference.channels[c], image.channels[c], na, nb, used)) return NAN;
  double all = 0, part = 0;
  for (size_t i = 0; i < na.size(); ++i) {
    if (!used[i]) continue;
    const double term = (na[i] - nb[i]) * (na[i] - nb[i]);
    all += term;
    if (mask[i]) part += term;
  }
  return all > 0 ? part / all : NAN;
}

std::vector<unsigned char> channelHeatmap(const ImageF& a, const ImageF& b, int c, double decades) {
  const size_t n = a.channels[c].size();
  std::vector<unsigned char> rgb(3 * n, 0);
  std::vector<double> na, nb;
  std::vector<uint8_t> used;
  const bool ok = normalisedPair(a.channels[c], b.channels[c], na, nb, used);
  double vmax = 0;
  if (ok)
    for (size_t i = 0; i < n; ++i)
      if (used[i]) vmax = std::max(vmax, std::fabs(na[i] - nb[i]));
  for (size_t i = 0; i < n; ++i) {
    const float x = a.channels[c][i], y = b.channels[c][i];
    if (!std::isfinite(x) || !std::isfinite(y)) {
      if (std::isfinite(x) != std::isfinite(y) || x != y) heatColor(1, &rgb[3 * i]);  // one side infinite
      continue;
    }
    if (!ok || !(vmax > 0)) continue;
    const double v = std::fabs(na[i] - nb[i]);
    if (v > 0) heatColor(1 + std::log10(v / vmax) / decades, &rgb[3 * i]);
  }
  return rgb;
}

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const size_t h = v.size() / 2;
  return v.size() % 2 ? v[h] : 0.5 * (v[h - 1] + v[h]);
}

Timing summarize(std::vector<double> ms, int64_t work) {
  Timing t;
  t.frames = static_cast<int>(ms.size());
  t.work = work;
  if (ms.empty()) return t;
  t.median = median(ms);
  t.min = *std::min_element(ms.begin(), ms.end());
  t.max = *std::max_element(ms.begin(), ms.end());
  return t;
}

double meanDisplayDifference(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b) {
  double sum = 0;
  for (size_t i = 0; i < a.size(); ++i) sum += std::abs(int(a[i]) - int(b[i]));
  return a.empty() ? NAN : sum / a.size();
}

}  // namespace folar::study
