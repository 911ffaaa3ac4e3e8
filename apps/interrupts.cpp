#include "interrupts.hpp"

#include <atomic>
#include <csignal>

namespace trady::cli {
namespace {

std::atomic<bool> g_requested{false};
struct sigaction g_old_int {};
struct sigaction g_old_term {};

extern "C" void on_interrupt(int) { g_requested.store(true); }

}  // namespace

InterruptRequests::InterruptRequests() {
  g_requested.store(false);
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, &g_old_int);
  sigaction(SIGTERM, &action, &g_old_term);
}

InterruptRequests::~InterruptRequests() {
  sigaction(SIGINT, &g_old_int, nullptr);
  sigaction(SIGTERM, &g_old_term, nullptr);
}

bool InterruptRequests::requested() noexcept { return g_requested.load(); }

}  // namespace trady::cli
