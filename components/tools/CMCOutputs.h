#pragma once
// The files a CMC run writes (tools/CMCTool.h lists them), opened together once every input has been
// checked. Per window: record() writes one row of every .sto at the window's start state and the controls
// just computed; window() keeps those controls for NAME_controls.xml. close() closes the .sto files (their
// rows are flushed every window, so a stopped run keeps them), then writes NAME_controls.xml and the
// report from them. The log stays open until the tool closes it.
#include "io/StorageStreamWriter.h"
#include "io/TextStreamWriter.h"
#include "model/Model.h"
#include "tools/CMCControlsFile.h"
#include "tools/CMCReport.h"
#include "tools/CoordinateTrajectory.h"
#include "tools/KneeCMCController.h"

#include <map>
#include <string>
#include <vector>

namespace kneesim {

struct CMCRunResult {
  std::string controlsFile, statesFile, actuationFile, pErrFile, kinematicsFile, logFile, controlsXmlFile, reportFile;
  int windows = 0, failedWindows = 0;
  double reachedTime = 0, wallSeconds = 0;
  // Where the time went (the main windows, not the initial-state passes) [s], and each window's IPOPT iterations.
  double integrationSeconds = 0, optimiseSeconds = 0, excitationSeconds = 0;
  std::vector<int> optimiserIterations;
};

class CMCOutputs {
 public:
  // Files base + "_controls.sto" etc.; `title` names the report. Throws FileAccessError naming a file
  // that cannot be created.
  CMCOutputs(const std::string& base, const std::string& title, const Model& model, const std::vector<KneeCMCController::Task>& tasks,
             const CoordinateTrajectory& desired, double initialTime, int precision, const std::map<std::string, std::vector<std::string>>& groups);

  const CMCRunResult& files() const { return files_; }
  io::TextStreamWriter& log() { return log_; }
  // One row of every .sto at s (realized here to Dynamics) with `controls` (those applied at s), flushed.
  void record(const SimTK::State& s, const std::vector<double>& controls);
  // The controls held from the window's start to windowEnd.
  void window(double windowEnd, const std::vector<double>& controls);
  // Closes the .sto files, writes NAME_controls.xml and the report. Once.
  void close(int windows, int failedWindows);

 private:
  const Model& model_;
  const std::vector<KneeCMCController::Task>& tasks_;
  const CoordinateTrajectory& desired_;
  const std::vector<Coordinate*> coords_;
  const std::vector<Actuator*> actuators_;
  const std::vector<AuxiliaryState> auxiliary_;
  int precision_;
  CMCRunResult files_;
  io::StorageStreamWriter controls_, states_, actuation_, pErr_, q_;
  io::TextStreamWriter log_;
  ControlsTimeline timeline_;
  CMCReportInput report_;
  std::vector<double> stateRow_, forceRow_, pErrRow_, qRow_;
  bool closed_ = false;
};

}  // namespace kneesim
