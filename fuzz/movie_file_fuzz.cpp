// The movie file of Table 30 (output/movie_file.h), as 3DP reads it.
#include <sstream>

#include "fuzz_common.h"
#include "hsri3d/output/movie_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::istringstream in(hsri3d::fuzz::as_text(data, size));
  try {
    const hsri3d::MovieFile movie = hsri3d::read_movie_file(in, "fuzz.movie");
    for (const auto& f : movie.frames)
      if (!std::isfinite(f.time)) hsri3d::fuzz::finding("movie file: a frame time not finite");
  } catch (const hsri3d::MovieFileError&) {
  } catch (...) {
    hsri3d::fuzz::unexpected_exception();
  }
  return 0;
}
