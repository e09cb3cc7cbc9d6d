#include "BenchSupport.h"

#include "geometry/ContactTestSurfaces.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

namespace kneesim::bench {

bool BenchArgs::next() {
  if (++i_ >= argc_) return false;
  option_ = argv_[i_];
  return true;
}

std::string BenchArgs::value() {
  if (i_ + 1 >= argc_) {
    std::fprintf(stderr, "%s: %s needs a value\n", argv_[0], option_.c_str());
    std::exit(2);
  }
  return argv_[++i_];
}

std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> out;
  std::size_t from = 0;
  while (from <= s.size()) {
    const std::size_t comma = s.find(',', from);
    const std::string item = s.substr(from, comma == std::string::npos ? std::string::npos : comma - from);
    if (!item.empty()) out.push_back(item);
    if (comma == std::string::npos) break;
    from = comma + 1;
  }
  return out;
}

std::string cpuModel() {
  std::ifstream f("/proc/cpuinfo");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown CPU";
}

void writeBenchJson(const std::string& file, const std::vector<BenchRow>& rows) {
  std::ofstream f(file);
  if (!f) throw std::runtime_error("cannot write " + file + " (does its folder exist?)");
  f << "[\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const BenchRow& r = rows[i];
    f << "  {\"triangles\": " << r.triangles << ", \"method\": \"" << r.method << "\", \"threads\": " << r.threads
      << ", \"ms\": " << r.ms;
    if (r.extrapolated) f << ", \"extrapolated\": true";
    f << "}" << (i + 1 < rows.size() ? "," : "") << "\n";
  }
  f << "]\n";
}

KneeCase makeKneeCase(int perSurface, const geometry::BvhBuildOptions& bvhOptions) {
  using geometry::ContactSurface;
  KneeCase c;
  c.perSurface = perSurface;
  const auto t0 = Clock::now();
  c.tibia = std::make_unique<ContactSurface>(geometry::makeTibialLikeSurface(perSurface), kThickness, kCartilage,
                                             bvhOptions);
  c.femur = std::make_unique<ContactSurface>(geometry::makeFemoralLikeSurface(perSurface), kThickness, kCartilage,
                                             bvhOptions);
  c.buildSeconds = msSince(t0) / 1000;
  c.X_G_tibia.linear() = Eigen::AngleAxisd(0.3, geometry::Vec3(0.2, 1, 0.1).normalized()).toRotationMatrix();
  c.X_G_tibia.translation() = geometry::Vec3(0.02, -0.4, 0.9);
  c.X_G_femur = c.X_G_tibia * geometry::kneeContactPose();
  return c;
}

}  // namespace kneesim::bench
