// The world file loader: reads a world XML (schema: worlds/README.md) into an
// agents::Scenario, validating every element and attribute (SPEC §8).
#pragma once
#include <string>

#include "agents/scenario.h"

namespace efsim::worlds {

// Throws std::runtime_error "FILE:LINE: message" for malformed XML, an
// unknown element or attribute, a missing/non-numeric/NaN/out-of-range value
// (naming the element and attribute), an empty route or a dangling reference.
agents::Scenario load_world(const std::string& path);
// Same, from text; `source_name` stands in for FILE in messages.
agents::Scenario parse_world(const std::string& xml_text, const std::string& source_name);

}  // namespace efsim::worlds
