// The Griffith laboratory's figures (lab/griffith_sweep.h): the paper's Fig. 6, the crack
// sets, and a sample broken to failure.
#pragma once
#include <string>
#include <vector>

#include "dem/labs/griffith.h"
#include "lab/griffith_sweep.h"

namespace granlab::lab {

// Log-log strength against half-length, the sets, a slope -1/2 reference through the first
// set's longest crack.
void write_fig6(const std::string& path, const std::vector<CrackSweep>& sweeps, const dem::GriffithSpec& s,
                double intact_Pa);
// The three sets of an n-bond crack, stacked (connected, irregular, flat from the bottom).
void write_crack_sets(const std::string& path, const dem::GriffithSpec& s, int n);
// The sample of an n-bond crack of `set` loaded past its first break: initial and new breaks.
void write_failure(const std::string& path, const dem::GriffithSpec& s, dem::CrackSet set, int n,
                   const dem::CrackLaw& law);

}  // namespace granlab::lab
