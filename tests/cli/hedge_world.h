// A world with its own environments, for the tests of environments read from
// the world file: the shipped T junction with visibility variants "hedge"
// (its buildings and parked cars), "truck" (one tall truck on the shoulder)
// and "open" (nothing), densities "sparse" (3 vehicles) and "busy" (10), and
// the shipped behaviors: 3 x 2 x 3 = 18 environments, none of the paper's names.
#pragma once
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace efsim::test {

inline std::string replace_once(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos) throw std::logic_error("hedge_world: '" + from + "' not in the shipped world");
  return text.replace(at, from.size(), to);
}

inline std::string hedge_world_text() {
  std::ifstream in(std::string(EFSIM_SOURCE_DIR) + "/worlds/t_intersection.xml", std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string t = ss.str();
  t = replace_once(t, "<occluders visibility=\"no\">", "<occluders visibility=\"hedge\">");
  t = replace_once(t, "  </occluders>\n",
                   "  </occluders>\n  <occluders visibility=\"truck\">\n"
                   "    <parked_car x=\"-12\" y=\"-4.6\" yaw=\"0\" length=\"8\" width=\"1.8\" height=\"3.5\"/>\n"
                   "  </occluders>\n");
  t = replace_once(t,
                   "    <visibility name=\"no\"/>\n    <visibility name=\"yes\"/>\n"
                   "    <density name=\"low\" vehicles=\"5\"/>\n    <density name=\"med\" vehicles=\"15\"/>\n"
                   "    <density name=\"high\" vehicles=\"40\"/>\n",
                   "    <visibility name=\"hedge\"/>\n    <visibility name=\"truck\"/>\n    <visibility name=\"open\"/>\n"
                   "    <density name=\"sparse\" vehicles=\"3\"/>\n    <density name=\"busy\" vehicles=\"10\"/>\n");
  return t;
}

}  // namespace efsim::test
