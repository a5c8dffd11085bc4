#pragma once
// giflib (Debian's libgif7), opened when an animated GIF is first written (shared_library.h).

#include <gif_lib.h>

#include "hsri3d/optional/shared_library.h"

// The functions hsri3d calls (a call of another needs it added here).
#define HSRI3D_GIF_FUNCTIONS(X) \
  X(EGifOpenFileName)           \
  X(EGifCloseFile)              \
  X(EGifSetGifVersion)          \
  X(EGifPutScreenDesc)          \
  X(EGifPutImageDesc)           \
  X(EGifPutLine)                \
  X(EGifPutExtension)           \
  X(EGifPutExtensionLeader)     \
  X(EGifPutExtensionBlock)      \
  X(EGifPutExtensionTrailer)    \
  X(EGifGCBToExtension)         \
  X(GifMakeMapObject)           \
  X(GifFreeMapObject)           \
  X(GifErrorString)

namespace hsri3d::optional {

struct GifLibrary {
#define HSRI3D_OPTIONAL_MEMBER(name) decltype(&::name) name;
  HSRI3D_GIF_FUNCTIONS(HSRI3D_OPTIONAL_MEMBER)
#undef HSRI3D_OPTIONAL_MEMBER
};

// The library, opened at the first call (thread-safe); OptionalLibraryError when it cannot be.
const GifLibrary& gif();

}  // namespace hsri3d::optional

// Calls written as against the library's header go through the table.
#ifndef HSRI3D_OPTIONAL_LOADING
#define EGifOpenFileName (::hsri3d::optional::gif().EGifOpenFileName)
#define EGifCloseFile (::hsri3d::optional::gif().EGifCloseFile)
#define EGifSetGifVersion (::hsri3d::optional::gif().EGifSetGifVersion)
#define EGifPutScreenDesc (::hsri3d::optional::gif().EGifPutScreenDesc)
#define EGifPutImageDesc (::hsri3d::optional::gif().EGifPutImageDesc)
#define EGifPutLine (::hsri3d::optional::gif().EGifPutLine)
#define EGifPutExtension (::hsri3d::optional::gif().EGifPutExtension)
#define EGifPutExtensionLeader (::hsri3d::optional::gif().EGifPutExtensionLeader)
#define EGifPutExtensionBlock (::hsri3d::optional::gif().EGifPutExtensionBlock)
#define EGifPutExtensionTrailer (::hsri3d::optional::gif().EGifPutExtensionTrailer)
#define EGifGCBToExtension (::hsri3d::optional::gif().EGifGCBToExtension)
#define GifMakeMapObject (::hsri3d::optional::gif().GifMakeMapObject)
#define GifFreeMapObject (::hsri3d::optional::gif().GifFreeMapObject)
#define GifErrorString (::hsri3d::optional::gif().GifErrorString)
#endif
