// worlds/README.md's parameter tables are the generated ones (issue 11 item
// 7: each parameter declared once), and the tables agree with the reader.
#include <doctest/doctest.h>

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "agents/scenario_params.h"
#include "worlds/world_file.h"
#include "worlds/world_params_doc.h"

TEST_CASE("worlds/README.md's parameter tables are up to date (cmake --build build --target world_params_doc)") {
  std::ifstream in(std::string(EFSIM_SOURCE_DIR) + "/worlds/README.md", std::ios::binary);
  REQUIRE(static_cast<bool>(in));
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string readme = ss.str();
  const std::string want = efsim::worlds::replace_params_block(readme, efsim::worlds::world_params_markdown());
  CHECK_MESSAGE(readme == want, "stale: run cmake --build build --target world_params_doc");
}

TEST_CASE("every table parameter is read from the world file, with the table's range") {
  // An element with each attribute just outside its range must be refused,
  // naming that attribute: the reader uses the table, not a second list.
  const auto world_with = [](const std::string& element) {
    std::ifstream in(std::string(EFSIM_SOURCE_DIR) + "/worlds/t_intersection.xml", std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    std::string text = ss.str();
    // Replace the whole element <NAME .../> by <NAME ATTR="V"/>.
    const std::string tag = "<" + element.substr(0, element.find(' ')) + " ";
    const auto at = text.find(tag);
    REQUIRE(at != std::string::npos);
    const auto end = text.find("/>", at);
    text.replace(at, end - at, "<" + element);
    return text;
  };
  for (const auto& p : efsim::agents::kEpisodeParams) {
    CAPTURE(p.name);
    const std::string bad = efsim::planner::param_number(p.hi * 2 + 1);
    std::string what;
    try {
      efsim::worlds::parse_world(world_with(std::string("episode ") + p.name + "=\"" + bad + "\""), "w.xml");
    } catch (const std::runtime_error& e) {
      what = e.what();
    }
    CHECK(what.find(std::string("attribute '") + p.name + "'") != std::string::npos);
  }
  for (const auto& p : efsim::agents::kTrafficParams) {
    CAPTURE(p.name);
    const std::string bad = efsim::planner::param_number(p.hi * 2 + 1);
    std::string what;
    try {
      efsim::worlds::parse_world(world_with(std::string("traffic ") + p.name + "=\"" + bad + "\""), "w.xml");
    } catch (const std::runtime_error& e) {
      what = e.what();
    }
    CHECK(what.find(std::string("attribute '") + p.name + "'") != std::string::npos);
  }
}
