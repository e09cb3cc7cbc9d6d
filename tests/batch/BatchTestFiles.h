#pragma once
// A small batch for the tests: a pendulum's forward simulation (tenths of a second per case) over its
// release angle and its mass, and the peak and 1 s angle of every case.
#include "TestSupport.h"
#include "batch/BatchPlan.h"
#include "batch/BatchTool.h"

#include <string>

namespace kneesim::test {

inline std::string pendulumForwardSetup(const std::string& finalTime = "2") {
  return R"(<?xml version="1.0" encoding="UTF-8"?>
<OpenSimDocument Version="40000">
<ForwardTool name="run">
<model_file>pendulum.osim</model_file>
<results_directory>out</results_directory>
<final_time>)" + finalTime + R"(</final_time>
<integrator_error_tolerance>1e-8</integrator_error_tolerance>
</ForwardTool>
</OpenSimDocument>
)";
}

// A batch of `base` with `body` inside <BatchTool>.
inline std::string batchSetup(const std::string& body, const std::string& base = "forward.xml") {
  return R"(<?xml version="1.0" encoding="UTF-8"?>
<OpenSimDocument Version="40000">
<BatchTool name="swing">
<base_setup_file>)" + base + R"(</base_setup_file>
<results_directory>batch</results_directory>
)" + body + R"(
</BatchTool>
</OpenSimDocument>
)";
}

inline const char* kPendulumMetrics = R"(<metrics>
<Metric name="peak_theta"><file>run_states.sto</file><column>/jointset/pivot/theta/value</column></Metric>
<Metric name="theta_at_1s"><file>run_states.sto</file><column>/jointset/pivot/theta/value</column><statistic>at_time</statistic><time>1</time></Metric>
</metrics>)";

// Writes pendulum.osim, forward.xml and batch.xml (with `variations`) into a fresh folder; returns the batch file.
inline std::string writePendulumBatch(const std::string& tag, const std::string& variations, const std::string& extra = "",
                                      const std::string& finalTime = "2") {
  const std::string dir = tempDirectory(tag);
  writeFile(dir + "/pendulum.osim", pendulumModelXml(1.0, 1.0, 0.5));
  writeFile(dir + "/forward.xml", pendulumForwardSetup(finalTime));
  writeFile(dir + "/batch.xml", batchSetup(extra + "<variations>" + variations + "</variations>\n" + kPendulumMetrics));
  return dir + "/batch.xml";
}

// The plan of a batch file, read quietly with the batch types registered.
inline batch::BatchPlan plan(const std::string& file) {
  batch::registerBatchTypes(registry());
  ToolOptions quiet;
  quiet.quiet = true;
  return batch::readBatchPlan(file, registry(), pluginLoader(), quiet);
}

}  // namespace kneesim::test
