// SIGINT and SIGTERM: a run stops cleanly at its next step instead of dying mid-write.
//
// The handler only records the signal. Long loops call check() once per step (one relaxed
// atomic load), which throws Interrupted; the stack unwinds through the TempFile
// destructors (core/output.h), which remove their temporaries, and main exits with
// 128 + signal (130 for SIGINT, 143 for SIGTERM). A second signal does not wait: the
// handler removes the registered temporaries itself and exits at once.
#pragma once
#include <stdexcept>
#include <string>

namespace granlab::interrupt {

struct Interrupted : std::runtime_error {
  Interrupted(int signal, const std::string& where);
  int signal;
};

void install_handlers();
// The signal received, or 0.
int pending();
// Forgets a received signal (for a process that handled it and goes on, e.g. a test).
void clear();
// Throws Interrupted when a signal has arrived; `where` says what stopped (e.g. "step 1200").
inline void check(const char* where);
void raise_pending(const char* where);

// The temporaries a second signal removes (at most kMaxRegistered at once; others are left
// to their destructors). Used by output::TempFile.
inline constexpr int kMaxRegistered = 32;
void register_temporary(const std::string& path);
void unregister_temporary(const std::string& path);

}  // namespace granlab::interrupt

namespace granlab::interrupt {
inline void check(const char* where) {
  if (pending() != 0) raise_pending(where);
}
}  // namespace granlab::interrupt
