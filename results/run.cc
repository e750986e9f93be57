#include "results/run.h"

#include <string>

namespace granlab::results {

nlohmann::json to_json(const dem::RunSummary& s) {
  nlohmann::json j;
  dem::for_each_entry(s, [&](const char* name, const auto& value) {
    std::string pointer = std::string("/") + name;
    for (char& c : pointer)
      if (c == '.') c = '/';
    j[nlohmann::json::json_pointer(pointer)] = value;
  });
  return j;
}

}  // namespace granlab::results
