#include "results/run.h"

#include <string>

namespace granlab::results {

nlohmann::json to_json(const dem::RunSummary& s) {
  nlohmann::json j;
  dem::for_each_entry(s, [&](const char* name, const auto& value) {
    j[nlohmann::json::json_pointer(dem::entry_pointer(name))] = value;
  });
  return j;
}

}  // namespace granlab::results
