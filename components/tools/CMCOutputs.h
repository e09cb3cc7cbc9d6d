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
#include "tools/ForceOutputs.h"
#include "tools/KneeCMCController.h"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace kneesim {

struct CMCRunResult {
  std::string controlsFile, statesFile, actuationFile, pErrFile, kinematicsFile, logFile, controlsXmlFile, reportFile;
  // NAME_forces.sto: every force's outputs (contact forces per region, ligament forces, muscle states; tools/ForceOutputs.h),
  // "" when no force of the model has outputs. Beside it the contacts' pressure maps, NAME_CONTACT.pvd (writeFrame).
  std::string forcesFile;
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
  // One row of every .sto at s (realized here to Dynamics) with `controls` (those applied at s), flushed; a
  // pressure map frame of every contact each pressureMapInterval-th row.
  void record(const SimTK::State& s, const std::vector<double>& controls);
  // Rows between two pressure map (VTP) frames; 0: none. Default 1: every row; CMCTool sets its
  // pressure_frame_interval (tools/CMCTool.h says why its default is 5).
  void setPressureMapInterval(int rows) { pressureMapInterval_ = rows; }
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
  const ForceOutputs forceOutputs_;
  std::unique_ptr<io::StorageStreamWriter> forces_;  // none when no force has outputs
  int pressureMapInterval_ = 1, rows_ = 0;
  std::string base_;
  io::TextStreamWriter log_;
  ControlsTimeline timeline_;
  CMCReportInput report_;
  std::vector<double> stateRow_, forceRow_, pErrRow_, qRow_, outputRow_;
  bool closed_ = false;
};

}  // namespace kneesim
