#pragma once
// A test that needs something outside its own program (the hsri3d program, the front-end
// bundle, Chromium, node packages) skips on a developer's machine that lacks it, but fails when
// the environment variable CI is set: the README's test command on a fresh machine installs
// all of them, so there a missing prerequisite is a defect, not a reason to go green.

#include <gtest/gtest.h>

#include <cstdlib>
#include <string_view>

namespace hsri3d::test {

inline bool in_ci() {
  const char* ci = std::getenv("CI");
  return ci != nullptr && *ci != '\0' && std::string_view(ci) != "0" &&
         std::string_view(ci) != "false";
}

}  // namespace hsri3d::test

// Use at the top of a TEST body: HSRI3D_REQUIRE(fs::exists(p), "the hsri3d program is not built");
#define HSRI3D_REQUIRE(condition, why)                                                      \
  do {                                                                                      \
    if (!(condition)) {                                                                     \
      if (::hsri3d::test::in_ci()) FAIL() << why << " (CI is set: this test may not skip)"; \
      GTEST_SKIP() << why;                                                                  \
    }                                                                                       \
  } while (false)
