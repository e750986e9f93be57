// Where the shipped data lives (scenes, the paper's values, studies): $GRANLAB_DATA_DIR when
// set, else the source tree's data/ folder as configured.
#pragma once
#include <string>

namespace granlab {

std::string data_dir();
inline std::string data_path(const std::string& rel_path) { return data_dir() + "/" + rel_path; }

}  // namespace granlab
