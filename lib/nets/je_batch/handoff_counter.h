#pragma once
// A counter one thread raises and another waits for. The waiter spins for
// up to a millisecond before it sleeps: the two threads of a training cycle
// hand over every few tens of microseconds, and waking a sleeping thread
// costs more than that on a virtual machine.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace nets {

class HandoffCounter {
 public:
  // Raises the counter to v (never lowers it) and wakes a sleeping waiter.
  void publish(std::uint64_t v) {
    value_.store(v, std::memory_order_seq_cst);
    if (sleepers_.load(std::memory_order_seq_cst) > 0) {
      std::lock_guard<std::mutex> lock(mutex_);
      wake_.notify_all();
    }
  }

  // Returns once the counter is at least v.
  void wait_for(std::uint64_t v) {
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::milliseconds(1);
    for (int spins = 1;; ++spins) {
      if (value_.load(std::memory_order_acquire) >= v) return;
      pause();
      if (spins % 256 == 0 && std::chrono::steady_clock::now() > give_up) break;
    }
    std::unique_lock<std::mutex> lock(mutex_);
    sleepers_.fetch_add(1, std::memory_order_seq_cst);
    wake_.wait(lock, [&] { return value_.load(std::memory_order_seq_cst) >= v; });
    sleepers_.fetch_sub(1, std::memory_order_seq_cst);
  }

 private:
  static void pause() {
#if defined(__x86_64__) || defined(__i386__)
    _mm_pause();
#endif
  }

  std::atomic<std::uint64_t> value_{0};
  std::atomic<int> sleepers_{0};
  std::mutex mutex_;
  std::condition_variable wake_;
};

}  // namespace nets
