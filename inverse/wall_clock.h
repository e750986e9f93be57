// Wall time of a stage, for the reports (never for a number a study computes).
#pragma once
#include <chrono>

namespace granlab::inverse {

inline double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace granlab::inverse
