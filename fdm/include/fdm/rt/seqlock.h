#pragma once
// A single-writer, many-reader value channel that never blocks the writer (a seqlock).
//
// The writer bumps a sequence counter to odd, stores the value, bumps it to even. A reader copies
// the value between two loads of the counter and retries when it saw an odd or changed counter,
// so it never returns a torn value. The value is stored as relaxed atomic 64-bit words with
// acquire/release fences around them (Boehm, "Can seqlocks get along with programming language
// memory models?", MSPC 2012), so the copy is race-free in the C++ memory model and clean under
// ThreadSanitizer. T must be trivially copyable.
#include <array>
#include <atomic>
#include <cstdint>
#include <cstring>
#include <type_traits>

namespace fdm::rt {

template <class T>
class Seqlock {
  static_assert(std::is_trivially_copyable_v<T>, "a seqlock value must be trivially copyable");
  static constexpr std::size_t kWords = (sizeof(T) + 7) / 8;

 public:
  Seqlock() { store(T{}); }
  explicit Seqlock(const T& initial) { store(initial); }

  /// Writer side: never waits. Only one thread may store at a time.
  void store(const T& value) {
    std::array<std::uint64_t, kWords> words{};
    std::memcpy(words.data(), &value, sizeof(T));
    const std::uint64_t s = seq_.load(std::memory_order_relaxed);
    seq_.store(s + 1, std::memory_order_relaxed);
    std::atomic_thread_fence(std::memory_order_release);
    for (std::size_t i = 0; i < kWords; ++i) data_[i].store(words[i], std::memory_order_relaxed);
    seq_.store(s + 2, std::memory_order_release);
  }

  /// Reader side: any number of threads; retries while a store is in progress.
  T load() const {
    std::array<std::uint64_t, kWords> words{};
    for (;;) {
      const std::uint64_t s0 = seq_.load(std::memory_order_acquire);
      if (s0 & 1u) continue;
      for (std::size_t i = 0; i < kWords; ++i) words[i] = data_[i].load(std::memory_order_relaxed);
      std::atomic_thread_fence(std::memory_order_acquire);
      if (seq_.load(std::memory_order_relaxed) == s0) break;
    }
    T value;
    std::memcpy(static_cast<void*>(&value), words.data(), sizeof(T));  // T is trivially copyable
    return value;
  }

  /// Number of completed stores (for readers that want to know whether anything is new).
  std::uint64_t version() const { return seq_.load(std::memory_order_acquire) / 2; }

 private:
  std::atomic<std::uint64_t> seq_{0};
  std::array<std::atomic<std::uint64_t>, kWords> data_{};
};

}  // namespace fdm::rt
