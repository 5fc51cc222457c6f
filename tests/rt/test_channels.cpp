// The lock-free channels between the FDM thread and the rest: the seqlock (state and inputs),
// the MPMC command queue, the SPSC sample ring, and the latency histogram of the telemetry.
// The threaded tests are sized to overlap for certain (each side waits until the other has
// done enough), not by time, so they are deterministic in what they check on any machine.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <memory>
#include <random>
#include <thread>
#include <vector>

#include "fdm/rt/latency_histogram.h"
#include "fdm/rt/mpmc_queue.h"
#include "fdm/rt/seqlock.h"
#include "fdm/rt/spsc_ring.h"

namespace {

// ---------------------------------------------------------------------------------------------
// Seqlock

// 16 words, every one derived from the counter: a copy mixing two stores shows up as a field
// that does not match the counter. Large enough that a store takes many instructions.
struct Derived {
  std::uint64_t counter = 0;
  std::array<std::uint64_t, 14> field{};
  double as_double = 0.0;
};
Derived derived(std::uint64_t c) {
  Derived d;
  d.counter = c;
  for (std::size_t i = 0; i < d.field.size(); ++i) d.field[i] = c * (i + 2) + 0x9e3779b97f4a7c15ull;
  d.as_double = static_cast<double>(c) * 0.5;
  return d;
}
bool consistent(const Derived& d) {
  for (std::size_t i = 0; i < d.field.size(); ++i)
    if (d.field[i] != d.counter * (i + 2) + 0x9e3779b97f4a7c15ull) return false;
  return d.as_double == static_cast<double>(d.counter) * 0.5;
}

TEST(Seqlock, StoresAndLoadsValuesOfAnySize) {
  struct Odd {  // 13 bytes: not a whole number of 64-bit words
    std::uint64_t a;
    std::uint32_t b;
    char c;
  };
  fdm::rt::Seqlock<Odd> s;
  EXPECT_EQ(s.version(), 1u);  // the constructor stores the default value
  EXPECT_EQ(s.load().a, 0u);
  s.store(Odd{0x0123456789abcdefull, 0xdeadbeefu, 'z'});
  const Odd o = s.load();
  EXPECT_EQ(o.a, 0x0123456789abcdefull);
  EXPECT_EQ(o.b, 0xdeadbeefu);
  EXPECT_EQ(o.c, 'z');
  EXPECT_EQ(s.version(), 2u);

  fdm::rt::Seqlock<Derived> d(derived(7));
  EXPECT_EQ(d.load().counter, 7u);
  EXPECT_TRUE(consistent(d.load()));
}

TEST(Seqlock, ReadersNeverSeeATornValueNorTheCounterGoBackwards) {
  constexpr int kReaders = 3;
  constexpr int kReadsEach = 2000;     // each reader's minimum, while the writer is writing
  constexpr std::uint64_t kMinWrites = 10000;
  fdm::rt::Seqlock<Derived> lock(derived(0));
  std::atomic<int> readers_done_enough{0};
  std::atomic<bool> writer_done{false};
  std::atomic<std::uint64_t> torn{0}, backwards{0}, distinct_total{0};

  std::vector<std::thread> readers;
  for (int r = 0; r < kReaders; ++r)
    readers.emplace_back([&] {
      std::uint64_t last = 0, distinct = 0;
      int reads = 0;
      bool counted = false;
      while (!writer_done.load(std::memory_order_acquire)) {
        const Derived d = lock.load();
        if (!consistent(d)) torn.fetch_add(1);
        if (d.counter < last) backwards.fetch_add(1);
        if (d.counter != last) ++distinct;
        last = d.counter;
        if (++reads == kReadsEach && !counted) {
          counted = true;
          readers_done_enough.fetch_add(1);
        }
      }
      distinct_total.fetch_add(distinct);
    });

  // The writer goes on until every reader has done its reads, so reads and writes overlap
  // however the threads are scheduled.
  std::uint64_t c = 0;
  while (c < kMinWrites || readers_done_enough.load(std::memory_order_acquire) < kReaders) {
    lock.store(derived(++c));
    if (c % 256 == 0) std::this_thread::yield();  // let readers in on a machine with few cores
  }
  writer_done.store(true, std::memory_order_release);
  for (auto& t : readers) t.join();

  EXPECT_EQ(torn.load(), 0u);
  EXPECT_EQ(backwards.load(), 0u);
  EXPECT_GT(distinct_total.load(), static_cast<std::uint64_t>(kReaders));  // they saw it move
  EXPECT_EQ(lock.load().counter, c);
  EXPECT_EQ(lock.version(), c + 1);  // c stores plus the constructor's
  EXPECT_TRUE(consistent(lock.load()));
}

// ---------------------------------------------------------------------------------------------
// MpmcQueue

TEST(MpmcQueue, CapacityIsRoundedUpToAPowerOfTwo) {
  EXPECT_EQ(fdm::rt::MpmcQueue<int>(1).capacity(), 2u);
  EXPECT_EQ(fdm::rt::MpmcQueue<int>(5).capacity(), 8u);
  EXPECT_EQ(fdm::rt::MpmcQueue<int>(64).capacity(), 64u);
  EXPECT_EQ(fdm::rt::MpmcQueue<int>(65).capacity(), 128u);
}

TEST(MpmcQueue, FifoAndFullAndEmpty) {
  fdm::rt::MpmcQueue<int> q(8);
  EXPECT_FALSE(q.pop().has_value());
  for (int lap = 0; lap < 5; ++lap) {  // several laps round the ring
    for (int i = 0; i < 8; ++i) ASSERT_TRUE(q.push(lap * 100 + i));
    EXPECT_FALSE(q.push(-1)) << "a full queue must refuse";
    const auto first = q.pop();
    ASSERT_TRUE(first.has_value());
    EXPECT_EQ(*first, lap * 100);
    EXPECT_TRUE(q.push(lap * 100 + 8));  // room for one again
    EXPECT_FALSE(q.push(-1));
    for (int i = 1; i <= 8; ++i) {
      const auto v = q.pop();
      ASSERT_TRUE(v.has_value());
      EXPECT_EQ(*v, lap * 100 + i);
    }
    EXPECT_FALSE(q.pop().has_value());
  }
}

TEST(MpmcQueue, DestroysWhatIsLeftInIt) {
  auto token = std::make_shared<int>(42);
  {
    fdm::rt::MpmcQueue<std::shared_ptr<int>> q(4);
    ASSERT_TRUE(q.push(token));
    ASSERT_TRUE(q.push(token));
    ASSERT_TRUE(q.push(token));
    EXPECT_EQ(token.use_count(), 4);
    { const auto popped = q.pop(); }  // popped and destroyed
    EXPECT_EQ(token.use_count(), 3);
  }
  EXPECT_EQ(token.use_count(), 1);  // the queue's destructor released the other two
}

struct Tagged {
  int producer;
  int seq;
};

TEST(MpmcQueue, ManyProducersOneConsumerEveryItemOnceAndInOrderPerProducer) {
  constexpr int kProducers = 4;
  // Sized for a loaded machine: every time the queue runs full or empty a thread yields, and
  // with other processes runnable a yield can cost a time slice.
  constexpr int kItems = 5000;  // per producer
  fdm::rt::MpmcQueue<Tagged> q(128);  // small enough that producers find it full
  std::vector<std::thread> producers;
  for (int p = 0; p < kProducers; ++p)
    producers.emplace_back([&, p] {
      for (int i = 0; i < kItems; ++i)
        while (!q.push(Tagged{p, i})) std::this_thread::yield();
    });

  std::array<int, kProducers> next{};  // the next sequence number expected from each producer
  int received = 0, out_of_order = 0, bad_tag = 0;
  while (received < kProducers * kItems) {
    const auto item = q.pop();
    if (!item) {
      std::this_thread::yield();
      continue;
    }
    ++received;
    if (item->producer < 0 || item->producer >= kProducers) {
      ++bad_tag;
      continue;
    }
    // In order and exactly once: each producer's items come as 0, 1, 2, ... with no gap or repeat.
    if (item->seq != next[static_cast<std::size_t>(item->producer)]) ++out_of_order;
    next[static_cast<std::size_t>(item->producer)] = item->seq + 1;
  }
  for (auto& t : producers) t.join();
  EXPECT_EQ(bad_tag, 0);
  EXPECT_EQ(out_of_order, 0);
  for (int p = 0; p < kProducers; ++p) EXPECT_EQ(next[static_cast<std::size_t>(p)], kItems) << "producer " << p;
  EXPECT_FALSE(q.pop().has_value());  // nothing extra
}

TEST(MpmcQueue, ManyProducersManyConsumersEveryItemExactlyOnce) {
  constexpr int kProducers = 2, kConsumers = 2, kItems = 5000;
  fdm::rt::MpmcQueue<Tagged> q(64);
  std::vector<std::atomic<int>> seen(static_cast<std::size_t>(kProducers * kItems));
  std::atomic<int> received{0}, out_of_order{0};
  std::vector<std::thread> threads;
  for (int p = 0; p < kProducers; ++p)
    threads.emplace_back([&, p] {
      for (int i = 0; i < kItems; ++i)
        while (!q.push(Tagged{p, i})) std::this_thread::yield();
    });
  for (int c = 0; c < kConsumers; ++c)
    threads.emplace_back([&] {
      std::array<int, kProducers> last{};
      last.fill(-1);
      while (received.load() < kProducers * kItems) {
        const auto item = q.pop();
        if (!item) {
          std::this_thread::yield();
          continue;
        }
        seen[static_cast<std::size_t>(item->producer * kItems + item->seq)].fetch_add(1);
        // Each consumer too sees a producer's items in increasing order (FIFO per producer).
        if (item->seq <= last[static_cast<std::size_t>(item->producer)]) out_of_order.fetch_add(1);
        last[static_cast<std::size_t>(item->producer)] = item->seq;
        received.fetch_add(1);
      }
    });
  for (auto& t : threads) t.join();
  int missing = 0, repeated = 0;
  for (const auto& s : seen) {
    if (s.load() == 0) ++missing;
    if (s.load() > 1) ++repeated;
  }
  EXPECT_EQ(missing, 0);
  EXPECT_EQ(repeated, 0);
  EXPECT_EQ(out_of_order.load(), 0);
  EXPECT_EQ(received.load(), kProducers * kItems);
}

TEST(MpmcQueue, ContendedPushesThenContendedPopsLoseAndRepeatNothing) {
  // The sharpest contention: several threads hammering the same end of the queue at once, with
  // no waiting for room or items in between (the queue holds everything). Started together
  // from a spin barrier, they race on every compare-and-swap.
  constexpr int kThreads = 4, kItems = 4096;  // per thread
  fdm::rt::MpmcQueue<Tagged> q(kThreads * kItems);
  std::atomic<int> ready{0};
  auto barrier = [&] {
    ready.fetch_add(1);
    while (ready.load() % kThreads != 0) {
    }
  };
  std::vector<std::thread> threads;
  std::atomic<int> refused{0};
  for (int p = 0; p < kThreads; ++p)
    threads.emplace_back([&, p] {
      barrier();
      for (int i = 0; i < kItems; ++i)
        if (!q.push(Tagged{p, i})) refused.fetch_add(1);
    });
  for (auto& t : threads) t.join();
  threads.clear();
  EXPECT_EQ(refused.load(), 0);
  EXPECT_FALSE(q.push(Tagged{-1, -1})) << "exactly full";

  std::vector<std::atomic<int>> seen(static_cast<std::size_t>(kThreads * kItems));
  std::atomic<int> bad{0};
  ready.store(0);
  for (int c = 0; c < kThreads; ++c)
    threads.emplace_back([&] {
      barrier();
      while (const auto item = q.pop()) {
        if (item->producer < 0 || item->producer >= kThreads || item->seq < 0 || item->seq >= kItems) {
          bad.fetch_add(1);
          continue;
        }
        seen[static_cast<std::size_t>(item->producer * kItems + item->seq)].fetch_add(1);
      }
    });
  for (auto& t : threads) t.join();
  int wrong = 0;
  for (const auto& n : seen) wrong += n.load() != 1;
  EXPECT_EQ(bad.load(), 0);
  EXPECT_EQ(wrong, 0) << "items lost or taken twice";
  EXPECT_FALSE(q.pop().has_value());
}

// ---------------------------------------------------------------------------------------------
// SpscRing

TEST(SpscRing, OrderAndOverflow) {
  fdm::rt::SpscRing<int> ring(4);
  EXPECT_FALSE(ring.pop().has_value());
  int next_in = 0, next_out = 0;
  // Fill and drain by different amounts so the indices wrap at every offset.
  for (int round = 0; round < 50; ++round) {
    const int fill = 1 + round % 4;
    for (int i = 0; i < fill; ++i) {
      if (!ring.push(next_in)) break;
      ++next_in;
    }
    const int drain = 1 + (round * 7) % 4;
    for (int i = 0; i < drain; ++i) {
      const auto v = ring.pop();
      if (!v) break;
      EXPECT_EQ(*v, next_out++);
    }
  }
  while (const auto v = ring.pop()) EXPECT_EQ(*v, next_out++);
  EXPECT_EQ(next_out, next_in);

  for (int i = 0; i < 4; ++i) EXPECT_TRUE(ring.push(100 + i));
  EXPECT_FALSE(ring.push(999)) << "a full ring must refuse, not overwrite";
  for (int i = 0; i < 4; ++i) EXPECT_EQ(ring.pop().value_or(-1), 100 + i);
  EXPECT_FALSE(ring.pop().has_value());
}

TEST(SpscRing, ProducerAndConsumerThreadsKeepOrder) {
  constexpr std::uint64_t kItems = 20000;  // 150 laps of the ring
  fdm::rt::SpscRing<std::uint64_t> ring(128);
  std::thread producer([&] {
    for (std::uint64_t i = 0; i < kItems; ++i)
      while (!ring.push(i * 3 + 1)) std::this_thread::yield();
  });
  std::uint64_t expected = 0, wrong = 0;
  while (expected < kItems) {
    const auto v = ring.pop();
    if (!v) {
      std::this_thread::yield();
      continue;
    }
    if (*v != expected * 3 + 1) ++wrong;
    ++expected;
  }
  producer.join();
  EXPECT_EQ(wrong, 0u);
  EXPECT_FALSE(ring.pop().has_value());
}

// ---------------------------------------------------------------------------------------------
// LatencyHistogram

// Percentiles are the upper edge of a bin 2^(1/8) (9.05 %) wide, rounded up to a whole
// nanosecond: the reported value lies in [exact, exact * 2^(1/8) + 1].
const double kBinRatio = std::exp2(1.0 / fdm::rt::LatencyHistogram::kBinsPerOctave);

void expect_within_a_bin(std::int64_t reported, std::int64_t exact, const char* what) {
  EXPECT_GE(reported, exact) << what;
  EXPECT_LE(static_cast<double>(reported), static_cast<double>(exact) * kBinRatio + 1.0) << what;
}

// The exact q-quantile as the histogram defines it: the ceil(q * n)-th smallest sample.
std::int64_t exact_quantile(std::vector<std::int64_t> v, double q) {
  const auto rank = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size()))));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(rank - 1), v.end());
  return v[rank - 1];
}

TEST(LatencyHistogram, EmptyAndSingleValue) {
  fdm::rt::LatencyHistogram h;
  EXPECT_EQ(h.count(), 0u);
  EXPECT_EQ(h.percentile(0.5), 0);
  EXPECT_EQ(h.max(), 0);
  h.record(12345);
  EXPECT_EQ(h.count(), 1u);
  EXPECT_EQ(h.max(), 12345);
  // The bin's upper edge is capped by the exact maximum: one sample is reported exactly.
  EXPECT_EQ(h.percentile(0.0), 12345);
  EXPECT_EQ(h.percentile(0.5), 12345);
  EXPECT_EQ(h.percentile(1.0), 12345);
  h.record(-50);  // a negative duration (clock adjustment) counts as zero
  EXPECT_EQ(h.count(), 2u);
  EXPECT_EQ(h.percentile(0.5), 2);  // 0 falls in the first bin, [0, 2^(1/8)) -> 2 ns
  EXPECT_EQ(h.max(), 12345);
  h.clear();
  EXPECT_EQ(h.count(), 0u);
  EXPECT_EQ(h.max(), 0);
}

TEST(LatencyHistogram, UniformDistribution) {
  fdm::rt::LatencyHistogram h;
  std::vector<std::int64_t> v;
  for (std::int64_t ns = 1000; ns <= 100000; ++ns) v.push_back(ns);  // 1 us .. 100 us, each once
  for (const auto ns : v) h.record(ns);
  EXPECT_EQ(h.count(), v.size());
  EXPECT_EQ(h.max(), 100000);
  for (double q : {0.01, 0.1, 0.25, 0.5, 0.75, 0.9, 0.99, 0.999}) {
    const std::int64_t exact = exact_quantile(v, q);
    expect_within_a_bin(h.percentile(q), exact, "uniform");
  }
  EXPECT_EQ(h.percentile(1.0), 100000);  // the top bin is capped by the exact maximum
  EXPECT_NEAR(static_cast<double>(exact_quantile(v, 0.5)), 50500.0, 1.0);  // sanity of the reference
}

TEST(LatencyHistogram, BimodalDistributionSeparatesTheTail) {
  fdm::rt::LatencyHistogram h;
  for (int i = 0; i < 9900; ++i) h.record(1000);     // 99 % at 1 us
  for (int i = 0; i < 100; ++i) h.record(1'000'000);  // 1 % at 1 ms
  expect_within_a_bin(h.percentile(0.5), 1000, "p50");
  expect_within_a_bin(h.percentile(0.99), 1000, "p99");   // rank 9900: still the fast mode
  expect_within_a_bin(h.percentile(0.991), 1'000'000, "p99.1");
  EXPECT_EQ(h.percentile(0.999), 1'000'000);  // capped by the maximum
  EXPECT_EQ(h.max(), 1'000'000);
}

TEST(LatencyHistogram, ExponentialDistributionAndExactMax) {
  std::mt19937_64 rng(20240611);
  std::exponential_distribution<double> exp_dist(1.0 / 50000.0);  // mean 50 us
  fdm::rt::LatencyHistogram h;
  std::vector<std::int64_t> v;
  for (int i = 0; i < 50000; ++i) v.push_back(1 + static_cast<std::int64_t>(exp_dist(rng)));
  v.push_back(987'654'321);  // one outlier, far away: the max must be it, to the nanosecond
  for (const auto ns : v) h.record(ns);
  for (double q : {0.05, 0.5, 0.9, 0.99, 0.999}) expect_within_a_bin(h.percentile(q), exact_quantile(v, q), "exp");
  EXPECT_EQ(h.max(), 987'654'321);
  EXPECT_LE(h.percentile(0.5), h.percentile(0.99));
  EXPECT_LE(h.percentile(0.99), h.max());
}

}  // namespace
