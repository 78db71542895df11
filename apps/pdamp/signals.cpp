#include "signals.hpp"

#include <csignal>

namespace pdamp::cli {

namespace {
// The one piece of global mutable state: what a signal handler may touch.
std::atomic<int> stop_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "the handler needs a lock-free flag");

extern "C" void on_stop_signal(int signal) { stop_signal.store(signal); }
}  // namespace

const std::atomic<int>& install_stop_handlers() {
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND;  // the second signal: default action, at once
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  return stop_signal;
}

}  // namespace pdamp::cli
