// Instruction sets of the per-fragment kernels, chosen at run time.
//
// The per-fragment templates (noise, density, facets, samplers, the FOLAR and particle shaders,
// coloring) are compiled once per instruction set in their own translation units (core/simd/,
// raster/shade_*.cpp), each with its lane type: scalar float, SSE4 (4 lanes), AVX2 (8 lanes) and
// AVX-512 (16 lanes). Every one gives the bits of the scalar float path (docs/determinism.md).
// The active set is the best the CPU supports, or the one FOLAR_ISA names (auto, scalar, sse4,
// avx2, avx512), or the one setIsa() sets; a set the CPU lacks is refused with a message naming
// what it lacks.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace folar {

enum class Isa { Auto, Scalar, Sse4, Avx2, Avx512 };

// "auto", "scalar", "sse4", "avx2", "avx512"
const char* isaName(Isa isa);
// The Isa of a name as isaName spells it (case-sensitive); throws std::invalid_argument naming
// the accepted names otherwise.
Isa parseIsa(std::string_view name);
// The lane count of the set's kernels (1 for scalar; Auto: the best supported set's).
int isaWidth(Isa isa);

// True when this CPU and OS run the set (Auto and Scalar always). SSE4: SSE4.1, SSE4.2, POPCNT;
// AVX2: AVX, AVX2 (with the OS saving the YMM state); AVX-512: F, VL, DQ, BW (and ZMM state).
bool isaSupported(Isa isa);
// The widest supported set.
Isa bestIsa();
// Scalar first, then every supported vector set, narrowest first.
std::vector<Isa> supportedIsas();
// What the CPU lacks for a set, e.g. "AVX-512 (F, VL, DQ, BW)"; empty when supported.
std::string isaMissingFeatures(Isa isa);

// Selects the set every dispatched kernel uses from now on: Auto = bestIsa(). Throws
// std::runtime_error with a message naming the set and the missing CPU features when the CPU
// lacks it. Thread-safe, but meant to be called before rendering starts (a frame rendered while
// it changes may mix sets; the bits are the same either way).
void setIsa(Isa isa);
// The set in use (never Auto). The first call reads FOLAR_ISA (unset or empty: auto) and throws
// std::runtime_error when it names an unknown or unsupported set.
Isa activeIsa();

// The set a kernel table is taken for: Auto = bestIsa(); throws std::runtime_error naming the set
// and the missing CPU features when the CPU lacks it.
Isa resolveSupportedIsa(Isa isa);

// One of a kernel family's four tables (scalar, SSE4, AVX2, AVX-512) for a set, resolved and
// checked by resolveSupportedIsa (core/kernels.cpp, raster/shade.cpp).
template <class Table>
const Table& kernelTableFor(Isa isa, const Table& scalar, const Table& sse4, const Table& avx2,
                            const Table& avx512) {
  switch (resolveSupportedIsa(isa)) {
    case Isa::Sse4:
      return sse4;
    case Isa::Avx2:
      return avx2;
    case Isa::Avx512:
      return avx512;
    default:
      return scalar;
  }
}

}  // namespace folar
