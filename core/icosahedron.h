// Icosahedron, parallel groups and facet tracing (docs/method.md section 2, thesis 3.3.2, tables 1-3).
//
// The 12 vertices are the directions n_k of the 12 ray-mapped textures ("parallel groups").
// A view ray w = -d hits one of the 20 facets; its three vertices, each in a fixed one of four
// slots, are the textures a fragment blends with the weights of eq. 30.
#pragma once

#include <array>
#include <cstdint>

#include "cg.h"
#include "vec3.h"

namespace folar {

inline constexpr int kGroupCount = 12;
inline constexpr int kFacetCount = 20;
inline constexpr int kSlotCount = 4;
inline constexpr int kNullVertex = -1;
// Radius of a vertex's weight in eq. 30: w_i = max(1 - |w - n_i| / 0.99, 0).
inline constexpr float kWeightRadius = 0.99f;

// A parallel group's frame: direction n, up i, right j = n x i (all unit, orthogonal).
struct GroupFrame {
  Vec3f n, up, right;
};

// Exact vertices: A = phi / sqrt(1 + phi^2), B = 1 / sqrt(1 + phi^2), rounded once to float.
const std::array<Vec3f, kGroupCount>& icosahedronVertices();
const std::array<GroupFrame, kGroupCount>& groupFrames();
// The same vertices as a flat x, y, z array, for per-lane table lookups.
const std::array<float, 3 * kGroupCount>& vertexComponents();

// The facet, vertex-slot and vertex tables laid out for lookup32 (lanes.h): facet[4 octant +
// column] = kFacetTable, slot[s][facet] = kVertexTable[facet][s], vertex[c][k] = component c of
// vertex k; padded to 32 entries.
struct IcosahedronLookup {
  alignas(64) int32_t facet[32];
  alignas(64) int32_t slot[kSlotCount][32];
  alignas(64) float vertex[3][32];
};
const IcosahedronLookup& icosahedronLookup();

// Facet table (table 2): row = octant of d (bit 0: d.x < 0, bit 1: d.y < 0, bit 2: d.z < 0),
// column = condition (0: N, 1: X-, 2: Y-, 3: Z-).
extern const int32_t kFacetTable[8][4];
// Vertex table (table 3): the vertex in each slot of a facet, or kNullVertex.
extern const int32_t kVertexTable[kFacetCount][kSlotCount];
// Condition normals, with phi exact: nx = (-phi, phi^2, 1), ny = (1, -phi, phi^2), nz = (phi^2, 1, -phi).
extern const Vec3f kConditionNormals[3];

// Facet hit by the ray from the centre along w = -d (d: unit vector toward the eye).
// The octant is the sign pattern of d (a zero component counts as positive); the conditions
// are tested on |d| (docs/method.md section 2's resolution).
template <class F>
IntOf<F> traceFacet(const Vec3T<F>& d) {
  using I = IntOf<F>;
  const I octant =
      select(d.x < F(0), I(1), I(0)) + select(d.y < F(0), I(2), I(0)) + select(d.z < F(0), I(4), I(0));
  const Vec3T<F> a = absLane(d);
  const auto xMinus = dot(a, Vec3T<F>(kConditionNormals[0])) < F(0);
  const auto yMinus = dot(a, Vec3T<F>(kConditionNormals[1])) < F(0);
  const auto zMinus = dot(a, Vec3T<F>(kConditionNormals[2])) < F(0);
  I column = select(zMinus, I(3), I(0));
  column = select(yMinus, I(2), column);
  column = select(xMinus, I(1), column);
  return lookup32(icosahedronLookup().facet, octant * I(4) + column);
}

// The vertex table row of a facet, slot by slot.
template <class F>
std::array<IntOf<F>, kSlotCount> facetSlots(IntOf<F> facet) {
  std::array<IntOf<F>, kSlotCount> slots;
  for (int s = 0; s < kSlotCount; ++s) slots[s] = lookup32(icosahedronLookup().slot[s], facet);
  return slots;
}

// Eq. 30 by slot: w_s = max(1 - |w - n_v| / 0.99, 0) for the vertex v in slot s, 0 for a null slot.
template <class F>
std::array<F, kSlotCount> facetWeights(const Vec3T<F>& w, const std::array<IntOf<F>, kSlotCount>& slots) {
  using I = IntOf<F>;
  const IcosahedronLookup& t = icosahedronLookup();
  std::array<F, kSlotCount> weights;
  for (int s = 0; s < kSlotCount; ++s) {
    const I safe = maxInt(slots[s], I(0));
    const Vec3T<F> n{lookup32(t.vertex[0], safe), lookup32(t.vertex[1], safe), lookup32(t.vertex[2], safe)};
    const F wi = maxLane(F(1) - length(w - n) / F(kWeightRadius), F(0));
    weights[s] = select(slots[s] == I(kNullVertex), F(0), wi);
  }
  return weights;
}

}  // namespace folar
