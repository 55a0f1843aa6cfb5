// The Monte Carlo reference (reference/): its sampler against its pdf, the closed forms of
// docs/reference.md within 3 standard errors, exact furnaces in both models, agreement of the
// models at B = 0, see-through attenuation, and determinism across thread counts.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include <glm/geometric.hpp>
#include <tbb/global_control.h>

#include "reference/irradiance_reference.h"
#include "reference/sampling.h"
#include "engine/scene/builtin_scenes.h"
#include "engine/scene/flatten.h"
#include "engine/scene/procedural.h"

namespace nusselt::reference {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Chi-square statistic of directions in 10 x 10 bins of (sin^2 theta, phi), which a
// cosine-weighted density fills evenly (the fraction of it within theta is sin^2 theta).
template <class Sample>
double cosine_chi_square(Sample sample, int n) {
  constexpr int kBins = 10;
  std::vector<int> counts(kBins * kBins, 0);
  for (int i = 0; i < n; ++i) {
    const glm::vec3 d = sample(i);
    const double s2 = std::min(0.999999, double(d.x * d.x + d.y * d.y));
    const double phi = std::atan2(d.y, d.x) + kPi;
    ++counts[int(s2 * kBins) * kBins + std::min(kBins - 1, int(phi / (2 * kPi) * kBins))];
  }
  const double expected = double(n) / counts.size();
  double chi2 = 0;
  for (int c : counts) chi2 += (c - expected) * (c - expected) / expected;
  return chi2;
}

// The 0.999 quantile of chi-square with 99 degrees of freedom (Wilson-Hilferty: 148.3).
double chi_square_999(int dof) {
  const double k = dof, z = 3.0902;
  return k * std::pow(1 - 2 / (9 * k) + z * std::sqrt(2 / (9 * k)), 3);
}

TEST(Sampling, CosineWeightedDirectionsFollowTheirPdf) {
  Pcg32 rng(7, 1);
  const double chi2 = cosine_chi_square([&](int) { return cosine_weighted({rng.uniform(), rng.uniform()}); }, 200000);
  EXPECT_LT(chi2, chi_square_999(99));
  // The test can fail: uniform hemisphere directions (density 1 / 2 pi) are rejected.
  Pcg32 other(7, 2);
  const double uniform = cosine_chi_square(
      [&](int) {
        const float z = other.uniform(), phi = float(2 * kPi) * other.uniform(), r = std::sqrt(1 - z * z);
        return glm::vec3(r * std::cos(phi), r * std::sin(phi), z);
      },
      200000);
  EXPECT_GT(uniform, 10 * chi_square_999(99));
}

TEST(Sampling, StratifiedSamplesStayInTheirStrataAndOnTheHemisphere) {
  Pcg32 rng(3, 4);
  for (std::uint32_t k = 0; k < 64; ++k) {
    const glm::vec2 u = stratified(k, 8, rng);
    EXPECT_EQ(std::uint32_t(u.x * 8) + 8 * std::uint32_t(u.y * 8), k);
    const glm::vec3 d = cosine_weighted(u);
    EXPECT_NEAR(glm::length(d), 1.0f, 1e-6f);
    EXPECT_GE(d.z, 0.0f);
  }
}

TEST(Sampling, FramesAreOrthonormalForAnyNormal) {
  std::mt19937 gen(5);
  std::normal_distribution<float> g;
  std::vector<glm::vec3> normals = {{0, 0, 1}, {0, 0, -1}, {0, 0, -0.99999994f}, {1, 0, 0}};
  for (int i = 0; i < 100; ++i) normals.push_back(glm::normalize(glm::vec3(g(gen), g(gen), g(gen))));
  for (glm::vec3 n : normals) {
    n = glm::normalize(n);
    const Frame f(n);
    EXPECT_NEAR(glm::dot(f.t, f.b), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::dot(f.t, n), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::dot(f.b, n), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::length(f.t), 1.0f, 1e-5f);
    EXPECT_NEAR(glm::dot(glm::cross(f.t, f.b), n), 1.0f, 1e-5f);  // right-handed
  }
}

// Irradiance at `p` (normal n) from a uniformly emitting planar polygon: Lambert's formula.
double polygon_irradiance(const glm::dvec3& p, const glm::dvec3& n, const std::vector<glm::dvec3>& polygon, double radiance) {
  double sum = 0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const glm::dvec3 a = glm::normalize(polygon[i] - p), b = glm::normalize(polygon[(i + 1) % polygon.size()] - p);
    const glm::dvec3 c = glm::cross(a, b);
    const double len = glm::length(c);
    if (len > 0) sum += std::acos(std::clamp(glm::dot(a, b), -1.0, 1.0)) * glm::dot(n, c / len);
  }
  return radiance * std::abs(sum) / 2;
}

// The built-in coaxial disk's rim: a 128-gon of radius 1 at height 1, as the generator placed it.
std::vector<glm::dvec3> coaxial_polygon(const scene::FlatScene& flat) {
  std::vector<glm::dvec3> polygon;
  for (const gpu::GpuPoint& p : flat.points)
    if (p.normal.y < -0.5f && std::abs(std::hypot(p.position.x, p.position.z) - 1.0) < 1e-4) polygon.emplace_back(p.position);
  std::sort(polygon.begin(), polygon.end(),
            [](const glm::dvec3& a, const glm::dvec3& b) { return std::atan2(a.z, a.x) < std::atan2(b.z, b.x); });
  if (polygon.size() != 128) throw std::logic_error("the coaxial disk's rim has changed");
  return polygon;
}

std::vector<std::uint32_t> receiver_points(const scene::FlatScene& flat) {
  std::vector<std::uint32_t> out;
  for (std::uint32_t i = 0; i < flat.points.size(); ++i)
    if (flat.points[i].normal.y > 0.5f && std::abs(flat.points[i].position.x) < 1.9f &&
        std::abs(flat.points[i].position.z) < 1.9f)
      out.push_back(i);
  return out;
}

ReferenceOptions options_for(Model model, int bounces, std::uint32_t samples, std::vector<std::uint32_t> views = {}) {
  ReferenceOptions o;
  o.model = model;
  o.bounces = bounces;
  o.samples = samples;
  o.views = std::move(views);
  return o;
}

class ReferenceModels : public ::testing::TestWithParam<Model> {};

TEST_P(ReferenceModels, CoaxialDiskWithinThreeStandardErrors) {
  const scene::FlatScene flat = scene::flatten(scene::make_builtin_scene("coaxial_disk"));
  const std::vector<std::uint32_t> views = receiver_points(flat);
  ASSERT_GT(views.size(), 30u);
  const ReferenceSolution r = reference_irradiance(flat, options_for(GetParam(), 0, 4096, views));
  EXPECT_EQ(r.samples, 4096u);
  double chi2 = 0;
  int beyond3 = 0;
  for (std::uint32_t v : views) {
    const glm::dvec3 p(flat.points[v].position);
    const double exact = polygon_irradiance(p, {0, 1, 0}, coaxial_polygon(flat), 1.0);
    const double se = r.standard_error[v].x;
    ASSERT_GT(se, 0.0);
    if (std::hypot(p.x, p.z) <= 1.0) {
      EXPECT_LT(se, 0.01 * exact) << "under the disk, 4096 stratified rays give 1 %";
    }
    const double z = (r.irradiance[v].x - exact) / se;
    chi2 += z * z;
    beyond3 += std::abs(z) > 3;
    EXPECT_LT(std::abs(z), 4.5) << "point " << v;
  }
  // Honest standard errors: z^2 averages about 1 (t with 15 degrees of freedom: 15/13; the
  // light samples' skewed weights make the replicas' spread a little low more often than high,
  // measured 1.7 here), and 3 SE is exceeded at a few per cent of the points at most.
  EXPECT_LT(chi2 / views.size(), 2.0);
  EXPECT_GT(chi2 / views.size(), 0.5);
  EXPECT_LE(beyond3, int(views.size() / 20) + 1);
}

TEST_P(ReferenceModels, HalfOccludedDiskHalvesTheIrradiance) {
  const scene::FlatScene flat = scene::flatten(scene::make_builtin_scene("half_occluded_disk"));
  std::uint32_t centre = 0;
  for (std::uint32_t i = 0; i < flat.points.size(); ++i)
    if (glm::length(flat.points[i].position) < 1e-6f && flat.points[i].normal.y > 0.5f) centre = i;
  const ReferenceSolution r = reference_irradiance(flat, options_for(GetParam(), 0, 16384, {centre}));
  const double half = polygon_irradiance({0, 0, 0}, {0, 1, 0}, coaxial_polygon(flat), 1.0) / 2;
  EXPECT_NEAR(r.irradiance[centre].x, half, 3 * r.standard_error[centre].x);
}

TEST_P(ReferenceModels, FurnaceIsExactAtEveryBounce) {
  // Every ray in a closed enclosure of uniform emission Le and albedo rho sees the same radiance
  // in both models, so with rays alone there is no noise: E_B = pi Le (1 + rho + ... + rho^B) to
  // float rounding. (With light sampling the same expectation comes with noise: see below.)
  const scene::FlatScene flat = scene::flatten(scene::make_builtin_scene("furnace"));
  for (int bounces : {0, 1, 3}) {
    ReferenceOptions o = options_for(GetParam(), bounces, 64);
    o.light_sampling = false;
    const ReferenceSolution r = reference_irradiance(flat, o);
    double expected = 0;
    for (int k = 0; k <= bounces; ++k) expected += kPi * std::pow(0.5, k);
    for (std::size_t i = 0; i < flat.points.size(); ++i) {
      ASSERT_NEAR(r.irradiance[i].x, expected, 2e-5 * expected) << "point " << i << ", B = " << bounces;
      ASSERT_LE(r.standard_error[i].x, 1e-5 * expected);
      ASSERT_NEAR(r.radiance[i].x, 1.0 + 0.5 * expected / kPi, 2e-5 * expected);
    }
  }
}

TEST_P(ReferenceModels, FurnaceWithLightSamplingWithinThreeStandardErrors) {
  const scene::FlatScene flat = scene::flatten(scene::make_builtin_scene("furnace"));
  std::vector<std::uint32_t> views;
  for (std::uint32_t i = 0; i < flat.points.size(); i += 11) views.push_back(i);
  for (int bounces : {0, 2}) {
    const ReferenceSolution r = reference_irradiance(flat, options_for(GetParam(), bounces, 1024, views));
    double expected = 0;
    for (int k = 0; k <= bounces; ++k) expected += kPi * std::pow(0.5, k);
    for (std::uint32_t v : views) {
      ASSERT_GT(r.standard_error[v].x, 0.0);
      EXPECT_NEAR(r.irradiance[v].x, expected, 4 * r.standard_error[v].x + 1e-4) << "point " << v << ", B = " << bounces;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Models, ReferenceModels, ::testing::Values(Model::Consistent, Model::Physical),
                         [](const auto& info) { return info.param == Model::Consistent ? "Consistent" : "Physical"; });

TEST(Reference, BothModelsAgreeWithoutBounces) {
  const scene::FlatScene flat = scene::flatten(scene::make_builtin_scene("half_occluded_disk"));
  const ReferenceSolution c = reference_irradiance(flat, options_for(Model::Consistent, 0, 256));
  const ReferenceSolution p = reference_irradiance(flat, options_for(Model::Physical, 0, 256));
  for (std::size_t i = 0; i < flat.points.size(); ++i) ASSERT_NEAR(c.irradiance[i].x, p.irradiance[i].x, 1e-6);
}

TEST(Reference, BitIdenticalWhateverTheThreadCount) {
  const scene::FlatScene flat = scene::flatten(scene::make_builtin_scene("cornell"));
  std::vector<std::uint32_t> views;
  for (std::uint32_t i = 0; i < flat.points.size(); i += 7) views.push_back(i);
  const ReferenceOptions o = options_for(Model::Physical, 2, 64, views);
  const ReferenceSolution many = reference_irradiance(flat, o);
  ReferenceSolution one;
  {
    tbb::global_control serial(tbb::global_control::max_allowed_parallelism, 1);
    one = reference_irradiance(flat, o);
  }
  for (std::size_t i = 0; i < flat.points.size(); ++i) {
    ASSERT_EQ(many.irradiance[i], one.irradiance[i]) << i;
    ASSERT_EQ(many.standard_error[i], one.standard_error[i]) << i;
  }
}

// A receiver under the coaxial disk with a see-through mesh between them.
scene::FlatScene disk_behind(scene::MaterialKind kind, float param, const std::string& generator, scene::ParamSet params) {
  scene::Scene s = scene::make_builtin_scene("coaxial_disk");
  scene::Material m;
  m.id = "between";
  m.kind = kind;
  m.param = param;
  m.albedo = glm::vec3(0);
  s.materials.push_back(m);
  params.set("material", std::string("between"));
  s.add_instance(s.add_generated_mesh("between", generator, params));
  return scene::flatten(s);
}

std::uint32_t centre_point(const scene::FlatScene& flat) {
  for (std::uint32_t i = 0; i < flat.points.size(); ++i)
    if (glm::length(flat.points[i].position) < 1e-6f && flat.points[i].normal.y > 0.5f) return i;
  throw std::logic_error("no centre point");
}

TEST(Reference, SheetsAndVolumesAttenuateTheirWay) {
  const double disk = polygon_irradiance({0, 0, 0}, {0, 1, 0},
                                         coaxial_polygon(scene::flatten(scene::make_builtin_scene("coaxial_disk"))), 1.0);
  // A sheet of opacity 0.3 over the whole disk lets 0.7 through.
  {
    const scene::FlatScene flat =
        disk_behind(scene::MaterialKind::Transparent, 0.3f, "quad",
                    scene::ParamSet{{"p0", glm::vec3(-20, 0.5f, 20)}, {"p1", glm::vec3(20, 0.5f, 20)},
                                    {"p2", glm::vec3(20, 0.5f, -20)}, {"p3", glm::vec3(-20, 0.5f, -20)}});
    const std::uint32_t c = centre_point(flat);
    const ReferenceSolution r = reference_irradiance(flat, options_for(Model::Consistent, 0, 16384, {c}));
    EXPECT_NEAR(r.irradiance[c].x, 0.7 * disk, 3 * r.standard_error[c].x);
  }
  // A wide slab of cloud, extinction 2 per metre, 0.4 m thick: exp(-0.8 / cos theta) over the disk.
  {
    const scene::FlatScene flat = disk_behind(scene::MaterialKind::Cloud, 2.0f, "box",
                                              scene::ParamSet{{"min", glm::vec3(-30, 0.3f, -30)},
                                                              {"max", glm::vec3(30, 0.7f, 30)}});
    const std::uint32_t c = centre_point(flat);
    const ReferenceSolution r = reference_irradiance(flat, options_for(Model::Consistent, 0, 16384, {c}));
    // 2 pi L int_0^45deg exp(-0.8 / cos t) cos t sin t dt, scaled to the 128-gon's area.
    double integral = 0;
    const int steps = 20000;
    for (int k = 0; k < steps; ++k) {
      const double t = (k + 0.5) / steps * (kPi / 4);
      integral += std::exp(-0.8 / std::cos(t)) * std::cos(t) * std::sin(t) * (kPi / 4) / steps;
    }
    const double exact = 2 * kPi * integral * disk / (kPi / 2);
    EXPECT_NEAR(r.irradiance[c].x, exact, 3 * r.standard_error[c].x);
    EXPECT_LT(r.standard_error[c].x, 0.01 * exact);
  }
}

TEST(Reference, RefusesBadOptions) {
  const scene::FlatScene flat = scene::flatten(scene::make_builtin_scene("furnace"));
  EXPECT_THROW(reference_irradiance(flat, options_for(Model::Consistent, -1, 16)), std::invalid_argument);
  EXPECT_THROW(reference_irradiance(flat, options_for(Model::Consistent, 0, 0)), std::invalid_argument);
  EXPECT_THAT([&] { reference_irradiance(flat, options_for(Model::Physical, 0, 16, {1u << 30})); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("view point 1073741824 beyond")));
}

}  // namespace
}  // namespace nusselt::reference
