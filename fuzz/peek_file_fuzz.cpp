// The PEEK file (Table 31) and the cameras of its entries.
#include "picture_files_fuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::istringstream in(hsri3d::fuzz::as_text(data, size));
  try {
    for (const auto& entry : hsri3d::picture::read_peek_file(in, "fuzz.peek"))
      hsri3d::fuzz::check_camera(entry);
  } catch (const hsri3d::picture::CameraError&) {
  } catch (...) {
    hsri3d::fuzz::unexpected_exception();
  }
  return 0;
}
