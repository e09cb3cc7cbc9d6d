#pragma once
// One header for callers that evaluate elastic-foundation contact on the CPU or the GPU (the Simbody force,
// benchmarks): the backend choice, the backend-neutral evaluator interface (ContactEvaluatorInterface.h) and the
// factory. Needs no CUDA
// header and works in builds without CUDA (then the GPU is reported unavailable).
//
//   ContactBackend backend = parseContactBackend(text);  // "cpu" | "gpu" | "auto", e.g. <broadphase>
//   std::unique_ptr<ContactEvaluatorInterface> eval = makeContactEvaluator(backend, casting, target, options);
//   const ContactResult& r = eval->evaluate(X_G_cast, X_G_target);
//
//   Cpu   the CPU evaluator (ContactEvaluator.h).
//   Gpu   the CUDA evaluator (GpuContactEvaluator.h); throws GpuError naming the reason when this build has no
//         CUDA or no usable device is present, and for device errors (out of memory with the size asked for).
//   Auto  the GPU when one is usable, else the CPU, logging one line:
//           "GPU broadphase unavailable (<reason>); using the CPU"
//         A GPU that is present but fails to set up (e.g. out of memory) also falls back, with the same line.
// Both backends give the same answers (GpuContactEvaluator.h says how closely) through the same interface.
#include "geometry/ContactBackendKind.h"
#include "geometry/ContactEvaluatorInterface.h"
#include "geometry/ContactSurface.h"
#include "geometry/ContactThreadPool.h"
#include "geometry/cuda/GpuError.h"

#include <functional>
#include <memory>
#include <string>

namespace kneesim::geometry {

// "cpu", "gpu" or "auto" (any case). Throws std::invalid_argument naming the text and the accepted values.
ContactBackend parseContactBackend(const std::string& text);
const char* toString(ContactBackend backend);  // "cpu", "gpu", "auto"

// Whether this build contains the CUDA backend (nvcc was found at configure time).
bool cudaBackendBuilt();
// Whether the GPU backend can run here (built with CUDA, a device present that runs its kernels). When not,
// *why says why, e.g. "KneeSim was built without CUDA" or "no CUDA device found".
bool gpuAvailable(std::string* why = nullptr);

// Where the Auto fallback line goes; empty: std::clog.
using ContactLogFunction = std::function<void(const std::string&)>;

// Options of the GPU backend that the factory passes on (see GpuContactEvaluator.h for their meaning).
struct ContactGpuSettings {
  int device = 0;
  bool useGraph = true;
  int blockSize = 128;
};

// The evaluator for `backend` (see the top of this file). `pool` is used by the CPU backend only.
std::unique_ptr<ContactEvaluatorInterface> makeContactEvaluator(ContactBackend backend, const ContactSurface& casting,
                                                                const ContactSurface& target,
                                                                ContactOptions options = {},
                                                                const ContactLogFunction& log = {},
                                                                std::shared_ptr<ContactThreadPool> pool = nullptr,
                                                                const ContactGpuSettings& gpu = {});

}  // namespace kneesim::geometry
