// Opening zip_library.h's library and filling its table.
#define HSRI3D_OPTIONAL_LOADING
#include "hsri3d/optional/zip_library.h"

#include "hsri3d_optional_libraries.h"

namespace hsri3d::optional {

const ZipLibrary& zip() {
  static const ZipLibrary library = [] {
    const SharedLibrary so = SharedLibrary::open(kZipLibrary);
    ZipLibrary l;
#define HSRI3D_OPTIONAL_LOAD(name) so.load(l.name, #name);
    HSRI3D_ZIP_FUNCTIONS(HSRI3D_OPTIONAL_LOAD)
#undef HSRI3D_OPTIONAL_LOAD
    return l;
  }();
  return library;
}

}  // namespace hsri3d::optional
