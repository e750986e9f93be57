// JSON and figures of a wave-laboratory result, shared by `wave`, `table1` and `demo`.
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "dem/labs/wave_lab.h"

namespace granlab::lab {

// The docs/cli.md fields of `granlab wave --json`, every convention named.
nlohmann::json wave_json(const dem::WaveLabResult& r);

// Fig. 2 (the sample, its bonds and the six regions), Figs. 3-4 (six P and six S velocity
// histories), written into dir with the given file prefix.
void write_wave_figures(const dem::WaveLabResult& r, const std::string& dir, const std::string& prefix);

// `granlab wave`: the scene with its overrides, the P and S tests (progress and the run plan on
// stderr), the figures into out_dir when it is not empty; the result and its JSON.
struct WaveReport {
  dem::WaveLabResult result;
  nlohmann::json json;
};
// With `frames`, ParaView frames of both tests go to OUT_DIR/wave_p.xmf and wave_s.xmf.
WaveReport run_wave_report(const std::string& scene, const std::vector<std::string>& sets, const std::string& out_dir,
                           bool frames = false);

}  // namespace granlab::lab
