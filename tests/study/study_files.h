#pragma once
// Study files of the sample run (examples/a045.yaml) for the tests, and the comparison of two
// studies' databases run for run.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "hsri3d/study/database.h"

namespace hsri3d::test {

// A new, empty folder under the temporary directory.
inline std::filesystem::path fresh_folder(const std::string& name) {
  const std::filesystem::path d = std::filesystem::temp_directory_path() / ("hsri3d_" + name);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

// A study of the sample run: the lines under parameters:, the design (a flow map), the lines
// under responses:, and any further top-level lines.
inline std::string sample_study(const std::string& parameters, const std::string& design,
                                const std::string& responses = "  hic15: {criterion: HIC15}\n",
                                const std::string& more = "") {
  return "hsri3d_study: 1\nbase: " + std::string(HSRI3D_SOURCE_DIR) +
         "/examples/a045.yaml\nparameters:\n" + parameters + "design: " + design +
         "\nresponses:\n" + responses + more;
}

// Writes `text` as dir/s.yaml and returns its path.
inline std::string write_study(const std::filesystem::path& dir, const std::string& text) {
  std::ofstream(dir / "s.yaml") << text;
  return (dir / "s.yaml").string();
}

// Every run of two databases recorded alike: status, values and responses bit for bit.
inline void expect_same_runs(const std::string& a, const std::string& b) {
  const auto x = study::Database::open(a).rows(), y = study::Database::open(b).rows();
  ASSERT_EQ(x.size(), y.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    EXPECT_EQ(x[i].run, y[i].run);
    EXPECT_TRUE(x[i].recorded && y[i].recorded) << "run " << x[i].run;
    EXPECT_EQ(x[i].status, y[i].status) << "run " << x[i].run;
    EXPECT_EQ(x[i].values, y[i].values) << "run " << x[i].run;
    EXPECT_EQ(x[i].responses, y[i].responses) << "run " << x[i].run;
  }
}

}  // namespace hsri3d::test
