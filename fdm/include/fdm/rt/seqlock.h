#pragma once
// A single-writer, many-reader value channel that never blocks the writer (a seqlock).
//
// The writer bumps a sequence counter to odd, stores the value, bumps it to even. A reader copies
// the value between two loads of the counter and retries when it saw an odd or changed counter,
// so it never returns a torn value. The value is stored as atomic 64-bit words, each written with
// release and read with acquire ordering (Boehm, "Can seqlocks get along with programming language
// memory models?", MSPC 2012): a reader that sees any word of a newer store is then guaranteed to
// see the counter changed. No stand-alone fences: ThreadSanitizer does not model
// std::atomic_thread_fence (GCC rejects it under -fsanitize=thread), whereas it checks these
// per-word orderings, so the copy is race-free in the C++ memory model and verifiably so under
// TSan. On x86-64 a release store and an acquire load are plain moves: the same code as relaxed.
// T must be trivially copyable.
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
    // Release on every word: a reader that acquires one of them also sees the odd count above.
    for (std::size_t i = 0; i < kWords; ++i) data_[i].store(words[i], std::memory_order_release);
    seq_.store(s + 2, std::memory_order_release);
  }

  /// Reader side: any number of threads; retries while a store is in progress.
  T load() const {
    std::array<std::uint64_t, kWords> words{};
    for (;;) {
      const std::uint64_t s0 = seq_.load(std::memory_order_acquire);
      if (s0 & 1u) continue;
      // Acquire on every word: the second load of the counter cannot move above them, and it
      // sees at least the odd count of any store whose word was read.
      for (std::size_t i = 0; i < kWords; ++i) words[i] = data_[i].load(std::memory_order_acquire);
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
