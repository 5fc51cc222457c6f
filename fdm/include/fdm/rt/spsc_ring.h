#pragma once
// A bounded single-producer single-consumer ring (the FDM thread's sample stream to a recorder).
// Wait-free on both sides; no allocation after construction. When the consumer falls behind
// and the ring is full, push returns false and the producer counts the loss.
#include <atomic>
#include <cstddef>
#include <optional>
#include <type_traits>
#include <vector>

namespace fdm::rt {

template <class T>
class SpscRing {
  static_assert(std::is_trivially_copyable_v<T>);

 public:
  explicit SpscRing(std::size_t capacity) : slots_(capacity + 1) {}

  bool push(const T& v) {
    const std::size_t t = tail_.load(std::memory_order_relaxed);
    const std::size_t next = t + 1 == slots_.size() ? 0 : t + 1;
    if (next == head_.load(std::memory_order_acquire)) return false;
    slots_[t] = v;
    tail_.store(next, std::memory_order_release);
    return true;
  }

  /// Fills the next slot in place, `fill(T&)`, for a large T that should not be built and then
  /// copied; false (and `fill` not called) when the ring is full.
  template <class Fill>
  bool push_with(Fill&& fill) {
    const std::size_t t = tail_.load(std::memory_order_relaxed);
    const std::size_t next = t + 1 == slots_.size() ? 0 : t + 1;
    if (next == head_.load(std::memory_order_acquire)) return false;
    fill(slots_[t]);
    tail_.store(next, std::memory_order_release);
    return true;
  }

  std::optional<T> pop() {
    const std::size_t h = head_.load(std::memory_order_relaxed);
    if (h == tail_.load(std::memory_order_acquire)) return std::nullopt;
    const T v = slots_[h];
    head_.store(h + 1 == slots_.size() ? 0 : h + 1, std::memory_order_release);
    return v;
  }

 private:
  std::vector<T> slots_;
  alignas(64) std::atomic<std::size_t> head_{0};
  alignas(64) std::atomic<std::size_t> tail_{0};
};

}  // namespace fdm::rt
