#include "tools/CMCPrescribedCoordinates.h"

#include "functions/ScalarFunction.h"
#include "model/Function.h"

#include <algorithm>

namespace kneesim {

namespace {

// f(t) = the desired value of one coordinate; f', f'' its speed and acceleration.
class DesiredCoordinateFunction final : public functions::ScalarFunction {
 public:
  DesiredCoordinateFunction(std::shared_ptr<const CoordinateTrajectory> desired, std::size_t coordinate)
      : desired_(std::move(desired)), coordinate_(coordinate) {}
  int argumentCount() const override { return 1; }
  std::unique_ptr<ScalarFunction> clone() const override { return std::make_unique<DesiredCoordinateFunction>(*this); }

 protected:
  // Outside the file's time range the end value is held (the spline may not be evaluated there: Simbody's GCVSPL
  // asserts); only the model's default state, projected at t = 0, asks there.
  double calcValue(const double* t) const override { return desired_->value(coordinate_, clamped(*t)); }
  double calcDerivative(const int*, int order, const double* t) const override {
    if (clamped(*t) != *t) return 0;
    return order == 1 ? desired_->speed(coordinate_, *t) : desired_->acceleration(coordinate_, *t);
  }
  double clamped(double t) const {
    const std::vector<double>& times = desired_->sampleTimes();
    return std::clamp(t, times.front(), times.back());
  }

 private:
  std::shared_ptr<const CoordinateTrajectory> desired_;
  std::size_t coordinate_;
};

// The function as a model component (Coordinate::prescribed_function), made by CMCTool, never read from a file.
class DesiredCoordinate final : public Function {
  KNEESIM_COMPONENT(DesiredCoordinate)
 public:
  DesiredCoordinate(std::shared_ptr<const CoordinateTrajectory> desired, std::size_t coordinate)
      : desired_(std::move(desired)), coordinate_(coordinate) {}
  std::unique_ptr<functions::ScalarFunction> createFunction() const override {
    return std::make_unique<DesiredCoordinateFunction>(desired_, coordinate_);
  }

 private:
  std::shared_ptr<const CoordinateTrajectory> desired_;
  std::size_t coordinate_;
};

}  // namespace

void prescribeDesiredKinematics(Model& model, const std::shared_ptr<const CoordinateTrajectory>& desired, const std::vector<std::size_t>& indices) {
  const auto coords = model.coordinates();
  for (std::size_t i : indices) {
    coords[i]->prescribedFunction.set(std::make_unique<DesiredCoordinate>(desired, i));
    coords[i]->prescribed.set(true);
  }
}

}  // namespace kneesim
