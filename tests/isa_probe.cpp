// folar_isa_probe: the dispatched kernels on a fixed battery of inputs, for tests/qemu_isa_test.sh.
// Prints
//   best <isa>                          bestIsa() on this CPU
//   active <isa>                        activeIsa() (FOLAR_ISA, default auto) and runs the battery
//   hash <isa> <hex>                    FNV-1a of every output bit of the battery, for every
//                                       supported set (the same value for all: the scalar bits)
// or, when FOLAR_ISA names a set the CPU lacks, the refusal on stderr and exit status 2.
// Run natively and under qemu-x86_64 -cpu Nehalem / Haswell (no AVX / no AVX-512): the auto
// choice must follow the CPU, run there, and give this machine's hash.
#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <vector>

#include "kernels.h"
#include "shade.h"
#include "test_tables.h"
#include "test_util.h"

namespace folar {
namespace {

struct Hash {
  uint64_t h = 1469598103934665603ull;
  int stage = 0;
  void add(const std::vector<float>& v) {
    if (std::getenv("FOLAR_PROBE_STAGES")) std::fprintf(stderr, "stage %d %016" PRIx64 "\n", stage, h);
    ++stage;
    for (float f : v) {
      // NaNs hash as one value: which operand's NaN a two-NaN operation propagates is the
      // compiler's choice (tests/isa_test.cpp); none of the battery's outputs is NaN anyway.
      const uint32_t b = f != f ? 0x7fc00000u : test::bitsOf(f);
      for (int k = 0; k < 4; ++k) h = (h ^ ((b >> (8 * k)) & 0xff)) * 1099511628211ull;
    }
  }
  void add(const std::vector<int32_t>& v) {
    std::vector<float> f;
    for (int32_t i : v) f.push_back(std::bit_cast<float>(i));
    add(f);
  }
};

uint64_t battery(Isa isa, const test::TestTables& tables) {
  const CoreKernels& k = coreKernels(isa);
  const ShadeKernels& sk = shadeKernels(isa);
  test::Random rng(77);
  const int n = 1003;
  std::vector<float> x(n), y(n), z(n), bg(n), out(n), out2(n), out3(n), out4(n), w(4 * n);
  std::vector<int32_t> facet(n), group(n);
  Hash h;
  for (int i = 0; i < n; ++i) {
    const Vec3f p = i % 2 ? rng.vec3(-50, 50) : rng.vec3(-1.1f, 1.1f);
    x[i] = p.x, y[i] = p.y, z[i] = p.z;
  }
  k.snoise(n, x.data(), y.data(), z.data(), out.data()), h.add(out);
  k.fbm(n, x.data(), y.data(), z.data(), out.data()), h.add(out);
  FogParams fog;
  fog.alpha = 1.3f, fog.s0 = 2.5f, fog.v0 = {3, -7, 11};
  k.density(fog, n, x.data(), y.data(), z.data(), out.data()), h.add(out);
  for (int i = 0; i < n; ++i) {
    const Vec3f d = rng.direction();
    x[i] = d.x, y[i] = d.y, z[i] = d.z;
    group[i] = static_cast<int32_t>(rng.bits() % kGroupCount);
  }
  k.facets(n, x.data(), y.data(), z.data(), facet.data(), w.data()), h.add(facet), h.add(w);
  for (int i = 0; i < n; ++i) x[i] = rng.uniform(-1.5f, 1.5f), y[i] = rng.uniform(-1.5f, 1.5f);
  const RaymapSampler raymap(tables.raymap);
  const LsmSampler lsm(tables.lsm, 1.0);
  const IlsmSampler ilsm(tables.ilsm, 1.0);
  k.raymapSample(raymap, n, group.data(), x.data(), y.data(), out.data(), out2.data()), h.add(out),
      h.add(out2);
  for (int i = 0; i < n; ++i) x[i] = std::exp(rng.uniform(-12, 12)), y[i] = rng.uniform(-3, 3);
  k.lsmRadiance(lsm, n, x.data(), out.data()), h.add(out);
  k.ilsmIntegrated(ilsm, n, x.data(), y.data(), out.data()), h.add(out);
  k.unary(UnaryOp::Exp, n, y.data(), out.data()), h.add(out);
  k.unary(UnaryOp::Log, n, x.data(), out.data()), h.add(out);
  k.binary(BinaryOp::Atan2, n, y.data(), x.data(), out.data()), h.add(out);
  // FOLAR, the classic card and realistic coloring.
  FolarScene scene;
  scene.laser = makeLaserFrame({-0.310, -0.252, 0}, {0, 0, 1});
  scene.raymap = &raymap, scene.lsm = &lsm, scene.ilsm = &ilsm;
  const Vec3f eye{0.0f, 1.472f, 0.910f};
  for (int i = 0; i < n; ++i) {
    x[i] = rng.uniform(-0.9f, 0.9f), y[i] = rng.uniform(-0.45f, 0.45f), z[i] = rng.uniform(-0.9f, 0.9f);
    bg[i] = i % 5 ? INFINITY : 1.7f;
  }
  sk.folar(scene, eye, Vec3f{0, 0, 0}, 1.0f, n, x.data(), y.data(), z.data(), bg.data(), out.data(),
           out2.data());
  h.add(out), h.add(out2);
  sk.realistic(RealisticParams{}, n, out.data(), out2.data(), w.data(), w.data() + n, w.data() + 2 * n,
               w.data() + 3 * n);
  h.add(w);
  ParticleScene ps;
  ps.laser = scene.laser, ps.lsm = &lsm;
  sk.particle(ps, Vec3f{0, 0, 0}, 1.0f, Vec3f{1, 0, 0}, Vec3f{0, 0.526f, -0.851f}, n, x.data(), y.data(),
              z.data(), out3.data(), out4.data());
  h.add(out3), h.add(out4);
  return h.h;
}

}  // namespace
}  // namespace folar

int main() {
  using namespace folar;
  std::printf("best %s\n", isaName(bestIsa()));
  Isa active;
  try {
    active = activeIsa();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "folar_isa_probe: %s\n", e.what());
    return 2;
  }
  const test::TestTables tables = test::buildTestTables(32, 16);
  std::printf("active %s %016" PRIx64 "\n", isaName(active),
              battery(Isa::Auto == active ? bestIsa() : active, tables));
  for (Isa isa : supportedIsas()) std::printf("hash %s %016" PRIx64 "\n", isaName(isa), battery(isa, tables));
  return 0;
}
