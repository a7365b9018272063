// Every vector instruction set gives the scalar bits, stage by stage: lane operations, the
// elementary functions, noise, fBm, density, facets, the three samplers, the FOLAR and particle
// fragments and realistic coloring, on random and edge inputs, with batch sizes that leave a
// padded partial vector. A set the CPU lacks is skipped with a message naming it.
#include "isa.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "folar_plus_shader.h"
#include "kernels.h"
#include "shade.h"
#include "test_tables.h"
#include "test_util.h"

namespace folar {
namespace {

using Floats = std::vector<float>;

// ---- The dispatch API ----

TEST(Isa, NamesRoundTripAndUnknownNamesAreRefused) {
  for (Isa i : {Isa::Auto, Isa::Scalar, Isa::Sse4, Isa::Avx2, Isa::Avx512})
    EXPECT_EQ(parseIsa(isaName(i)), i);
  EXPECT_THROW(parseIsa("avx3"), std::invalid_argument);
  EXPECT_EQ(isaWidth(Isa::Scalar), 1);
  EXPECT_EQ(isaWidth(Isa::Avx512), 16);
}

TEST(Isa, AutoIsTheBestSupportedAndTheKernelsSayWhichTheyAre) {
  const std::vector<Isa> s = supportedIsas();
  ASSERT_FALSE(s.empty());
  EXPECT_EQ(s.front(), Isa::Scalar);
  EXPECT_EQ(s.back(), bestIsa());
  std::printf("[ isa ] supported:");
  for (Isa i : s) std::printf(" %s", isaName(i));
  std::printf("; best %s\n", isaName(bestIsa()));
  EXPECT_EQ(coreKernels(Isa::Auto).isa, bestIsa());
  for (Isa i : s) {
    EXPECT_EQ(coreKernels(i).isa, i);
    EXPECT_EQ(shadeKernels(i).isa, i);
    // A kernel vector is one register of the set, or two side by side (AVX-512).
    EXPECT_EQ(coreKernels(i).width % isaWidth(i), 0);
    EXPECT_EQ(shadeKernels(i).width % isaWidth(i), 0);
  }
}

TEST(Isa, UnsupportedSetsAreRefusedWithTheMissingFeatures) {
  for (Isa i : {Isa::Sse4, Isa::Avx2, Isa::Avx512}) {
    if (isaSupported(i)) continue;
    try {
      setIsa(i);
      ADD_FAILURE() << "setIsa(" << isaName(i) << ") accepted on a CPU without it";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(isaMissingFeatures(i)), std::string::npos) << e.what();
    }
  }
  // Whatever FOLAR_ISA says, setIsa wins.
  for (Isa i : supportedIsas()) {
    setIsa(i);
    EXPECT_EQ(activeIsa(), i);
  }
  setIsa(Isa::Auto);
  EXPECT_EQ(activeIsa(), bestIsa());
}

// ---- Inputs ----

Floats edgeFloats() {
  return {0.0f,
          -0.0f,
          1.0f,
          -1.0f,
          0.5f,
          -0.5f,
          1e-45f,
          -1e-45f,
          1e-40f,
          -1e-40f,
          1.17549435e-38f,
          -1.17549435e-38f,
          3.4e38f,
          -3.4e38f,
          INFINITY,
          -INFINITY,
          NAN,
          -NAN,
          88.7f,
          88.8f,
          -103.9f,
          -104.5f,
          8388608.0f,
          -8388607.5f,
          16777216.0f,
          2.5f,
          -2.5f,
          1e-7f,
          0.9999999f,
          1.0000001f,
          289.0f,
          -289.0f,
          48.99999f,
          49.0f,
          2.0f,
          7.0f,
          1.4142135f,
          1.4142137f,
          2.4142137f,
          0.41421357f,
          3.0e9f,
          -3.0e9f};
}

// Edge values, their pairwise combinations and random values (uniform, and arbitrary bit patterns).
struct Pairs {
  Floats a, b;
};
Pairs mixedPairs(uint32_t seed, int random) {
  Pairs p;
  const Floats e = edgeFloats();
  for (float x : e)
    for (float y : e) p.a.push_back(x), p.b.push_back(y);
  test::Random rng(seed);
  for (int i = 0; i < random; ++i) {
    if (i % 3 == 0) {
      p.a.push_back(std::bit_cast<float>(rng.bits()));
      p.b.push_back(std::bit_cast<float>(rng.bits()));
    } else {
      p.a.push_back(rng.uniform(-120.0f, 120.0f));
      p.b.push_back(i % 3 == 1 ? rng.uniform(-120.0f, 120.0f) : p.a.back() * rng.uniform(0.5f, 2.0f));
    }
  }
  p.a.push_back(1.0f), p.b.push_back(2.0f);  // a count that leaves a partial vector
  return p;
}

struct Points {
  Floats x, y, z;
  void add(const Vec3f& v) { x.push_back(v.x), y.push_back(v.y), z.push_back(v.z); }
  int size() const { return static_cast<int>(x.size()); }
};

// Noise arguments: small and large random points, lattice points, faces and diagonals of the
// skewed lattice, magnitudes that force the arithmetic fallback, and non-finite values.
Points noisePoints() {
  Points p;
  test::Random rng(17);
  for (int i = 0; i < 6000; ++i) p.add(rng.vec3(-1.2f, 1.2f));
  for (int i = 0; i < 6000; ++i) p.add(rng.vec3(-50, 50));
  for (int i = 0; i < 500; ++i) p.add(rng.vec3(-3e6f, 3e6f));
  for (int i = 0; i < 200; ++i) p.add(rng.vec3(-1e9f, 1e9f));
  for (int ix = -3; ix <= 3; ++ix)
    for (int iy = -3; iy <= 3; ++iy)
      for (int iz = -3; iz <= 3; ++iz) {
        const Vec3f c{float(ix), float(iy), float(iz)};
        p.add(c);
        p.add(c * 0.5f);
        p.add(c * (1.0f / 3.0f));
        p.add(Vec3f{c.x + 0.25f, c.y + 0.25f, c.z + 0.25f});
      }
  for (float t : edgeFloats()) {
    p.add({t, 0.3f, -0.7f});
    p.add({t, t, t});
    p.add({0.1f, t, -t});
  }
  p.add({0.2f, 0.4f, 0.6f});  // odd count: a partial last vector
  return p;
}

// ---- Comparison ----

class IsaBits : public testing::TestWithParam<Isa> {
 protected:
  void SetUp() override {
    if (!isaSupported(GetParam()))
      GTEST_SKIP() << "this CPU lacks " << isaMissingFeatures(GetParam()) << ": " << isaName(GetParam())
                   << " not tested";
  }
  const CoreKernels& k() const { return coreKernels(GetParam()); }
  const CoreKernels& s() const { return coreKernels(Isa::Scalar); }
  const ShadeKernels& sk() const { return shadeKernels(GetParam()); }
  const ShadeKernels& ss() const { return shadeKernels(Isa::Scalar); }
};

// Bit-for-bit equality of two result arrays; describe(i) names input i in a failure. A NaN
// matches any NaN unless exactNaN: when both operands of + or * are NaN, IEEE 754 leaves open
// whose payload and sign propagate, and x86 returns the first source operand's, which is the
// compiler's choice since it commutes + and * (it does so in the scalar path too: g++ and
// clang++ differ). With one NaN operand the result is that NaN, quieted, in every path.
struct AnyNaN {
  bool operator()(size_t) const { return false; }
};
template <class Describe, class ExactNaN = AnyNaN>
void expectSameBits(const std::string& what, const Floats& got, const Floats& want, Describe describe,
                    ExactNaN exactNaN = {}) {
  ASSERT_EQ(got.size(), want.size());
  int bad = 0;
  for (size_t i = 0; i < got.size(); ++i)
    if (test::bitsOf(got[i]) != test::bitsOf(want[i]) &&
        (exactNaN(i) || !(std::isnan(got[i]) && std::isnan(want[i])))) {
      if (bad++ < 5)
        ADD_FAILURE() << what << " at " << describe(i) << ": " << got[i] << " (0x" << std::hex
                      << test::bitsOf(got[i]) << ") instead of " << want[i] << " (0x" << test::bitsOf(want[i])
                      << std::dec << ")";
    }
  EXPECT_EQ(bad, 0) << what << ": " << bad << " of " << got.size() << " differ";
}

const char* unaryName(UnaryOp op) {
  static const char* names[] = {"neg",  "abs",   "floor",   "sqrt",   "exp",      "log",
                                "atan", "trunc", "toFloat", "gather", "gatherInt"};
  return names[static_cast<int>(op)];
}

TEST_P(IsaBits, LaneOperationsAndElementaryFunctions) {
  const Pairs p = mixedPairs(3, 30000);
  const int n = static_cast<int>(p.a.size());
  for (UnaryOp op : {UnaryOp::Neg, UnaryOp::Abs, UnaryOp::Floor, UnaryOp::Sqrt, UnaryOp::Exp, UnaryOp::Log,
                     UnaryOp::Atan, UnaryOp::Trunc, UnaryOp::ToFloat, UnaryOp::Gather, UnaryOp::GatherInt}) {
    Floats in = p.a;
    if (op == UnaryOp::Trunc)  // defined for |x| < 2^31 only
      for (float& x : in)
        if (!(std::fabs(x) < 2.1e9f)) x = 0.5f;
    Floats got(n), want(n);
    k().unary(op, n, in.data(), got.data());
    s().unary(op, n, in.data(), want.data());
    expectSameBits(
        unaryName(op), got, want, [&](size_t i) { return std::to_string(in[i]); },
        [](size_t) { return true; });
  }
  for (int op = 0; op <= static_cast<int>(BinaryOp::NotMask); ++op) {
    Floats got(n), want(n);
    k().binary(static_cast<BinaryOp>(op), n, p.a.data(), p.b.data(), got.data());
    s().binary(static_cast<BinaryOp>(op), n, p.a.data(), p.b.data(), want.data());
    expectSameBits(
        "binary op " + std::to_string(op), got, want,
        [&](size_t i) { return "(" + std::to_string(p.a[i]) + ", " + std::to_string(p.b[i]) + ")"; },
        [&](size_t i) { return !(std::isnan(p.a[i]) && std::isnan(p.b[i])); });
  }
}

// The rules the wrapper must keep against its library's defaults.
TEST_P(IsaBits, NegationNotEqualMinMaxAndAnyFollowTheScalarRules) {
  const Floats a{0.0f, -0.0f, NAN, 1.0f, NAN, 2.0f, -0.0f, 0.0f},
      b{1.0f, 1.0f, NAN, NAN, 3.0f, NAN, 0.0f, -0.0f};
  const int n = static_cast<int>(a.size());
  Floats r(n);
  k().unary(UnaryOp::Neg, n, a.data(), r.data());
  EXPECT_EQ(test::bitsOf(r[0]), 0x80000000u) << "-(+0) must be -0";
  EXPECT_EQ(test::bitsOf(r[1]), 0u) << "-(-0) must be +0";
  EXPECT_EQ(test::bitsOf(r[2]), 0xffc00000u) << "-NaN must be the NaN with its sign flipped";
  k().binary(BinaryOp::Ne, n, a.data(), b.data(), r.data());
  EXPECT_EQ(r[2], 1.0f) << "NaN != NaN must be true";
  EXPECT_EQ(r[3], 1.0f) << "1 != NaN must be true";
  k().binary(BinaryOp::Min, n, a.data(), b.data(), r.data());
  EXPECT_EQ(r[3], 1.0f) << "min(1, NaN) = 1";
  EXPECT_EQ(r[4], 3.0f) << "min(NaN, 3) = 3";
  EXPECT_EQ(test::bitsOf(r[6]), 0x80000000u) << "min(-0, +0) = -0 (the first on ties)";
  EXPECT_EQ(test::bitsOf(r[7]), 0u) << "min(+0, -0) = +0 (the first on ties)";
  k().binary(BinaryOp::Max, n, a.data(), b.data(), r.data());
  EXPECT_EQ(r[5], 2.0f) << "max(2, NaN) = 2";
  EXPECT_EQ(r[4], 3.0f) << "max(NaN, 3) = 3";
  // anyOf per vector of the set's width.
  const int w = k().width, m = 5 * w + 3;
  Floats x(m, 1.0f), y(m, 0.0f), any(m);
  y[2 * w + 1] = 2.0f;  // one lane of vector 2 has x < y
  y[m - 1] = 2.0f;      // the last, partial vector
  k().binary(BinaryOp::Any, m, x.data(), y.data(), any.data());
  for (int i = 0; i < m; ++i) EXPECT_EQ(any[i], (i / w == 2 || i / w == 5) ? 1.0f : 0.0f) << i;
}

TEST_P(IsaBits, NoiseAndFbm) {
  const Points p = noisePoints();
  const int n = p.size();
  auto where = [&](size_t i) {
    return std::to_string(p.x[i]) + "," + std::to_string(p.y[i]) + "," + std::to_string(p.z[i]);
  };
  Floats got(n), want(n);
  k().snoise(n, p.x.data(), p.y.data(), p.z.data(), got.data());
  s().snoise(n, p.x.data(), p.y.data(), p.z.data(), want.data());
  expectSameBits("snoise", got, want, where);
  // The scalar kernel is the float template itself.
  for (int i = 0; i < n; i += 97)
    ASSERT_EQ(test::bitsOf(want[i]), test::bitsOf(snoise(Vec3f{p.x[i], p.y[i], p.z[i]})));
  k().fbm(n, p.x.data(), p.y.data(), p.z.data(), got.data());
  s().fbm(n, p.x.data(), p.y.data(), p.z.data(), want.data());
  expectSameBits("fbm", got, want, where);
  for (int i = 0; i < n; i += 97)
    ASSERT_EQ(test::bitsOf(want[i]), test::bitsOf(fbm(Vec3f{p.x[i], p.y[i], p.z[i]})));
  // Every form of the noise, in this set and in the scalar path, gives the same bits.
  Floats wantSnoise(n);
  s().snoise(n, p.x.data(), p.y.data(), p.z.data(), wantSnoise.data());
  for (NoiseForm form :
       {NoiseForm::Table, NoiseForm::Arithmetic, NoiseForm::Gradient49, NoiseForm::TableGradient49}) {
    const std::string name = "form " + std::to_string(static_cast<int>(form));
    for (const CoreKernels* kk : {&k(), &s()}) {
      kk->snoiseAs(form, n, p.x.data(), p.y.data(), p.z.data(), got.data());
      expectSameBits(name + " snoise", got, wantSnoise, where);
      kk->fbmAs(form, n, p.x.data(), p.y.data(), p.z.data(), got.data());
      expectSameBits(name + " fbm", got, want, where);
    }
  }
}

TEST_P(IsaBits, DensityTextureDistribAndTheRayMarchSum) {
  Points p;
  test::Random rng(23);
  for (int i = 0; i < 8000; ++i) p.add(rng.vec3(-1.1f, 1.1f));
  for (float t : edgeFloats()) p.add({t, 0.1f, 0.2f});
  const int n = p.size();
  auto where = [&](size_t i) {
    return std::to_string(p.x[i]) + "," + std::to_string(p.y[i]) + "," + std::to_string(p.z[i]);
  };
  std::vector<FogParams> fogs(3);
  fogs[1].alpha = 1.7f, fogs[1].s0 = 2.3f, fogs[1].v0 = {3, -7, 11}, fogs[1].intensity = 0.8f;
  fogs[2].alpha = 0.0f;
  for (const FogParams& fog : fogs) {
    Floats got(n), want(n), got2(n), want2(n);
    k().density(fog, n, p.x.data(), p.y.data(), p.z.data(), got.data());
    s().density(fog, n, p.x.data(), p.y.data(), p.z.data(), want.data());
    expectSameBits("density", got, want, where);
    for (int i = 0; i < n; i += 97)
      ASSERT_EQ(test::bitsOf(want[i]), test::bitsOf(density(fog, Vec3f{p.x[i], p.y[i], p.z[i]})));
    k().textureDistrib(fog, n, p.x.data(), p.y.data(), p.z.data(), got.data(), got2.data());
    s().textureDistrib(fog, n, p.x.data(), p.y.data(), p.z.data(), want.data(), want2.data());
    expectSameBits("texture", got, want, where);
    expectSameBits("distrib", got2, want2, where);
  }
  const Floats cx{0.0f, 0.3f, -0.4f}, cy{0.0f, 0.1f, 0.0f}, cz{0.0f, -0.2f, 0.3f}, r{1.0f, 0.6f, 0.4f};
  const ParticleList particles{3, cx.data(), cy.data(), cz.data(), r.data()};
  Floats got(n), want(n);
  k().densitySum(fogs[1], 2.5f, particles, n, p.x.data(), p.y.data(), p.z.data(), got.data());
  s().densitySum(fogs[1], 2.5f, particles, n, p.x.data(), p.y.data(), p.z.data(), want.data());
  expectSameBits("densitySum", got, want, where);
}

TEST_P(IsaBits, FacetTracingAndWeights) {
  Points d;
  test::Random rng(9);
  for (int i = 0; i < 20000; ++i) d.add(rng.direction());
  for (float a : {0.0f, -0.0f, 1.0f, -1.0f})
    for (float b : {0.0f, -0.0f, 1.0f, -1.0f})
      for (float c : {0.0f, -0.0f, 0.5f, -0.5f}) d.add(Vec3f{a, b, c});
  for (const Vec3f& v : icosahedronVertices()) d.add(v), d.add(v * -1.0f);
  const int n = d.size();
  std::vector<int32_t> fGot(n), fWant(n);
  Floats wGot(4 * n), wWant(4 * n);
  k().facets(n, d.x.data(), d.y.data(), d.z.data(), fGot.data(), wGot.data());
  s().facets(n, d.x.data(), d.y.data(), d.z.data(), fWant.data(), wWant.data());
  EXPECT_EQ(fGot, fWant);
  expectSameBits("facet weights", wGot, wWant, [&](size_t i) {
    return std::to_string(d.x[i / 4]) + "," + std::to_string(d.y[i / 4]) + "," + std::to_string(d.z[i / 4]);
  });
}

const test::TestTables& tables() {
  static const test::TestTables t = test::buildTestTables(48, 32);
  return t;
}

TEST_P(IsaBits, Samplers) {
  const RaymapSampler raymap(tables().raymap);
  const LsmSampler lsm(tables().lsm, 1.0);
  const IlsmSampler ilsm(tables().ilsm, 1.0);
  test::Random rng(31);
  std::vector<int32_t> group;
  Floats a, b;
  for (int i = 0; i < 6001; ++i) {
    group.push_back(static_cast<int32_t>(rng.bits() % kGroupCount));
    a.push_back(rng.uniform(-1.6f, 1.6f));
    b.push_back(rng.uniform(-1.6f, 1.6f));
  }
  for (float t : edgeFloats()) group.push_back(5), a.push_back(t), b.push_back(0.3f);
  int n = static_cast<int>(a.size());
  Floats t1(n), r1(n), t2(n), r2(n);
  k().raymapSample(raymap, n, group.data(), a.data(), b.data(), t1.data(), r1.data());
  s().raymapSample(raymap, n, group.data(), a.data(), b.data(), t2.data(), r2.data());
  auto where = [&](size_t i) { return std::to_string(a[i]) + "," + std::to_string(b[i]); };
  expectSameBits("raymap tau", t1, t2, where);
  expectSameBits("raymap r", r1, r2, where);
  // Distances and ray offsets: exponentially spread over the tables' range and beyond, and edges.
  Floats x, mu;
  for (int i = 0; i < 8000; ++i) {
    x.push_back(std::exp(rng.uniform(-14.0f, 14.0f)));
    mu.push_back((i % 2 ? -1.0f : 1.0f) * std::exp(rng.uniform(-14.0f, 14.0f)));
  }
  for (float t : edgeFloats()) x.push_back(t), mu.push_back(t);
  for (float t : edgeFloats()) x.push_back(0.5f), mu.push_back(t);
  n = static_cast<int>(x.size());
  Floats got(n), want(n);
  auto whereX = [&](size_t i) { return std::to_string(x[i]) + "," + std::to_string(mu[i]); };
  k().lsmRadiance(lsm, n, x.data(), got.data());
  s().lsmRadiance(lsm, n, x.data(), want.data());
  expectSameBits("lsm radiance", got, want, whereX);
  Floats xPositive = x;  // the integrated model is read at x > 0 (a distance to the laser)
  for (float& v : xPositive) v = std::isnan(v) ? v : std::fabs(v);
  k().ilsmIntegrated(ilsm, n, xPositive.data(), mu.data(), got.data());
  s().ilsmIntegrated(ilsm, n, xPositive.data(), mu.data(), want.data());
  expectSameBits("ilsm integrated", got, want, whereX);
}

// Fragments of one particle seen from one eye (the kernels' batch), in groups covering the
// FOLAR cases: rays parallel to the laser, eyes inside the spheroid, backgrounds cutting chords,
// fragments behind the laser's origin.
struct FragmentCase {
  Vec3f eye, centre;
  float radius;
  Floats x, y, z, bg;
};
std::vector<FragmentCase> fragmentCases() {
  std::vector<FragmentCase> cases;
  test::Random rng(6);
  for (int c = 0; c < 120; ++c) {
    FragmentCase f;
    f.centre = c % 3 ? rng.vec3(-0.5f, 0.5f) : Vec3f{0, 0, 0};
    f.radius = c % 4 ? rng.uniform(0.3f, 1.5f) : 1.0f;
    const int kind = c % 5;
    f.eye = kind == 1 ? f.centre + rng.vec3(-0.3f, 0.3f) * f.radius
                      : f.centre + rng.direction() * (1.73f * f.radius);
    const int count = 1 + static_cast<int>(rng.bits() % 70);
    for (int i = 0; i < count; ++i) {
      Vec3f p = f.centre + rng.vec3(-1, 1) * f.radius;
      if (kind == 2) p = {-0.310f, -0.252f, p.z};           // on the laser line
      if (kind == 3 && i % 2) p = {f.eye.x, f.eye.y, p.z};  // ray parallel to the laser
      f.x.push_back(p.x), f.y.push_back(p.y), f.z.push_back(p.z);
      const float dist = length(f.eye - p);
      f.bg.push_back(kind == 4 ? dist + rng.uniform(0.0f, 0.5f) : (i % 7 == 0 ? dist : INFINITY));
    }
    if (kind == 3) f.eye = {f.eye.x, f.eye.y, 1.73f};
    cases.push_back(f);
  }
  return cases;
}

FolarScene folarScene(const RaymapSampler& raymap, const LsmSampler& lsm, const IlsmSampler& ilsm,
                      int variant) {
  FolarScene s;
  s.sigma = variant == 2 ? 2.5f : 1.0f;
  s.fog.alpha = variant == 2 ? 1.3f : 1.0f;
  s.laser = variant == 3 ? makeLaserFrame({0.1, 0.2, -0.3}, {0.3, -0.2, 0.9})
                         : makeLaserFrame({-0.310, -0.252, 0}, {0, 0, 1});
  s.settings.midpoint = variant == 1 ? MidpointMode::Exact : MidpointMode::Fragment;
  s.settings.attenuation = variant == 2 ? AttenuationMode::Thesis : AttenuationMode::Scaled;
  s.raymap = &raymap;
  s.lsm = &lsm;
  s.ilsm = &ilsm;
  return s;
}

TEST_P(IsaBits, FolarFragmentEveryStageAndSettings) {
  const RaymapSampler raymap(tables().raymap);
  const LsmSampler lsm(tables().lsm, 1.0);
  const IlsmSampler ilsm(tables().ilsm, 1.0);
  int lit = 0, total = 0;
  for (int variant = 0; variant < 4; ++variant) {
    const FolarScene scene = folarScene(raymap, lsm, ilsm, variant);
    for (const FragmentCase& f : fragmentCases()) {
      const int n = static_cast<int>(f.x.size());
      auto where = [&](size_t i) {
        return "variant " + std::to_string(variant) + " fragment " + std::to_string(f.x[i]) + "," +
               std::to_string(f.y[i]) + "," + std::to_string(f.z[i]);
      };
      Floats tau(n), L(n), tauS(n), LS(n);
      sk().folar(scene, f.eye, f.centre, f.radius, n, f.x.data(), f.y.data(), f.z.data(), f.bg.data(),
                 tau.data(), L.data());
      ss().folar(scene, f.eye, f.centre, f.radius, n, f.x.data(), f.y.data(), f.z.data(), f.bg.data(),
                 tauS.data(), LS.data());
      expectSameBits("folar tau", tau, tauS, where);
      expectSameBits("folar L", L, LS, where);
      for (int i = 0; i < n; ++i) {
        const RawFragment<float> one =
            folarFragment(scene, f.eye, Vec3f{f.x[i], f.y[i], f.z[i]}, f.centre, f.radius, f.bg[i]);
        ASSERT_EQ(test::bitsOf(one.tau), test::bitsOf(tauS[i]));
        ASSERT_EQ(test::bitsOf(one.L), test::bitsOf(LS[i]));
        lit += one.L > 0;
      }
      total += n;
      // The enclosing form (an eye inside the particle), from an eye moved into it.
      const Vec3f inside = f.centre + (f.eye - f.centre) * (0.5f * f.radius / length(f.eye - f.centre));
      sk().folarEnclosing(scene, inside, f.centre, f.radius, n, f.x.data(), f.y.data(), f.z.data(),
                          f.bg.data(), tau.data(), L.data());
      ss().folarEnclosing(scene, inside, f.centre, f.radius, n, f.x.data(), f.y.data(), f.z.data(),
                          f.bg.data(), tauS.data(), LS.data());
      expectSameBits("folar enclosing tau", tau, tauS, where);
      expectSameBits("folar enclosing L", L, LS, where);
      for (int i = 0; i < n; ++i) {
        const RawFragment<float> one =
            folarFragment(scene, inside, Vec3f{f.x[i], f.y[i], f.z[i]}, f.centre, f.radius, f.bg[i], true);
        ASSERT_EQ(test::bitsOf(one.tau), test::bitsOf(tauS[i]));
        ASSERT_EQ(test::bitsOf(one.L), test::bitsOf(LS[i]));
      }
      sk().facetSample(raymap, f.eye, f.centre, f.radius, n, f.x.data(), f.y.data(), f.z.data(), tau.data(),
                       L.data());
      ss().facetSample(raymap, f.eye, f.centre, f.radius, n, f.x.data(), f.y.data(), f.z.data(), tauS.data(),
                       LS.data());
      expectSameBits("facet sample tau", tau, tauS, where);
      expectSameBits("facet sample r", L, LS, where);
      if (HasFailure()) return;
    }
  }
  EXPECT_GT(lit, total / 10);
}

// The plus variant (raster/folar_plus_shader.h) through the same kernels: its facet, laser and
// two-sample density passes give the scalar bits, and the scalar kernel gives folarPlusFragment's.
TEST_P(IsaBits, FolarPlusFragmentAndItsEnclosingForm) {
  const RaymapSampler raymap(tables().raymap);
  const LsmSampler lsm(tables().lsm, 1.0);
  const IlsmSampler ilsm(tables().ilsm, 1.0);
  int lit = 0, total = 0;
  for (int variant = 0; variant < 4; ++variant) {
    FolarScene scene = folarScene(raymap, lsm, ilsm, variant);
    scene.settings.variant = FolarVariant::Plus;
    for (const FragmentCase& f : fragmentCases()) {
      const int n = static_cast<int>(f.x.size());
      auto where = [&](size_t i) {
        return "variant " + std::to_string(variant) + " fragment " + std::to_string(f.x[i]) + "," +
               std::to_string(f.y[i]) + "," + std::to_string(f.z[i]);
      };
      const Vec3f inside = f.centre + (f.eye - f.centre) * (0.5f * f.radius / length(f.eye - f.centre));
      for (const bool enclosing : {false, true}) {
        const Vec3f eye = enclosing ? inside : f.eye;
        const auto kernel = enclosing ? sk().folarEnclosing : sk().folar;
        const auto scalar = enclosing ? ss().folarEnclosing : ss().folar;
        Floats tau(n), L(n), tauS(n), LS(n);
        kernel(scene, eye, f.centre, f.radius, n, f.x.data(), f.y.data(), f.z.data(), f.bg.data(), tau.data(),
               L.data());
        scalar(scene, eye, f.centre, f.radius, n, f.x.data(), f.y.data(), f.z.data(), f.bg.data(),
               tauS.data(), LS.data());
        expectSameBits(enclosing ? "plus enclosing tau" : "plus tau", tau, tauS, where);
        expectSameBits(enclosing ? "plus enclosing L" : "plus L", L, LS, where);
        for (int i = 0; i < n; ++i) {
          const RawFragment<float> one = folarPlusFragment(scene, eye, Vec3f{f.x[i], f.y[i], f.z[i]},
                                                           f.centre, f.radius, f.bg[i], enclosing);
          ASSERT_EQ(test::bitsOf(one.tau), test::bitsOf(tauS[i])) << where(i);
          ASSERT_EQ(test::bitsOf(one.L), test::bitsOf(LS[i])) << where(i);
          lit += one.L > 0;
        }
        total += n;
      }
      if (HasFailure()) return;
    }
  }
  EXPECT_GT(lit, total / 10);
}

TEST_P(IsaBits, ParticleFragmentAndRealisticColoring) {
  const LsmSampler lsm(tables().lsm, 1.0);
  ParticleScene scene;
  scene.sigma = 1.5f;
  scene.fog.alpha = 1.2f;
  scene.laser = makeLaserFrame({-0.310, -0.252, 0}, {0, 0, 1});
  scene.lsm = &lsm;
  test::Random rng(41);
  for (const FragmentCase& f : fragmentCases()) {
    const Vec3f right = normalize(rng.direction()), up = normalize(cross(rng.direction(), right));
    const int n = static_cast<int>(f.x.size());
    Floats tau(n), L(n), tauS(n), LS(n);
    auto where = [&](size_t i) {
      return std::to_string(f.x[i]) + "," + std::to_string(f.y[i]) + "," + std::to_string(f.z[i]);
    };
    sk().particle(scene, f.centre, f.radius, right, up, n, f.x.data(), f.y.data(), f.z.data(), tau.data(),
                  L.data());
    ss().particle(scene, f.centre, f.radius, right, up, n, f.x.data(), f.y.data(), f.z.data(), tauS.data(),
                  LS.data());
    expectSameBits("particle tau", tau, tauS, where);
    expectSameBits("particle L", L, LS, where);
    for (int i = 0; i < n; ++i) {
      const RawFragment<float> one =
          particleFragment(scene, Vec3f{f.x[i], f.y[i], f.z[i]}, f.centre, f.radius, right, up);
      ASSERT_EQ(test::bitsOf(one.tau), test::bitsOf(tauS[i]));
      ASSERT_EQ(test::bitsOf(one.L), test::bitsOf(LS[i]));
    }
    const Vec3f inside = f.centre + (f.eye - f.centre) * (0.5f * f.radius / length(f.eye - f.centre));
    sk().particleEnclosing(scene, inside, f.centre, f.radius, right, up, n, f.x.data(), f.y.data(),
                           f.z.data(), tau.data(), L.data());
    ss().particleEnclosing(scene, inside, f.centre, f.radius, right, up, n, f.x.data(), f.y.data(),
                           f.z.data(), tauS.data(), LS.data());
    expectSameBits("particle enclosing tau", tau, tauS, where);
    expectSameBits("particle enclosing L", L, LS, where);
  }
  // Coloring on random and edge (tau, L).
  const Pairs p = mixedPairs(43, 20000);
  const int n = static_cast<int>(p.a.size());
  RealisticParams params;
  params.a = 0.3f, params.b = 1.7f, params.fogOpacity = 0.9f;
  Floats c[8];
  for (Floats& v : c) v.resize(n);
  sk().realistic(params, n, p.a.data(), p.b.data(), c[0].data(), c[1].data(), c[2].data(), c[3].data());
  ss().realistic(params, n, p.a.data(), p.b.data(), c[4].data(), c[5].data(), c[6].data(), c[7].data());
  auto where = [&](size_t i) { return std::to_string(p.a[i]) + "," + std::to_string(p.b[i]); };
  for (int ch = 0; ch < 4; ++ch)
    expectSameBits("realistic channel " + std::to_string(ch), c[ch], c[ch + 4], where);
  for (int i = 0; i < n; i += 37) {
    const Rgba<float> one = realisticColor(params, p.a[i], p.b[i]);
    ASSERT_EQ(test::bitsOf(one.a), test::bitsOf(c[7][i]));
  }
}

INSTANTIATE_TEST_SUITE_P(Isa, IsaBits, testing::Values(Isa::Sse4, Isa::Avx2, Isa::Avx512),
                         [](const testing::TestParamInfo<Isa>& i) { return std::string(isaName(i.param)); });

}  // namespace
}  // namespace folar
