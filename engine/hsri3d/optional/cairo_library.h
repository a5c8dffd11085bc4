#pragma once
// cairo (Debian's libcairo2), opened when a picture or plot is first drawn (shared_library.h).

#include <cairo-svg.h>
#include <cairo.h>

#include "hsri3d/optional/shared_library.h"

// The functions hsri3d calls (a call of another needs it added here).
#define HSRI3D_CAIRO_FUNCTIONS(X)   \
  X(cairo_create)                   \
  X(cairo_destroy)                  \
  X(cairo_save)                     \
  X(cairo_restore)                  \
  X(cairo_paint)                    \
  X(cairo_clip)                     \
  X(cairo_rotate)                   \
  X(cairo_move_to)                  \
  X(cairo_line_to)                  \
  X(cairo_rectangle)                \
  X(cairo_close_path)               \
  X(cairo_stroke)                   \
  X(cairo_fill)                     \
  X(cairo_fill_preserve)            \
  X(cairo_set_source_rgb)           \
  X(cairo_set_source_rgba)          \
  X(cairo_set_line_width)           \
  X(cairo_set_line_cap)             \
  X(cairo_set_line_join)            \
  X(cairo_set_dash)                 \
  X(cairo_select_font_face)         \
  X(cairo_set_font_size)            \
  X(cairo_text_extents)             \
  X(cairo_show_text)                \
  X(cairo_status_to_string)         \
  X(cairo_surface_status)           \
  X(cairo_surface_flush)            \
  X(cairo_surface_finish)           \
  X(cairo_surface_destroy)          \
  X(cairo_surface_write_to_png)     \
  X(cairo_image_surface_create)     \
  X(cairo_image_surface_get_data)   \
  X(cairo_image_surface_get_width)  \
  X(cairo_image_surface_get_height) \
  X(cairo_image_surface_get_stride) \
  X(cairo_svg_surface_create)

namespace hsri3d::optional {

struct CairoLibrary {
#define HSRI3D_OPTIONAL_MEMBER(name) decltype(&::name) name;
  HSRI3D_CAIRO_FUNCTIONS(HSRI3D_OPTIONAL_MEMBER)
#undef HSRI3D_OPTIONAL_MEMBER
};

// The library, opened at the first call (thread-safe); OptionalLibraryError when it cannot be.
const CairoLibrary& cairo();

}  // namespace hsri3d::optional

// Calls written as against the library's header go through the table.
#ifndef HSRI3D_OPTIONAL_LOADING
#define cairo_create (::hsri3d::optional::cairo().cairo_create)
#define cairo_destroy (::hsri3d::optional::cairo().cairo_destroy)
#define cairo_save (::hsri3d::optional::cairo().cairo_save)
#define cairo_restore (::hsri3d::optional::cairo().cairo_restore)
#define cairo_paint (::hsri3d::optional::cairo().cairo_paint)
#define cairo_clip (::hsri3d::optional::cairo().cairo_clip)
#define cairo_rotate (::hsri3d::optional::cairo().cairo_rotate)
#define cairo_move_to (::hsri3d::optional::cairo().cairo_move_to)
#define cairo_line_to (::hsri3d::optional::cairo().cairo_line_to)
#define cairo_rectangle (::hsri3d::optional::cairo().cairo_rectangle)
#define cairo_close_path (::hsri3d::optional::cairo().cairo_close_path)
#define cairo_stroke (::hsri3d::optional::cairo().cairo_stroke)
#define cairo_fill (::hsri3d::optional::cairo().cairo_fill)
#define cairo_fill_preserve (::hsri3d::optional::cairo().cairo_fill_preserve)
#define cairo_set_source_rgb (::hsri3d::optional::cairo().cairo_set_source_rgb)
#define cairo_set_source_rgba (::hsri3d::optional::cairo().cairo_set_source_rgba)
#define cairo_set_line_width (::hsri3d::optional::cairo().cairo_set_line_width)
#define cairo_set_line_cap (::hsri3d::optional::cairo().cairo_set_line_cap)
#define cairo_set_line_join (::hsri3d::optional::cairo().cairo_set_line_join)
#define cairo_set_dash (::hsri3d::optional::cairo().cairo_set_dash)
#define cairo_select_font_face (::hsri3d::optional::cairo().cairo_select_font_face)
#define cairo_set_font_size (::hsri3d::optional::cairo().cairo_set_font_size)
#define cairo_text_extents (::hsri3d::optional::cairo().cairo_text_extents)
#define cairo_show_text (::hsri3d::optional::cairo().cairo_show_text)
#define cairo_status_to_string (::hsri3d::optional::cairo().cairo_status_to_string)
#define cairo_surface_status (::hsri3d::optional::cairo().cairo_surface_status)
#define cairo_surface_flush (::hsri3d::optional::cairo().cairo_surface_flush)
#define cairo_surface_finish (::hsri3d::optional::cairo().cairo_surface_finish)
#define cairo_surface_destroy (::hsri3d::optional::cairo().cairo_surface_destroy)
#define cairo_surface_write_to_png (::hsri3d::optional::cairo().cairo_surface_write_to_png)
#define cairo_image_surface_create (::hsri3d::optional::cairo().cairo_image_surface_create)
#define cairo_image_surface_get_data (::hsri3d::optional::cairo().cairo_image_surface_get_data)
#define cairo_image_surface_get_width (::hsri3d::optional::cairo().cairo_image_surface_get_width)
#define cairo_image_surface_get_height (::hsri3d::optional::cairo().cairo_image_surface_get_height)
#define cairo_image_surface_get_stride (::hsri3d::optional::cairo().cairo_image_surface_get_stride)
#define cairo_svg_surface_create (::hsri3d::optional::cairo().cairo_svg_surface_create)
#endif
