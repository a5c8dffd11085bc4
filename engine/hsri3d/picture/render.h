#pragma once
// Frames of the pictorial output: the stick figure (and the extras when the scene has them)
// through the camera, drawn with cairo onto the 9.375-inch picture square of report 5.1, as SVG
// or PNG. The square maps to `pixels` on a side (SVG: points; PNG: pixels).

#include <string>

#include "hsri3d/optional/cairo_library.h"
#include "hsri3d/picture/camera.h"
#include "hsri3d/picture/stick_figure.h"

namespace hsri3d::picture {

struct FrameStyle {
  int pixels = 720;                   // side of the picture square
  double line_width = 1.25;           // px, single-intensity lines; double intensity is twice this
  bool time_label = true;             // "T = 0.0450 S" on the frame
  bool extras = true;                 // draw the extras when the scene has them
  bool vehicle_axes = true;           // with the extras
  double vehicle_axis_length = 10.0;  // in
  std::string title;                  // run title, drawn under the time label when not empty
};

class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Draws one frame into a cairo context whose user space is style.pixels square (y down).
void draw_frame(cairo_t* cr, const FrameScene& scene, const CameraSchedule& cameras,
                const FrameStyle& style);
// The same through one camera (the schedule's entry already chosen).
void draw_frame(cairo_t* cr, const FrameScene& scene, const Camera& camera, CameraFrame frame,
                const FrameStyle& style);

void write_frame_svg(const std::string& path, const FrameScene& scene,
                     const CameraSchedule& cameras, const FrameStyle& style);
void write_frame_png(const std::string& path, const FrameScene& scene,
                     const CameraSchedule& cameras, const FrameStyle& style);

// A frame as a cairo image surface (ARGB32, style.pixels square); the caller destroys it.
cairo_surface_t* render_frame_image(const FrameScene& scene, const CameraSchedule& cameras,
                                    const FrameStyle& style);

// The picture-square pixel of an inertial point through a camera (y down), or nothing when the
// point is at or behind the vantage point.
std::optional<Vec2> frame_pixel(const Vec3& p_inertial, const Camera& camera, CameraFrame frame,
                                const VehiclePose& vehicle, int pixels);

// The silhouette (occluding contour) of an ellipsoid seen from the camera: closed polyline of
// `samples` points in stick-figure coordinates; empty when the vantage point is inside it.
std::vector<Vec3> ellipsoid_silhouette(const EllipsoidShape& e, const Camera& camera,
                                       CameraFrame frame, const VehiclePose& vehicle,
                                       int samples = 72);

}  // namespace hsri3d::picture
