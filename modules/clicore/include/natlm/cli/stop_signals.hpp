#pragma once
// SIGINT and SIGTERM routed to a command's handler (which sets a flag its bounded loop reads).
#include <signal.h>

namespace natlm::cli {

inline void onStopSignals(void (*handler)(int)) {
  struct sigaction sa {};
  sa.sa_handler = handler;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

}  // namespace natlm::cli
