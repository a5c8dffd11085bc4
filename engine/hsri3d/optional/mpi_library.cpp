// Opening mpi_library.h's library and filling its table (a build with MPI only).
#ifdef HSRI3D_HAVE_MPI
#define HSRI3D_OPTIONAL_LOADING
#include "hsri3d/optional/mpi_library.h"

#include "hsri3d_optional_libraries.h"

namespace hsri3d::optional {

namespace {
const SharedLibrary& mpi_shared_library() {
  static const SharedLibrary so = SharedLibrary::open(kMpiLibrary, /*global=*/true);
  return so;
}
}  // namespace

const MpiLibrary& mpi() {
  static const MpiLibrary library = [] {
    const SharedLibrary& so = mpi_shared_library();
    MpiLibrary l;
#define HSRI3D_OPTIONAL_LOAD(name) so.load(l.name, #name);
    HSRI3D_MPI_FUNCTIONS(HSRI3D_OPTIONAL_LOAD)
#undef HSRI3D_OPTIONAL_LOAD
    return l;
  }();
  return library;
}

void* mpi_predefined(const char* name) { return mpi_shared_library().symbol(name); }

}  // namespace hsri3d::optional
#endif
