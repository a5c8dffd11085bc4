// Job arrays: every shard of a study run into its own database, merged, equals the study run
// in one process (responses bit for bit); merging overlapping shards or shards of another
// study is bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "hsri3d/study/database.h"
#include "prerequisite.h"
#include "run_command.h"
#include "study_files.h"

namespace fs = std::filesystem;
using namespace hsri3d::study;

namespace {

fs::path make_study(const std::string& name, int seed) {
  const fs::path dir = hsri3d::test::fresh_folder("shard_" + name);
  hsri3d::test::write_study(
      dir, hsri3d::test::sample_study(
               "  slack: {paths: [belts.left_shoulder.slack, belts.right_shoulder.slack], range: "
               "[0, 2]}\n  dur: {pulse_scale: time, range: [0.9, 1.1]}\n",
               "{type: latin_hypercube, runs: 10, seed: " + std::to_string(seed) + "}",
               "  hic15: {criterion: HIC15}\n  chest: {criterion: CHEST 3 MS CLIP}\n"));
  return dir;
}

}  // namespace

TEST(Shards, AllShardsMergedEqualOneProcess) {
  HSRI3D_REQUIRE(fs::exists(HSRI3D_BINARY), "the hsri3d program is not built");
  const fs::path dir = fs::temp_directory_path() / "hsri3d_shard_merge";
  fs::remove_all(dir);
  make_study("merge", 3);
  const std::string s = (dir / "s.yaml").string();
  std::string out;
  ASSERT_EQ(hsri3d::test::run_program(
                "study run " + s + " --jobs 1 --db " + (dir / "whole.sqlite").string(), out),
            0)
      << out;
  std::string inputs;
  for (int k = 1; k <= 3; ++k) {
    ASSERT_EQ(hsri3d::test::run_program(
                  "study run " + s + " --jobs 2 --shard " + std::to_string(k) + "/3", out),
              0)
        << out;
    const std::string shard = (dir / ("s-" + std::to_string(k) + "of3.sqlite")).string();
    ASSERT_TRUE(fs::exists(shard));
    // 10 runs in 3 slices: 3, 3, 4.
    EXPECT_EQ(Database::open(shard).planned_count(), k == 3 ? 4 : 3);
    inputs += " " + shard;
  }
  const std::string merged = (dir / "merged.sqlite").string();
  ASSERT_EQ(hsri3d::test::run_program("study merge " + merged + inputs, out), 0) << out;
  const Database m = Database::open(merged);
  EXPECT_TRUE(m.integrity_ok());
  EXPECT_EQ(m.info().shard.n, 1);
  EXPECT_EQ(m.planned_count(), 10);
  hsri3d::test::expect_same_runs(merged, (dir / "whole.sqlite").string());
  // The merged database answers status as a whole study.
  ASSERT_EQ(hsri3d::test::run_program("study status " + merged, out), 0) << out;
  EXPECT_NE(out.find("10 in this database: 9 done, 1 stopped by a fatal error, 0 failed, 0 to run"),
            std::string::npos)
      << out;

  // A shard twice, and a shard of another study.
  EXPECT_EQ(hsri3d::test::run_program("study merge " + (dir / "twice.sqlite").string() + inputs +
                                          " " + (dir / "s-1of3.sqlite").string(),
                                      out),
            2);
  EXPECT_NE(out.find("run 1 is also in another input (shards overlap)"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(dir / "twice.sqlite"));
  const fs::path other = make_study("other", 4);
  ASSERT_EQ(
      hsri3d::test::run_program("study run " + (other / "s.yaml").string() + " --shard 1/3", out),
      0)
      << out;
  EXPECT_EQ(hsri3d::test::run_program("study merge " + (dir / "mixed.sqlite").string() + inputs +
                                          " " + (other / "s-1of3.sqlite").string(),
                                      out),
            2);
  EXPECT_NE(out.find("a database of another study"), std::string::npos) << out;
  // A bad --shard is a usage error.
  EXPECT_EQ(hsri3d::test::run_program("study run " + s + " --shard 4/3", out), 2);
  EXPECT_NE(out.find("expected K/N with 1 <= K <= N"), std::string::npos) << out;
}
