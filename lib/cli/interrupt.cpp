#include "lib/cli/interrupt.h"

#include <pthread.h>
#include <unistd.h>

#include <atomic>
#include <climits>
#include <cstring>

namespace cli {
namespace {

// The handler may only touch lock-free atomics and fixed storage: a slot is
// claimed (1), its path copied, then armed (2) for the handler to unlink.
struct TempSlot {
  std::atomic<int> state{0};
  char path[PATH_MAX];
};
constexpr int kSlots = 32;
TempSlot slots[kSlots];

std::atomic<int> stop_scopes{0};
std::atomic<int> stop_requested{0};
static_assert(std::atomic<int>::is_always_lock_free, "the handler needs lock-free atomics");

void remove_temp_files() {
  for (TempSlot& slot : slots)
    if (slot.state.load() == 2) unlink(slot.path);
}

void on_interrupt(int signal_number) {
  if (stop_scopes.load() > 0 && stop_requested.load() == 0) {
    stop_requested.store(signal_number);
    return;
  }
  remove_temp_files();
  die_by_signal(signal_number);
}

void catch_unless_ignored(int signal_number) {
  struct sigaction old {};
  sigaction(signal_number, nullptr, &old);
  // A shell starts background jobs with SIGINT ignored; they keep it so.
  if (old.sa_handler == SIG_IGN) return;
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  sigaction(signal_number, &action, nullptr);
}

}  // namespace

void install_interrupt_handlers() {
  catch_unless_ignored(SIGINT);
  catch_unless_ignored(SIGTERM);
  // A parent that ignores SIGPIPE would turn a closed reader into EPIPE
  // errors on every write; the default ends the tool quietly instead.
  std::signal(SIGPIPE, SIG_DFL);
}

void die_by_signal(int signal_number) {
  std::signal(signal_number, SIG_DFL);
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, signal_number);
  pthread_sigmask(SIG_UNBLOCK, &set, nullptr);
  raise(signal_number);
  _exit(128 + signal_number);
}

TempFileGuard::TempFileGuard(const std::string& path) : slot_(-1) {
  if (path.size() >= PATH_MAX) throw std::runtime_error(path + ": path too long");
  for (int i = 0; i < kSlots && slot_ < 0; ++i) {
    int expected = 0;
    if (slots[i].state.compare_exchange_strong(expected, 1)) slot_ = i;
  }
  if (slot_ < 0) throw std::runtime_error(path + ": too many output files open at once");
  std::memcpy(slots[slot_].path, path.c_str(), path.size() + 1);
  slots[slot_].state.store(2);
}

TempFileGuard::~TempFileGuard() { slots[slot_].state.store(0); }

StopOnInterrupt::StopOnInterrupt() { ++stop_scopes; }
StopOnInterrupt::~StopOnInterrupt() { --stop_scopes; }
bool StopOnInterrupt::requested() const { return stop_requested.load() != 0; }
int StopOnInterrupt::signal_number() const { return stop_requested.load(); }

}  // namespace cli
