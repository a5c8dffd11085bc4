#pragma once
// Studies over MPI ranks (docs/studies.md "MPI"): `mpirun -np N hsri3d study run STUDY.yaml`.
// Rank 0 owns the database and hands out runs one at a time to ranks 1..N-1, which run them
// and send back their records; rank 0 writes each one as it comes (a rank that finishes early
// takes the next run, so uneven runs balance). The results equal those of one process: the
// runs and their values come from the design alone.

#include <string>

#include "hsri3d/study/runner.h"

namespace hsri3d::study {

// Whether this build has MPI (HSRI3D_MPI, on when CMake finds MPI).
bool mpi_built();
// Whether the program was started by an MPI launcher with more than one rank (mpirun, srun):
// its environment says so (OMPI_COMM_WORLD_SIZE, PMI_SIZE).
bool mpi_launched();

// Runs the study over the ranks (MPI_Init and MPI_Finalize inside). On rank 0 the summary of
// the study; on the other ranks a summary of their own runs, with `worker` set. Bad input
// (StudyError) is thrown on every rank, so that all of them end with the same exit code.
struct MpiSummary {
  StudySummary summary;
  bool worker = false;
};
MpiSummary run_study_mpi(const PreparedStudy& prepared, const std::string& db_path,
                         const RunnerOptions& options);

}  // namespace hsri3d::study
