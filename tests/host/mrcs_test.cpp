// MRCS clustering (host/mrcs.h): unbiasedness of the representative estimate
// against a full matrix over many seeds, the exact limits (C >= N, identical
// and parallel columns), the partition and cost invariants, robustness, and a
// timing print.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <set>

#include "core/error.h"
#include "core/random.h"
#include "host/mrcs.h"

using namespace vsl;

namespace {

// A full matrix: P rows (all pixels) x N lights, row-major like ReducedMatrix.
struct Full {
  std::uint32_t rows = 0, cols = 0;
  std::vector<glm::vec3> rgb;
  glm::vec3& at(std::uint32_t i, std::uint32_t j) { return rgb[std::size_t(i) * cols + j]; }
  const glm::vec3& at(std::uint32_t i, std::uint32_t j) const {
    return rgb[std::size_t(i) * cols + j];
  }
};

// The reduced matrix made of the first r rows.
ReducedMatrix reduce(const Full& f, std::uint32_t r) {
  ReducedMatrix m;
  m.rows = r;
  m.cols = f.cols;
  m.rgb.assign(f.rgb.begin(), f.rgb.begin() + std::ptrdiff_t(std::size_t(r) * f.cols));
  return m;
}

glm::vec3 random_color(Pcg32& rng) { return {rng.uniform(), rng.uniform(), rng.uniform()}; }

// Independent uniform entries; every 10th column is zero in the reduced rows
// (but not in the others), every 10th + 5 is 1e-4 times smaller there.
Full random_full(std::uint32_t rows, std::uint32_t reduced, std::uint32_t n, std::uint64_t seed) {
  Pcg32 rng(seed, 7);
  Full f{rows, n, {}};
  f.rgb.resize(std::size_t(rows) * n);
  for (std::uint32_t i = 0; i < rows; ++i)
    for (std::uint32_t j = 0; j < n; ++j) {
      glm::vec3 v = random_color(rng);
      if (i < reduced && j % 10 == 0) v = glm::vec3(0.0f);
      if (i < reduced && j % 10 == 5) v *= 1e-4f;
      f.at(i, j) = v;
    }
  return f;
}

// A toy scene: pixels and lights in a box split by a wall at x = 0 with a
// window; a light contributes color * cos / (d^2 + 0.05) where it sees the
// pixel. The first `reduced` pixels all lie at x < 0, and the lights with
// j % 7 == 0 sit behind the wall (x > 0) away from the window, so their
// reduced columns are zero while they light the pixels at x > 0.
Full scene_full(std::uint32_t rows, std::uint32_t reduced, std::uint32_t n, std::uint64_t seed) {
  Pcg32 rng(seed, 9);
  auto in = [&](float lo, float hi) { return lo + (hi - lo) * rng.uniform(); };
  std::vector<glm::vec3> px(rows), pn(rows), albedo(rows), lp(n), lc(n);
  for (std::uint32_t i = 0; i < rows; ++i) {
    const bool left = i < reduced || i % 2 == 0;
    px[i] = {left ? in(-1.0f, -0.1f) : in(0.1f, 1.0f), in(-1.0f, 1.0f), -1.0f};
    pn[i] = {0.0f, 0.0f, 1.0f};  // a floor
    albedo[i] = 0.2f + 0.8f * random_color(rng);
  }
  for (std::uint32_t j = 0; j < n; ++j) {
    const bool hidden = j % 7 == 0;
    lp[j] = {hidden ? in(0.2f, 1.0f) : in(-1.0f, 1.0f), in(-1.0f, 1.0f), in(-0.8f, 1.0f)};
    lc[j] = random_color(rng) * (j % 3 == 0 ? 5.0f : 1.0f);
  }
  auto visible = [&](const glm::vec3& a, const glm::vec3& b) {
    if ((a.x < 0.0f) == (b.x < 0.0f)) return true;
    const float t = a.x / (a.x - b.x);  // crossing of x = 0
    const glm::vec3 q = a + t * (b - a);
    return q.y > 0.5f && q.z > 0.3f;  // the window
  };
  Full f{rows, n, {}};
  f.rgb.resize(std::size_t(rows) * n);
  for (std::uint32_t i = 0; i < rows; ++i)
    for (std::uint32_t j = 0; j < n; ++j) {
      const glm::vec3 d = lp[j] - px[i];
      const float d2 = glm::dot(d, d), cosine = glm::dot(d, pn[i]) / std::sqrt(d2);
      bool vis = cosine > 0.0f && visible(px[i], lp[j]);
      if (j % 7 == 0 && i < reduced) vis = false;  // hidden from every sampled pixel
      f.at(i, j) = vis ? albedo[i] * lc[j] * (cosine / (d2 + 0.05f)) : glm::vec3(0.0f);
    }
  return f;
}

std::vector<glm::dvec3> truth(const Full& f) {
  std::vector<glm::dvec3> t(f.rows, glm::dvec3(0.0));
  for (std::uint32_t i = 0; i < f.rows; ++i)
    for (std::uint32_t j = 0; j < f.cols; ++j) t[i] += glm::dvec3(f.at(i, j));
  return t;
}

std::vector<glm::dvec3> estimate(const Full& f, const std::vector<Representative>& reps) {
  std::vector<glm::dvec3> e(f.rows, glm::dvec3(0.0));
  for (const Representative& r : reps)
    for (std::uint32_t i = 0; i < f.rows; ++i) e[i] += double(r.weight) * glm::dvec3(f.at(i, r.light));
  return e;
}

double column_norm(const ReducedMatrix& m, std::uint32_t j) {
  double s = 0.0;
  for (std::uint32_t i = 0; i < m.rows; ++i) {
    const glm::dvec3 v(m.rgb[std::size_t(i) * m.cols + j]);
    s += glm::dot(v, v);
  }
  return std::sqrt(s);
}

// The clustering cost of a partition, computed independently of mrcs.cpp:
// the pairwise sum over i, j in K of |rho_i||rho_j| - rho_i . rho_j, as
// (sum |rho|)^2 - |sum rho|^2.
double partition_cost(const ReducedMatrix& m, const std::vector<std::uint32_t>& cluster_of,
                      std::uint32_t clusters) {
  std::vector<double> w(clusters, 0.0);
  std::vector<std::vector<glm::dvec3>> s(clusters, std::vector<glm::dvec3>(m.rows, glm::dvec3(0.0)));
  for (std::uint32_t j = 0; j < m.cols; ++j) {
    w[cluster_of[j]] += column_norm(m, j);
    for (std::uint32_t i = 0; i < m.rows; ++i)
      s[cluster_of[j]][i] += glm::dvec3(m.rgb[std::size_t(i) * m.cols + j]);
  }
  double cost = 0.0;
  for (std::uint32_t k = 0; k < clusters; ++k) {
    double s2 = 0.0;
    for (const glm::dvec3& v : s[k]) s2 += glm::dot(v, v);
    cost += std::max(0.0, w[k] * w[k] - s2);
  }
  return cost;
}

double total_norm(const ReducedMatrix& m) {
  double w = 0.0;
  for (std::uint32_t j = 0; j < m.cols; ++j) w += column_norm(m, j);
  return w;
}

// Checks the partition and the representatives: every light in exactly one
// of `clusters` non-empty clusters, representative k in cluster k, weight
// 1 / p with p the documented mixture probability.
void check_partition(const ReducedMatrix& m, const ClusterOptions& o,
                     const std::vector<Representative>& reps,
                     const std::vector<std::uint32_t>& cluster_of, std::uint32_t clusters) {
  ASSERT_EQ(reps.size(), clusters);
  ASSERT_EQ(cluster_of.size(), m.cols);
  std::vector<std::uint32_t> size(clusters, 0);
  std::vector<double> w(clusters, 0.0);
  for (std::uint32_t j = 0; j < m.cols; ++j) {
    ASSERT_LT(cluster_of[j], clusters);
    ++size[cluster_of[j]];
    w[cluster_of[j]] += column_norm(m, j);
  }
  for (std::uint32_t k = 0; k < clusters; ++k) {
    ASSERT_GT(size[k], 0u) << "cluster " << k;
    const Representative& r = reps[k];
    ASSERT_LT(r.light, m.cols);
    EXPECT_EQ(cluster_of[r.light], k);
    ASSERT_TRUE(std::isfinite(r.weight) && r.weight > 0.0f) << r.weight;
    double p = 1.0 / size[k];
    if (w[k] > 0.0 && size[k] > 1)
      p = (1.0 - o.uniform_mix) * column_norm(m, r.light) / w[k] + o.uniform_mix / size[k];
    EXPECT_NEAR(r.weight, 1.0 / p, 1e-5 / p) << "cluster " << k << " of " << size[k];
    if (size[k] == 1) {
      EXPECT_EQ(r.weight, 1.0f);
    }
  }
}

// Mean and standard error over seeds of the estimate, per pixel and channel
// and for a few aggregates; all must lie within 4 standard errors of the
// truth. Returns the largest relative standard error of the aggregates.
struct Aggregate {
  std::vector<std::uint32_t> pixels;
  const char* name;
};

void check_unbiased(const Full& f, std::uint32_t reduced, ClusterOptions o, int seeds,
                    const std::vector<Aggregate>& groups, double max_rel_se) {
  const ReducedMatrix m = reduce(f, reduced);
  const std::vector<glm::dvec3> t = truth(f);
  const std::size_t P = f.rows;
  std::vector<double> sum(3 * P, 0.0), sum2(3 * P, 0.0), gsum(groups.size(), 0.0),
      gsum2(groups.size(), 0.0);
  for (int s = 0; s < seeds; ++s) {
    o.seed = 1000 + std::uint64_t(s);
    const std::vector<glm::dvec3> e = estimate(f, cluster_lights(m, o));
    for (std::size_t i = 0; i < P; ++i)
      for (int c = 0; c < 3; ++c) {
        sum[3 * i + c] += e[i][c];
        sum2[3 * i + c] += e[i][c] * e[i][c];
      }
    for (std::size_t g = 0; g < groups.size(); ++g) {
      double x = 0.0;
      for (std::uint32_t i : groups[g].pixels) x += e[i].x + e[i].y + e[i].z;
      gsum[g] += x;
      gsum2[g] += x * x;
    }
  }
  const double S = seeds;
  auto z_of = [&](double s1, double s2, double expect, double* rel_se) {
    const double mean = s1 / S, var = std::max(0.0, s2 / S - mean * mean) * S / (S - 1);
    const double se = std::sqrt(var / S);
    if (rel_se) *rel_se = se / std::abs(expect);
    return se > 0.0 ? (mean - expect) / se : (std::abs(mean - expect) <= 1e-6 * std::abs(expect) ? 0.0 : 1e9);
  };
  for (std::size_t g = 0; g < groups.size(); ++g) {
    double expect = 0.0;
    for (std::uint32_t i : groups[g].pixels) expect += t[i].x + t[i].y + t[i].z;
    ASSERT_GT(expect, 0.0) << groups[g].name;
    double rel_se = 0.0;
    const double z = z_of(gsum[g], gsum2[g], expect, &rel_se);
    EXPECT_LT(std::abs(z), 4.0) << groups[g].name << ": mean off by " << z << " standard errors";
    EXPECT_LT(rel_se, max_rel_se) << groups[g].name << ": the check has too little power";
    std::printf("  %-22s z = %+.2f  relative SE %.4f\n", groups[g].name, z, rel_se);
  }
  // Per pixel and channel: 3P comparisons, so 4 standard errors each would
  // fail by chance with probability ~3P * 6e-5; count them instead and allow
  // the few a normal tail gives (expected 3P * 6.3e-5 < 0.1), none past 5.5.
  int over4 = 0;
  double zmax = 0.0;
  for (std::size_t k = 0; k < 3 * P; ++k) {
    if (t[k / 3][int(k % 3)] == 0.0) {
      EXPECT_EQ(sum[k], 0.0);
      continue;
    }
    const double z = std::abs(z_of(sum[k], sum2[k], t[k / 3][int(k % 3)], nullptr));
    over4 += z > 4.0;
    zmax = std::max(zmax, z);
  }
  std::printf("  per pixel: max |z| = %.2f, %d of %zu over 4\n", zmax, over4, 3 * P);
  EXPECT_LE(over4, 2);
  EXPECT_LT(zmax, 5.5);
}

std::vector<std::uint32_t> range(std::uint32_t a, std::uint32_t b) {
  std::vector<std::uint32_t> v(b - a);
  std::iota(v.begin(), v.end(), a);
  return v;
}

}  // namespace

TEST(Mrcs, UnbiasedRandomMatrix) {
  // 200 pixels, the first 16 sampled (3R = 48: exact directions), 400 lights.
  const Full f = random_full(200, 16, 400, 3);
  ClusterOptions o;
  o.clusters = 40;
  check_unbiased(f, 16, o, 2000,
                 {{range(0, 200), "all pixels"},
                  {range(0, 16), "sampled pixels"},
                  {range(16, 200), "other pixels"},
                  {range(100, 110), "ten pixels"}},
                 0.01);
}

TEST(Mrcs, UnbiasedScene) {
  // 40 sampled pixels (3R = 120 > 64: sketched directions).
  const std::uint32_t P = 200, R = 40;
  const Full f = scene_full(P, R, 500, 5);
  std::vector<std::uint32_t> right;  // pixels at x > 0: lit by the hidden lights
  for (std::uint32_t i = R; i < P; ++i)
    if (i % 2 == 1) right.push_back(i);
  // The hidden lights (zero reduced columns) carry a large share of those
  // pixels, so an estimator that never picked them would miss by far more
  // than 4 standard errors (relative SE < 3% below).
  double hidden = 0.0, all = 0.0;
  for (std::uint32_t i : right)
    for (std::uint32_t j = 0; j < f.cols; ++j) {
      const glm::vec3 v = f.at(i, j);
      all += v.x + v.y + v.z;
      if (j % 7 == 0) hidden += v.x + v.y + v.z;
    }
  std::printf("hidden lights: %.1f%% of the pixels behind the wall\n", 100.0 * hidden / all);
  EXPECT_GT(hidden, 0.2 * all);
  ClusterOptions o;
  o.clusters = 50;
  for (float u : {0.05f, 0.0f}) {
    o.uniform_mix = u;
    std::printf("uniform_mix %.2f\n", u);
    check_unbiased(f, R, o, 2000,
                   {{range(0, P), "all pixels"}, {range(0, R), "sampled pixels"},
                    {right, "pixels behind the wall"}},
                   0.03);
  }
}

TEST(Mrcs, UnbiasedSketchedRandom) {
  const Full f = random_full(120, 30, 300, 11);
  ClusterOptions o;
  o.clusters = 30;
  o.sketch_dims = 16;
  o.sampled_fraction = 0.3f;
  check_unbiased(f, 30, o, 1500, {{range(0, 120), "all pixels"}, {range(30, 120), "other pixels"}},
                 0.01);
}

TEST(Mrcs, AsManyClustersAsLightsIsExact) {
  const Full f = scene_full(60, 10, 50, 2);
  const ReducedMatrix m = reduce(f, 10);
  for (std::uint32_t c : {50u, 80u}) {
    ClusterOptions o;
    o.clusters = c;
    ClusterStats st;
    std::vector<std::uint32_t> of;
    const auto reps = cluster_lights(m, o, &st, &of);
    ASSERT_EQ(reps.size(), 50u);
    EXPECT_EQ(st.clusters, 50u);
    check_partition(m, o, reps, of, 50);
    std::set<std::uint32_t> lights;
    for (const auto& r : reps) {
      EXPECT_EQ(r.weight, 1.0f);
      lights.insert(r.light);
    }
    EXPECT_EQ(lights.size(), 50u);
    EXPECT_EQ(st.cost_final, 0.0);
    const auto e = estimate(f, reps), t = truth(f);
    for (std::uint32_t i = 0; i < f.rows; ++i)
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(e[i][k], t[i][k], 1e-12 * (1.0 + t[i][k]));
  }
}

TEST(Mrcs, IdenticalColumnsCollapse) {
  // 5 distinct random columns, 24 copies each in a shuffled order; C = 5 must
  // put each set of copies in one cluster at zero cost, and with u = 0 the
  // estimate of the reduced rows is then exact for every seed.
  for (std::uint32_t R : {8u, 40u}) {  // exact and sketched directions
    Pcg32 rng(17, 1);
    const std::uint32_t K = 5, N = 120;
    std::vector<std::uint32_t> kind(N);
    for (std::uint32_t j = 0; j < N; ++j) kind[j] = j % K;
    for (std::uint32_t j = N; j-- > 1;) std::swap(kind[j], kind[rng.next() % (j + 1)]);
    std::vector<glm::vec3> base(std::size_t(R) * K);
    for (auto& v : base) v = random_color(rng);
    ReducedMatrix m{R, N, std::vector<glm::vec3>(std::size_t(R) * N)};
    for (std::uint32_t i = 0; i < R; ++i)
      for (std::uint32_t j = 0; j < N; ++j) m.rgb[std::size_t(i) * N + j] = base[i * K + kind[j]];
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      ClusterOptions o;
      o.clusters = K;
      o.seed = seed;
      o.uniform_mix = 0.0f;
      ClusterStats st;
      std::vector<std::uint32_t> of;
      const auto reps = cluster_lights(m, o, &st, &of);
      check_partition(m, o, reps, of, K);
      const double W = total_norm(m);
      EXPECT_LE(st.cost_final, 1e-12 * W * W) << "R " << R << " seed " << seed;
      for (std::uint32_t j = 0; j < N; ++j)
        EXPECT_EQ(kind[reps[of[j]].light], kind[j]) << "light " << j << " seed " << seed;
      for (const auto& r : reps) EXPECT_NEAR(r.weight, float(N / K), 1e-4);
      EXPECT_LE(st.cost_final, st.cost_sampling + 1e-12 * W * W);
    }
  }
}

TEST(Mrcs, ParallelColumnsCostNothing) {
  // Columns s_j * v with power-of-two s_j: exactly parallel in float.
  const std::uint32_t R = 30, N = 200;
  Pcg32 rng(23, 1);
  std::vector<glm::vec3> v(R);
  for (auto& x : v) x = random_color(rng);
  ReducedMatrix m{R, N, std::vector<glm::vec3>(std::size_t(R) * N)};
  std::vector<float> scale(N);
  for (auto& s : scale) s = std::ldexp(1.0f, int(rng.next() % 9) - 4);
  for (std::uint32_t i = 0; i < R; ++i)
    for (std::uint32_t j = 0; j < N; ++j) m.rgb[std::size_t(i) * N + j] = scale[j] * v[i];
  const double W = total_norm(m);
  for (float u : {0.0f, 0.3f}) {
    ClusterOptions o;
    o.clusters = 16;
    o.uniform_mix = u;
    ClusterStats st;
    std::vector<std::uint32_t> of;
    const auto reps = cluster_lights(m, o, &st, &of);
    EXPECT_EQ(st.clusters, 16u);  // filled up by halving, though no split gains anything
    check_partition(m, o, reps, of, 16);
    EXPECT_LE(st.cost_sampling, 1e-12 * W * W);
    EXPECT_LE(st.cost_final, 1e-12 * W * W);
    if (u == 0.0f) {  // cost 0 and p proportional to the norm: the reduced image is exact
      glm::dvec3 e(0.0), t(0.0);
      for (const auto& r : reps) e += double(r.weight) * glm::dvec3(m.rgb[r.light]);
      for (std::uint32_t j = 0; j < N; ++j) t += glm::dvec3(m.rgb[j]);
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(e[k], t[k], 1e-5 * t[k]);
    }
  }
}

TEST(Mrcs, PartitionAndCosts) {
  const Full f = scene_full(40, 40, 3000, 8);
  const ReducedMatrix m = reduce(f, 40);
  const double W = total_norm(m);
  for (float frac : {0.0f, 0.5f, 1.0f}) {
    for (std::uint32_t dims : {0u, 64u}) {
      ClusterOptions o;
      o.clusters = 120;
      o.sampled_fraction = frac;
      o.sketch_dims = dims;
      ClusterStats st;
      std::vector<std::uint32_t> of;
      const auto reps = cluster_lights(m, o, &st, &of);
      EXPECT_EQ(st.clusters, 120u);
      check_partition(m, o, reps, of, 120);
      EXPECT_GE(st.empty_norm_columns, (3000u + 6) / 7);  // the hidden lights, at least
      EXPECT_LE(st.cost_final, st.cost_sampling * (1 + 1e-12));
      const double cost = partition_cost(m, of, 120);
      EXPECT_NEAR(st.cost_final, cost, 1e-9 * W * W);
      // Better than a random partition of the lights into as many clusters.
      std::vector<std::uint32_t> random_of(m.cols);
      Pcg32 rng(5, 5);
      for (auto& k : random_of) k = rng.next() % 120;
      const double random_cost = partition_cost(m, random_of, 120);
      std::printf("  fraction %.1f sketch %2u: cost sampling %.4g final %.4g (random %.4g, "
                  "W^2 %.4g)\n",
                  frac, dims, st.cost_sampling, st.cost_final, random_cost, W * W);
      EXPECT_LT(st.cost_final, 0.5 * random_cost);
    }
  }
}

TEST(Mrcs, Deterministic) {
  const Full f = scene_full(30, 30, 2000, 4);
  const ReducedMatrix m = reduce(f, 30);
  ClusterOptions o;
  o.clusters = 100;
  std::vector<std::uint32_t> of1, of2, of3;
  const auto a = cluster_lights(m, o, nullptr, &of1);
  const auto b = cluster_lights(m, o, nullptr, &of2);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].light, b[k].light);
    EXPECT_EQ(a[k].weight, b[k].weight);
  }
  EXPECT_EQ(of1, of2);
  o.seed = 2;
  const auto c = cluster_lights(m, o, nullptr, &of3);
  EXPECT_NE(of1, of3);
}

TEST(Mrcs, Robustness) {
  ClusterOptions o;
  o.clusters = 10;
  ClusterStats st;
  std::vector<std::uint32_t> of;
  {  // all zero: uniform picks, the weights are the cluster sizes
    ReducedMatrix m{5, 100, std::vector<glm::vec3>(500, glm::vec3(0.0f))};
    const auto reps = cluster_lights(m, o, &st, &of);
    EXPECT_EQ(st.clusters, 10u);
    EXPECT_EQ(st.empty_norm_columns, 100u);
    EXPECT_EQ(st.cost_final, 0.0);
    check_partition(m, o, reps, of, 10);
    double sum = 0.0;
    for (const auto& r : reps) sum += r.weight;
    EXPECT_EQ(sum, 100.0);
  }
  {  // no rows: every column empty
    ReducedMatrix m{0, 30, {}};
    const auto reps = cluster_lights(m, o, &st, &of);
    EXPECT_EQ(reps.size(), 10u);
    check_partition(m, o, reps, of, 10);
  }
  {  // one light
    ReducedMatrix m{3, 1, {glm::vec3(1.0f), glm::vec3(0.0f), glm::vec3(2.0f)}};
    const auto reps = cluster_lights(m, o, &st, &of);
    ASSERT_EQ(reps.size(), 1u);
    EXPECT_EQ(reps[0].light, 0u);
    EXPECT_EQ(reps[0].weight, 1.0f);
  }
  {  // one row, one cluster, a mix of empty and non-empty columns
    const Full f = random_full(1, 1, 50, 3);
    const ReducedMatrix m = reduce(f, 1);
    for (std::uint32_t c : {1u, 2u, 7u}) {
      ClusterOptions oc = o;
      oc.clusters = c;
      const auto reps = cluster_lights(m, oc, &st, &of);
      check_partition(m, oc, reps, of, c);
      EXPECT_EQ(st.empty_norm_columns, 5u);
      EXPECT_LE(st.cost_final, st.cost_sampling);
    }
  }
  {  // one huge and many tiny columns, u = 0 and u = 1
    const std::uint32_t N = 64;
    ReducedMatrix m{2, N, std::vector<glm::vec3>(2 * N, glm::vec3(1e-30f))};
    m.rgb[3] = glm::vec3(1e30f);
    for (float u : {0.0f, 1.0f}) {
      ClusterOptions ou = o;
      ou.uniform_mix = u;
      const auto reps = cluster_lights(m, ou, &st, &of);
      check_partition(m, ou, reps, of, 10);
    }
  }
  {  // empty input: no representatives
    ReducedMatrix m{300, 0, {}};
    EXPECT_TRUE(cluster_lights(m, o, &st, &of).empty());
    EXPECT_EQ(st.clusters, 0u);
    EXPECT_TRUE(of.empty());
  }
  {  // bad input throws
    ReducedMatrix m{2, 3, std::vector<glm::vec3>(5, glm::vec3(1.0f))};
    EXPECT_THROW(cluster_lights(m, o), Error);
    m.rgb.resize(6, glm::vec3(1.0f));
    ClusterOptions bad = o;
    bad.clusters = 0;
    EXPECT_THROW(cluster_lights(m, bad), Error);
    bad = o;
    bad.sampled_fraction = 1.5f;
    EXPECT_THROW(cluster_lights(m, bad), Error);
    bad = o;
    bad.uniform_mix = std::nanf("");
    EXPECT_THROW(cluster_lights(m, bad), Error);
    m.rgb[4].y = std::nanf("");
    EXPECT_THROW(cluster_lights(m, o), Error);
    m.rgb[4].y = INFINITY;
    EXPECT_THROW(cluster_lights(m, o), Error);
  }
}

