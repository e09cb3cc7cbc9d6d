// The backend factory. Compiled in every build; the GPU parts only where CUDA was found (KNEESIM_HAVE_CUDA).
#include "geometry/cuda/ContactBackend.h"

#if KNEESIM_HAVE_CUDA
#include "geometry/cuda/GpuContactEvaluator.h"
#endif

#include <algorithm>
#include <cctype>
#include <iostream>
#include <stdexcept>

namespace kneesim::geometry {

ContactBackend parseContactBackend(const std::string& text) {
  std::string t = text;
  std::transform(t.begin(), t.end(), t.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (t == "cpu") return ContactBackend::Cpu;
  if (t == "gpu") return ContactBackend::Gpu;
  if (t == "auto") return ContactBackend::Auto;
  throw std::invalid_argument("broadphase: '" + text + "' is not a contact backend; use cpu, gpu or auto");
}

const char* toString(ContactBackend backend) {
  switch (backend) {
    case ContactBackend::Cpu: return "cpu";
    case ContactBackend::Gpu: return "gpu";
    case ContactBackend::Auto: return "auto";
  }
  return "?";
}

bool cudaBackendBuilt() { return KNEESIM_HAVE_CUDA != 0; }

#if KNEESIM_HAVE_CUDA

namespace {

class GpuBackendEvaluator final : public ForwardingContactEvaluator<GpuContactEvaluator> {
 public:
  GpuBackendEvaluator(const ContactSurface& casting, const ContactSurface& target, ContactOptions options,
                      const GpuContactOptions& gpu)
      : ForwardingContactEvaluator(casting, target, std::move(options), gpu) {}
  ContactBackend backend() const override { return ContactBackend::Gpu; }
  std::string description() const override {
    return "GPU " + std::to_string(eval_.gpuOptions().device) + ": " + eval_.deviceInfo().name;
  }
};

}  // namespace

bool gpuAvailable(std::string* why) { return gpuDeviceUsable(0, why); }

#else

bool gpuAvailable(std::string* why) {
  if (why) *why = "KneeSim was built without CUDA (nvcc was not found at configure time)";
  return false;
}

#endif

std::unique_ptr<ContactEvaluatorInterface> makeContactEvaluator(ContactBackend backend, const ContactSurface& casting,
                                                                const ContactSurface& target, ContactOptions options,
                                                                const ContactLogFunction& log,
                                                                std::shared_ptr<ContactThreadPool> pool,
                                                                const ContactGpuSettings& gpu) {
  auto say = [&log](const std::string& line) {
    if (log) log(line);
    else std::clog << line << '\n';
  };
  auto cpu = [&] { return std::make_unique<CpuContactEvaluator>(casting, target, std::move(options), std::move(pool)); };
  if (backend == ContactBackend::Cpu) return cpu();
  if (options.rimFade) {  // the GPU kernels have no rim fade (ContactOptions::rimFade)
    if (backend == ContactBackend::Gpu)
      throw GpuError("GPU broadphase requested (broadphase gpu) with the rim fade, which runs on the CPU only: use cpu or auto");
    say("CPU contact: the rim fade runs on the CPU only");
    return cpu();
  }

#if KNEESIM_HAVE_CUDA
  std::string why;
  GpuDeviceInfo info;
  const bool usable = gpuDeviceUsable(gpu.device, &why, &info);
  if (usable) {
    GpuContactOptions g;
    g.device = gpu.device;
    g.useGraph = gpu.useGraph;
    g.blockSize = gpu.blockSize;
    // One line either way, so that a log always says where the contact ran.
    const std::string where = "GPU broadphase on " + info.name + " (device " + std::to_string(gpu.device) + ")";
    try {
      auto evaluator = std::make_unique<GpuBackendEvaluator>(casting, target, options, g);
      say(where);
      return evaluator;
    } catch (const GpuError& e) {
      if (backend == ContactBackend::Gpu) throw;  // requested explicitly: no fallback
      why = e.what();
    }
  }
#else
  std::string why;
  gpuAvailable(&why);
#endif
  if (backend == ContactBackend::Gpu)
    throw GpuError("GPU broadphase requested (broadphase gpu) but unavailable: " + why);
  say("GPU broadphase unavailable (" + why + "); using the CPU");
  return cpu();
}

}  // namespace kneesim::geometry
