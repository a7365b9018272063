// The three lookup tables (docs/method.md section 3) as value types, their OpenEXR files and lookups.
//
// RaymapTable: 12 ray-mapped textures (tau, r) of the fog spheroid, one per icosahedron vertex.
// LsmTable: the Light Scattering Model L_sigma(x) and its iterates L_0..L_H.
// IlsmTable: the Integrated Light Scattering Model ln L_{sigma,x}(lambda).
// A table holds the parameters that shaped it; LSM and ILSM may hold only some density samples
// (the rows a scene's densities touch), and refuse lookups outside them. docs/lut-format.md
// describes the files for readers who do not read this code.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "density.h"
#include "image_io.h"
#include "lut_axes.h"

namespace folar {

// 2: typed parameter attributes, a data checksum (folar.checksum), generator and units.
inline constexpr int kLutSchemaVersion = 2;

// Parameters Definition
struct RaymapParams {
  FogParams fog;
  int resolution = 512;  // N x N texels per group
  float step = 0.02f;    // largest midpoint-rule step along a line, in units of R
};

struct LsmParams {
  int resolution = 256;  // N samples on each of the x and sigma axes
  int iterations = 10;   // H: L = L_0 + ... + L_H
  double rho = 1.0;      // scattering albedo factor of eq. 17
  int cells = 30;        // Nc: cells i, j in [-Nc, Nc]
  int layers = 1;        // M: cells k in [-M, M]
};

struct IlsmParams {
  int resolution = 256;  // N samples on each of the x, sigma and lambda axes
  int subSteps = 10;     // trapezoid sub-intervals between consecutive lambda samples
  LsmParams lsm;         // the 2D model integrated (its x resolution and iteration)
};

// Canonical descriptions: the header attributes that identify a table (and its cache key).
Attributes describe(const RaymapParams& p);
Attributes describe(const LsmParams& p);
Attributes describe(const IlsmParams& p);

// The density samples a table holds: all of them, or those a list of densities needs.
struct SigmaSamples {
  std::vector<double> requested;  // densities asked for; empty = the whole axis
  std::vector<int> indices;       // sample indices held, ascending
};
// Throws InputError ("WHAT SIGMA is outside the tables' range [0.01, 100]") for a density outside
// the density axis (limits::kSigma) or not finite.
void checkDensity(double sigma, const std::string& what);
// Samples that lookups at these densities read (each with its interpolation neighbour).
// Throws InputError for a density outside [0.01, 100] or not finite.
SigmaSamples sigmaSamplesFor(const std::vector<double>& sigmas, int resolution);

// Tables Definition
struct RaymapTable {
  RaymapParams params;
  // channel 2g is group g's tau, 2g + 1 its r; texel (col c, row r) at [r * N + c], row 0 on top
  std::vector<std::vector<float>> channels;

  int resolution() const { return params.resolution; }
  float tau(int g, int c, int r) const { return channels[2 * g][static_cast<size_t>(r) * resolution() + c]; }
  float halfLength(int g, int c, int r) const {
    return channels[2 * g + 1][static_cast<size_t>(r) * resolution() + c];
  }
};

struct LsmTable {
  LsmParams params;
  SigmaSamples sigma;
  // iterates[e][slot * N + n]: L_e at x sample n of density sample sigma.indices[slot];
  // total the same layout for L = sum of the iterates.
  std::vector<std::vector<float>> iterates;
  std::vector<float> total;
  std::string source;  // file it was loaded from, for messages

  int resolution() const { return params.resolution; }
  // Slot of a density sample, or throws naming the densities the table was built for.
  int slotOf(int sigmaIndex) const;
};

struct IlsmTable {
  IlsmParams params;
  SigmaSamples sigma;
  // lnL[(slot * N + w) * N + u]: ln L_{sigma,x}(lambda) at x = X(t_u), lambda = X(t_w)
  std::vector<float> lnL;
  std::string source;

  int resolution() const { return params.resolution; }
  int slotOf(int sigmaIndex) const;
};

// OpenEXR files (docs/lut-format.md). save* write atomically; load* validate the file against the
// expected parameters (and, for LSM and ILSM, that it holds the density samples asked for) and
// throw std::runtime_error naming the file and the cause: missing or unreadable file, wrong table
// kind or schema, a differing parameter (named), a missing channel, a wrong resolution, a
// non-finite value.
void saveRaymap(const std::string& path, const RaymapTable& table);
void saveLsm(const std::string& path, const LsmTable& table);
void saveIlsm(const std::string& path, const IlsmTable& table);
RaymapTable loadRaymap(const std::string& path, const RaymapParams& expected);
LsmTable loadLsm(const std::string& path, const LsmParams& expected,
                 const std::vector<int>& needSigmaIndices);
IlsmTable loadIlsm(const std::string& path, const IlsmParams& expected,
                   const std::vector<int>& needSigmaIndices);

// The data checksum a table file carries (folar.checksum, docs/lut-format.md): FNV-1a 64 over every
// channel, channels by name, each name with its terminating zero and then its float data.
std::string dataChecksum(const ImageF& img);

// Helpers shared by the formats
std::string formatDouble(double v);  // shortest text that reads back to the same double
std::string joinInts(const std::vector<int>& v);

}  // namespace folar
