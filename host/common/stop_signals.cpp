#include "common/stop_signals.hpp"

#include <csignal>

namespace kingpin::host {
namespace {

volatile std::sig_atomic_t g_stop = 0;
volatile std::sig_atomic_t g_report = 0;

void on_stop(int) { g_stop = 1; }
void on_report(int) { g_report = 1; }  // as dd's SIGUSR1

void handle(int signal, void (*handler)(int)) {
  struct sigaction sa {};
  sa.sa_handler = handler;
  sigemptyset(&sa.sa_mask);
  sigaction(signal, &sa, nullptr);
}

}  // namespace

void install_stop_signals(bool report) {
  handle(SIGINT, on_stop);
  handle(SIGTERM, on_stop);
  if (report) handle(SIGUSR1, on_report);
}

bool stop_requested() { return g_stop != 0; }

bool take_report_request() {
  if (g_report == 0) return false;
  g_report = 0;
  return true;
}

}  // namespace kingpin::host
