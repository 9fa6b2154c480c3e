// SIGINT and SIGTERM: the handler only records the signal; runs and sweeps read it at their next
// sample boundary, stop there and keep what was measured.
#pragma once
#include <atomic>

namespace granflux::app {

std::atomic<int>& interrupt_signal();  // 0 until a signal arrives, then its number
void install_interrupt_handlers();

}  // namespace granflux::app
