#pragma once
// What contact_bench and gpu_contact_bench share: the clock, the machine's name, the result rows and their one
// JSON writer, and the knee-like case they both time (the generated tibial/femoral pair of
// ContactTestSurfaces.h at one Table 2 resolution, posed in contact).
//
// JSON (--json FILE): an array of rows,
//   {"triangles": N, "method": "...", "threads": T, "ms": X}            ("extrapolated": true when estimated)
// triangles counts both surfaces; threads is the CPU thread count (0 for GPU rows); ms is the figure the table
// prints for that row.
#include "geometry/Bvh.h"
#include "geometry/ContactSurface.h"
#include "geometry/ElasticFoundation.h"

#include <Eigen/Geometry>

#include <chrono>
#include <memory>
#include <string>
#include <vector>

namespace kneesim::bench {

using Clock = std::chrono::steady_clock;
inline double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// The command line, option by option: while (cl.next()) { if (cl.option() == "--json") json = cl.value(); ... }.
// value() when no value follows prints "<program>: <option> needs a value" and exits with status 2.
class BenchArgs {
 public:
  BenchArgs(int argc, char** argv) : argc_(argc), argv_(argv) {}
  bool next();                                         // moves to the next option; false after the last
  const std::string& option() const { return option_; }
  std::string value();                                 // the argument after the option (consumed)

 private:
  int argc_;
  char** argv_;
  int i_ = 0;
  std::string option_;
};

// The items of a comma list "a,b,c" (empty items dropped).
std::vector<std::string> splitList(const std::string& s);

// /proc/cpuinfo's model name, or "unknown CPU".
std::string cpuModel();

struct BenchRow {
  long triangles;  // both surfaces
  std::string method;
  int threads;  // CPU threads; 0 for the GPU
  double ms;
  bool extrapolated = false;
};
// Writes the rows as the JSON array above; throws std::runtime_error naming the file when it cannot be written.
void writeBenchJson(const std::string& file, const std::vector<BenchRow>& rows);

const geometry::ElasticMaterial kCartilage{5e6, 0.45};  // thesis ch. 6
constexpr double kThickness = 0.003;                    // per surface: 6 mm total (thesis ch. 6) [m]

// One resolution of the knee-like pair: tibia casting, femur target, each `perSurface` triangles.
struct KneeCase {
  int perSurface = 0;
  std::unique_ptr<geometry::ContactSurface> tibia, femur;
  Eigen::Isometry3d X_G_tibia = Eigen::Isometry3d::Identity(), X_G_femur = Eigen::Isometry3d::Identity();
  double buildSeconds = 0;  // both surfaces: mesh generation and BVH builds
};
KneeCase makeKneeCase(int perSurface, const geometry::BvhBuildOptions& bvhOptions = {});

}  // namespace kneesim::bench
