// The mixed-mode law's vectorised element loop against its scalar loop: on a row of element
// pairs in every state (compressed, pre-peak in tension and slip, softening, already damaged,
// broken, breaking), step after step, the forces, damage, broken flags, modes and the list of
// elements that broke must be the same bit for bit, on whatever instruction set this processor
// can run (each in turn).
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <random>

#include <hwy/highway.h>

#include "crackle/vector_loops.hpp"
#include "laws.hpp"

namespace {

using crackle::Index;

// `count` pairs of triangles (6 nodes each, as fixture::makePair) at random orientations, each
// with one crack element.
crackle::Model pairs(Index count, std::mt19937& rng) {
  crackle::Model m;
  m.nodes.resize(6 * count);
  m.triangles.resize(2 * count);
  m.cracks.resize(count);
  std::uniform_real_distribution<double> angle(0.0, 6.283185307179586), length(0.5, 2.0);
  for (Index k = 0; k < count; ++k) {
    const double a = angle(rng), L = length(rng), h = 0.8 * L, c = std::cos(a), s = std::sin(a);
    const double local[6][2] = {{0, 0}, {L, 0}, {0.5 * L, -h}, {0, 0}, {L, 0}, {0.5 * L, h}};
    for (Index i = 0; i < 6; ++i) {
      m.nodes.X[6 * k + i] = 10.0 * k + c * local[i][0] - s * local[i][1];
      m.nodes.Y[6 * k + i] = s * local[i][0] + c * local[i][1];
      m.nodes.mass[6 * k + i] = 1.0;
    }
    m.triangles.nodes[2 * k] = {6 * k, 6 * k + 2, 6 * k + 1};
    m.triangles.nodes[2 * k + 1] = {6 * k + 3, 6 * k + 4, 6 * k + 5};
    m.triangles.h[2 * k] = m.triangles.h[2 * k + 1] = h;
    // Every other element listed from its other end: the side of its normal must not matter.
    m.cracks.nodes[k] = k % 2 ? std::array<Index, 4>{6 * k + 1, 6 * k, 6 * k + 4, 6 * k + 3}
                              : std::array<Index, 4>{6 * k, 6 * k + 1, 6 * k + 3, 6 * k + 4};
    m.cracks.tri_a[k] = 2 * k;
    m.cracks.tri_b[k] = 2 * k + 1;
    m.cracks.length0[k] = L;
    m.cracks.h[k] = h;
  }
  return m;
}

bool sameBits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

}  // namespace

namespace {

void compareLoops() {
  using laws::MixedMode;
  // 203 elements: groups of every vector width (2, 4, 8) and a remainder.
  constexpr Index kCount = 203;
  std::mt19937 rng(20261222);
  crackle::Model scalar_model = pairs(kCount, rng);
  crackle::Model vector_model = scalar_model;
  MixedMode scalar_law = laws::makeLaw<MixedMode>(), vector_law = laws::makeLaw<MixedMode>();
  scalar_law.setup(scalar_model, {0, kCount});
  vector_law.setup(vector_model, {0, kCount});
  // The peak opening o_p = 2 h f_t / p_n and the softening length G_I / (f_t int z): separations
  // drawn around them reach every branch of the law.
  const double o_p = 2.0 * 1.0 * laws::kFt / laws::kPn, o_soft = laws::kGI / (laws::kFt * 0.3863);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> kind(0, 9);
  std::vector<Index> scalar_broke, vector_broke;
  long broke = 0, damaged = 0;
  for (int step = 0; step < 40; ++step) {
    // Most elements move within the pre-peak range (the vectorised path), a few far beyond it.
    for (Index k = 0; k < kCount; ++k) {
      const double scale = kind(rng) == 0 ? 0.2 * o_soft : 0.3 * o_p;
      for (Index b : {6 * k + 3, 6 * k + 4}) {
        const double dx = scale * unit(rng), dy = scale * unit(rng);
        scalar_model.nodes.ux[b] += dx;
        scalar_model.nodes.uy[b] += dy;
        vector_model.nodes.ux[b] += dx;
        vector_model.nodes.uy[b] += dy;
      }
    }
    for (crackle::Model* m : {&scalar_model, &vector_model}) {
      std::fill(m->nodes.fx.begin(), m->nodes.fx.end(), 0.0);
      std::fill(m->nodes.fy.begin(), m->nodes.fy.end(), 0.0);
    }
    scalar_broke.clear();
    vector_broke.clear();
    crackle::setVectorLoops(false);
    scalar_law.addForces(scalar_model, {0, kCount}, scalar_broke);
    crackle::setVectorLoops(true);
    vector_law.addForces(vector_model, {0, kCount}, vector_broke);
    INFO("step " << step << ", vectorised loop on " << std::string(crackle::vectorTarget()));
    REQUIRE(sameBits(scalar_model.nodes.fx, vector_model.nodes.fx));
    REQUIRE(sameBits(scalar_model.nodes.fy, vector_model.nodes.fy));
    REQUIRE(sameBits(scalar_model.cracks.damage, vector_model.cracks.damage));
    REQUIRE(sameBits(scalar_model.cracks.damage_I, vector_model.cracks.damage_I));
    REQUIRE(sameBits(scalar_model.cracks.damage_II, vector_model.cracks.damage_II));
    REQUIRE(sameBits(scalar_law.elementData().reached, vector_law.elementData().reached));
    REQUIRE(scalar_model.cracks.broken == vector_model.cracks.broken);
    REQUIRE(scalar_model.cracks.mode == vector_model.cracks.mode);
    REQUIRE(scalar_broke == vector_broke);
    broke += static_cast<long>(scalar_broke.size());
  }
  for (Index k = 0; k < kCount; ++k) damaged += scalar_model.cracks.damage[k] > 0.0 && !scalar_model.cracks.broken[k];
  // The run went through every state: some elements broke, some are damaged, most are intact.
  CHECK(broke >= 5);
  CHECK(damaged >= 1);
  CHECK(broke + damaged < kCount / 2);
}

}  // namespace

TEST_CASE("mixed_mode: the vectorised element loop gives the scalar loop's forces, damage and breaks bit for bit") {
  // Every instruction set compiled in that this processor runs (SSE4, AVX2, AVX-512 ...).
  int targets = 0;
  for (int64_t t = hwy::SupportedTargets() & HWY_TARGETS; t != 0; t &= t - 1) {
    hwy::SetSupportedTargetsForTest(t & -t);
    INFO("instruction set " << std::string(hwy::TargetName(t & -t)));
    compareLoops();
    ++targets;
  }
  hwy::SetSupportedTargetsForTest(0);
  CHECK(targets >= 1);
}
