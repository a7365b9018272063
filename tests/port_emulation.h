// CPU emulations of GPU ports, for the port tier's tests (tests/port_tier_test.cpp): a second,
// deliberately simple renderer of the reference's frame (no tiles, no batches: every covered pixel
// of every set-up triangle in submission order, one fragment at a time) whose parts can be swapped
// for what a correct port may legitimately do differently, or for a porting bug.
//
// With the default EmulatedPort it gives the reference renderer's bits (checked on every golden
// image), so any difference a variation makes is the variation's alone.
#pragma once

#include <functional>
#include <string>

#include "coloring.h"
#include "folar_shader.h"
#include "image_io.h"
#include "pipeline.h"
#include "scene.h"
#include "setup.h"

namespace folar::test {

// Where a port's fragments land, and the world position it interpolates there.
enum class Positions {
  Reference,       // the CPU rasterizer: vertices snapped to 1/256 pixel, the world position in double
  SubPixelBits4,   // vertices snapped to 1/16 pixel (the least sub-pixel precision GL and Vulkan allow)
  BillboardPlane,  // the exact intersection of the pixel centre's ray with the triangle's plane
  FloatVaryings,   // the reference's coverage, barycentrics and world position interpolated in float
};

// One fragment's tau and L: the FOLAR stage of the scene's variant, or a replacement.
using ShadeFunction =
    std::function<RawFragment<float>(const FolarScene& scene, const Vec3f& eye, const Vec3f& fragment,
                                     const Vec3f& centre, float radius, float background, bool enclosing)>;
using ColorFunction = std::function<Rgba<float>(const RealisticParams& params, float tau, float L)>;

struct EmulatedPort {
  Positions positions = Positions::Reference;
  // Every fragment's position moved by this many pixels (a port sampling elsewhere in the pixel).
  double offsetX = 0, offsetY = 0;
  ShadeFunction shade;          // empty: folarVariantFragment<float>, the reference
  ColorFunction color;          // empty: realisticColor<float>
  bool flushDenormals = false;  // FTZ and DAZ set while the frame is rendered, as llvmpipe's fragment threads
  // Porting bugs of the geometry stages (tests/port_bugs.h).
  bool skipDepthTest = false;            // fragments behind the background plane are shaded and blended
  bool frontToBack = false;              // particles drawn nearest first
  bool noEnclosingForm = false;          // a particle around the eye drawn as its billboard, outside form
  bool rightEyeWithLeftFrustum = false;  // the right eye rendered through the left eye's angles
};

// The scene's image (stereo: both eyes side by side), with the scene's coloring.
ImageF renderEmulated(const Scene& scene, const FrameTables& tables, const EmulatedPort& port);

// The FOLAR stage and the coloring on an EmuFloat lane type (tests/emulated_lanes.h), by name:
// "reference" (EmuFloat with the project's math: must give the reference bits), "glibc-math",
// "spec-bound-math", "spec-bound-absolute-log", "8-bit-filter", "4-bit-filter", "naive-expm1" (e^x - 1
// where the project has expm1Lane: a bug).
struct EmulatedLanes {
  ShadeFunction shade;
  ColorFunction color;
};
EmulatedLanes emulatedLanes(const std::string& name);

// The same stage and coloring compiled with contraction into fused multiply-adds
// (-ffp-contract=fast -mfma, tests/port_contracted.cpp), as a GPU compiler may do without `precise`.
// Only on a CPU with FMA (contractionAvailable()).
bool contractionAvailable();
RawFragment<float> contractedFragment(const FolarScene& scene, const Vec3f& eye, const Vec3f& fragment,
                                      const Vec3f& centre, float radius, float background, bool enclosing);
Rgba<float> contractedColor(const RealisticParams& params, float tau, float L);
// Contraction with the Vulkan bound's exp and log and 8-bit filter weights, all at once.
RawFragment<float> allVariationsFragment(const FolarScene& scene, const Vec3f& eye, const Vec3f& fragment,
                                         const Vec3f& centre, float radius, float background, bool enclosing);
Rgba<float> allVariationsColor(const RealisticParams& params, float tau, float L);

}  // namespace folar::test
