// Animated GIF (giflib) and video through ffmpeg.
#include "hsri3d/picture/animation.h"

#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <vector>

#include "hsri3d/optional/gif_library.h"

extern char** environ;

namespace hsri3d::picture {

namespace {
constexpr int kCube = 6;                            // levels per channel: 0, 51, ..., 255
constexpr int kCubeColors = kCube * kCube * kCube;  // 216
constexpr int kGreys = 256 - kCubeColors;           // 40 greys between the cube's
GifFileType* gif(void* p) { return static_cast<GifFileType*>(p); }
}  // namespace

void gif_palette_color(int index, int& r, int& g, int& b) {
  if (index < kCubeColors) {
    r = (index / (kCube * kCube)) * 51;
    g = ((index / kCube) % kCube) * 51;
    b = (index % kCube) * 51;
  } else {
    r = g = b = static_cast<int>(std::lround(255.0 * (index - kCubeColors + 1) / (kGreys + 1)));
  }
}

int gif_palette_index(int r, int g, int b) {
  // Nearest cube colour, or nearest grey when that is closer (anti-aliased black-on-white
  // lines are mostly grey).
  auto level = [](int v) { return static_cast<int>(std::lround(v / 51.0)); };
  const int cube = level(r) * kCube * kCube + level(g) * kCube + level(b);
  int cr, cg, cb;
  gif_palette_color(cube, cr, cg, cb);
  const long cube_err = (r - cr) * (r - cr) + (g - cg) * (g - cg) + (b - cb) * (b - cb);
  const int mean = (r + g + b) / 3;
  int grey = static_cast<int>(std::lround(mean * (kGreys + 1) / 255.0)) - 1;
  grey = std::clamp(grey, 0, kGreys - 1);
  int gr, gg, gb;
  gif_palette_color(kCubeColors + grey, gr, gg, gb);
  const long grey_err = (r - gr) * (r - gr) + (g - gg) * (g - gg) + (b - gb) * (b - gb);
  return grey_err < cube_err ? kCubeColors + grey : cube;
}

GifWriter::GifWriter(const std::string& path, int width, int height, int delay_cs, bool loop)
    : path_(path), width_(width), height_(height), delay_cs_(delay_cs) {
  int err = 0;
  GifFileType* g = EGifOpenFileName(path.c_str(), false, &err);
  if (!g)
    throw AnimationError(fmt::format("{}: cannot write the GIF ({})", path, GifErrorString(err)));
  gif_ = g;
  EGifSetGifVersion(g, true);  // GIF89a: delays and looping
  ColorMapObject* map = GifMakeMapObject(256, nullptr);
  for (int i = 0; i < 256; ++i) {
    int r, gg, b;
    gif_palette_color(i, r, gg, b);
    map->Colors[i] = GifColorType{static_cast<GifByteType>(r), static_cast<GifByteType>(gg),
                                  static_cast<GifByteType>(b)};
  }
  const int ok = EGifPutScreenDesc(g, width, height, 8, 0, map);
  GifFreeMapObject(map);
  if (ok == GIF_ERROR)
    throw AnimationError(
        fmt::format("{}: GIF screen descriptor ({})", path, GifErrorString(g->Error)));
  if (loop) {
    // NETSCAPE2.0 application extension: loop count 0 = for ever.
    static const GifByteType app[] = {'N', 'E', 'T', 'S', 'C', 'A', 'P', 'E', '2', '.', '0'};
    static const GifByteType sub[] = {1, 0, 0};
    if (EGifPutExtensionLeader(g, APPLICATION_EXT_FUNC_CODE) == GIF_ERROR ||
        EGifPutExtensionBlock(g, sizeof app, app) == GIF_ERROR ||
        EGifPutExtensionBlock(g, sizeof sub, sub) == GIF_ERROR ||
        EGifPutExtensionTrailer(g) == GIF_ERROR)
      throw AnimationError(
          fmt::format("{}: GIF loop extension ({})", path, GifErrorString(g->Error)));
  }
}

GifWriter::~GifWriter() {
  try {
    close();
  } catch (...) {
  }
}

void GifWriter::add(cairo_surface_t* frame) {
  if (!gif_) throw AnimationError(fmt::format("{}: the GIF is closed", path_));
  if (cairo_image_surface_get_width(frame) != width_ ||
      cairo_image_surface_get_height(frame) != height_)
    throw AnimationError(fmt::format("{}: frame {} is {}x{}, the animation {}x{}", path_, frames_,
                                     cairo_image_surface_get_width(frame),
                                     cairo_image_surface_get_height(frame), width_, height_));
  GifFileType* g = gif(gif_);
  GraphicsControlBlock gcb{};
  gcb.DisposalMode = DISPOSE_DO_NOT;
  gcb.DelayTime = delay_cs_;
  gcb.TransparentColor = NO_TRANSPARENT_COLOR;
  GifByteType ext[4];
  const size_t n = EGifGCBToExtension(&gcb, ext);
  if (EGifPutExtension(g, GRAPHICS_EXT_FUNC_CODE, static_cast<int>(n), ext) == GIF_ERROR ||
      EGifPutImageDesc(g, 0, 0, width_, height_, false, nullptr) == GIF_ERROR)
    throw AnimationError(
        fmt::format("{}: GIF frame {} ({})", path_, frames_, GifErrorString(g->Error)));
  cairo_surface_flush(frame);
  const unsigned char* data = cairo_image_surface_get_data(frame);
  const int stride = cairo_image_surface_get_stride(frame);
  std::vector<GifPixelType> line(width_);
  for (int y = 0; y < height_; ++y) {
    const uint32_t* row = reinterpret_cast<const uint32_t*>(data + y * stride);
    for (int x = 0; x < width_; ++x) {
      // ARGB32, premultiplied; frames are opaque (white background) so alpha is 255.
      const uint32_t p = row[x];
      line[x] =
          static_cast<GifPixelType>(gif_palette_index((p >> 16) & 0xff, (p >> 8) & 0xff, p & 0xff));
    }
    if (EGifPutLine(g, line.data(), width_) == GIF_ERROR)
      throw AnimationError(
          fmt::format("{}: GIF frame {} ({})", path_, frames_, GifErrorString(g->Error)));
  }
  ++frames_;
}

void GifWriter::close() {
  if (!gif_) return;
  int err = 0;
  const int ok = EGifCloseFile(gif(gif_), &err);
  gif_ = nullptr;
  if (ok == GIF_ERROR)
    throw AnimationError(fmt::format("{}: closing the GIF ({})", path_, GifErrorString(err)));
}

std::optional<std::string> find_ffmpeg() {
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/bin:/bin";
  size_t start = 0;
  while (start <= dirs.size()) {
    size_t end = dirs.find(':', start);
    if (end == std::string::npos) end = dirs.size();
    std::string dir = dirs.substr(start, end - start);
    if (!dir.empty()) {
      std::string candidate = dir + "/ffmpeg";
      if (::access(candidate.c_str(), X_OK) == 0) return candidate;
    }
    start = end + 1;
  }
  return std::nullopt;
}

void encode_video(const std::string& frame_dir, const std::string& output, double fps) {
  auto ffmpeg = find_ffmpeg();
  if (!ffmpeg)
    throw AnimationError(fmt::format(
        "cannot write {}: ffmpeg is not installed (Debian: apt-get install ffmpeg); an animated "
        "GIF (.gif) needs no ffmpeg",
        output));
  const std::string ext = std::filesystem::path(output).extension().string();
  std::vector<std::string> args = {*ffmpeg,      "-y",
                                   "-loglevel",  "error",
                                   "-framerate", fmt::format("{}", fps),
                                   "-i",         frame_dir + "/frame_%05d.png"};
  if (ext == ".mp4") {
    // yuv420p needs even sizes; the pad keeps odd-sized frames encodable.
    for (const char* a : {"-c:v", "libx264", "-pix_fmt", "yuv420p", "-vf",
                          "pad=ceil(iw/2)*2:ceil(ih/2)*2:color=white"})
      args.push_back(a);
  } else if (ext == ".webm") {
    for (const char* a : {"-c:v", "libvpx-vp9", "-b:v", "0", "-crf", "32", "-pix_fmt", "yuv420p"})
      args.push_back(a);
  } else {
    throw AnimationError(
        fmt::format("cannot write {}: a video is .mp4 or .webm (or .gif, without ffmpeg)", output));
  }
  args.push_back(output);
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, ffmpeg->c_str(), nullptr, nullptr, argv.data(), environ) != 0)
    throw AnimationError(fmt::format("cannot run {}: {}", *ffmpeg, std::strerror(errno)));
  int status = 0;
  if (waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw AnimationError(fmt::format("ffmpeg failed writing {} (exit status {})", output,
                                     WIFEXITED(status) ? WEXITSTATUS(status) : -1));
}

}  // namespace hsri3d::picture
