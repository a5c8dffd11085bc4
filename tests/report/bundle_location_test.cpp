// Where the report's front end is looked for (docs/install.md): the HSRI3D_WEB_BUNDLE
// environment variable, the source tree's web/dist for a program of the build folder (this test
// program is one), the installed layout beside the executable, the configured install prefix.
// tests/install/install_test.sh shows the other side: an installed program uses its own copy and
// never the source tree's.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>

#include "hsri3d/report/report.h"
#include "hsri3d_web_bundle_path.h"

namespace hsri3d::report {
namespace {

namespace fs = std::filesystem;

// Sets an environment variable for one test and restores it after.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    setenv(name, value.c_str(), 1);
  }
  ~ScopedEnv() {
    if (old_.empty())
      unsetenv(name_);
    else
      setenv(name_, old_.c_str(), 1);
  }

 private:
  const char* name_;
  std::string old_;
};

TEST(BundleLocation, BuildTreeProgramLooksInTheSourceTreeFirst) {
  ScopedEnv env("HSRI3D_WEB_BUNDLE", "");
  const auto list = bundle_candidates();
  const fs::path exe_dir = fs::read_symlink("/proc/self/exe").parent_path();
  ASSERT_EQ(list.size(), 3u);
  EXPECT_EQ(list[0], HSRI3D_WEB_BUNDLE_PATH);
  EXPECT_EQ(list[1], (exe_dir / ".." / HSRI3D_INSTALL_WEB_BUNDLE).lexically_normal().string());
  EXPECT_EQ(list[2], std::string(HSRI3D_INSTALLED_WEB_BUNDLE));
  // The installed layout is <prefix>/bin beside <prefix>/share/hsri3d.
  EXPECT_EQ(std::string(HSRI3D_INSTALLED_WEB_BUNDLE_FROM_BIN),
            "../" + std::string(HSRI3D_INSTALL_WEB_BUNDLE));
  EXPECT_EQ(std::string(HSRI3D_INSTALL_WEB_BUNDLE), "share/hsri3d/report.bundle.js");
}

TEST(BundleLocation, EnvironmentVariableComesFirstAndIsRead) {
  const std::string path = testing::TempDir() + "/env-bundle.js";
  std::ofstream(path) << "/* the bundle named by HSRI3D_WEB_BUNDLE */";
  ScopedEnv env("HSRI3D_WEB_BUNDLE", path);
  const auto list = bundle_candidates();
  ASSERT_EQ(list.size(), 4u);
  EXPECT_EQ(list[0], path);
  EXPECT_EQ(default_bundle_path(), path);
  EXPECT_EQ(load_web_bundle(), "/* the bundle named by HSRI3D_WEB_BUNDLE */");
  fs::remove(path);
}

TEST(BundleLocation, NoneFoundListsEveryPlace) {
  const std::string path = testing::TempDir() + "/no-such-dir/report.bundle.js";
  ScopedEnv env("HSRI3D_WEB_BUNDLE", path);
  if (fs::exists(HSRI3D_WEB_BUNDLE_PATH)) {
    // The source tree's bundle is next in line: found, the missing one is passed over.
    EXPECT_EQ(default_bundle_path(), HSRI3D_WEB_BUNDLE_PATH);
    return;
  }
  try {
    load_web_bundle();
    FAIL() << "no error";
  } catch (const ReportError& e) {
    const std::string what = e.what();
    for (const auto& place : bundle_candidates())
      EXPECT_NE(what.find(place), std::string::npos) << place;
    EXPECT_NE(what.find("HSRI3D_WEB_BUNDLE"), std::string::npos);
  }
}

}  // namespace
}  // namespace hsri3d::report
