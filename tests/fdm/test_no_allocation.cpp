// No allocation inside a step: the FDM thread's hot path must not touch the heap (a malloc can
// take a lock and page-fault). A counting global operator new for this test program; counting is
// switched on only around the steps under test.
#include <atomic>
#include <cstdlib>
#include <memory>
#include <new>

#include <gtest/gtest.h>

#include "fdm/scenario.h"
#include "fdm/vehicle_reader.h"
#include "support/refdata.h"

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace

// The sanitizers bring their own allocator (and GCC then sees our free() of its new as a
// mismatch): the count is taken in the builds without them.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define FLIGHTSIM_COUNTING_NEW 0
#else
#define FLIGHTSIM_COUNTING_NEW 1
// A replaced operator new and delete that pair malloc with free are matched by definition; GCC 12
// at -O1 inlines the replacement into callers and then warns that free() receives "new"'s pointer
// (-Wmismatched-new-delete, a false positive for replacement functions).
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#endif

namespace {

long allocations_in_steps(const std::string& scenario, int steps) {
  const fdm::Scenario sc = fdm::load_scenario(std::string(FLIGHTSIM_DATA_DIR) + scenario);
  fdm::Simulation sim(fdm::load_vehicle(sc.vehicle_file), sc.environment(), sc.initial, sc.step_s);
  sim.step(sc.controls);  // warm: nothing lazily sized on the first step either, but be fair
  g_allocations = 0;
  g_counting = true;
  for (int i = 0; i < steps; ++i) sim.step(sc.controls);
  g_counting = false;
  return g_allocations.load();
}

// The C172 in flight (engine, fuel burning and its mass update) and on the ground (three gear
// legs, friction anchors, the heightfield terrain), the R44 in a hover and in cruise (rotor
// inflow iterations, governor, clutch), and the NASA brick: 500 steps each. (Plain tests, not a
// parameterized suite: GCC 12 inlines gtest's parameter machinery into the replaced operator
// delete and reports a false -Wmismatched-new-delete.)
#define SKIP_WITHOUT_COUNTING() \
  if (!FLIGHTSIM_COUNTING_NEW) GTEST_SKIP() << "the sanitizers replace operator new: counted in the other builds"
#define NO_ALLOCATION_TEST(name, scenario)                     \
  TEST(NoAllocation, name) {                                   \
    SKIP_WITHOUT_COUNTING();                                   \
    EXPECT_EQ(allocations_in_steps(scenario, 500), 0);         \
  }
NO_ALLOCATION_TEST(C172InFlight, "/scenarios/c172/cruise.xml")
NO_ALLOCATION_TEST(C172OnTheRunway, "/scenarios/c172/runway.xml")
NO_ALLOCATION_TEST(R44Hover, "/scenarios/r44/hover.xml")
NO_ALLOCATION_TEST(R44Cruise, "/scenarios/r44/cruise.xml")
NO_ALLOCATION_TEST(NasaBrick, "/scenarios/nasa/atmos_03.xml")

// The counter counts: a step that allocates would be seen.
TEST(NoAllocation, TheCounterSeesAnAllocation) {
  SKIP_WITHOUT_COUNTING();
  g_allocations = 0;
  g_counting = true;
  auto p = std::make_unique<double>(1.0);
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 1);
  EXPECT_EQ(*p, 1.0);
}

}  // namespace
