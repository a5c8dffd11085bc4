#pragma once
// OpenMPI (Debian's libopenmpi3), opened when a study is started by an MPI launcher
// (shared_library.h); part of the build only with MPI (HSRI3D_HAVE_MPI). OpenMPI's predefined
// handles (MPI_COMM_WORLD, MPI_CHAR, ...) are the addresses of objects inside libmpi: they are
// looked up there by name. With another MPI (MPICH) they are constants and need nothing.

#include <mpi.h>

#include "hsri3d/optional/shared_library.h"

// The functions hsri3d calls (a call of another needs it added here).
#define HSRI3D_MPI_FUNCTIONS(X) \
  X(MPI_Init)                   \
  X(MPI_Finalize)               \
  X(MPI_Comm_rank)              \
  X(MPI_Comm_size)              \
  X(MPI_Bcast)                  \
  X(MPI_Send)                   \
  X(MPI_Recv)                   \
  X(MPI_Probe)                  \
  X(MPI_Get_count)

namespace hsri3d::optional {

struct MpiLibrary {
#define HSRI3D_OPTIONAL_MEMBER(name) decltype(&::name) name;
  HSRI3D_MPI_FUNCTIONS(HSRI3D_OPTIONAL_MEMBER)
#undef HSRI3D_OPTIONAL_MEMBER
};

// The library, opened at the first call (thread-safe, with its symbols global: OpenMPI's
// components need them); OptionalLibraryError when it cannot be.
const MpiLibrary& mpi();
// The address of the predefined object `name` in libmpi (OpenMPI's handles).
void* mpi_predefined(const char* name);

}  // namespace hsri3d::optional

// Calls written as against the library's header go through the table.
#ifndef HSRI3D_OPTIONAL_LOADING
#define MPI_Init (::hsri3d::optional::mpi().MPI_Init)
#define MPI_Finalize (::hsri3d::optional::mpi().MPI_Finalize)
#define MPI_Comm_rank (::hsri3d::optional::mpi().MPI_Comm_rank)
#define MPI_Comm_size (::hsri3d::optional::mpi().MPI_Comm_size)
#define MPI_Bcast (::hsri3d::optional::mpi().MPI_Bcast)
#define MPI_Send (::hsri3d::optional::mpi().MPI_Send)
#define MPI_Recv (::hsri3d::optional::mpi().MPI_Recv)
#define MPI_Probe (::hsri3d::optional::mpi().MPI_Probe)
#define MPI_Get_count (::hsri3d::optional::mpi().MPI_Get_count)
#ifdef OPEN_MPI
#undef OMPI_PREDEFINED_GLOBAL
#define OMPI_PREDEFINED_GLOBAL(type, global) \
  (reinterpret_cast<type>(::hsri3d::optional::mpi_predefined(#global)))
#endif
#endif
