// Shared test helpers: a deterministic random source and ulp distances.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>

#include "scene.h"
#include "vec3.h"

namespace folar::test {

// Uniform floats from the raw mt19937 stream (same numbers under every standard library).
class Random {
 public:
  explicit Random(uint32_t seed) : engine_(seed) {}
  // Uniform in [0, 1) with 24 random bits.
  float unit() { return static_cast<float>(engine_() >> 8) * (1.0f / 16777216.0f); }
  float uniform(float lo, float hi) { return lo + (hi - lo) * unit(); }
  Vec3f vec3(float lo, float hi) { return {uniform(lo, hi), uniform(lo, hi), uniform(lo, hi)}; }
  // Uniform direction on the unit sphere (in double, then rounded).
  Vec3f direction() {
    const double z = 2.0 * unit() - 1.0, phi = 6.283185307179586 * unit();
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    return {static_cast<float>(r * std::cos(phi)), static_cast<float>(r * std::sin(phi)),
            static_cast<float>(z)};
  }
  uint32_t bits() { return engine_(); }

 private:
  std::mt19937 engine_;
};

// Size of one float ulp at the magnitude of the exact value y (subnormal spacing below 2^-126).
inline double floatUlpAt(double y) {
  int e = 0;
  std::frexp(std::fabs(y), &e);  // |y| = m 2^e, m in [0.5, 1)
  return std::ldexp(1.0, std::max(e - 1, -126) - 23);
}

// Error of a float result against an exact reference, in float ulps at the reference.
inline double ulpError(float result, double reference) {
  if (std::isnan(reference)) return std::isnan(result) ? 0.0 : INFINITY;
  if (std::isinf(reference)) return result == reference ? 0.0 : INFINITY;
  if (!std::isfinite(result)) return INFINITY;
  return std::fabs(static_cast<double>(result) - reference) / floatUlpAt(reference);
}

// An exact value as float arithmetic must deliver it: beyond the largest float it rounds to
// infinity (IEEE round to nearest overflows at FLT_MAX + half an ulp).
inline double floatRange(double y) {
  const double limit = 3.4028235677973366e38;  // FLT_MAX + 2^103
  return std::fabs(y) >= limit ? std::copysign(INFINITY, y) : y;
}

// An empty folder of its own for a test's files (removed and made anew).
inline std::filesystem::path freshDir(const std::string& name) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("folar_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

inline uint32_t bitsOf(float x) { return std::bit_cast<uint32_t>(x); }

// A shell command's exit code and its standard output and error, interleaved.
struct CommandResult {
  int exitCode;
  std::string output;
};
inline CommandResult runCommand(const std::string& command) {
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  std::string out;
  std::array<char, 4096> buf;
  while (size_t n = fread(buf.data(), 1, buf.size(), pipe)) out.append(buf.data(), n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

// The thesis's Group 1 (docs/method.md section 6): the particle at the origin (size 2), the laser
// from (-0.310, -0.252, 0) along +z, the camera 1.73 from the particle along (0, -0.851, -0.526)
// with the up hint (0, -0.526, -0.851), a size x size image, default fog at sigma 1.
inline Scene group1Scene(int size) {
  Scene s;
  s.width = s.height = size;
  s.camera = makeCameraBasis({0, 1.472, 0.910}, {0, -0.851, -0.526}, {0, -0.526, -0.851});
  s.laser = makeLaserFrame({-0.310, -0.252, 0}, {0, 0, 1});
  s.particles = {Particle{{0, 0, 0}, 2.0f}};
  return s;
}

}  // namespace folar::test
