#include "lut.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <stdexcept>

#include "errors.h"
#include "icosahedron.h"
#include "input_limits.h"
#include "version.h"

namespace folar {

std::string formatDouble(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string joinInts(const std::vector<int>& v) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? "," : "") + std::to_string(v[i]);
  return s;
}

namespace {

std::string joinDoubles(const std::vector<double>& v) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? "," : "") + formatDouble(v[i]);
  return s;
}

const char* kRaymapUnits =
    "gNN.tau: integral of Density along the chord, in units of the spheroid radius R (world optical depth = "
    "sigma R tau); "
    "gNN.r: the chord's half-length h in units of R";
const char* kLsmUnits =
    "L and LNN: in-scattered radiance L_sigma(x) per unit laser radiance (Llaser = 1); x and sigma in world "
    "units";
const char* kIlsmUnits =
    "lnL: natural log of L_{sigma,x}(lambda), the radiance integrated along lambda (world units) per unit "
    "laser radiance";

const char* kSampleConvention =
    "sample n of N at t = n/(N-1); lookup index t*(N-1), linear, t clamped to [0,1]";

std::string groupChannel(int g, const char* what) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "g%02d.%s", g, what);
  return buf;
}
std::string iterateChannel(int e) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "L%02d", e);
  return buf;
}

}  // namespace

// Descriptions

Attributes describe(const RaymapParams& p) {
  return {{"folar.table", "raymap"},
          {"folar.schema", kLutSchemaVersion},
          {"raymap.resolution", p.resolution},
          {"raymap.step", p.step},
          {"raymap.texels",
           "col c, row r (row 0 at the top): a = ((c+0.5)/N - 0.5)*2.5, b = (0.5 - (r+0.5)/N)*2.5, "
           "offset v = a*right_k + b*up_k, units of the spheroid radius"},
          {"raymap.quadrature",
           "|v| >= 1: (0, 0); else h = sqrt(1-|v|^2), n = max(1, ceil(2h/step)) midpoint steps "
           "over [-h, h] along n_k; tau = integral of Density, r = h"},
          {"fog.alpha", p.fog.alpha},
          {"fog.s0", p.fog.s0},
          {"fog.v0", std::array<float, 3>{p.fog.v0.x, p.fog.v0.y, p.fog.v0.z}},
          {"fog.intensity", p.fog.intensity},
          {"fog.noise",
           "Density = clamp(alpha*fBm(s0*v+v0)+1, 0, 2) * intensity*max(1-|v|^2, 0); "
           "fBm = sum_{i=1..5} 0.5^i snoise(2^i p); snoise = keijiro/NoiseShader SimplexNoise3D "
           "(float, exact gradient-tie test)"}};
}

Attributes describe(const LsmParams& p) {
  return {{"folar.table", "lsm"},
          {"folar.schema", kLutSchemaVersion},
          {"lsm.resolution", p.resolution},
          {"lsm.H", p.iterations},
          {"lsm.rho", p.rho},
          {"lsm.Nc", p.cells},
          {"lsm.M", p.layers},
          {"lsm.cellWidth", "l(v) = 0.5*exp(-4*v^2)/256"},
          {"lsm.axes",
           "column n: x = exp(20u-10), u = t_n; row: sigma sample (see sigma.samples), sigma = 10^(4v-2), v "
           "= t_n"},
          {"lsm.sampleConvention", kSampleConvention},
          {"lsm.regularisation",
           "L_e(X1) interpolated in u (X1 < exp(-10), X1 = 0 included, reads sample 0); "
           "X2 floored at l/2"},
          {"lsm.source", "L_0(x) = sum_k exp(-sigma X)/(4 pi X^2), X = |(x,0,k l)|, Llaser = 1"}};
}

Attributes describe(const IlsmParams& p) {
  Attributes a = {
      {"folar.table", "ilsm"},
      {"folar.schema", kLutSchemaVersion},
      {"ilsm.resolution", p.resolution},
      {"ilsm.subSteps", p.subSteps},
      {"ilsm.axes",
       "column: x = exp(20u-10); row within a slice: lambda = exp(20w-10); "
       "slice: sigma sample (see sigma.samples), sigma = 10^(4v-2)"},
      {"ilsm.sampleConvention", kSampleConvention},
      {"ilsm.layout", "tall image: slice s occupies rows s*N .. s*N+N-1"},
      {"ilsm.value", "ln(max(L, FLT_MIN)), L = integral_0^lambda L_sigma(sqrt(x^2+s^2)) exp(-sigma s) ds"},
      {"ilsm.quadrature",
       "L(X(0)) = L_sigma(x)*X(0); then per sample, subSteps equal steps in w, "
       "trapezoid with midpoint attenuation exp(-sigma*(a+b)/2)"}};
  for (auto& kv : describe(p.lsm))
    if (kv.first.rfind("lsm.", 0) == 0) a.push_back(kv);
  return a;
}

// Density samples

void checkDensity(double sigma, const std::string& what) {
  if (!(std::isfinite(sigma) && limits::kSigma.contains(sigma)))
    throw InputError(what + " " + formatDouble(sigma) + " is outside the tables' range " +
                     limits::kSigma.text());
}

SigmaSamples sigmaSamplesFor(const std::vector<double>& sigmas, int resolution) {
  SigmaSamples s;
  s.requested = sigmas;
  if (sigmas.empty()) {
    for (int i = 0; i < resolution; ++i) s.indices.push_back(i);
    return s;
  }
  for (double sigma : sigmas) {
    checkDensity(sigma, "fog density sigma");
    const lut::Bracket b = lut::bracket(resolution, lut::coordOfSigma(sigma));
    s.indices.push_back(b.lo);
    s.indices.push_back(b.hi);
  }
  std::sort(s.indices.begin(), s.indices.end());
  s.indices.erase(std::unique(s.indices.begin(), s.indices.end()), s.indices.end());
  return s;
}

namespace {

int slotIn(const SigmaSamples& s, int sigmaIndex, const std::string& what) {
  const auto it = std::lower_bound(s.indices.begin(), s.indices.end(), sigmaIndex);
  if (it != s.indices.end() && *it == sigmaIndex) return static_cast<int>(it - s.indices.begin());
  throw std::runtime_error(
      what + ": density sample " + std::to_string(sigmaIndex) + " is not in this table (built for sigma " +
      (s.requested.empty() ? std::string("all") : joinDoubles(s.requested)) + ", samples " +
      joinInts(s.indices) + "); rebuild it for this density (folar precompute --sigma ...)");
}

}  // namespace

int LsmTable::slotOf(int sigmaIndex) const {
  return slotIn(sigma, sigmaIndex, source.empty() ? "lsm" : source);
}
int IlsmTable::slotOf(int sigmaIndex) const {
  return slotIn(sigma, sigmaIndex, source.empty() ? "ilsm" : source);
}

// Files

namespace {

std::string attribute(const Attributes& attrs, const std::string& key) {
  const AttributeValue* v = findAttribute(attrs, key);
  return v ? attributeText(*v) : std::string();
}

// Checks the file's identity attributes against the expected description (value and type);
// names the first difference.
void validateAttributes(const std::string& path, const Attributes& file, const Attributes& expected) {
  for (const auto& [key, value] : expected) {
    const AttributeValue* got = findAttribute(file, key);
    if (!got)
      throw std::runtime_error(path + ": header attribute '" + key + "' is missing (expected '" +
                               attributeText(value) + "')");
    if (*got != value)
      throw std::runtime_error(path + ": parameter '" + key + "' is '" + attributeText(*got) +
                               "', expected '" + attributeText(value) + "'");
  }
}

}  // namespace

// FNV-1a 64 of every channel's name and float data, channels by name (the order OpenEXR keeps
// them in, whatever order they were written in): the data checksum a table
// file carries (folar.checksum), so that a file whose pixels changed after it was written is
// detected even when its header is intact.
std::string dataChecksum(const ImageF& img) {
  uint64_t h = 1469598103934665603ull;
  auto add = [&](const void* p, size_t n) {
    for (size_t i = 0; i < n; ++i) h = (h ^ static_cast<const unsigned char*>(p)[i]) * 1099511628211ull;
  };
  std::vector<size_t> order(img.channels.size());
  for (size_t c = 0; c < order.size(); ++c) order[c] = c;
  std::sort(order.begin(), order.end(),
            [&](size_t a, size_t b) { return img.channelNames[a] < img.channelNames[b]; });
  for (size_t c : order) {
    add(img.channelNames[c].data(), img.channelNames[c].size() + 1);
    add(img.channels[c].data(), img.channels[c].size() * sizeof(float));
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "fnv1a64:%016llx", static_cast<unsigned long long>(h));
  return buf;
}

namespace {

// What every table file carries besides its identity: the data checksum, the generator, units.
Attributes withProvenance(Attributes a, const ImageF& img, const char* units) {
  a.emplace_back("folar.checksum", dataChecksum(img));
  a.emplace_back("folar.generator", std::string("folar ") + kFolarVersion + " (" + kFolarCommit + ")");
  a.emplace_back("folar.units", units);
  return a;
}

void checkChecksum(const std::string& path, const ImageF& img, const Attributes& attrs) {
  const std::string stored = attribute(attrs, "folar.checksum");
  if (stored.empty()) throw std::runtime_error(path + ": header attribute 'folar.checksum' is missing");
  const std::string actual = dataChecksum(img);
  if (stored != actual)
    throw std::runtime_error(path + ": the data does not match its checksum (" + stored + " in the header, " +
                             actual + " computed): the file was changed after it was written");
}

const std::vector<float>& channel(const std::string& path, const ImageF& img, const std::string& name) {
  const int c = img.channelIndex(name);
  if (c < 0) throw std::runtime_error(path + ": channel '" + name + "' is missing");
  return img.channels[c];
}

void checkFinite(const std::string& path, const std::string& name, const std::vector<float>& values,
                 int width) {
  for (size_t i = 0; i < values.size(); ++i)
    if (!std::isfinite(values[i]))
      throw std::runtime_error(path + ": channel '" + name + "' holds a non-finite value at column " +
                               std::to_string(i % width) + ", row " + std::to_string(i / width));
}

void checkSize(const std::string& path, const ExrHeader& img, int width, int height) {
  if (img.width != width || img.height != height)
    throw std::runtime_error(path + ": image is " + std::to_string(img.width) + "x" +
                             std::to_string(img.height) + ", expected " + std::to_string(width) + "x" +
                             std::to_string(height) + " for the resolution in its header");
}

Attributes withSigma(Attributes a, const SigmaSamples& s) {
  a.emplace_back("sigma.requested", s.requested.empty() ? "all" : joinDoubles(s.requested));
  a.emplace_back("sigma.samples", joinInts(s.indices));
  return a;
}

SigmaSamples readSigma(const std::string& path, const Attributes& attrs, int resolution) {
  SigmaSamples s;
  const std::string requested = attribute(attrs, "sigma.requested"),
                    samples = attribute(attrs, "sigma.samples");
  if (requested.empty() || samples.empty())
    throw std::runtime_error(path + ": header attributes 'sigma.requested' and 'sigma.samples' are missing");
  std::istringstream in(samples);
  std::string item;
  while (std::getline(in, item, ',')) {
    const int i = std::stoi(item);
    if (i < 0 || i >= resolution || (!s.indices.empty() && i <= s.indices.back()))
      throw std::runtime_error(path + ": 'sigma.samples' must be ascending sample indices in [0, " +
                               std::to_string(resolution - 1) + "], got '" + samples + "'");
    s.indices.push_back(i);
  }
  if (requested != "all") {
    std::istringstream r(requested);
    while (std::getline(r, item, ',')) s.requested.push_back(std::stod(item));
  }
  return s;
}

void requireSamples(const std::string& path, const SigmaSamples& s, const std::vector<int>& need) {
  for (int i : need)
    if (!std::binary_search(s.indices.begin(), s.indices.end(), i))
      throw std::runtime_error(path + ": density sample " + std::to_string(i) +
                               " is not in this table (samples " + joinInts(s.indices) + ")");
}

}  // namespace

void saveRaymap(const std::string& path, const RaymapTable& t) {
  const int n = t.resolution();
  ImageF img(n, n, {});
  for (int g = 0; g < kGroupCount; ++g) {
    img.channelNames.push_back(groupChannel(g, "tau"));
    img.channelNames.push_back(groupChannel(g, "r"));
  }
  img.channels = t.channels;
  writeExr(path, img, withProvenance(describe(t.params), img, kRaymapUnits));
}

void saveLsm(const std::string& path, const LsmTable& t) {
  const int n = t.resolution();
  ImageF img;
  img.width = n;
  img.height = static_cast<int>(t.sigma.indices.size());
  img.channelNames.push_back("L");
  img.channels.push_back(t.total);
  for (size_t e = 0; e < t.iterates.size(); ++e) {
    img.channelNames.push_back(iterateChannel(static_cast<int>(e)));
    img.channels.push_back(t.iterates[e]);
  }
  writeExr(path, img, withProvenance(withSigma(describe(t.params), t.sigma), img, kLsmUnits));
}

void saveIlsm(const std::string& path, const IlsmTable& t) {
  const int n = t.resolution();
  ImageF img;
  img.width = n;
  img.height = static_cast<int>(t.sigma.indices.size()) * n;
  img.channelNames = {"lnL"};
  img.channels = {t.lnL};
  writeExr(path, img, withProvenance(withSigma(describe(t.params), t.sigma), img, kIlsmUnits));
}

RaymapTable loadRaymap(const std::string& path, const RaymapParams& expected) {
  const int n = expected.resolution;
  // The header is checked before the pixels are allocated.
  Attributes attrs;
  const ImageF img = readExr(path, &attrs, [&](const ExrHeader& h) {
    validateAttributes(path, h.attributes, describe(expected));
    checkSize(path, h, n, n);
  });
  RaymapTable t{expected, {}};
  for (int g = 0; g < kGroupCount; ++g)
    for (const char* what : {"tau", "r"}) {
      const std::string name = groupChannel(g, what);
      t.channels.push_back(channel(path, img, name));
      checkFinite(path, name, t.channels.back(), n);
    }
  checkChecksum(path, img, attrs);
  return t;
}

namespace {

// The parts of an LSM or ILSM file that both share: validated header, the density samples held
// (which must include the needed ones) and an image of rowsPerSample rows per sample.
struct SampledFile {
  ImageF img;
  Attributes attributes;
  SigmaSamples sigma;
  // A channel, checked to be finite.
  std::vector<float> finiteChannel(const std::string& path, const std::string& name) const {
    std::vector<float> values = channel(path, img, name);
    checkFinite(path, name, values, img.width);
    return values;
  }
};

SampledFile readSampledFile(const std::string& path, const Attributes& expected, int resolution,
                            const std::vector<int>& need, int rowsPerSample) {
  SampledFile f;
  // The header is checked before the pixels are allocated.
  f.img = readExr(path, &f.attributes, [&](const ExrHeader& h) {
    validateAttributes(path, h.attributes, expected);
    f.sigma = readSigma(path, h.attributes, resolution);
    requireSamples(path, f.sigma, need);
    checkSize(path, h, resolution, static_cast<int>(f.sigma.indices.size()) * rowsPerSample);
  });
  return f;
}

}  // namespace

LsmTable loadLsm(const std::string& path, const LsmParams& expected, const std::vector<int>& need) {
  const SampledFile f = readSampledFile(path, describe(expected), expected.resolution, need, 1);
  LsmTable t;
  t.params = expected;
  t.source = path;
  t.sigma = f.sigma;
  t.total = f.finiteChannel(path, "L");
  for (int e = 0; e <= expected.iterations; ++e)
    t.iterates.push_back(f.finiteChannel(path, iterateChannel(e)));
  checkChecksum(path, f.img, f.attributes);
  return t;
}

IlsmTable loadIlsm(const std::string& path, const IlsmParams& expected, const std::vector<int>& need) {
  const SampledFile f =
      readSampledFile(path, describe(expected), expected.resolution, need, expected.resolution);
  IlsmTable t;
  t.params = expected;
  t.source = path;
  t.sigma = f.sigma;
  t.lnL = f.finiteChannel(path, "lnL");
  checkChecksum(path, f.img, f.attributes);
  return t;
}

}  // namespace folar
