#include "core/interrupt.h"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cstring>

namespace granlab::interrupt {

namespace {

// The handler may touch only lock-free atomics and async-signal-safe calls (unlink, _exit),
// so the registry is a fixed table of fixed-size paths.
constexpr std::size_t kPathBytes = 4096;
std::atomic<int> g_signal{0};
char g_paths[kMaxRegistered][kPathBytes];
std::atomic<bool> g_used[kMaxRegistered];
std::atomic<bool> g_claimed[kMaxRegistered];  // a slot taken by a thread, before its path is in

extern "C" void on_signal(int sig) {
  int expected = 0;
  if (g_signal.compare_exchange_strong(expected, sig)) return;  // the first: stop at the next step
  for (int k = 0; k < kMaxRegistered; ++k)
    if (g_used[k].load()) ::unlink(g_paths[k]);
  ::_exit(128 + sig);
}

}  // namespace

Interrupted::Interrupted(int sig, const std::string& where)
    : std::runtime_error(std::string(sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : "a signal") +
                         " received; stopped at " + where + ", temporary outputs removed"),
      signal(sig) {}

void install_handlers() {
  struct sigaction sa;
  std::memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

int pending() { return g_signal.load(std::memory_order_relaxed); }

void clear() { g_signal.store(0); }

void raise_pending(const char* where) { throw Interrupted(pending(), where); }

void register_temporary(const std::string& path) {
  if (path.size() + 1 > kPathBytes) return;
  // A slot is claimed atomically: threads running side by side register theirs at once.
  for (int k = 0; k < kMaxRegistered; ++k) {
    if (g_claimed[k].exchange(true)) continue;
    std::memcpy(g_paths[k], path.c_str(), path.size() + 1);
    g_used[k].store(true);
    return;
  }
}

void unregister_temporary(const std::string& path) {
  for (int k = 0; k < kMaxRegistered; ++k)
    if (g_used[k].load() && path == g_paths[k]) {
      g_used[k].store(false);
      g_claimed[k].store(false);
      return;
    }
}

}  // namespace granlab::interrupt
