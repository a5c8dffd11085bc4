#pragma once
// Animations of a picture run: an animated GIF written with giflib (a fixed 256-colour palette:
// a 6x6x6 colour cube and 40 greys), and MP4 or WebM encoded by ffmpeg from PNG frames when
// ffmpeg is installed (Debian: apt-get install ffmpeg).

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "hsri3d/optional/cairo_library.h"

namespace hsri3d::picture {

class AnimationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Collects frames (cairo ARGB32 image surfaces, all the same size) and writes them out.
class GifWriter {
 public:
  // delay: per frame, hundredths of a second (GIF's unit); loop: repeat for ever.
  GifWriter(const std::string& path, int width, int height, int delay_cs, bool loop = true);
  ~GifWriter();
  GifWriter(const GifWriter&) = delete;
  GifWriter& operator=(const GifWriter&) = delete;
  void add(cairo_surface_t* frame);
  void close();  // also by the destructor (errors then are lost: call close())
  int frames() const { return frames_; }

 private:
  void* gif_ = nullptr;  // GifFileType
  std::string path_;
  int width_, height_, delay_cs_;
  int frames_ = 0;
};

// The palette index of a colour (r, g, b in 0..255) in the fixed palette.
int gif_palette_index(int r, int g, int b);
// The colour of a palette index.
void gif_palette_color(int index, int& r, int& g, int& b);

// Where ffmpeg is (searching PATH), or nothing.
std::optional<std::string> find_ffmpeg();

// Encodes frame_00000.png, frame_00001.png, ... of `frame_dir` into `output` (.mp4: H.264,
// .webm: VP9) at `fps` frames per second. Throws AnimationError naming the remedy when ffmpeg is
// missing or fails.
void encode_video(const std::string& frame_dir, const std::string& output, double fps);

}  // namespace hsri3d::picture
