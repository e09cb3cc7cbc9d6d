// The report's validation checks compare like with like (intact or ACL-deficient data, chosen from the
// model's ligaments) and each can fail: synthetic results inside the published ranges pass, outside fail.
#include "ReportWriter.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>

using namespace kneesim::knee;

namespace {

constexpr double kDeg = M_PI / 180.0;

// Passive flexion frames 0..120 deg (every 10) with tibial internal rotation rot(flexion) [deg], all converged.
template <class F>
ReportData flexionData(F rot, bool acl) {
  ReportData d;
  d.freeNames = {"knee_rot_r"};
  d.freeRotational = {true};
  d.forceTolerance = 0.01;
  d.momentTolerance = 0.001;
  d.outputLabels = {"tf_contact.contact_area"};
  if (acl) d.outputLabels.insert(d.outputLabels.end(), {"ACLam.strain", "ACLpl.strain"});
  for (int a = 0; a <= 120; a += 10) {
    FrameRecord f;
    f.flexionDeg = a;
    f.result.converged = true;
    f.freeValues.push_back(rot(a) * kDeg);
    for (std::size_t i = 0; i < d.outputLabels.size(); ++i) f.outputs.push_back(0.0);
    d.frames.push_back(std::move(f));
  }
  return d;
}

// An anterior-posterior curve, linear: anterior = slope * load [mm per N], loads -200..200 N.
LaxityCurve drawer(double flexion, double mmPerNAnterior, double mmPerNPosterior, const std::string& test = "anterior-posterior") {
  LaxityCurve c;
  c.test = test;
  c.units = "N";
  c.flexionDeg = flexion;
  for (int load = -200; load <= 200; load += 20) {
    LaxityPoint p;
    p.load = load;
    p.anteriorMm = load * (load > 0 ? mmPerNAnterior : mmPerNPosterior);
    p.converged = true;
    c.points.push_back(p);
  }
  return c;
}

const ValidationCheck* find(const std::vector<ValidationCheck>& checks, const std::string& startsWith) {
  for (const auto& c : checks)
    if (c.quantity.compare(0, startsWith.size(), startsWith) == 0) return &c;
  return nullptr;
}

}  // namespace

TEST_CASE("PhysiologicalInternalRotationAndScrewHomePassTheKinematicChecks") {
  // 0.3 deg of internal rotation per degree of flexion to 40 deg (12 deg, Chen et al. 2014), then 0.1 deg per degree.
  const auto checks = validate(flexionData([](double a) { return a <= 40 ? 0.3 * a : 12 + 0.1 * (a - 40); }, false));
  for (const char* q : {"Screw-home", "Tibial internal rotation from 0 to 40", "Tibial internal rotation with passive flexion", "Quasi-static"}) {
    const ValidationCheck* c = find(checks, q);
    REQUIRE(c);
    CHECK(c->pass);
  }
}

TEST_CASE("ExternalRotationWithFlexionFailsTheScrewHomeAndRotationChecks") {
  const auto checks = validate(flexionData([](double a) { return -0.1 * a; }, false));
  for (const char* q : {"Screw-home", "Tibial internal rotation from 0 to 40", "Tibial internal rotation with passive flexion"}) {
    const ValidationCheck* c = find(checks, q);
    REQUIRE(c);
    CHECK_FALSE(c->pass);
  }
}

TEST_CASE("AnUnconvergedFrameFailsTheEquilibriumCheck") {
  ReportData d = flexionData([](double a) { return 0.2 * a; }, false);
  d.frames.back().result.converged = false;
  const ValidationCheck* c = nullptr;
  const auto checks = validate(d);
  REQUIRE((c = find(checks, "Quasi-static")));
  CHECK_FALSE(c->pass);
}

TEST_CASE("DrawerIsJudgedAgainstAclSectionedDataWithoutAnAclAndIntactDataWithOne") {
  // 0.11 mm/N anterior: 9.9 mm at 90 N, inside ACL-cut 10.0 +- 2 * 2.9 at 0 deg but outside intact 4.0 +- 2 * 1.4.
  for (bool acl : {false, true}) {
    ReportData d = flexionData([](double a) { return 0.2 * a; }, acl);
    d.laxity.push_back(drawer(0, 0.11, 0.02));
    const auto checks = validate(d);
    const ValidationCheck* c = find(checks, "Anterior tibial translation under 90 N at 0 deg");
    REQUIRE(c);
    CHECK(c->quantity.find(acl ? "intact" : "ACL-deficient") != std::string::npos);
    CHECK(c->model == "9.9 mm");
    CHECK(c->pass == !acl);
  }
}

TEST_CASE("TotalDrawerLaxityUsesTheLoadOfItsSource") {
  // ACL absent: Markolf 1984 at +-200 N (11.0 mm at full extension); 0.03 mm/N each way = 12 mm passes, 0.06 mm/N = 24 mm fails.
  ReportData d = flexionData([](double a) { return 0.2 * a; }, false);
  d.laxity.push_back(drawer(0, 0.03, 0.03));
  const auto firstChecks = validate(d);  // kept: c points into it
  const ValidationCheck* c = find(firstChecks, "Total anterior-posterior laxity at 0 deg (+-200 N)");
  REQUIRE(c);
  CHECK(c->pass);
  d.laxity.back() = drawer(0, 0.06, 0.06);
  const auto checks = validate(d);
  REQUIRE((c = find(checks, "Total anterior-posterior laxity at 0 deg (+-200 N)")));
  CHECK_FALSE(c->pass);
  // Intact: Markolf 1984's uninjured knees, the same +-200 N (3.1 mm / 0.39 = 7.9 mm at full extension): 0.02 mm/N each
  // way = 8 mm passes; 0.008 mm/N = 3.2 mm (below half the mean) and 0.04 mm/N = 16 mm (above 1.5 times it) fail.
  ReportData intact = flexionData([](double a) { return 0.2 * a; }, true);
  for (double slope : {0.02, 0.008, 0.04}) {
    intact.laxity = {drawer(0, slope, slope)};
    const auto intactChecks = validate(intact);
    REQUIRE((c = find(intactChecks, "Total anterior-posterior laxity at 0 deg (+-200 N), intact knee")));
    INFO("slope " << slope << " mm/N: " << c->model);
    CHECK(c->source.find("mean 7.9 mm") != std::string::npos);
    CHECK(c->pass == (slope == 0.02));
  }
}

TEST_CASE("MarkolfTotalsReadTheDrawerWithTheFootHeldAndTheCadaverDrawerTheFreeOne") {
  // Free drawer 0.11 mm/N (9.9 mm at 90 N; +-200 N total 24.2 mm, outside Markolf 1984's 11.0 +- 50 %); held drawer
  // 0.03 mm/N (+-200 N total 12 mm, inside). Markolf held the foot, so his total is judged on the held curve; the
  // 90 N cadaver row keeps the free one.
  ReportData d = flexionData([](double a) { return 0.2 * a; }, false);
  d.laxity.push_back(drawer(0, 0.11, 0.011));
  d.laxity.push_back(drawer(0, 0.03, 0.03, "anterior-posterior-held"));
  const auto checks = validate(d);
  const ValidationCheck* total = find(checks, "Total anterior-posterior laxity at 0 deg (+-200 N)");
  REQUIRE(total);
  CHECK(total->pass);
  CHECK(total->model.find("12.0 mm (tibial rotation held") == 0);
  const ValidationCheck* anterior = find(checks, "Anterior tibial translation under 90 N at 0 deg");
  REQUIRE(anterior);
  CHECK(anterior->model == "9.9 mm");
  // Without a held curve the free one is judged, and the row says the source held the foot.
  d.laxity.pop_back();
  const auto freeChecks = validate(d);
  REQUIRE((total = find(freeChecks, "Total anterior-posterior laxity at 0 deg (+-200 N)")));
  CHECK_FALSE(total->pass);
  CHECK(total->model.find("tibial rotation free") != std::string::npos);
}
