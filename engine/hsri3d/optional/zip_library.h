#pragma once
// libzip (Debian's libzip4), opened when a zip file is first read or written (shared_library.h).

#include <zip.h>

#include "hsri3d/optional/shared_library.h"

// The functions hsri3d calls (a call of another needs it added here).
#define HSRI3D_ZIP_FUNCTIONS(X) \
  X(zip_open)                   \
  X(zip_close)                  \
  X(zip_strerror)               \
  X(zip_error_init_with_code)   \
  X(zip_error_strerror)         \
  X(zip_error_fini)             \
  X(zip_get_num_entries)        \
  X(zip_stat_index)             \
  X(zip_fopen_index)            \
  X(zip_fread)                  \
  X(zip_fclose)                 \
  X(zip_source_file)            \
  X(zip_file_add)

namespace hsri3d::optional {

struct ZipLibrary {
#define HSRI3D_OPTIONAL_MEMBER(name) decltype(&::name) name;
  HSRI3D_ZIP_FUNCTIONS(HSRI3D_OPTIONAL_MEMBER)
#undef HSRI3D_OPTIONAL_MEMBER
};

// The library, opened at the first call (thread-safe); OptionalLibraryError when it cannot be.
const ZipLibrary& zip();

}  // namespace hsri3d::optional

// Calls written as against the library's header go through the table.
#ifndef HSRI3D_OPTIONAL_LOADING
#define zip_open (::hsri3d::optional::zip().zip_open)
#define zip_close (::hsri3d::optional::zip().zip_close)
#define zip_strerror (::hsri3d::optional::zip().zip_strerror)
#define zip_error_init_with_code (::hsri3d::optional::zip().zip_error_init_with_code)
#define zip_error_strerror (::hsri3d::optional::zip().zip_error_strerror)
#define zip_error_fini (::hsri3d::optional::zip().zip_error_fini)
#define zip_get_num_entries (::hsri3d::optional::zip().zip_get_num_entries)
#define zip_stat_index (::hsri3d::optional::zip().zip_stat_index)
#define zip_fopen_index (::hsri3d::optional::zip().zip_fopen_index)
#define zip_fread (::hsri3d::optional::zip().zip_fread)
#define zip_fclose (::hsri3d::optional::zip().zip_fclose)
#define zip_source_file (::hsri3d::optional::zip().zip_source_file)
#define zip_file_add (::hsri3d::optional::zip().zip_file_add)
#endif
