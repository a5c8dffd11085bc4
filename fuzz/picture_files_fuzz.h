#pragma once
// The camera files of 3DP (picture/camera.h): the PEEK file (Table 31) and the picture boundary
// file (Table 32). What is read goes on to make the cameras, as a picture run does with it; a
// camera that cannot be made is a CameraError too (vantage point on the point of interest,
// empty boundaries).

#include <sstream>

#include "fuzz_common.h"
#include "hsri3d/picture/camera.h"

namespace hsri3d::fuzz {

using namespace hsri3d::picture;

inline void check_camera(const CameraEntry& entry) {
  try {
    const Camera camera = camera_from_entry(entry);
    const ImagePoint p = camera.project(camera.point_of_interest());
    (void)p;
    if (!std::isfinite(camera.sheet_scale()) || !camera.rotation().allFinite())
      finding("camera: a camera accepted with a scale or rotation that is not finite");
  } catch (const CameraError&) {
  }
}

}  // namespace hsri3d::fuzz
