#include "tools/semiwave/domain_report.h"

namespace semiwave::cli {

nlohmann::json domain_components_json(const std::vector<ComponentDomain>& components) {
  nlohmann::json list = nlohmann::json::array();
  for (size_t c = 0; c < components.size(); ++c) {
    const ComponentDomain& d = components[c];
    list.push_back({{"component", c},
                    {"input_faces", d.input_faces},
                    {"input_vertices", d.input_vertices},
                    {"path", domain_path_name(d.path)},
                    {"refinements", d.refinements},
                    {"base_vertices", d.base_vertices},
                    {"base_faces", d.base_faces},
                    {"fallback_reason", d.fallback_reason}});
  }
  return list;
}

std::string domain_components_summary(const std::vector<ComponentDomain>& components) {
  size_t count[3] = {0, 0, 0};
  for (const ComponentDomain& d : components) ++count[static_cast<int>(d.path)];
  if (count[0] == components.size()) return "";
  std::string line = "base domain: " + std::to_string(components.size()) + " component" +
                     (components.size() == 1 ? "" : "s") + ":";
  const char* sep = " ";
  for (DomainPath p : {DomainPath::kVoronoi, DomainPath::kVoronoiRefined, DomainPath::kIdentity}) {
    if (count[static_cast<int>(p)] == 0) continue;
    line += sep + std::to_string(count[static_cast<int>(p)]) + " " + domain_path_name(p);
    sep = ", ";
  }
  return line;
}

}  // namespace semiwave::cli
