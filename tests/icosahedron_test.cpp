#include "icosahedron.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>
#include <glm/gtx/intersect.hpp>
#include <set>
#include <vector>

#include "test_util.h"

namespace folar {
namespace {

const double kPhi = (1.0 + std::sqrt(5.0)) / 2.0;

glm::dvec3 exactVertex(int k) {
  const double n = std::sqrt(1.0 + kPhi * kPhi), A = kPhi / n, B = 1.0 / n;
  const glm::dvec3 v[12] = {{-A, -B, 0}, {-A, B, 0}, {A, -B, 0},  {A, B, 0},  {0, -A, -B}, {0, -A, B},
                            {0, A, -B},  {0, A, B},  {-B, 0, -A}, {B, 0, -A}, {-B, 0, A},  {B, 0, A}};
  return v[k];
}

std::vector<int> facetVertices(int f) {
  std::vector<int> v;
  for (int s = 0; s < kSlotCount; ++s)
    if (kVertexTable[f][s] != kNullVertex) v.push_back(kVertexTable[f][s]);
  return v;
}

const double kEdge = glm::distance(exactVertex(0), exactVertex(1));  // 1.0515 for the unit icosahedron

bool adjacent(int a, int b) {
  return a != b && std::fabs(glm::distance(exactVertex(a), exactVertex(b)) - kEdge) < 1e-9;
}

// Facets hit by the ray from the centre along w, brute force against all 20 triangles: a
// barycentric test with a margin (negative: hit by at least that much; positive: allowance).
std::vector<int> facetsHit(const glm::dvec3& w, double tolerance) {
  std::vector<int> hits;
  for (int f = 0; f < kFacetCount; ++f) {
    const auto v = facetVertices(f);
    const glm::dvec3 a = exactVertex(v[0]), b = exactVertex(v[1]), c = exactVertex(v[2]);
    // Barycentric test with a tolerance (glm's intersectRayTriangle for the strict test).
    const glm::dvec3 n = glm::cross(b - a, c - a);
    if (glm::dot(w, n) == 0) continue;  // parallel to the facet
    const double t = glm::dot(a, n) / glm::dot(w, n);
    if (t <= 0) continue;
    const glm::dvec3 p = w * t;
    const double area = glm::length(n);
    const double u = glm::dot(glm::cross(c - b, p - b), n) / (area * area);
    const double v2 = glm::dot(glm::cross(a - c, p - c), n) / (area * area);
    const double w2 = 1 - u - v2;
    if (u >= -tolerance && v2 >= -tolerance && w2 >= -tolerance) hits.push_back(f);
  }
  return hits;
}

Vec3f toVec3f(const glm::dvec3& v) {
  return {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)};
}
glm::dvec3 toGlm(const Vec3f& v) { return {v.x, v.y, v.z}; }

TEST(Icosahedron, VerticesAreTheExactGoldenRatioPointsRoundedOnce) {
  for (int k = 0; k < kGroupCount; ++k) {
    const glm::dvec3 e = exactVertex(k);
    const Vec3f v = icosahedronVertices()[k];
    EXPECT_EQ(v.x, static_cast<float>(e.x));
    EXPECT_EQ(v.y, static_cast<float>(e.y));
    EXPECT_EQ(v.z, static_cast<float>(e.z));
    int neighbours = 0;
    for (int j = 0; j < kGroupCount; ++j) neighbours += adjacent(k, j);
    EXPECT_EQ(neighbours, 5);
  }
  EXPECT_NEAR(icosahedronVertices()[3].x, 0.8507f, 1e-4f);
  EXPECT_NEAR(icosahedronVertices()[3].y, 0.5257f, 1e-4f);
}

TEST(Icosahedron, GroupFramesAreOrthonormalWithRightEqualNCrossUp) {
  for (int k = 0; k < kGroupCount; ++k) {
    const GroupFrame& g = groupFrames()[k];
    const glm::dvec3 n = toGlm(g.n), up = toGlm(g.up), right = toGlm(g.right);
    EXPECT_NEAR(glm::length(n), 1.0, 1e-7);
    EXPECT_NEAR(glm::length(right), 1.0, 1e-7);
    EXPECT_NEAR(glm::dot(n, up), 0.0, 1e-7);
    EXPECT_NEAR(glm::dot(n, right), 0.0, 1e-7);
    EXPECT_NEAR(glm::dot(up, right), 0.0, 1e-7);
    const glm::dvec3 expected = glm::cross(n, up);
    EXPECT_NEAR(glm::distance(right, expected), 0.0, 1e-7);
    const glm::dvec3 expectedUp = k < 4   ? glm::dvec3(0, 0, 1)
                                  : k < 8 ? glm::dvec3(1, 0, 0)
                                          : glm::dvec3(0, 1, 0);
    EXPECT_EQ(up, expectedUp);
  }
}

TEST(Icosahedron, VertexTableHoldsTwentyDistinctFacetsWithFixedSlots) {
  std::set<std::set<int>> facets;
  int slotOf[kGroupCount];
  std::fill(std::begin(slotOf), std::end(slotOf), -1);
  for (int f = 0; f < kFacetCount; ++f) {
    const auto v = facetVertices(f);
    ASSERT_EQ(v.size(), 3u) << "facet " << f << " needs exactly one null slot";
    EXPECT_TRUE(adjacent(v[0], v[1]) && adjacent(v[1], v[2]) && adjacent(v[0], v[2])) << "facet " << f;
    facets.insert(std::set<int>(v.begin(), v.end()));
    for (int s = 0; s < kSlotCount; ++s) {
      const int vertex = kVertexTable[f][s];
      if (vertex == kNullVertex) continue;
      if (slotOf[vertex] == -1) slotOf[vertex] = s;
      EXPECT_EQ(slotOf[vertex], s) << "vertex " << vertex << " changes slot in facet " << f;
    }
  }
  EXPECT_EQ(facets.size(), 20u);
}

TEST(Icosahedron, FacetTableUsesEveryFacet) {
  std::set<int> used;
  for (auto& row : kFacetTable)
    for (int f : row) used.insert(f);
  EXPECT_EQ(used.size(), 20u);
}

TEST(FacetTracing, EqualsBruteForceOnAMillionRandomDirections) {
  test::Random rng(42);
  int ambiguous = 0;
  for (int i = 0; i < 1000000; ++i) {
    const Vec3f d = rng.direction();
    const glm::dvec3 w = -toGlm(d);
    const int traced = traceFacet(d);
    const auto strict = facetsHit(w, -1e-6);  // hit with a margin: unambiguous
    if (strict.size() == 1) {
      ASSERT_EQ(traced, strict[0]) << d.x << " " << d.y << " " << d.z;
      // And glm's ray-triangle intersection, an independent test, agrees.
      const auto v = facetVertices(traced);
      glm::dvec2 bary;
      double distance = 0;
      ASSERT_TRUE(glm::intersectRayTriangle(glm::dvec3(0), w, exactVertex(v[0]), exactVertex(v[1]),
                                            exactVertex(v[2]), bary, distance));
    } else {
      ++ambiguous;
      const auto loose = facetsHit(w, 1e-6);
      ASSERT_NE(std::find(loose.begin(), loose.end(), traced), loose.end());
    }
  }
  std::printf("[ facets   ] %d of 1e6 directions have no facet hit with a 1e-6 margin\n", ambiguous);
}

TEST(FacetTracing, EqualsBruteForceOnAndNearEveryVertexAndEdge) {
  std::vector<glm::dvec3> targets;
  for (int a = 0; a < kGroupCount; ++a) {
    targets.push_back(exactVertex(a));
    for (int b = a + 1; b < kGroupCount; ++b)
      if (adjacent(a, b))
        for (double t : {0.001, 0.1, 0.25, 0.5, 0.75, 0.9, 0.999})
          targets.push_back(glm::normalize(glm::mix(exactVertex(a), exactVertex(b), t)));
  }
  test::Random rng(8);
  int checked = 0;
  for (const glm::dvec3& target : targets) {
    for (double offset : {0.0, 1e-7, 1e-5, 1e-3, 1e-2}) {
      for (int k = 0; k < 8; ++k) {
        const glm::dvec3 jitter{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
        const glm::dvec3 w = glm::normalize(target + offset * jitter);
        const Vec3f d = toVec3f(-w);
        const int traced = traceFacet(d);
        const auto loose = facetsHit(-toGlm(d), 2e-7);
        ASSERT_FALSE(loose.empty());
        ASSERT_NE(std::find(loose.begin(), loose.end(), traced), loose.end())
            << "w = (" << w.x << ", " << w.y << ", " << w.z << ") offset " << offset;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 5000);
}

// The thesis's 4-digit condition normals (docs/method.md section 2), the reading the code rejects for phi
// exactly.
int traceWithFourDigitNormals(const Vec3f& d) {
  const Vec3f normals[3] = {{-1.618f, 2.618f, 1.0f}, {1.0f, -1.618f, 2.618f}, {2.618f, 1.0f, -1.618f}};
  const int octant = (d.x < 0) + 2 * (d.y < 0) + 4 * (d.z < 0);
  const Vec3f a = absLane(d);
  const int column = dot(a, normals[0]) < 0 ? 1 : dot(a, normals[1]) < 0 ? 2 : dot(a, normals[2]) < 0 ? 3 : 0;
  return kFacetTable[octant][column];
}

TEST(FacetTracing, FourDigitConditionNormalsMisTraceNearEdges) {
  int exactWrong = 0, roundedWrong = 0, checked = 0;
  for (int a = 0; a < kGroupCount; ++a)
    for (int b = a + 1; b < kGroupCount; ++b) {
      if (!adjacent(a, b)) continue;
      const glm::dvec3 across = glm::normalize(glm::cross(exactVertex(a), exactVertex(b)));
      for (int i = 1; i < 50; ++i) {
        const glm::dvec3 p = glm::normalize(glm::mix(exactVertex(a), exactVertex(b), i / 50.0));
        for (double side : {-2e-6, 2e-6}) {
          const Vec3f d = toVec3f(-glm::normalize(p + side * across));
          const auto hits = facetsHit(-toGlm(d), -1e-8);  // unambiguous at this offset
          if (hits.size() != 1) continue;
          ++checked;
          exactWrong += traceFacet(d) != hits[0];
          roundedWrong += traceWithFourDigitNormals(d) != hits[0];
        }
      }
    }
  std::printf("[ facets   ] 2e-6 from an edge: exact normals wrong %d, 4-digit normals wrong %d of %d\n",
              exactWrong, roundedWrong, checked);
  EXPECT_GT(checked, 2000);
  EXPECT_EQ(exactWrong, 0);
  EXPECT_GT(roundedWrong, 100);
}

// The rejected reading: the octant label from the signs of w instead of d.
TEST(FacetTracing, LabelFromSignsOfWIsWrongForEveryDirection) {
  test::Random rng(43);
  for (int i = 0; i < 100000; ++i) {
    const Vec3f d = rng.direction();
    const auto hits = facetsHit(-toGlm(d), 1e-6);
    const int otherReading = traceFacet(-d);  // labels the octant with w's signs
    ASSERT_EQ(std::find(hits.begin(), hits.end(), otherReading), hits.end());
  }
}

TEST(FacetTracing, ZeroComponentOfDCountsAsPositive) {
  // d = (0, 0.6, 0.8) and d = (-0, 0.6, 0.8) are the same direction: same facet, label X+.
  EXPECT_EQ(traceFacet(Vec3f{0.0f, 0.6f, 0.8f}), traceFacet(Vec3f{-0.0f, 0.6f, 0.8f}));
  EXPECT_EQ(traceFacet(Vec3f{0.0f, 0.6f, 0.8f}), traceFacet(Vec3f{1e-30f, 0.6f, 0.8f}));
}

TEST(FacetWeights, AVertexDirectionWeighsOnlyItsOwnVertex) {
  for (int k = 0; k < kGroupCount; ++k) {
    const Vec3f w = icosahedronVertices()[k];
    const auto slots = facetSlots<float>(traceFacet(-w));
    const auto weights = facetWeights(w, slots);
    for (int s = 0; s < kSlotCount; ++s) {
      if (slots[s] == k) {
        EXPECT_EQ(weights[s], 1.0f);
      } else {
        EXPECT_EQ(weights[s], 0.0f) << "group " << k << " slot " << s;  // neighbours are 1.05 > 0.99 away
      }
    }
  }
}

TEST(FacetWeights, SumIsPositiveEverywhere) {
  test::Random rng(44);
  double minSum = 10;
  for (int i = 0; i < 1000000; ++i) {
    const Vec3f d = rng.direction();
    const auto weights = facetWeights(-d, facetSlots<float>(traceFacet(d)));
    const double sum = double(weights[0]) + weights[1] + weights[2] + weights[3];
    minSum = std::min(minSum, sum);
  }
  std::printf("[ weights  ] min weight sum over 1e6 directions %.4f\n", minSum);
  EXPECT_GT(minSum, 0.9);  // 0.913 at an edge's midpoint, 1.057 at a facet's centre
}

// Across an edge (u, v) the facet changes from (u, v, c) to (u, v, c'). u and v keep their slots
// and their weights vary continuously. The third weight is not 0 on the edge: at the edge's
// midpoint |w - c| = 0.974 < 0.99, so c weighs up to 1 - 0.974/0.99 = 0.0164 and c' weighs the
// same on the other side (c and c' are mirror images across the edge's plane). The blended S
// therefore jumps by at most that share of (S_c - S_c'): a property of eq. 30, documented in
// docs/spec-resolutions.md.
TEST(FacetWeights, SharedVertexWeightsAreContinuousAcrossEveryEdge) {
  const double delta = 1e-5;
  const double lipschitz = 1.0 / kWeightRadius;
  double maxThird = 0;
  int edges = 0;
  for (int a = 0; a < kGroupCount; ++a)
    for (int b = a + 1; b < kGroupCount; ++b) {
      if (!adjacent(a, b)) continue;
      ++edges;
      const glm::dvec3 u = exactVertex(a), v = exactVertex(b);
      const glm::dvec3 across = glm::normalize(glm::cross(u, v));
      for (int i = 1; i < 40; ++i) {
        const glm::dvec3 p = glm::normalize(glm::mix(u, v, i / 40.0));
        const glm::dvec3 w1 = glm::normalize(p + delta * across), w2 = glm::normalize(p - delta * across);
        const Vec3f f1 = toVec3f(w1), f2 = toVec3f(w2);
        const int facet1 = traceFacet(-f1), facet2 = traceFacet(-f2);
        ASSERT_NE(facet1, facet2);
        const auto s1 = facetSlots<float>(facet1), s2 = facetSlots<float>(facet2);
        const auto wt1 = facetWeights(f1, s1), wt2 = facetWeights(f2, s2);
        double third1 = 0, third2 = 0;
        for (int s = 0; s < kSlotCount; ++s) {
          if (s1[s] == a || s1[s] == b) {
            ASSERT_EQ(s1[s], s2[s]) << "shared vertex changes slot across edge " << a << "-" << b;
            EXPECT_NEAR(wt1[s], wt2[s], 2 * delta * lipschitz + 1e-6);
          } else {
            third1 += wt1[s];
            third2 += wt2[s];
          }
        }
        EXPECT_NEAR(third1, third2, 2 * delta * lipschitz + 1e-6);
        maxThird = std::max(maxThird, third1);
      }
    }
  EXPECT_EQ(edges, 30);
  // Analytic bound at an edge midpoint.
  const glm::dvec3 m = glm::normalize(exactVertex(10) + exactVertex(11));
  double bound = 0;
  for (int c = 0; c < kGroupCount; ++c)
    if (c != 10 && c != 11 && adjacent(c, 10) && adjacent(c, 11))
      bound = 1.0 - glm::distance(m, exactVertex(c)) / kWeightRadius;
  std::printf("[ weights  ] third-vertex weight on an edge: max %.5f (analytic %.5f)\n", maxThird, bound);
  EXPECT_NEAR(maxThird, bound, 1e-3);
  EXPECT_LT(maxThird, 0.017);
}

}  // namespace
}  // namespace folar
