// The JSON summary names the CSV of its time histories (time_history.file). The writer names the
// CSV beside it by its file name alone; the reader refuses anything else (a folder, a path
// elsewhere) instead of opening it: found while fuzzing the JSON reader (docs/reliability.md),
// where such a name made the reader open any file and quote its first line.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "hsri3d/output/results_json.h"
#include "sample_run.h"

namespace hsri3d {
namespace {

using testing::sample_run;
using testing::scratch_dir;
using testing::slurp;
using testing::spit;

// The error of reading the pair after the JSON's CSV name was changed to `name`.
std::string error_for_csv_name(const std::string& name) {
  auto dir = scratch_dir("csv_name");
  write_results((dir / "run.json").string(), sample_run());
  nlohmann::json j = nlohmann::json::parse(slurp(dir / "run.json"));
  j["time_history"]["file"] = name;
  spit(dir / "run.json", j.dump());
  try {
    read_results((dir / "run.json").string());
  } catch (const ResultsError& e) {
    return std::string(e.what()).substr((dir / "run.json").string().size() + 2);
  }
  return "";
}

TEST(ResultsJson, NamesItsCsvByFileNameAlone) {
  EXPECT_EQ(error_for_csv_name("run.csv"), "");
  for (const std::string name : {"/etc/passwd", "../run.csv", "sub/run.csv", ".", ".."}) {
    EXPECT_EQ(error_for_csv_name(name), " names its time histories '" + name +
                                            "': expected the file name of the CSV beside it")
        << name;
  }
  EXPECT_EQ(error_for_csv_name(""),
            " names its time histories '': expected the file name of the CSV beside it");
  const std::string other = (scratch_dir("csv_name") / "other.csv").string();
  EXPECT_EQ(error_for_csv_name("other.csv"),
            " names its time histories '" + other + "', which does not exist");
}

}  // namespace
}  // namespace hsri3d
