// Starting the program (docs/performance.md, "Seventh round"): cairo, giflib, libzip and
// OpenMPI are opened by the commands that need them (optional/), not at every start. The
// witness is the dynamic loader's own account of the files it opens (LD_DEBUG=files).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <regex>
#include <set>
#include <string>

#include "hsri3d_optional_libraries.h"
#include "run_command.h"

namespace fs = std::filesystem;

namespace hsri3d {
namespace {

using namespace optional;

const std::string kSource = HSRI3D_SOURCE_DIR;

// The program with `args` under LD_DEBUG=files: its exit code, and the names (without folder)
// of the shared objects the loader opened, at the start or later by dlopen.
int run_watched(const std::string& args, std::set<std::string>& opened, std::string& output) {
  const int code = test::run_command(
      "LD_DEBUG=files " + std::string(HSRI3D_BINARY) + " " + args + " 2>&1", output);
  static const std::regex file_line(R"re(file=(\S+) \[\d+\];)re");
  opened.clear();
  for (auto it = std::sregex_iterator(output.begin(), output.end(), file_line);
       it != std::sregex_iterator(); ++it)
    opened.insert(fs::path((*it)[1].str()).filename().string());
  return code;
}

class Startup : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("hsri3d_startup_" + std::to_string(getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  // `hsri3d run` of the sample deck with its movie file, watched.
  int run_sample(std::set<std::string>& opened, std::string& out) const {
    return run_watched(
        "run " + kSource + "/examples/a045.deck -q --recording 3 --date X -o " + dir.string(),
        opened, out);
  }
  fs::path dir;
};

TEST_F(Startup, ARunOfTheSampleDeckOpensNoneOfTheOptionalLibraries) {
  std::set<std::string> opened;
  std::string out;
  ASSERT_EQ(run_sample(opened, out), 0) << out;
  // the witness works: the loader reported the libraries every start opens
  EXPECT_TRUE(opened.count("libstdc++.so.6")) << out.substr(0, 2000);
  for (const LibraryName& l : {kCairoLibrary, kGifLibrary, kZipLibrary})
    EXPECT_FALSE(opened.count(l.soname)) << l.soname << " opened by a run";
#ifdef HSRI3D_HAVE_MPI
  EXPECT_FALSE(opened.count(kMpiLibrary.soname)) << "libmpi opened by a run";
#endif
  EXPECT_TRUE(fs::exists(dir / "a045.movie"));
}

TEST_F(Startup, DrawingThePicturesOpensCairoAndGiflib) {
  std::set<std::string> opened;
  std::string out;
  ASSERT_EQ(run_sample(opened, out), 0) << out;
  ASSERT_EQ(
      run_watched("picture " + (dir / "a045.movie").string() + " --begin 0 --final 0.01 --png " +
                      (dir / "png").string() + " --gif " + (dir / "a045.gif").string(),
                  opened, out),
      0)
      << out;
  EXPECT_TRUE(opened.count(kCairoLibrary.soname)) << out.substr(0, 2000);
  EXPECT_TRUE(opened.count(kGifLibrary.soname)) << out.substr(0, 2000);
  EXPECT_FALSE(opened.count(kZipLibrary.soname));
  EXPECT_FALSE(fs::is_empty(dir / "png"));
  EXPECT_GT(fs::file_size(dir / "a045.gif"), 100u);
}

}  // namespace
}  // namespace hsri3d
