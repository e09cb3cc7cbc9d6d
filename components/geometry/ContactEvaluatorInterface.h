#pragma once
// The evaluation interface both contact backends implement (CPU: ContactEvaluator.h; GPU:
// cuda/GpuContactEvaluator.h), and the CPU evaluator behind it. Backend-neutral: no CUDA header, and the CPU
// side needs no CUDA build. The factory that picks a backend is cuda/ContactBackend.h.
#include "geometry/ContactBackendKind.h"
#include "geometry/ContactEvaluator.h"
#include "geometry/ContactSurface.h"
#include "geometry/ContactThreadPool.h"

#include <Eigen/Geometry>

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace kneesim::geometry {

// The methods of ContactEvaluator, as every backend offers them.
class ContactEvaluatorInterface {
 public:
  virtual ~ContactEvaluatorInterface() = default;
  // The contact at this pose. The reference stays valid until the next call.
  virtual const ContactResult& evaluate(const Eigen::Isometry3d& X_G_cast, const Eigen::Isometry3d& X_G_target) = 0;
  // Per casting triangle, from the last evaluate() (the GPU copies them from the device when asked).
  virtual const std::vector<double>& pressure() const = 0;             // [Pa]
  virtual const std::vector<double>& depth() const = 0;                // [m]
  virtual const std::vector<std::int32_t>& targetTriangle() const = 0;  // -1 without a hit
  virtual void resetCoherence() = 0;
  virtual const ContactOptions& options() const = 0;
  virtual ContactBackend backend() const = 0;  // Cpu or Gpu, never Auto
  virtual std::string description() const = 0;  // e.g. "CPU, 16 threads" or "GPU 0: NVIDIA H100 80GB HBM3"
};

// An evaluator with ContactEvaluator's methods, held behind the interface; backend() and description() are the
// derived class's.
template <class Evaluator>
class ForwardingContactEvaluator : public ContactEvaluatorInterface {
 public:
  template <class... Args>
  explicit ForwardingContactEvaluator(Args&&... args) : eval_(std::forward<Args>(args)...) {}
  const ContactResult& evaluate(const Eigen::Isometry3d& X_G_cast, const Eigen::Isometry3d& X_G_target) override {
    return eval_.evaluate(X_G_cast, X_G_target);
  }
  const std::vector<double>& pressure() const override { return eval_.pressure(); }
  const std::vector<double>& depth() const override { return eval_.depth(); }
  const std::vector<std::int32_t>& targetTriangle() const override { return eval_.targetTriangle(); }
  void resetCoherence() override { eval_.resetCoherence(); }
  const ContactOptions& options() const override { return eval_.options(); }
  Evaluator& evaluator() { return eval_; }

 protected:
  Evaluator eval_;
};

// The CPU evaluator behind the interface (header-only).
class CpuContactEvaluator final : public ForwardingContactEvaluator<ContactEvaluator> {
 public:
  CpuContactEvaluator(const ContactSurface& casting, const ContactSurface& target, ContactOptions options = {},
                      std::shared_ptr<ContactThreadPool> pool = nullptr)
      : ForwardingContactEvaluator(casting, target, std::move(options), std::move(pool)) {}
  ContactBackend backend() const override { return ContactBackend::Cpu; }
  std::string description() const override {
    return "CPU, " + std::to_string(eval_.threadCount()) + (eval_.threadCount() == 1 ? " thread" : " threads");
  }
};

}  // namespace kneesim::geometry
