// The tables of cairo_library.h, gif_library.h, zip_library.h and, in a build with MPI,
// mpi_library.h: each library opened and its functions looked up at the first call.
#define HSRI3D_OPTIONAL_LOADING
#include "hsri3d/optional/cairo_library.h"
#include "hsri3d/optional/gif_library.h"
#include "hsri3d/optional/zip_library.h"
#ifdef HSRI3D_HAVE_MPI
#include "hsri3d/optional/mpi_library.h"
#endif

#include "hsri3d_optional_libraries.h"

namespace hsri3d::optional {

// `accessor()`: the table `Type` of the library `name`, its entries the X-list `FUNCTIONS`;
// `accessor_shared_library()`: the library itself (opened with its symbols global when
// `global`). Both are function-local statics, made once at the first call whichever thread
// makes it.
#define HSRI3D_OPTIONAL_LOAD(function) so.load(table.function, #function);
#define HSRI3D_OPTIONAL_TABLE(Type, accessor, FUNCTIONS, name, global) \
  static const SharedLibrary& accessor##_shared_library() {            \
    static const SharedLibrary so = SharedLibrary::open(name, global); \
    return so;                                                         \
  }                                                                    \
  const Type& accessor() {                                             \
    static const Type loaded_table = [] {                              \
      const SharedLibrary& so = accessor##_shared_library();           \
      Type table;                                                      \
      FUNCTIONS(HSRI3D_OPTIONAL_LOAD)                                  \
      return table;                                                    \
    }();                                                               \
    return loaded_table;                                               \
  }

HSRI3D_OPTIONAL_TABLE(CairoLibrary, cairo, HSRI3D_CAIRO_FUNCTIONS, kCairoLibrary, false)
HSRI3D_OPTIONAL_TABLE(GifLibrary, gif, HSRI3D_GIF_FUNCTIONS, kGifLibrary, false)
HSRI3D_OPTIONAL_TABLE(ZipLibrary, zip, HSRI3D_ZIP_FUNCTIONS, kZipLibrary, false)

#ifdef HSRI3D_HAVE_MPI
// With its symbols global: the components OpenMPI opens in turn need libmpi's.
HSRI3D_OPTIONAL_TABLE(MpiLibrary, mpi, HSRI3D_MPI_FUNCTIONS, kMpiLibrary, true)

void* mpi_predefined(const char* name) { return mpi_shared_library().symbol(name); }
#endif

}  // namespace hsri3d::optional
