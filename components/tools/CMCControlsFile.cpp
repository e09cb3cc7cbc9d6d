#include "tools/CMCControlsFile.h"

#include "io/WholeFile.h"

#include <cmath>
#include <sstream>

namespace kneesim {

namespace {

// OpenSim writes infinite bounds as "inf" / "-inf"; the property reader takes those.
std::string number(double v, int precision) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::ostringstream s;
  s.precision(precision);
  s << v;
  return s.str();
}

}  // namespace

void writeControlsXml(const std::string& path, const ControlsTimeline& timeline, int precision) {
  std::ostringstream xml;
  xml << "<?xml version=\"1.0\" encoding=\"UTF-8\" ?>\n<OpenSimDocument Version=\"40000\">\n\t<ControlSet name=\"Control Set\">\n\t\t<objects>\n";
  for (std::size_t i = 0; i < timeline.actuators.size(); ++i) {
    xml << "\t\t\t<ControlLinear name=\"" << timeline.actuators[i] << ".excitation\">\n"
        << "\t\t\t\t<is_model_control>true</is_model_control>\n\t\t\t\t<extrapolate>true</extrapolate>\n"
        << "\t\t\t\t<default_min>" << number(timeline.minControl[i], precision) << "</default_min>\n"
        << "\t\t\t\t<default_max>" << number(timeline.maxControl[i], precision) << "</default_max>\n"
        << "\t\t\t\t<filter_on>false</filter_on>\n\t\t\t\t<use_steps>" << (timeline.steps.empty() || timeline.steps[i] ? "true" : "false")
        << "</use_steps>\n\t\t\t\t<x_nodes>\n";
    auto node = [&](double t, double u) {
      xml << "\t\t\t\t\t<ControlLinearNode>\n\t\t\t\t\t\t<t>" << number(t, precision) << "</t>\n\t\t\t\t\t\t<value>" << number(u, precision)
          << "</value>\n\t\t\t\t\t</ControlLinearNode>\n";
    };
    if (!timeline.windowEnds.empty()) node(timeline.start, timeline.startControls.empty() ? timeline.controls[0][i] : timeline.startControls[i]);
    for (std::size_t k = 0; k < timeline.windowEnds.size(); ++k) node(timeline.windowEnds[k], timeline.controls[k][i]);
    // kp, kv: the gains of OpenSim's control filter (filter_on false), written with OpenSim's defaults.
    xml << "\t\t\t\t</x_nodes>\n\t\t\t\t<min_nodes />\n\t\t\t\t<max_nodes />\n\t\t\t\t<kp>100</kp>\n\t\t\t\t<kv>20</kv>\n\t\t\t</ControlLinear>\n";
  }
  xml << "\t\t</objects>\n\t\t<groups />\n\t</ControlSet>\n</OpenSimDocument>\n";
  io::writeWholeFile(path, xml.str());
}

}  // namespace kneesim
