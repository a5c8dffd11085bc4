// The program's memory policy (simulation/process_memory.h): once it is set, a second run of
// the sample deck in the same process takes its memory from what the first one freed, instead of
// faulting fresh pages in (about 100 of them without the policy: glibc trims the heap's freed
// top beyond 128 KB). The page faults are the process's own count (getrusage), which does not
// depend on the machine's speed.
#include "hsri3d/simulation/process_memory.h"

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <string>

#include "hsri3d/deck/deck.h"
#include "hsri3d/simulation/simulate.h"

namespace hsri3d {
namespace {

long minor_faults() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_minflt;
}

TEST(ProcessMemory, ASecondRunReusesWhatTheFirstFreed) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer's allocator has its own policy (quarantine), not glibc's";
#endif
  ASSERT_TRUE(keep_freed_memory());
  const Model m =
      read_deck_file(std::string(HSRI3D_SOURCE_DIR) + "/examples/a045.deck").decks.at(0);
  const double first_end = simulate(m).points.back().time;  // its memory freed at the end
  const long before = minor_faults();
  const RunResult second = simulate(m);
  const long faults = minor_faults() - before;
  EXPECT_EQ(second.points.back().time, first_end);
  EXPECT_LT(faults, 10) << "page faults of the second run";
}

}  // namespace
}  // namespace hsri3d
