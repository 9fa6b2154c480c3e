// Signal handlers (see interrupt.hpp).
#include "app/interrupt.hpp"

#include <csignal>

namespace granflux::app {

std::atomic<int>& interrupt_signal() {
  static std::atomic<int> s{0};
  return s;
}

namespace {
extern "C" void on_signal(int s) { interrupt_signal() = s; }
}  // namespace

void install_interrupt_handlers() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}

}  // namespace granflux::app
