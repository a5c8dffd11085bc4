// Opening cairo_library.h's library and filling its table.
#define HSRI3D_OPTIONAL_LOADING
#include "hsri3d/optional/cairo_library.h"

#include "hsri3d_optional_libraries.h"

namespace hsri3d::optional {

const CairoLibrary& cairo() {
  static const CairoLibrary library = [] {
    const SharedLibrary so = SharedLibrary::open(kCairoLibrary);
    CairoLibrary l;
#define HSRI3D_OPTIONAL_LOAD(name) so.load(l.name, #name);
    HSRI3D_CAIRO_FUNCTIONS(HSRI3D_OPTIONAL_LOAD)
#undef HSRI3D_OPTIONAL_LOAD
    return l;
  }();
  return library;
}

}  // namespace hsri3d::optional
