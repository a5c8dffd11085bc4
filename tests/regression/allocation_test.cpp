// No allocation in the right-hand side or in an accepted step in steady state: the sample run's
// dynamics and integrator, warmed up to t = 0.05 s (every vector at its working size, the
// contact lists at their largest so far), then every operator new counted over the steps to the
// end of the run (0.2 s) and over right-hand sides at the mid-crash state. Recording (the
// driver's StepSample and PrintPoint) is outside what is counted: it may allocate.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "hsri3d/deck/deck.h"
#include "hsri3d/integration/integrator.h"
#include "hsri3d/simulation/occupant_system.h"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

// Counting replacements of the global allocation functions (the rest of this test program
// allocates through them too; only the difference over a stretch of the run is asserted).
void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
// The nothrow forms too (std::stable_sort's temporary buffer uses them), so that every
// allocation of this program pairs malloc with free: AddressSanitizer checks the pairing.
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  ++g_allocations;
  return std::malloc(n == 0 ? 1 : n);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  ++g_allocations;
  return std::malloc(n == 0 ? 1 : n);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace hsri3d {
namespace {

TEST(Allocation, NoneInTheRightHandSideOrAnAcceptedStepAfterWarmUp) {
  const Model m =
      read_deck_file(std::string(HSRI3D_SOURCE_DIR) + "/examples/a045.deck").decks.at(0);
  const ThreeSegmentOccupant occupant(m);
  State state = State::initial(occupant);
  OccupantSystem dynamics(occupant, state.occupant);
  Integrator integrator(dynamics,
                        IntegratorSettings::from_controls(m.controls, m.effective_time_epsilon()),
                        state.integration);
  integrator.start(0.0, occupant.initial_z(), occupant.initial_zd());
  const double eps = m.effective_time_epsilon();
  while (integrator.time() < 0.05 - eps) integrator.step();

  // The right-hand side, at the mid-crash state t = 0.065 s.
  while (integrator.time() < 0.065 - eps) integrator.step();
  const VecX z = integrator.z(), zd = integrator.zd();
  VecX zdd(z.size());
  const long before_rhs = g_allocations.load();
  for (int i = 0; i < 100; ++i) dynamics.accelerations(0.065, z, zd, zdd, false);
  EXPECT_EQ(g_allocations.load() - before_rhs, 0) << "allocations in 100 right-hand sides";

  // Accepted steps to the end of the run.
  const long before_steps = g_allocations.load();
  long steps = 0;
  while (integrator.time() < m.switches.t_max - eps) {
    integrator.step();
    ++steps;
  }
  EXPECT_GT(steps, 200);
  EXPECT_EQ(g_allocations.load() - before_steps, 0) << "allocations in " << steps << " steps";
}

TEST(Allocation, TheCounterCounts) {
  const long before = g_allocations.load();
  std::vector<int>* volatile p = new std::vector<int>(10);
  delete p;
  EXPECT_EQ(g_allocations.load() - before, 2);  // the vector and its buffer
}

}  // namespace
}  // namespace hsri3d
