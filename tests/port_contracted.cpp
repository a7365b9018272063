// The FOLAR stage and the realistic coloring compiled with contraction of a * b + c into fused
// multiply-adds (this unit alone is built with -ffp-contract=fast -mfma, tests/CMakeLists.txt), as a
// GPU compiler may compile a shader that does not declare its results `precise`. The lane type's
// tag has internal linkage, so every template instantiated here is this unit's own: none can stand
// in for the reference's float code at link time (the golden-bits check of the reference renderer
// in the same program would show it).
#include "emulated_lanes.h"
#include "folar_plus_shader.h"
#include "port_emulation.h"

namespace folar::test {

namespace {
struct Contracted : Lanes<Math::Project> {};
using E = EmuFloat<Contracted>;
// Every shader variation at once: the Vulkan bound's exp and log, 8-bit filter weights, contraction.
struct AllAtOnce : Lanes<Math::SpecBound, 8> {};
using A = EmuFloat<AllAtOnce>;
}  // namespace
}  // namespace folar::test

namespace folar {
template <>
inline detail::TexelIndex<test::A> detail::texelIndex(test::A c, int n) {
  return snappedTexelIndex(c, n, test::AllAtOnce::kFilterBits);
}
}  // namespace folar

namespace folar::test {

RawFragment<float> contractedFragment(const FolarScene& scene, const Vec3f& eye, const Vec3f& fragment,
                                      const Vec3f& centre, float radius, float background, bool enclosing) {
  const RawFragment<E> out = folarVariantFragment(scene, Vec3T<E>(eye), Vec3T<E>(fragment), Vec3T<E>(centre),
                                                  E(radius), E(background), enclosing);
  return {out.tau.v, out.L.v};
}

Rgba<float> contractedColor(const RealisticParams& params, float tau, float L) {
  const Rgba<E> c = realisticColor(params, E(tau), E(L));
  return {c.r.v, c.g.v, c.b.v, c.a.v};
}

RawFragment<float> allVariationsFragment(const FolarScene& scene, const Vec3f& eye, const Vec3f& fragment,
                                         const Vec3f& centre, float radius, float background,
                                         bool enclosing) {
  const RawFragment<A> out = folarVariantFragment(scene, Vec3T<A>(eye), Vec3T<A>(fragment), Vec3T<A>(centre),
                                                  A(radius), A(background), enclosing);
  return {out.tau.v, out.L.v};
}

Rgba<float> allVariationsColor(const RealisticParams& params, float tau, float L) {
  const Rgba<A> c = realisticColor(params, A(tau), A(L));
  return {c.r.v, c.g.v, c.b.v, c.a.v};
}

}  // namespace folar::test
