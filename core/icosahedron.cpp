#include "icosahedron.h"

#include <cmath>

namespace folar {

namespace {
const double kPhi = (1.0 + std::sqrt(5.0)) / 2.0;
}  // namespace

const std::array<Vec3f, kGroupCount>& icosahedronVertices() {
  static const std::array<Vec3f, kGroupCount> vertices = [] {
    const double norm = std::sqrt(1.0 + kPhi * kPhi);
    const float A = static_cast<float>(kPhi / norm), B = static_cast<float>(1.0 / norm);
    return std::array<Vec3f, kGroupCount>{{{-A, -B, 0},
                                           {-A, B, 0},
                                           {A, -B, 0},
                                           {A, B, 0},
                                           {0, -A, -B},
                                           {0, -A, B},
                                           {0, A, -B},
                                           {0, A, B},
                                           {-B, 0, -A},
                                           {B, 0, -A},
                                           {-B, 0, A},
                                           {B, 0, A}}};
  }();
  return vertices;
}

const std::array<float, 3 * kGroupCount>& vertexComponents() {
  static const std::array<float, 3 * kGroupCount> xyz = [] {
    std::array<float, 3 * kGroupCount> a;
    for (int k = 0; k < kGroupCount; ++k) {
      a[3 * k] = icosahedronVertices()[k].x;
      a[3 * k + 1] = icosahedronVertices()[k].y;
      a[3 * k + 2] = icosahedronVertices()[k].z;
    }
    return a;
  }();
  return xyz;
}

const IcosahedronLookup& icosahedronLookup() {
  static const IcosahedronLookup t = [] {
    IcosahedronLookup l{};
    for (int o = 0; o < 8; ++o)
      for (int c = 0; c < 4; ++c) l.facet[4 * o + c] = kFacetTable[o][c];
    for (int s = 0; s < kSlotCount; ++s)
      for (int f = 0; f < kFacetCount; ++f) l.slot[s][f] = kVertexTable[f][s];
    for (int k = 0; k < kGroupCount; ++k) {
      l.vertex[0][k] = icosahedronVertices()[k].x;
      l.vertex[1][k] = icosahedronVertices()[k].y;
      l.vertex[2][k] = icosahedronVertices()[k].z;
    }
    return l;
  }();
  return t;
}

const std::array<GroupFrame, kGroupCount>& groupFrames() {
  static const std::array<GroupFrame, kGroupCount> frames = [] {
    std::array<GroupFrame, kGroupCount> f;
    for (int k = 0; k < kGroupCount; ++k) {
      const Vec3f n = icosahedronVertices()[k];
      const Vec3f up = k < 4 ? Vec3f{0, 0, 1} : (k < 8 ? Vec3f{1, 0, 0} : Vec3f{0, 1, 0});
      // n is perpendicular to its up vector (the up axis is n's zero component), so n x up is
      // unit up to rounding; it is computed in double and rounded once.
      const Vec3d nd{n.x, n.y, n.z}, ud{up.x, up.y, up.z};
      const Vec3d r = normalize(cross(nd, ud));
      f[k] = {n, up, {static_cast<float>(r.x), static_cast<float>(r.y), static_cast<float>(r.z)}};
    }
    return f;
  }();
  return frames;
}

const int32_t kFacetTable[8][4] = {
    {0, 8, 12, 16},   // X+Y+Z+
    {1, 9, 13, 16},   // X-Y+Z+
    {2, 8, 14, 17},   // X+Y-Z+
    {3, 9, 15, 17},   // X-Y-Z+
    {4, 10, 12, 18},  // X+Y+Z-
    {5, 11, 13, 18},  // X-Y+Z-
    {6, 10, 14, 19},  // X+Y-Z-
    {7, 11, 15, 19},  // X-Y-Z-
};

constexpr int32_t N = kNullVertex;
const int32_t kVertexTable[kFacetCount][kSlotCount] = {
    {4, 8, N, 0},  {4, N, 2, 9}, {1, 8, 6, N}, {3, N, 6, 9},  {N, 5, 10, 0},  {N, 5, 2, 11},  {1, 7, 10, N},
    {3, 7, N, 11}, {1, 8, N, 0}, {3, N, 2, 9}, {1, N, 10, 0}, {3, N, 2, 11},  {4, 5, N, 0},   {4, 5, 2, N},
    {1, 7, 6, N},  {3, 7, 6, N}, {4, 8, N, 9}, {N, 8, 6, 9},  {N, 5, 10, 11}, {N, 7, 10, 11},
};

const Vec3f kConditionNormals[3] = {
    {static_cast<float>(-kPhi), static_cast<float>(kPhi* kPhi), 1.0f},
    {1.0f, static_cast<float>(-kPhi), static_cast<float>(kPhi* kPhi)},
    {static_cast<float>(kPhi * kPhi), 1.0f, static_cast<float>(-kPhi)},
};

}  // namespace folar
