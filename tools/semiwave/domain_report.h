// How the base domain of each component was built (component_domains.h), for the CLI's text
// and --json output: `semiwave encode` and `semiwave base` print the same.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "codec/encoder/base_domain/base_domain.h"

namespace semiwave::cli {

// [{"component", "input_faces", "input_vertices", "path", "refinements", "base_vertices",
//   "base_faces", "fallback_reason"}, ...], one per component.
nlohmann::json domain_components_json(const std::vector<ComponentDomain>& components);

// One line, e.g. "base domain: 3 components: 1 voronoi, 1 voronoi-refined, 1 identity", or
// "" when every component took the default path.
std::string domain_components_summary(const std::vector<ComponentDomain>& components);

}  // namespace semiwave::cli
