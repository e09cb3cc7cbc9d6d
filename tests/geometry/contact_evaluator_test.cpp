// Elastic-foundation contact evaluation: analytic references, mechanics, invariance, determinism, coherence.
#include "AllocationCounter.h"

#include "geometry/ContactEvaluator.h"
#include "geometry/ContactSurface.h"
#include "geometry/ContactTestSurfaces.h"
#include "geometry/ElasticFoundation.h"
#include "geometry/MeshGenerators.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <memory>
#include <random>
#include <vector>

using namespace kneesim::geometry;
using kneesim::test::AllocationScope;
using Eigen::Isometry3d;

namespace {

const ElasticMaterial kCartilage{5e6, 0.45};  // thesis ch. 6

Isometry3d pose(const Vec3& axis, double angle, const Vec3& p) {
  Isometry3d X = Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  X.translation() = p;
  return X;
}

// Adaptive Simpson quadrature of f on [a, b] to relative tolerance rel (recursion at most 40 deep).
double simpson(const std::function<double(double)>& f, double a, double b, double fa, double fm, double fb,
               double whole, double tol, int depth) {
  const double m = 0.5 * (a + b), lm = 0.5 * (a + m), rm = 0.5 * (m + b);
  const double flm = f(lm), frm = f(rm);
  const double left = (m - a) / 6 * (fa + 4 * flm + fm), right = (b - m) / 6 * (fm + 4 * frm + fb);
  if (depth <= 0 || std::fabs(left + right - whole) <= 15 * tol) return left + right + (left + right - whole) / 15;
  return simpson(f, a, m, fa, flm, fm, left, tol / 2, depth - 1) + simpson(f, m, b, fm, frm, fb, right, tol / 2, depth - 1);
}
double integrate(const std::function<double(double)>& f, double a, double b, double rel) {
  // A first estimate from 64 panels sets the absolute tolerance.
  double estimate = 0;
  for (int i = 0; i < 64; ++i) {
    const double x0 = a + (b - a) * i / 64, x1 = a + (b - a) * (i + 1) / 64;
    estimate += (x1 - x0) / 6 * (f(x0) + 4 * f(0.5 * (x0 + x1)) + f(x1));
  }
  const double fa = f(a), fb = f(b), fm = f(0.5 * (a + b));
  return simpson(f, a, b, fa, fm, fb, (b - a) / 6 * (fa + 4 * fm + fb), rel * std::fabs(estimate), 40);
}

// The knee-like pair at 2 x 6500 triangles, tibia casting (3 mm), femur target (3 mm).
struct Knee {
  ContactSurface tibia{makeTibialLikeSurface(6500), 0.003, kCartilage};
  ContactSurface femur{makeFemoralLikeSurface(6500), 0.003, kCartilage};
  Isometry3d X_G_tibia = pose(Vec3(0.3, -1, 0.2), 0.7, Vec3(0.1, 0.9, -0.2));
  Isometry3d X_G_femur = X_G_tibia * kneeContactPose();
};
Knee& knee() {
  static Knee k;
  return k;
}

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool sameBits(const Vec3& a, const Vec3& b) { return std::memcmp(a.data(), b.data(), 3 * sizeof(double)) == 0; }

}  // namespace

TEST_CASE("FlatPunchGivesUniformPressure", "[contact]") {
  // Two parallel planes overlapping by δ: every casting triangle carries exactly p(δ) (1e-12 rel), for both laws
  // and both formulations; the total force is p(δ) times the casting area, along the casting normal.
  const double delta = 2e-4, h1 = 0.002, h2 = 0.003;
  const ElasticMaterial stiff{12e6, 0.3};
  const ContactSurface layer(makeGridPatch(20, 20, 0.01, 0.01), h1, kCartilage);  // normal +z
  const ContactSurface punch(
      makeHeightField(13, 11, -0.007, 0.007, -0.006, 0.006, [](double, double) { return 0.0; }, false), h2, stiff);
  const Isometry3d X_G_layer = Isometry3d::Identity();
  const Isometry3d X_G_punch = pose(Vec3::UnitZ(), 0, Vec3(0, 0, -delta));
  const double K1 = confinedModulus(kCartilage), K2 = confinedModulus(stiff);
  for (PressureLaw law : {PressureLaw::Linear, PressureLaw::Logarithmic}) {
    for (ContactFormulation form : {ContactFormulation::Lumped, ContactFormulation::VariableThickness}) {
      ContactOptions o;
      o.law = law;
      o.formulation = form;
      ContactEvaluator eval(layer, punch, o);
      const ContactResult& r = eval.evaluate(X_G_layer, X_G_punch);
      const double expected = form == ContactFormulation::Lumped ? layerPressure(law, K1, h1 + h2, delta)
                                                                 : seriesPressure(law, K1, h1, K2, h2, delta);
      REQUIRE(r.contactTriangles == 800);
      for (double p : eval.pressure()) REQUIRE(p == Approx(expected).epsilon(1e-12));
      for (double d : eval.depth()) REQUIRE(d == Approx(delta).epsilon(1e-12));
      CHECK(r.contactArea == Approx(1e-4).epsilon(1e-12));
      CHECK(r.meanPressure == Approx(expected).epsilon(1e-12));
      CHECK(r.maxPressure == Approx(expected).epsilon(1e-12));
      CHECK(r.topFractionMeanPressure == Approx(expected).epsilon(1e-12));
      CHECK(r.onCasting.force_G.z() == Approx(-expected * 1e-4).epsilon(1e-12));
      CHECK(std::hypot(r.onCasting.force_G.x(), r.onCasting.force_G.y()) < 1e-12 * expected * 1e-4);
      CHECK(r.centreOfPressure_G.norm() < 1e-15);
    }
  }
}

TEST_CASE("SphereOnElasticLayerMatchesAnalyticForce", "[contact]") {
  // A rigid sphere (radius R) indents a flat layer (thickness h) by δ. Foundation integral:
  //   F = ∫_0^a p(d(r)) 2πr dr,  d(r) = δ - (R - sqrt(R² - r²)),  a = sqrt(2Rδ - δ²),
  // by adaptive quadrature. The discrete force agrees within 0.5% at three depths, for both laws.
  const double R = 0.02, h = 0.002;
  const ContactSurface layer(makeGridPatch(200, 200, 0.01, 0.01), h, kCartilage);  // 0.05 mm cells
  const double L = 0.0055;
  const ContactSurface sphere(
      makeHeightField(150, 150, -L, L, -L, L, [R](double x, double y) { return -std::sqrt(R * R - x * x - y * y); },
                      false),
      0.0, kCartilage);  // rigid; normals point down, out of the sphere
  const double K = confinedModulus(kCartilage);
  for (PressureLaw law : {PressureLaw::Linear, PressureLaw::Logarithmic}) {
    ContactOptions o;
    o.law = law;
    ContactEvaluator eval(layer, sphere, o);
    for (double delta : {1e-4, 2.5e-4, 4e-4}) {
      const double a = std::sqrt(2 * R * delta - delta * delta);
      auto integrand = [&](double r) {
        const double d = delta - (R - std::sqrt(R * R - r * r));
        return layerPressure(law, K, h, d) * 2 * M_PI * r;
      };
      const double reference = integrate(integrand, 0, a, 1e-12);
      const ContactResult& res = eval.evaluate(Isometry3d::Identity(), pose(Vec3::UnitZ(), 0, Vec3(0, 0, R - delta)));
      INFO("law " << int(law) << " delta " << delta << " F " << -res.onCasting.force_G.z() << " reference " << reference);
      CHECK(-res.onCasting.force_G.z() == Approx(reference).epsilon(0.005));
      CHECK(res.contactArea == Approx(M_PI * a * a).epsilon(0.01));
    }
  }
  // Linear law, closed form: F = (K/h) π [ (δ - R) a² + (2/3)(R³ - (R² - a²)^{3/2}) ]; checks the quadrature.
  const double delta = 2.5e-4, a2 = 2 * R * delta - delta * delta;
  const double closed = K / h * M_PI * ((delta - R) * a2 + 2.0 / 3.0 * (R * R * R - std::pow(R * R - a2, 1.5)));
  const double quad = integrate(
      [&](double r) { return layerPressure(PressureLaw::Linear, K, h, delta - (R - std::sqrt(R * R - r * r))) * 2 * M_PI * r; },
      0, std::sqrt(a2), 1e-12);
  CHECK(quad == Approx(closed).epsilon(1e-9));
}

TEST_CASE("ContactForcesAreEqualAndOpposite", "[contact]") {
  // Equal and opposite force (exact) and, about any common point P, moments that cancel (1e-12 of |F| L).
  Knee& k = knee();
  ContactEvaluator eval(k.tibia, k.femur);
  const ContactResult& r = eval.evaluate(k.X_G_tibia, k.X_G_femur);
  REQUIRE(r.contactTriangles > 100);
  CHECK((r.onCasting.force_G + r.onTarget.force_G).norm() == 0.0);
  const double F = r.onCasting.force_G.norm(), L = 0.05;
  for (const Vec3& P : {Vec3(0, 0, 0), Vec3(1, -2, 0.5), r.centreOfPressure_G}) {
    const Vec3 Mc = r.onCasting.moment_G + (k.X_G_tibia.translation() - P).cross(r.onCasting.force_G);
    const Vec3 Mt = r.onTarget.moment_G + (k.X_G_femur.translation() - P).cross(r.onTarget.force_G);
    CHECK((Mc + Mt).norm() <= 1e-12 * F * (L + P.norm()));
  }
  // The force pushes the tibia away from the femur: along -n of the tibial surface (tibia z down).
  CHECK((k.X_G_tibia.linear().transpose() * r.onCasting.force_G).z() < -0.9 * F);
  // Knee-like magnitudes: ~2 x 300 mm^2, a few MPa.
  CHECK(r.contactArea > 3e-4);
  CHECK(r.contactArea < 9e-4);
  CHECK(r.maxPressure > 1e6);
  CHECK(r.maxPressure < 1e7);
}

TEST_CASE("ContactIsInvariantUnderRigidMotionOfBothBodies", "[contact]") {
  // Moving both bodies by the same rigid motion Q rotates forces and moments (about the bodies' origins) with Q
  // and moves the centre of pressure with Q; scalars and per-triangle values do not change (1e-9 rel).
  Knee& k = knee();
  ContactOptions o;
  o.regionCount = 2;
  o.regionLabels = regionLabelsFromPlanes(k.tibia.mesh(), {RegionPlane{Vec3::UnitX(), 0.0}});
  ContactEvaluator a(k.tibia, k.femur, o), b(k.tibia, k.femur, o);
  const ContactResult& ra = a.evaluate(k.X_G_tibia, k.X_G_femur);
  const Isometry3d Q = pose(Vec3(1, 2, 3), 2.1, Vec3(-0.4, 0.3, 1.7));
  const ContactResult& rb = b.evaluate(Q * k.X_G_tibia, Q * k.X_G_femur);
  const Eigen::Matrix3d R = Q.linear();
  const double F = ra.onCasting.force_G.norm(), M = F * 0.05;
  CHECK(rb.contactTriangles == ra.contactTriangles);
  CHECK(rb.contactArea == Approx(ra.contactArea).epsilon(1e-9));
  CHECK(rb.meanPressure == Approx(ra.meanPressure).epsilon(1e-9));
  CHECK(rb.maxPressure == Approx(ra.maxPressure).epsilon(1e-9));
  CHECK(rb.topFractionMeanPressure == Approx(ra.topFractionMeanPressure).epsilon(1e-9));
  CHECK((rb.onCasting.force_G - R * ra.onCasting.force_G).norm() <= 1e-9 * F);
  CHECK((rb.onTarget.force_G - R * ra.onTarget.force_G).norm() <= 1e-9 * F);
  CHECK((rb.onCasting.moment_G - R * ra.onCasting.moment_G).norm() <= 1e-9 * M);
  CHECK((rb.onTarget.moment_G - R * ra.onTarget.moment_G).norm() <= 1e-9 * M);
  CHECK((rb.centreOfPressure_G - Q * ra.centreOfPressure_G).norm() <= 1e-12);
  for (int g = 0; g < 2; ++g) {
    CHECK((rb.regions[g].force_G - R * ra.regions[g].force_G).norm() <= 1e-9 * F);
    CHECK(rb.regions[g].area == Approx(ra.regions[g].area).epsilon(1e-9));
    CHECK((rb.regions[g].centreOfPressure_G - Q * ra.regions[g].centreOfPressure_G).norm() <= 1e-12);
  }
  for (std::size_t i = 0; i < a.pressure().size(); ++i) {
    REQUIRE(b.targetTriangle()[i] == a.targetTriangle()[i]);
    REQUIRE(std::fabs(b.pressure()[i] - a.pressure()[i]) <= 1e-9 * ra.maxPressure);
  }
}

TEST_CASE("RegionsSplitTheContactWithoutLosingAny", "[contact]") {
  // Medial/lateral split by the plane x = 0 (tibia frame): region forces and areas sum to the totals (1e-12 rel);
  // the medial side (more overlap) carries more force; each region's centre of pressure is on its side.
  Knee& k = knee();
  ContactOptions o;
  o.regionCount = 2;
  o.regionLabels = regionLabelsFromPlanes(k.tibia.mesh(), {RegionPlane{Vec3::UnitX(), 0.0}});
  ContactEvaluator eval(k.tibia, k.femur, o);
  const ContactResult& r = eval.evaluate(k.X_G_tibia, k.X_G_femur);
  const ContactRegionResult &medial = r.regions[0], &lateral = r.regions[1];
  CHECK((medial.force_G + lateral.force_G - r.onCasting.force_G).norm() <= 1e-12 * r.onCasting.force_G.norm());
  CHECK(medial.area + lateral.area == Approx(r.contactArea).epsilon(1e-12));
  CHECK(medial.triangles + lateral.triangles == r.contactTriangles);
  CHECK(medial.normalForce > 1.2 * lateral.normalForce);
  CHECK((k.X_G_tibia.inverse() * medial.centreOfPressure_G).x() < -0.01);
  CHECK((k.X_G_tibia.inverse() * lateral.centreOfPressure_G).x() > 0.01);
}

TEST_CASE("TopFractionMeanIsTheMeanOfTheHighestPressures", "[contact]") {
  // Recomputed from the per-triangle pressures by a full sort (1e-12 rel).
  Knee& k = knee();
  for (double fraction : {0.05, 0.3, 1.0}) {
    ContactOptions o;
    o.topFraction = fraction;
    ContactEvaluator eval(k.tibia, k.femur, o);
    const ContactResult& r = eval.evaluate(k.X_G_tibia, k.X_G_femur);
    std::vector<double> p;
    for (double x : eval.pressure())
      if (x > 0) p.push_back(x);
    std::sort(p.begin(), p.end(), std::greater<double>());
    REQUIRE(static_cast<int>(p.size()) == r.contactTriangles);
    const std::size_t n = static_cast<std::size_t>(std::ceil(fraction * p.size()));
    double s = 0;
    for (std::size_t i = 0; i < n; ++i) s += p[i];
    CHECK(r.topFractionMeanPressure == Approx(s / n).epsilon(1e-12));
    CHECK(r.maxPressure == p.front());
  }
}

TEST_CASE("ThreadCountDoesNotChangeResults", "[contact][threads]") {
  // Bitwise identical totals, regions and per-triangle arrays for 1, 2, 3 and 8 threads.
  Knee& k = knee();
  ContactOptions o;
  o.regionCount = 2;
  o.regionLabels = regionLabelsFromPlanes(k.tibia.mesh(), {RegionPlane{Vec3::UnitX(), 0.0}});
  o.threadCount = 1;
  ContactEvaluator ref(k.tibia, k.femur, o);
  const ContactResult r1 = ref.evaluate(k.X_G_tibia, k.X_G_femur);
  for (int threads : {2, 3, 8}) {
    o.threadCount = threads;
    ContactEvaluator eval(k.tibia, k.femur, o);
    REQUIRE(eval.threadCount() == threads);
    for (int repeat = 0; repeat < 3; ++repeat) {
      const ContactResult& r = eval.evaluate(k.X_G_tibia, k.X_G_femur);
      CHECK(sameBits(r.onCasting.force_G, r1.onCasting.force_G));
      CHECK(sameBits(r.onCasting.moment_G, r1.onCasting.moment_G));
      CHECK(sameBits(r.onTarget.moment_G, r1.onTarget.moment_G));
      CHECK(sameBits(r.centreOfPressure_G, r1.centreOfPressure_G));
      CHECK(sameBits(r.contactArea, r1.contactArea));
      CHECK(sameBits(r.meanPressure, r1.meanPressure));
      CHECK(sameBits(r.topFractionMeanPressure, r1.topFractionMeanPressure));
      CHECK(r.contactTriangles == r1.contactTriangles);
      for (int g = 0; g < 2; ++g) {
        CHECK(sameBits(r.regions[g].force_G, r1.regions[g].force_G));
        CHECK(sameBits(r.regions[g].centreOfPressure_G, r1.regions[g].centreOfPressure_G));
      }
      CHECK(std::memcmp(eval.pressure().data(), ref.pressure().data(), ref.pressure().size() * sizeof(double)) == 0);
      CHECK(std::memcmp(eval.depth().data(), ref.depth().data(), ref.depth().size() * sizeof(double)) == 0);
    }
  }
}

TEST_CASE("CoherentQueriesMatchFullTraversal", "[contact][coherence]") {
  // After a pose step (1e-5 m, 1e-4 rad: an integration step), and after a large jump (2 mm, 0.05 rad: a stale
  // cache), the seeded evaluation gives identical per-triangle hits and depths and identical totals to a fresh
  // full traversal.
  Knee& k = knee();
  ContactOptions seeded;
  seeded.coherent = true;
  ContactOptions full;
  full.coherent = false;
  ContactEvaluator a(k.tibia, k.femur, seeded);
  a.evaluate(k.X_G_tibia, k.X_G_femur);
  const std::vector<std::int32_t> before = a.targetTriangle();
  for (const auto& step : {std::make_pair(1e-5, 1e-4), std::make_pair(2e-3, 5e-2)}) {
    const Isometry3d X_G_femur = k.X_G_femur * pose(Vec3(0.3, 1, -0.2), step.second, Vec3(0.6, -0.5, 0.3) * step.first);
    ContactEvaluator b(k.tibia, k.femur, full);
    const ContactResult& ra = a.evaluate(k.X_G_tibia, X_G_femur);
    const ContactResult& rb = b.evaluate(k.X_G_tibia, X_G_femur);
    REQUIRE(a.targetTriangle() == b.targetTriangle());
    CHECK(std::memcmp(a.depth().data(), b.depth().data(), a.depth().size() * sizeof(double)) == 0);
    CHECK(std::memcmp(a.pressure().data(), b.pressure().data(), a.pressure().size() * sizeof(double)) == 0);
    CHECK(sameBits(ra.onCasting.force_G, rb.onCasting.force_G));
    CHECK(sameBits(ra.onCasting.moment_G, rb.onCasting.moment_G));
    CHECK(ra.contactTriangles == rb.contactTriangles);
  }
  // The small step kept most hits on the same triangle (the seeds were exercised).
  ContactEvaluator c(k.tibia, k.femur, seeded);
  c.evaluate(k.X_G_tibia, k.X_G_femur * pose(Vec3::UnitZ(), 1e-4, Vec3(1e-5, 0, 0)));
  int same = 0, hits = 0;
  for (std::size_t i = 0; i < before.size(); ++i) {
    hits += before[i] >= 0;
    same += before[i] >= 0 && before[i] == c.targetTriangle()[i];
  }
  CHECK(same > 0.8 * hits);
}

TEST_CASE("CoherentLeafListsGiveTheAnswersOfAFreshTraversalAlongAWalk", "[contact][coherence][raytree]") {
  // ContactOptions::coherent with the dual traversal: batches reuse leaf lists collected with boxes grown by the
  // slack while the casting frame has moved less than that. Along a walk of integration steps (1e-5 m, 1e-4 rad), a
  // 2 mm jump and the way back, every evaluation gives bitwise the hits, depths, pressures and totals of an
  // evaluator without coherence: one and two passes, gaps searched (far parts on both sides), regions, two threads,
  // a slack so small that no list is ever reused (the collections then pause), and one so large (1 cm) that batches
  // overflow into root queries; each with per-batch leaf lists and with per-segment triangle lists.
  Knee& k = knee();
  const std::vector<std::int32_t> labels = regionLabelsFromPlanes(k.tibia.mesh(), {RegionPlane{Vec3::UnitX(), 0.0}});
  struct Variant {
    double slack, nearFraction, minProximity;
    int threads;
    bool regions;
  };
  std::vector<Isometry3d> walk{k.X_G_femur};
  for (int i = 1; i <= 24; ++i) walk.push_back(walk.back() * pose(Vec3(0.3, 1, -0.2), 1e-4, Vec3(0.6, -0.5, 0.3) * 1e-5));
  walk.push_back(walk.back() * pose(Vec3(0.3, 1, -0.2), 0.01, Vec3(0.6, -0.5, 0.3) * 1e-3));  // a jump
  for (int i = 1; i <= 4; ++i) walk.push_back(walk.back() * pose(Vec3(0, 1, 0), 1e-4, Vec3(1e-5, 0, 0)));
  walk.push_back(k.X_G_femur);  // back to the start
  for (const CoherencePlan plan : {CoherencePlan::Leaves, CoherencePlan::Triangles})
  for (const Variant& v : {Variant{5e-5, 0.25, 0.0, 1, true}, Variant{5e-5, 0.2, 0.0, 2, false},
                           Variant{1e-4, 0.2, -0.002, 2, true}, Variant{1e-9, 0.25, 0.0, 1, false},
                           Variant{1e-2, 1.0, 0.0, 1, false}, Variant{3e-4, 1.0, 0.0, 1, false}}) {
    ContactOptions plain;
    plain.nearFraction = v.nearFraction;
    plain.minProximity = v.minProximity;
    plain.maxProximity = 0.008;  // long segments: two passes at this resolution with nearFraction 0.2
    plain.threadCount = v.threads;
    if (v.regions) {
      plain.regionLabels = labels;
      plain.regionCount = 2;
    }
    ContactOptions coherent = plain;
    coherent.coherent = true;
    coherent.coherenceSlack = v.slack;
    coherent.coherencePlan = plan;
    ContactEvaluator ref(k.tibia, k.femur, plain), eval(k.tibia, k.femur, coherent);
    INFO("slack " << v.slack << " nearFraction " << v.nearFraction << " minProximity " << v.minProximity
                  << " triangle lists " << (plan == CoherencePlan::Triangles));
    if (v.nearFraction < 0.25) REQUIRE(std::isfinite(eval.nearLimit()));  // two passes in use
    if (v.nearFraction >= 1) REQUIRE(std::isinf(eval.nearLimit()));
    int compared = 0, inContact = 0;
    for (const Isometry3d& X : walk) {
      const ContactResult& r0 = ref.evaluate(k.X_G_tibia, X);
      const ContactResult& r = eval.evaluate(k.X_G_tibia, X);
      inContact += r0.contactTriangles > 100;
      REQUIRE(eval.targetTriangle() == ref.targetTriangle());
      CHECK(std::memcmp(eval.depth().data(), ref.depth().data(), ref.depth().size() * sizeof(double)) == 0);
      CHECK(std::memcmp(eval.pressure().data(), ref.pressure().data(), ref.pressure().size() * sizeof(double)) == 0);
      CHECK(sameBits(r.onCasting.force_G, r0.onCasting.force_G));
      CHECK(sameBits(r.onTarget.moment_G, r0.onTarget.moment_G));
      CHECK(sameBits(r.contactArea, r0.contactArea));
      CHECK(sameBits(r.topFractionMeanPressure, r0.topFractionMeanPressure));
      for (std::size_t g = 0; g < r.regions.size(); ++g)
        CHECK(sameBits(r.regions[g].centreOfPressure_G, r0.regions[g].centreOfPressure_G));
      ++compared;
    }
    CHECK(inContact == compared);
    const long refreshes = eval.coherenceRefreshes();
    if (v.slack < 1e-6) {
      // Every step moved by more than the slack: after 3 collections never reused, 8 plain evaluations, then one try.
      CHECK(refreshes >= 3);
      CHECK(refreshes <= 3 + (compared - 3) / 8 + 1);
    } else {
      if (v.slack < 1e-3) CHECK(refreshes >= 3);  // the start, the jump, the way back
      CHECK(refreshes < compared / 2);            // the lists were reused
    }
  }
}

TEST_CASE("CoherentEvaluationAllocatesNothingOnceItsListsHaveRoom", "[contact][coherence]") {
  // The coherent leaf and triangle lists keep their capacity: walking the same steps again (two threads) allocates
  // nothing.
  Knee& k = knee();
  for (const CoherencePlan plan : {CoherencePlan::Leaves, CoherencePlan::Triangles}) {
    INFO("triangle lists " << (plan == CoherencePlan::Triangles));
    ContactOptions o;
    o.coherencePlan = plan;
    o.coherent = true;
    o.coherenceSlack = 2e-5;
    o.threadCount = 2;
    ContactEvaluator eval(k.tibia, k.femur, o);
    std::vector<Isometry3d> walk{k.X_G_femur};
    for (int i = 1; i <= 12; ++i) walk.push_back(walk.back() * pose(Vec3(0.3, 1, -0.2), 1e-4, Vec3(1e-5, 0, 0)));
    for (const Isometry3d& X : walk) eval.evaluate(k.X_G_tibia, X);
    const long before = eval.coherenceRefreshes();
    AllocationScope scope;
    for (const Isometry3d& X : walk) eval.evaluate(k.X_G_tibia, X);
    const long allocations = scope.count();
    CHECK(allocations == 0);
    CHECK(eval.coherenceRefreshes() > before + 1);  // the lists were recollected on the way
  }
}

TEST_CASE("BruteForceContactMatchesBvhContact", "[contact]") {
  // The O(N^2) reference gives bitwise the same per-triangle hits and depths as the BVH (coarse knee pair).
  const ContactSurface tibia(makeTibialLikeSurface(650), 0.003, kCartilage);
  const ContactSurface femur(makeFemoralLikeSurface(650), 0.003, kCartilage);
  ContactOptions brute;
  brute.method = ContactQueryMethod::BruteForce;
  ContactEvaluator a(tibia, femur, brute), b(tibia, femur);
  const Isometry3d X = kneeContactPose();
  const ContactResult& ra = a.evaluate(Isometry3d::Identity(), X);
  const ContactResult& rb = b.evaluate(Isometry3d::Identity(), X);
  REQUIRE(ra.contactTriangles > 20);
  CHECK(a.targetTriangle() == b.targetTriangle());
  CHECK(std::memcmp(a.depth().data(), b.depth().data(), a.depth().size() * sizeof(double)) == 0);
  CHECK(sameBits(ra.onCasting.force_G, rb.onCasting.force_G));
}

TEST_CASE("EvaluationDoesNotAllocate", "[contact]") {
  // After the first evaluation, evaluate() makes no heap allocation (single- and multi-threaded, with regions).
  Knee& k = knee();
  for (int threads : {1, 2}) {
    ContactOptions o;
    o.threadCount = threads;
    o.regionCount = 2;
    o.regionLabels = regionLabelsFromPlanes(k.tibia.mesh(), {RegionPlane{Vec3::UnitX(), 0.0}});
    ContactEvaluator eval(k.tibia, k.femur, o);
    eval.evaluate(k.X_G_tibia, k.X_G_femur);
    AllocationScope scope;
    for (int i = 0; i < 3; ++i) eval.evaluate(k.X_G_tibia, k.X_G_femur * pose(Vec3::UnitY(), 1e-4 * i, Vec3::Zero()));
    const long allocations = scope.count();
    CHECK(allocations == 0);
  }
}

TEST_CASE("ContactRejectsBadOptionsAndRigidCastingSurfaces", "[contact]") {
  Knee& k = knee();
  ContactOptions o;
  o.maxProximity = o.minProximity;
  CHECK_THROWS_AS(ContactEvaluator(k.tibia, k.femur, o), std::invalid_argument);
  o = ContactOptions{};
  o.topFraction = 0;
  CHECK_THROWS_AS(ContactEvaluator(k.tibia, k.femur, o), std::invalid_argument);
  o = ContactOptions{};
  o.regionCount = 2;
  o.regionLabels.assign(k.tibia.triangleCount(), 2);
  CHECK_THROWS_AS(ContactEvaluator(k.tibia, k.femur, o), std::invalid_argument);
  for (double fraction : {0.0, -0.25, std::nan("")}) {
    o = ContactOptions{};
    o.nearFraction = fraction;
    CHECK_THROWS_AS(ContactEvaluator(k.tibia, k.femur, o), std::invalid_argument);
  }
  for (int group : {8, 65}) {
    o = ContactOptions{};
    o.treeGroupSize = group;  // must be in [batchSize = 16, 64]
    CHECK_THROWS_AS(ContactEvaluator(k.tibia, k.femur, o), std::invalid_argument);
  }
  const ContactSurface rigid(makeGridPatch(2, 2, 0.01, 0.01), 0.0, kCartilage);
  CHECK_THROWS_AS(ContactEvaluator(rigid, k.femur), std::invalid_argument);
  CHECK_THROWS_AS(ContactSurface(makeGridPatch(2, 2, 0.01, 0.01), -1.0, kCartilage), std::invalid_argument);
}

TEST_CASE("DualTraversalMatchesSingleQueriesAtEveryGroupSize", "[contact][raytree]") {
  // The casting-segment tree (ContactRayTree) with any group size, the per-group BVH traversal and single
  // queries give bitwise identical per-triangle hits and depths, at the contact pose and at a deep overlap
  // (3 mm more, many candidates per group).
  Knee& k = knee();
  ContactOptions single;
  single.rayTree = false;
  single.batchSize = 1;
  single.coherent = false;
  ContactEvaluator ref(k.tibia, k.femur, single);
  for (double extra : {0.0, 0.003}) {
    const Isometry3d X_G_femur = k.X_G_femur * pose(Vec3::UnitZ(), 0, Vec3(0, 0, -extra));
    ref.evaluate(k.X_G_tibia, X_G_femur);
    for (int group : {1, 7, 16, 64}) {
      for (bool tree : {true, false}) {
        ContactOptions o;
        o.batchSize = group;
        o.rayTree = tree;
        ContactEvaluator eval(k.tibia, k.femur, o);
        const ContactResult& r = eval.evaluate(k.X_G_tibia, X_G_femur);
        INFO("extra " << extra << " group " << group << " tree " << tree);
        REQUIRE(eval.targetTriangle() == ref.targetTriangle());
        CHECK(std::memcmp(eval.depth().data(), ref.depth().data(), ref.depth().size() * sizeof(double)) == 0);
        CHECK(r.contactTriangles > 0);
      }
    }
  }
}

TEST_CASE("SearchingNearPartsFirstNeverChangesTheAnswer", "[contact][raytree]") {
  // The segments searched in a near part first and the far parts after (ContactOptions::nearFraction), with far
  // parts on one side (t in [-max, -min], min >= 0) or on both (min < 0: gaps too), any traversal group and batch
  // size, at the contact pose and at a deep overlap (hits in the far parts): bitwise the per-triangle hits and
  // depths of single queries, and the same with 2 threads and with coherent seeds over a pose step.
  Knee& k = knee();
  struct Interval {
    double minProximity, maxProximity;
  };
  for (const Interval& iv : {Interval{0.0, 0.01}, Interval{-0.006, 0.01}}) {
    ContactOptions single;
    single.rayTree = false;
    single.batchSize = 1;
    single.minProximity = iv.minProximity;
    single.maxProximity = iv.maxProximity;
    ContactEvaluator ref(k.tibia, k.femur, single);
    for (double extra : {0.0, 0.004}) {
      const Isometry3d X_G_femur = k.X_G_femur * pose(Vec3::UnitZ(), 0, Vec3(0, 0, -extra));
      ref.evaluate(k.X_G_tibia, X_G_femur);
      for (double fraction : {0.1, 0.2, 0.35, 1.0}) {
        for (auto [group, batch] : {std::pair{64, 16}, std::pair{16, 16}, std::pair{32, 7}, std::pair{8, 1}}) {
          ContactOptions o = single;
          o.rayTree = true;
          o.nearFraction = fraction;
          o.treeGroupSize = group;
          o.batchSize = batch;
          ContactEvaluator eval(k.tibia, k.femur, o);
          if (fraction >= 0.2 && fraction < 1) CHECK(std::isfinite(eval.nearLimit()));  // two passes in use
          if (fraction >= 1) CHECK(std::isinf(eval.nearLimit()));
          const ContactResult& r = eval.evaluate(k.X_G_tibia, X_G_femur);
          INFO("interval [" << iv.minProximity << ", " << iv.maxProximity << "] extra " << extra << " fraction "
                            << fraction << " group " << group << " batch " << batch);
          REQUIRE(eval.targetTriangle() == ref.targetTriangle());
          CHECK(std::memcmp(eval.depth().data(), ref.depth().data(), ref.depth().size() * sizeof(double)) == 0);
          CHECK(r.contactTriangles > 0);
        }
      }
    }
    // Two threads and coherent seeds, two passes: a pose step, then back.
    ContactOptions o = single;
    o.rayTree = true;
    o.nearFraction = 0.2;
    o.threadCount = 2;
    o.coherent = true;
    ContactEvaluator eval(k.tibia, k.femur, o);
    REQUIRE(std::isfinite(eval.nearLimit()));
    for (const Isometry3d& X : {k.X_G_femur, Isometry3d(k.X_G_femur * pose(Vec3(0.3, 1, -0.2), 1e-4, Vec3(1e-5, 0, 0))),
                                k.X_G_femur}) {
      ref.evaluate(k.X_G_tibia, X);
      eval.evaluate(k.X_G_tibia, X);
      REQUIRE(eval.targetTriangle() == ref.targetTriangle());
      CHECK(std::memcmp(eval.depth().data(), ref.depth().data(), ref.depth().size() * sizeof(double)) == 0);
    }
  }
}

TEST_CASE("NearPartsAreSkippedWhereTheTargetLeavesAreLargerThanThem", "[contact][raytree]") {
  // The default near part (1.25 mm of a 5 mm segment) is used at 2 x 65,000 triangles (leaves ~0.5 mm) and not at
  // 2 x 6,500 (leaves ~1.5 mm), where it was measured not to pay (bench/README.md).
  Knee& k = knee();
  CHECK(std::isinf(ContactEvaluator(k.tibia, k.femur).nearLimit()));
  const ContactSurface tibia{makeTibialLikeSurface(65000), 0.003, kCartilage};
  const ContactSurface femur{makeFemoralLikeSurface(65000), 0.003, kCartilage};
  const ContactEvaluator fine(tibia, femur);
  CHECK(fine.nearLimit() == Approx(0.00125));
}

TEST_CASE("VectorTriangleKernelsGiveTheScalarAnswersBitwise", "[contact][raytree][simd]") {
  // ContactOptions::triangleKernel: every vector kernel this CPU has (and Auto) against the scalar triangle test, on
  // the knee pair at the contact pose, at a deep overlap and over a pose step, with one and two passes, regions, two
  // threads, coherent seeds, and the per-group queries without the segment tree: the same hit triangle and bitwise
  // the same depth, pressure and totals on every segment.
  Knee& k = knee();
  const std::vector<std::int32_t> labels =
      regionLabelsFromPlanes(k.tibia.mesh(), {RegionPlane{Vec3::UnitX(), 0.0}});
  std::vector<TriangleKernel> kernels{TriangleKernel::Auto};
  for (TriangleKernel kk : {TriangleKernel::Sse2, TriangleKernel::Avx2, TriangleKernel::Avx512})
    if (resolveTriangleKernel(kk) == kk) kernels.push_back(kk);
  struct Variant {
    double nearFraction;
    int threads;
    bool regions, coherent, rayTree;
    double minProximity;
  };
  int compared = 0;
  for (const Variant& v : {Variant{0.25, 1, false, false, true, 0.0}, Variant{0.2, 2, true, true, true, 0.0},
                           Variant{1.0, 1, true, false, true, -0.004}, Variant{0.25, 2, false, true, false, 0.0}}) {
    ContactOptions scalar;
    scalar.nearFraction = v.nearFraction;
    scalar.threadCount = v.threads;
    scalar.coherent = v.coherent;
    scalar.rayTree = v.rayTree;
    scalar.minProximity = v.minProximity;
    scalar.maxProximity = 0.008;
    if (v.regions) {
      scalar.regionLabels = labels;
      scalar.regionCount = 2;
    }
    scalar.triangleKernel = TriangleKernel::Scalar;
    ContactEvaluator ref(k.tibia, k.femur, scalar);
    for (TriangleKernel kernel : kernels) {
      ContactOptions o = scalar;
      o.triangleKernel = kernel;
      ContactEvaluator eval(k.tibia, k.femur, o);
      for (const Isometry3d& X : {k.X_G_femur, Isometry3d(k.X_G_femur * pose(Vec3::UnitZ(), 0, Vec3(0, 0, -0.003))),
                                  Isometry3d(k.X_G_femur * pose(Vec3(0.3, 1, -0.2), 1e-4, Vec3(1e-5, 0, 0))),
                                  k.X_G_femur}) {
        const ContactResult& a = ref.evaluate(k.X_G_tibia, X);
        const ContactResult& b = eval.evaluate(k.X_G_tibia, X);
        INFO("kernel " << triangleKernelName(kernel) << " fraction " << v.nearFraction << " threads " << v.threads
                       << " rayTree " << v.rayTree);
        REQUIRE(eval.targetTriangle() == ref.targetTriangle());
        CHECK(std::memcmp(eval.depth().data(), ref.depth().data(), ref.depth().size() * sizeof(double)) == 0);
        CHECK(std::memcmp(eval.pressure().data(), ref.pressure().data(), ref.pressure().size() * sizeof(double)) ==
              0);
        CHECK(sameBits(a.onCasting.force_G, b.onCasting.force_G));
        CHECK(sameBits(a.onCasting.moment_G, b.onCasting.moment_G));
        CHECK(sameBits(a.topFractionMeanPressure, b.topFractionMeanPressure));
        for (int g = 0; g < o.regionCount; ++g) CHECK(sameBits(a.regions[g].force_G, b.regions[g].force_G));
        CHECK(a.contactTriangles > 0);
        ++compared;
      }
    }
  }
  CHECK(compared >= 16);
}

TEST_CASE("ProximityOnlyEvaluationGivesTheSameHitsAndDepthsWithoutLoads", "[contact][coherence]") {
  // ContactOptions::computeLoads = false: the same per-triangle hits and depths (bitwise) as the full evaluation,
  // coherent or not, along a short walk; pressures are 0 and the totals empty.
  Knee& k = knee();
  for (const bool coherent : {false, true}) {
    ContactOptions full, proximity;
    full.coherent = proximity.coherent = coherent;
    proximity.computeLoads = false;
    ContactEvaluator a(k.tibia, k.femur, full), b(k.tibia, k.femur, proximity);
    Isometry3d X = k.X_G_femur;
    for (int i = 0; i < 6; ++i, X = X * pose(Vec3(0.3, 1, -0.2), 1e-4, Vec3(1e-5, 0, 0))) {
      const ContactResult& ra = a.evaluate(k.X_G_tibia, X);
      const ContactResult& rb = b.evaluate(k.X_G_tibia, X);
      REQUIRE(ra.contactTriangles > 100);
      CHECK(b.targetTriangle() == a.targetTriangle());
      CHECK(std::memcmp(b.depth().data(), a.depth().data(), a.depth().size() * sizeof(double)) == 0);
      CHECK(*std::max_element(b.pressure().begin(), b.pressure().end()) == 0.0);
      CHECK(rb.contactTriangles == 0);
      CHECK(rb.normalForce == 0.0);
      CHECK(rb.onCasting.force_G.norm() == 0.0);
    }
  }
}

TEST_CASE("AutomaticCoherenceSlackFollowsTheTargetResolution", "[contact][coherence]") {
  // coherenceSlack < 0 (the default): 0.2 x the target's mean leaf extent, within [0.075, 0.15] mm; a given slack
  // is kept. The coarse knee pair's leaves (~1.4 mm) give the upper bound, a fine target (~0.34 mm) the lower.
  Knee& k = knee();
  ContactOptions o;
  o.coherent = true;
  ContactEvaluator automatic(k.tibia, k.femur, o);
  CHECK(automatic.coherenceSlack() == autoCoherenceSlack(k.femur.bvh()));
  CHECK(automatic.coherenceSlack() == 1.5e-4);
  const ContactSurface fine(makeFemoralLikeSurface(104000), 0.003, kCartilage);
  CHECK(autoCoherenceSlack(fine.bvh()) == 7.5e-5);
  const ContactSurface middle(makeFemoralLikeSurface(26000), 0.003, kCartilage);  // leaves ~0.68 mm
  CHECK(autoCoherenceSlack(middle.bvh()) > 1.2e-4);
  CHECK(autoCoherenceSlack(middle.bvh()) < 1.5e-4);
  o.coherenceSlack = 5e-5;
  CHECK(ContactEvaluator(k.tibia, k.femur, o).coherenceSlack() == 5e-5);
  o.coherenceSlack = std::nan("");
  CHECK_THROWS_WITH(ContactEvaluator(k.tibia, k.femur, o), Catch::Contains("coherenceSlack must be finite"));
}
