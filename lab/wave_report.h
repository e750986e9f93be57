// JSON and figures of a wave-laboratory result, shared by `wave`, `table1` and `demo`.
#pragma once
#include <string>

#include <nlohmann/json.hpp>

#include "dem/wave_lab.h"

namespace granlab::lab {

// The cli.md fields of `granlab wave --json`, every convention named.
nlohmann::json wave_json(const dem::WaveLabResult& r);

// Fig. 2 (the sample, its bonds and the six regions), Figs. 3-4 (six P and six S velocity
// histories), written into dir with the given file prefix.
void write_wave_figures(const dem::WaveLabResult& r, const std::string& dir, const std::string& prefix);

}  // namespace granlab::lab
