// The picture boundary file (Table 32), each line's bounds tried on a camera.
#include "picture_files_fuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::istringstream in(hsri3d::fuzz::as_text(data, size));
  try {
    for (const auto& bounds : hsri3d::picture::read_boundary_file(in, "fuzz.bounds")) {
      hsri3d::picture::CameraEntry entry;
      entry.point_of_interest = hsri3d::Vec3(0.0, 0.0, 0.0);
      entry.vantage_point = hsri3d::Vec3(-100.0, 20.0, -10.0);
      entry.bounds = bounds;
      hsri3d::fuzz::check_camera(entry);
    }
  } catch (const hsri3d::picture::CameraError&) {
  } catch (...) {
    hsri3d::fuzz::unexpected_exception();
  }
  return 0;
}
