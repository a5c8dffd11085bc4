#pragma once
// The libraries that only some commands need are opened when first used, not when the program
// starts: cairo and giflib (pictures, plots, movies), libzip (ISO-MME data sets in zip files) and
// OpenMPI (studies over MPI ranks). Linked in the ordinary way they are loaded, with their own
// dependencies (X11, fontconfig, libcrypto, hwloc, ... 30 libraries in all), and their symbols
// relocated at every start, which cost a `hsri3d run` of one deck a quarter of its wall time
// (11 of 44 ms; docs/performance.md, "Seventh round"). Each library's functions are reached through
// a table filled from the opened library (cairo_library.h, gif_library.h, zip_library.h,
// mpi_library.h), so that the code that uses them is written as against the library's own header.

#include <stdexcept>
#include <string>

namespace hsri3d::optional {

// A library that could not be opened, or that lacks a function: says which library, what it is
// needed for and which Debian package has it.
class OptionalLibraryError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What the build found for one library (CMake writes these into hsri3d_optional_libraries.h).
struct LibraryName {
  const char* soname;   // e.g. "libcairo.so.2"
  const char* path;     // the build's copy of it, "" when unknown (tried first)
  const char* purpose;  // what it is needed for, for the message
  const char* package;  // the Debian package that has it
};

// An opened shared library, never closed: its functions are kept in tables of static lifetime.
class SharedLibrary {
 public:
  // Opens `name` (its build path first, then its soname on the loader's search path). `global`:
  // its symbols serve the libraries it opens in turn (OpenMPI's components need libmpi's).
  static SharedLibrary open(const LibraryName& name, bool global = false);
  // The address of `symbol`; OptionalLibraryError when the library has none.
  void* symbol(const char* symbol) const;
  template <class Function>
  void load(Function& f, const char* symbol_name) const {
    f = reinterpret_cast<Function>(symbol(symbol_name));
  }

 private:
  SharedLibrary(void* handle, LibraryName name) : handle_(handle), name_(name) {}
  void* handle_;
  LibraryName name_;
};

// Whether a library of this soname is loaded in this process now (for the tests and the
// startup check of docs/performance.md).
bool loaded(const char* soname);

}  // namespace hsri3d::optional
