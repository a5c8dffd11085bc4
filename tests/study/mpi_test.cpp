// `mpirun --oversubscribe -np 3 hsri3d study run`: rank 0 writes the database, ranks 1 and 2
// run; the database equals the one process's, response for response, bit for bit.
#include "hsri3d/study/mpi.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "hsri3d/study/database.h"
#include "prerequisite.h"
#include "run_command.h"
#include "study_files.h"

namespace fs = std::filesystem;
using namespace hsri3d::study;

TEST(Mpi, ThreeRanksEqualOneProcess) {
  HSRI3D_REQUIRE(fs::exists(HSRI3D_BINARY), "the hsri3d program is not built");
  HSRI3D_REQUIRE(mpi_built(), "built without MPI (HSRI3D_MPI, libopenmpi-dev)");
  std::string out;
  HSRI3D_REQUIRE(hsri3d::test::run_command("command -v mpirun", out) == 0,
                 "mpirun is not installed (openmpi-bin)");
  const fs::path dir = hsri3d::test::fresh_folder("mpi");
  const std::string s = hsri3d::test::write_study(
      dir, hsri3d::test::sample_study("  k1: {path: contacts.seat_cushion.k1, range: [150, 350]}\n"
                                      "  amp: {pulse_scale: amplitude, range: [0.8, 1.2]}\n",
                                      "{type: sobol, runs: 12}",
                                      "  hic15: {criterion: HIC15}\n"
                                      "  head_x: {channel: head_x_disp, of: max}\n",
                                      "time_histories: [head_x_disp]\n"));
  // As root, OpenMPI asks for --allow-run-as-root (docs/studies.md).
  const std::string root = geteuid() == 0 ? " --allow-run-as-root" : "";
  // In the sanitizer build, the ranks run without LeakSanitizer: OpenMPI's components are loaded
  // with dlopen and closed in MPI_Finalize, leaving allocations LeakSanitizer can name no library
  // for (so no suppression can match them). The same study code is leak-checked in every other
  // study test; this one is about the ranks' results.
  const std::string mpirun =
      std::string(std::getenv("ASAN_OPTIONS") ? "ASAN_OPTIONS=\"$ASAN_OPTIONS:detect_leaks=0\" "
                                              : "") +
      "mpirun";
  ASSERT_EQ(hsri3d::test::run_command(mpirun + " --oversubscribe -np 3" + root + " " +
                                          HSRI3D_BINARY + " study run " + s + " --db " +
                                          (dir / "mpi.sqlite").string() + " 2>&1",
                                      out),
            0)
      << out;
  // Only rank 0 speaks.
  EXPECT_NE(out.find("12 of 12 runs recorded"), std::string::npos) << out;
  ASSERT_EQ(hsri3d::test::run_program(
                "study run " + s + " --jobs 1 --db " + (dir / "one.sqlite").string(), out),
            0)
      << out;
  const Database m = Database::open((dir / "mpi.sqlite").string());
  EXPECT_TRUE(m.integrity_ok());
  hsri3d::test::expect_same_runs((dir / "mpi.sqlite").string(), (dir / "one.sqlite").string());
  const auto a = m.rows(), b = Database::open((dir / "one.sqlite").string()).rows();
  ASSERT_EQ(a.size(), 12u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    const auto ha = m.histories(a[i].run);
    ASSERT_EQ(ha.size(), 1u);
    EXPECT_EQ(ha[0].value,
              Database::open((dir / "one.sqlite").string()).histories(b[i].run)[0].value);
  }
  // Bad input is exit code 2 on every rank, and nothing is run.
  std::ofstream(dir / "bad.yaml") << hsri3d::test::sample_study(
      "  m: {path: segments.torso.mass, range: [-1, 1]}\n", "{type: sobol, runs: 4}");
  EXPECT_EQ(
      hsri3d::test::run_command(mpirun + " --oversubscribe -np 3" + root + " " + HSRI3D_BINARY +
                                    " study run " + (dir / "bad.yaml").string() + " 2>&1",
                                out),
      2)
      << out;
  EXPECT_NE(out.find("bad.yaml:4:3: parameters.m"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(dir / "bad.sqlite"));
}
