// Frames through the camera of report 5.1, drawn with cairo (SVG and PNG surfaces).
#include "hsri3d/picture/render.h"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <cmath>

#include "hsri3d/mechanics/rotation.h"
#include "hsri3d/optional/cairo_library.h"

namespace hsri3d::picture {

namespace {

struct Rgb {
  double r, g, b;
};
constexpr Rgb kFigure{0.0, 0.0, 0.0};
constexpr Rgb kEllipsoid{0.12, 0.33, 0.75};
constexpr Rgb kSurface{0.10, 0.52, 0.24};
constexpr Rgb kBelt{0.85, 0.33, 0.05};
constexpr Rgb kAxis[3] = {{0.80, 0.10, 0.10}, {0.10, 0.60, 0.10}, {0.10, 0.10, 0.80}};

// Everything a frame needs to put an inertial or stick point on the square.
struct Projector {
  const Camera& camera;
  CameraFrame frame;
  const VehiclePose& vehicle;
  double ppi;  // pixels per sheet inch
  int pixels;

  Vec3 stick(const Vec3& p_inertial) const { return scene_to_stick(p_inertial, frame, vehicle); }
  Vec2 pixel_of_view(const Vec3& view) const {
    const ImagePoint ip = camera.project_view(view);
    const Vec2 sheet = camera.to_sheet(ip.plane);
    return Vec2(sheet.x() * ppi, pixels - sheet.y() * ppi);  // the sheet's y is up
  }
  // A segment between stick points, clipped against the vantage point's near plane.
  bool segment(const Vec3& a_stick, const Vec3& b_stick, Vec2& pa, Vec2& pb) const {
    Vec3 qa = camera.to_view(a_stick), qb = camera.to_view(b_stick);
    if (!camera.orthographic()) {
      const double near = 1e-3 * camera.distance();
      const double da = camera.distance() - qa.z(), db = camera.distance() - qb.z();
      if (da < near && db < near) return false;
      if (da < near) qa = qb + (qa - qb) * ((db - near) / (db - da));
      if (db < near) qb = qa + (qb - qa) * ((da - near) / (da - db));
    }
    pa = pixel_of_view(qa);
    pb = pixel_of_view(qb);
    return true;
  }
};

void set_color(cairo_t* cr, const Rgb& c, double alpha = 1.0) {
  cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha);
}

void stroke_line(cairo_t* cr, const Projector& pr, const Vec3& a_stick, const Vec3& b_stick) {
  Vec2 pa, pb;
  if (!pr.segment(a_stick, b_stick, pa, pb)) return;
  cairo_move_to(cr, pa.x(), pa.y());
  cairo_line_to(cr, pb.x(), pb.y());
  cairo_stroke(cr);
}

void stroke_polyline(cairo_t* cr, const Projector& pr, const std::vector<Vec3>& stick,
                     bool closed) {
  const size_t n = stick.size();
  for (size_t i = 0; i + (closed ? 0 : 1) < n; ++i) {
    Vec2 pa, pb;
    if (!pr.segment(stick[i], stick[(i + 1) % n], pa, pb)) continue;
    cairo_move_to(cr, pa.x(), pa.y());
    cairo_line_to(cr, pb.x(), pb.y());
  }
  cairo_stroke(cr);
}

Mat3 frame_rotation(CameraFrame frame, const VehiclePose& vehicle) {
  return frame == CameraFrame::Inertial ? stick_matrix()
                                        : Mat3(stick_matrix() * euler_matrix(vehicle.angles));
}

}  // namespace

std::vector<Vec3> ellipsoid_silhouette(const EllipsoidShape& e, const Camera& camera,
                                       CameraFrame frame, const VehiclePose& vehicle, int samples) {
  // x = c + L u, |u| = 1 (stick coordinates). Seen from the eye E the contour is where the ray
  // is tangent: (L^-1 (E - c)) . u = 1, a circle on the unit sphere; orthographically along d,
  // (L^-1 d) . u = 0.
  const Vec3 c = scene_to_stick(e.center, frame, vehicle);
  const Mat3 L = frame_rotation(frame, vehicle) * e.axes * e.semiaxes.asDiagonal();
  if (std::abs(L.determinant()) < 1e-12) return {};
  const Mat3 Linv = L.inverse();
  Vec3 w;
  Vec3 u0 = Vec3::Zero();
  double r = 1.0;
  if (camera.orthographic()) {
    w = Linv * (camera.vantage() - camera.point_of_interest());
  } else {
    w = Linv * (camera.vantage() - c);
    const double n2 = w.squaredNorm();
    if (n2 <= 1.0) return {};  // the vantage point is inside the ellipsoid
    u0 = w / n2;
    r = std::sqrt(1.0 - 1.0 / n2);
  }
  const Vec3 n = w.normalized();
  Vec3 p = n.unitOrthogonal();
  Vec3 q = n.cross(p);
  std::vector<Vec3> out;
  out.reserve(samples);
  for (int k = 0; k < samples; ++k) {
    const double t = 2.0 * kPi * k / samples;
    const Vec3 u = u0 + r * (std::cos(t) * p + std::sin(t) * q);
    out.push_back(c + L * u);
  }
  return out;
}

std::optional<Vec2> frame_pixel(const Vec3& p, const Camera& camera, CameraFrame frame,
                                const VehiclePose& vehicle, int pixels) {
  const ImagePoint ip = camera.project(scene_to_stick(p, frame, vehicle));
  if (!ip.visible) return std::nullopt;
  const Vec2 sheet = camera.to_sheet(ip.plane);
  const double ppi = pixels / kSheetSize;
  return Vec2(sheet.x() * ppi, pixels - sheet.y() * ppi);
}

void draw_frame(cairo_t* cr, const FrameScene& s, const Camera& camera, CameraFrame frame,
                const FrameStyle& style) {
  const int px = style.pixels;
  const Projector pr{camera, frame, s.vehicle, px / kSheetSize, px};
  const double unit = px / 720.0;  // line widths and type scale with the picture
  cairo_save(cr);
  cairo_rectangle(cr, 0, 0, px, px);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_fill_preserve(cr);
  cairo_clip(cr);  // 5.1: the contents of the square are the picture
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);

  if (s.has_extras && style.extras) {
    // Contact surfaces: parallelograms, lightly filled.
    for (const auto& surf : s.surfaces) {
      std::vector<Vec3> c;
      for (const auto& p : surf.corners) c.push_back(pr.stick(p));
      std::vector<Vec2> pts;
      bool ok = true;
      for (int i = 0; i < 4 && ok; ++i) {
        Vec2 a, b;
        ok = pr.segment(c[i], c[i], a, b);
        pts.push_back(a);
      }
      if (ok) {
        cairo_move_to(cr, pts[0].x(), pts[0].y());
        for (int i = 1; i < 4; ++i) cairo_line_to(cr, pts[i].x(), pts[i].y());
        cairo_close_path(cr);
        set_color(cr, kSurface, 0.08);
        cairo_fill(cr);
      }
      set_color(cr, kSurface, 0.9);
      cairo_set_line_width(cr, 0.9 * unit);
      stroke_polyline(cr, pr, c, true);
    }
    // Contact ellipsoids: their silhouettes.
    set_color(cr, kEllipsoid, 0.85);
    cairo_set_line_width(cr, 0.9 * unit);
    for (const auto& e : s.ellipsoids)
      stroke_polyline(cr, pr, ellipsoid_silhouette(e, camera, frame, s.vehicle), true);
    // Belts as the run computed them, wider with load (1 px per 500 lb beyond the base width).
    for (const auto& b : s.belts) {
      set_color(cr, kBelt, 0.8);
      cairo_set_line_width(cr, (2.0 + std::abs(b.force) / 500.0) * unit);
      stroke_line(cr, pr, pr.stick(b.anchor), pr.stick(b.attachment));
    }
    if (style.vehicle_axes) {
      const Mat3 a = euler_matrix(s.vehicle.angles);
      const Vec3 o = pr.stick(s.vehicle.position);
      static const char* names[3] = {"x", "y", "z"};
      cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
      cairo_set_font_size(cr, 12 * unit);
      for (int k = 0; k < 3; ++k) {
        const Vec3 tip = pr.stick(s.vehicle.position + style.vehicle_axis_length * Vec3(a.row(k)));
        set_color(cr, kAxis[k]);
        cairo_set_line_width(cr, 1.5 * unit);
        stroke_line(cr, pr, o, tip);
        Vec2 pa, pb;
        if (pr.segment(tip, tip, pa, pb)) {
          cairo_move_to(cr, pa.x() + 3 * unit, pa.y() - 3 * unit);
          cairo_show_text(cr, names[k]);
        }
      }
    }
  }

  // The 1971 stick figure (Table 35): double-intensity lines drawn at twice the width.
  set_color(cr, kFigure);
  std::array<Vec3, kGuyPoints> stick;
  for (int i = 0; i < kGuyPoints; ++i) stick[i] = pr.stick(s.guy[i]);
  for (const StickLine& l : connectivity()) {
    if (!line_present(l, s.guy)) continue;
    cairo_set_line_width(cr, style.line_width * l.intensity * unit);
    stroke_line(cr, pr, stick[l.from - 1], stick[l.to - 1]);
  }

  if (style.time_label) {
    cairo_select_font_face(cr, "monospace", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, 16 * unit);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_move_to(cr, 10 * unit, 24 * unit);
    const std::string label = fmt::format("T = {:.4f} S", s.time);
    cairo_show_text(cr, label.c_str());
    if (!style.title.empty()) {
      cairo_set_font_size(cr, 11 * unit);
      cairo_move_to(cr, 10 * unit, 42 * unit);
      cairo_show_text(cr, style.title.c_str());
    }
  }
  cairo_restore(cr);
}

void draw_frame(cairo_t* cr, const FrameScene& s, const CameraSchedule& cameras,
                const FrameStyle& style) {
  draw_frame(cr, s, camera_from_entry(cameras.at(s.time)), cameras.frame, style);
}

namespace {
void check_surface(cairo_surface_t* surface, const std::string& path) {
  if (cairo_surface_status(surface) != CAIRO_STATUS_SUCCESS) {
    std::string why = cairo_status_to_string(cairo_surface_status(surface));
    cairo_surface_destroy(surface);
    throw RenderError(fmt::format("{}: cannot write the picture ({})", path, why));
  }
}
}  // namespace

void write_frame_svg(const std::string& path, const FrameScene& s, const CameraSchedule& cameras,
                     const FrameStyle& style) {
  const Camera camera = camera_from_entry(cameras.at(s.time));  // may throw before any file
  cairo_surface_t* surface = cairo_svg_surface_create(path.c_str(), style.pixels, style.pixels);
  check_surface(surface, path);
  cairo_t* cr = cairo_create(surface);
  draw_frame(cr, s, camera, cameras.frame, style);
  cairo_destroy(cr);
  cairo_surface_finish(surface);
  check_surface(surface, path);
  cairo_surface_destroy(surface);
}

cairo_surface_t* render_frame_image(const FrameScene& s, const CameraSchedule& cameras,
                                    const FrameStyle& style) {
  const Camera camera = camera_from_entry(cameras.at(s.time));
  cairo_surface_t* surface =
      cairo_image_surface_create(CAIRO_FORMAT_ARGB32, style.pixels, style.pixels);
  check_surface(surface, "frame");
  cairo_t* cr = cairo_create(surface);
  draw_frame(cr, s, camera, cameras.frame, style);
  cairo_destroy(cr);
  cairo_surface_flush(surface);
  return surface;
}

void write_frame_png(const std::string& path, const FrameScene& s, const CameraSchedule& cameras,
                     const FrameStyle& style) {
  cairo_surface_t* surface = render_frame_image(s, cameras, style);
  const cairo_status_t st = cairo_surface_write_to_png(surface, path.c_str());
  cairo_surface_destroy(surface);
  if (st != CAIRO_STATUS_SUCCESS)
    throw RenderError(
        fmt::format("{}: cannot write the PNG ({})", path, cairo_status_to_string(st)));
}

}  // namespace hsri3d::picture
