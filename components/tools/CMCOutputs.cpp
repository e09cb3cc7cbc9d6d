#include "tools/CMCOutputs.h"

#include "tools/ForwardTool.h"

#include <Simbody.h>

namespace kneesim {

namespace {

io::StreamWriterOptions writerOptions(const char* name, int precision, bool inDegrees = false) {
  io::StreamWriterOptions w;
  w.precision = precision;
  w.name = name;
  w.inDegrees = inDegrees;
  return w;
}

std::vector<std::string> actuatorLabels(const Model& model) {
  std::vector<std::string> labels{"time"};
  for (const Actuator* a : model.actuators()) labels.push_back(a->name());
  return labels;
}

std::vector<std::string> taskLabels(const std::vector<KneeCMCController::Task>& tasks) {
  std::vector<std::string> labels{"time"};
  for (const auto& task : tasks) labels.push_back(task.name);
  return labels;
}

std::vector<std::string> coordinateLabels(const Model& model) {
  std::vector<std::string> labels{"time"};
  for (const Coordinate* c : model.coordinates()) labels.push_back(c->name());
  return labels;
}

CMCRunResult filesOf(const std::string& base) {
  CMCRunResult r;
  r.controlsFile = base + "_controls.sto", r.statesFile = base + "_states.sto", r.actuationFile = base + "_Actuation_force.sto";
  r.pErrFile = base + "_pErr.sto", r.kinematicsFile = base + "_Kinematics_q.sto", r.logFile = base + "_log.txt";
  r.controlsXmlFile = base + "_controls.xml", r.reportFile = base + "_report.html", r.forcesFile = base + "_forces.sto";
  return r;
}

}  // namespace

CMCOutputs::CMCOutputs(const std::string& base, const std::string& title, const Model& model, const std::vector<KneeCMCController::Task>& tasks,
                       const CoordinateTrajectory& desired, double initialTime, int precision,
                       const std::map<std::string, std::vector<std::string>>& groups)
    : model_(model),
      tasks_(tasks),
      desired_(desired),
      coords_(model.coordinates()),
      actuators_(model.actuators()),
      auxiliary_(model.auxiliaryStates()),
      precision_(precision),
      files_(filesOf(base)),
      controls_(files_.controlsFile, actuatorLabels(model), writerOptions("Controls", precision)),
      states_(files_.statesFile, stateLabels(model, auxiliary_), writerOptions("States", precision)),
      actuation_(files_.actuationFile, actuatorLabels(model), writerOptions("Actuation_force", precision)),
      pErr_(files_.pErrFile, taskLabels(tasks), writerOptions("Position Error", precision)),
      q_(files_.kinematicsFile, coordinateLabels(model), writerOptions("Coordinates", precision, true)),
      forceOutputs_(model),
      log_(files_.logFile),
      stateRow_(2 * coords_.size() + auxiliary_.size()),
      forceRow_(actuators_.size()),
      pErrRow_(tasks.size()),
      qRow_(coords_.size()) {
  timeline_.start = initialTime;
  for (const Actuator* a : actuators_) {
    timeline_.actuators.push_back(a->name());
    timeline_.minControl.push_back(a->minControl());
    timeline_.maxControl.push_back(a->maxControl());
    timeline_.steps.push_back(a->isMuscle());
    report_.actuators.push_back(a->name());
    report_.isMuscle.push_back(a->isMuscle());
  }
  report_.title = title;
  report_.reportFile = files_.reportFile;
  report_.pErrFile = files_.pErrFile;
  report_.controlsFile = files_.controlsFile;
  report_.actuationFile = files_.actuationFile;
  report_.logFile = files_.logFile;
  for (const auto& task : tasks)
    if (coords_[task.coordinate]->motionType() != Coordinate::MotionType::Translational) report_.rotationalTasks.push_back(task.name);
  report_.groups = groups;
  if (forceOutputs_.labels().empty()) {
    files_.forcesFile.clear();
  } else {
    std::vector<std::string> labels{"time"};
    labels.insert(labels.end(), forceOutputs_.labels().begin(), forceOutputs_.labels().end());
    forces_ = std::make_unique<io::StorageStreamWriter>(files_.forcesFile, labels, writerOptions("Force outputs", precision));
  }
  base_ = base;
}

void CMCOutputs::record(const SimTK::State& s, const std::vector<double>& controls) {
  model_.system().realize(s, SimTK::Stage::Dynamics);
  const double t = s.getTime();
  for (std::size_t i = 0; i < coords_.size(); ++i) {
    stateRow_[i] = model_.coordinateValue(s, *coords_[i]);
    stateRow_[coords_.size() + i] = model_.coordinateSpeed(s, *coords_[i]);
    qRow_[i] = coords_[i]->motionType() == Coordinate::MotionType::Translational ? stateRow_[i] : stateRow_[i] * 180 / SimTK::Pi;
  }
  for (std::size_t i = 0; i < auxiliary_.size(); ++i) stateRow_[2 * coords_.size() + i] = auxiliary_[i].value(s);
  for (std::size_t i = 0; i < actuators_.size(); ++i) forceRow_[i] = actuators_[i]->actuation(s);
  for (std::size_t k = 0; k < tasks_.size(); ++k)
    pErrRow_[k] = desired_.value(tasks_[k].coordinate, t) - model_.coordinateValue(s, *coords_[tasks_[k].coordinate]);
  if (timeline_.startControls.empty()) timeline_.startControls = controls;
  controls_.appendRow(t, controls);
  states_.appendRow(t, stateRow_);
  actuation_.appendRow(t, forceRow_);
  pErr_.appendRow(t, pErrRow_);
  q_.appendRow(t, qRow_);
  for (auto* f : {&controls_, &states_, &actuation_, &pErr_, &q_}) f->flush();
  if (forces_) {
    forceOutputs_.compute(s, outputRow_);
    forces_->appendRow(t, outputRow_);
    forces_->flush();
  }
  if (pressureMapInterval_ > 0 && rows_ % pressureMapInterval_ == 0)
    for (const Force* f : forceOutputs_.forces()) f->writeFrame(s, base_);
  ++rows_;
}

void CMCOutputs::window(double windowEnd, const std::vector<double>& controls) {
  timeline_.windowEnds.push_back(windowEnd);
  timeline_.controls.push_back(controls);
}

void CMCOutputs::close(int windows, int failedWindows) {
  if (closed_) return;
  closed_ = true;
  for (auto* f : {&controls_, &states_, &actuation_, &pErr_, &q_}) f->close();
  if (forces_) forces_->close();
  writeControlsXml(files_.controlsXmlFile, timeline_, precision_);
  report_.windows = windows;
  report_.failedWindows = failedWindows;
  writeCMCReport(report_);
}

}  // namespace kneesim
