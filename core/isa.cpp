#include "isa.h"

#include <atomic>
#include <cstdlib>
#include <mutex>
#include <stdexcept>

namespace folar {

namespace {

// GCC's and clang's __builtin_cpu_supports read CPUID and, for AVX and AVX-512, also check with
// XGETBV that the OS saves the YMM/ZMM state, so a feature reported here is usable.
bool cpuHas(Isa isa) {
  __builtin_cpu_init();
  switch (isa) {
    case Isa::Auto:
    case Isa::Scalar:
      return true;
    case Isa::Sse4:
      return __builtin_cpu_supports("sse4.1") && __builtin_cpu_supports("sse4.2") &&
             __builtin_cpu_supports("popcnt");
    case Isa::Avx2:
      return cpuHas(Isa::Sse4) && __builtin_cpu_supports("avx") && __builtin_cpu_supports("avx2");
    case Isa::Avx512:
      return cpuHas(Isa::Avx2) && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
             __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512bw");
  }
  return false;
}

const char* featureText(Isa isa) {
  switch (isa) {
    case Isa::Sse4:
      return "SSE4 (SSE4.1, SSE4.2, POPCNT)";
    case Isa::Avx2:
      return "AVX2 (AVX, AVX2)";
    case Isa::Avx512:
      return "AVX-512 (F, VL, DQ, BW)";
    default:
      return "";
  }
}

std::string supportedList() {
  std::string s;
  for (Isa i : supportedIsas()) s += (s.empty() ? "" : ", ") + std::string(isaName(i));
  return s;
}

Isa resolve(Isa isa, const char* origin) {
  if (isa == Isa::Auto) return bestIsa();
  if (!isaSupported(isa))
    throw std::runtime_error(std::string(origin) + isaName(isa) + ": this CPU lacks " +
                             isaMissingFeatures(isa) + "; it supports " + supportedList());
  return isa;
}

std::atomic<int> gActive{-1};
std::once_flag gFromEnvironment;

}  // namespace

const char* isaName(Isa isa) {
  switch (isa) {
    case Isa::Auto:
      return "auto";
    case Isa::Scalar:
      return "scalar";
    case Isa::Sse4:
      return "sse4";
    case Isa::Avx2:
      return "avx2";
    case Isa::Avx512:
      return "avx512";
  }
  return "?";
}

Isa parseIsa(std::string_view name) {
  for (Isa i : {Isa::Auto, Isa::Scalar, Isa::Sse4, Isa::Avx2, Isa::Avx512})
    if (name == isaName(i)) return i;
  throw std::invalid_argument("instruction set '" + std::string(name) +
                              "' is not one of auto, scalar, sse4, avx2, avx512");
}

int isaWidth(Isa isa) {
  switch (isa) {
    case Isa::Auto:
      return isaWidth(bestIsa());
    case Isa::Scalar:
      return 1;
    case Isa::Sse4:
      return 4;
    case Isa::Avx2:
      return 8;
    case Isa::Avx512:
      return 16;
  }
  return 1;
}

bool isaSupported(Isa isa) {
  static const bool sse4 = cpuHas(Isa::Sse4), avx2 = cpuHas(Isa::Avx2), avx512 = cpuHas(Isa::Avx512);
  switch (isa) {
    case Isa::Sse4:
      return sse4;
    case Isa::Avx2:
      return avx2;
    case Isa::Avx512:
      return avx512;
    default:
      return true;
  }
}

Isa bestIsa() {
  for (Isa i : {Isa::Avx512, Isa::Avx2, Isa::Sse4})
    if (isaSupported(i)) return i;
  return Isa::Scalar;
}

std::vector<Isa> supportedIsas() {
  std::vector<Isa> v;
  for (Isa i : {Isa::Scalar, Isa::Sse4, Isa::Avx2, Isa::Avx512})
    if (isaSupported(i)) v.push_back(i);
  return v;
}

std::string isaMissingFeatures(Isa isa) { return isaSupported(isa) ? std::string() : featureText(isa); }

void setIsa(Isa isa) {
  std::call_once(gFromEnvironment, [] {});  // an explicit choice overrides FOLAR_ISA
  gActive.store(static_cast<int>(resolve(isa, "instruction set ")));
}

Isa activeIsa() {
  std::call_once(gFromEnvironment, [] {
    const char* env = std::getenv("FOLAR_ISA");
    const Isa wanted = env && *env ? parseIsa(env) : Isa::Auto;
    gActive.store(static_cast<int>(resolve(wanted, "FOLAR_ISA=")));
  });
  return static_cast<Isa>(gActive.load());
}

Isa resolveSupportedIsa(Isa isa) {
  if (isa == Isa::Auto) isa = bestIsa();
  if (!isaSupported(isa))
    throw std::runtime_error(std::string("instruction set ") + isaName(isa) + ": this CPU lacks " +
                             isaMissingFeatures(isa));
  return isa;
}

}  // namespace folar
