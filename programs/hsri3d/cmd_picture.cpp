// hsri3d picture MOVIEFILE: the pictorial output program 3DP (report part 5). Reads a movie file
// (Table 30), takes the camera from the report's prompts (--prompt), the PEEK and picture
// boundary files (Tables 31-32), or options, and draws the stick figure (Tables 34-35) as SVG or
// PNG frames, an animated GIF, or MP4/WebM through ffmpeg. With --deck, the contact ellipsoids
// and surfaces of the deck are drawn too (docs/pictures.md).
#include <iostream>
#include <memory>
#include <sstream>

#include "command.h"
#include "hsri3d/deck/deck.h"
#include "hsri3d/output/movie_file.h"
#include "hsri3d/picture/animation.h"
#include "hsri3d/picture/picture_run.h"
#include "hsri3d/scenario/scenario.h"

namespace hsri3d::cli {
namespace {

using namespace hsri3d::picture;

struct PictureArgs {
  std::string movie;
  bool prompt = false;
  bool relative = false;
  std::vector<double> poi{22.0, 0.0, 16.0};
  std::vector<double> vantage{22.0, 200.0, 16.0};
  double focal = -1.0;
  std::vector<double> bounds{-35.0, 35.0, -35.0, 35.0};
  std::string peek_file, boundary_file;
  double omega = 3.0;
  double begin = 0.0, increment = 0.0, final = 1e30;
  std::string svg, png, gif, video;
  double fps = 10.0;
  int size = 720;
  bool print = false;
  bool no_label = false;
  std::string deck;
  int deck_number = 1;
};

PictureSettings settings_from_options(const PictureArgs& a, bool relative_given) {
  PictureSettings s;
  s.omega = a.omega;
  s.begin = a.begin;
  s.increment = a.increment;
  s.final = a.final;
  // Without a PEEK file the default camera is relative to the vehicle (it follows the sled).
  const bool relative = relative_given ? a.relative : a.peek_file.empty();
  s.cameras.frame = relative ? CameraFrame::Relative : CameraFrame::Inertial;
  if (!a.peek_file.empty()) {
    s.cameras.entries = read_peek_file(a.peek_file);
  } else {
    CameraEntry e;
    e.point_of_interest = Vec3(a.poi[0], a.poi[1], a.poi[2]);
    e.vantage_point = Vec3(a.vantage[0], a.vantage[1], a.vantage[2]);
    e.focal_length = a.focal;
    s.cameras.entries.push_back(e);
  }
  std::vector<PictureBounds> b;
  if (!a.boundary_file.empty())
    b = read_boundary_file(a.boundary_file);
  else
    b.push_back({a.bounds[0], a.bounds[1], a.bounds[2], a.bounds[3]});
  apply_boundaries(s.cameras.entries, b);
  for (const auto& e : s.cameras.entries) (void)camera_from_entry(e);  // refuse bad cameras now
  return s;
}

void run(const PictureArgs& a, bool relative_given) {
  MovieFile movie;
  try {
    movie = read_movie_file(a.movie);
  } catch (const MovieFileError& e) {
    fail(e.what(), kExitBadInput);
  }
  PictureSettings settings;
  try {
    if (a.prompt) {
      PromptFiles files;
      if (!a.peek_file.empty()) files.peek_file = a.peek_file;
      if (!a.boundary_file.empty()) files.boundary_file = a.boundary_file;
      settings = ask_settings(std::cin, std::cout, files);
    } else {
      settings = settings_from_options(a, relative_given);
    }
  } catch (const std::exception& e) {
    fail(e.what(), kExitBadInput);
  }
  std::vector<FrameScene> scenes;
  for (const auto& f : movie.frames)
    scenes.push_back(scene_from_movie(movie.header, f, settings.omega));
  if (!a.deck.empty()) {
    DeckSet set;
    try {
      set = read_model_file(a.deck);
    } catch (const DeckError& e) {
      for (const auto& d : e.diagnostics()) std::cerr << d.text() << '\n';
      fail(a.deck + ": the deck has errors", kExitBadInput);
    }
    if (a.deck_number < 1 || a.deck_number > static_cast<int>(set.decks.size()))
      fail(a.deck + ": no deck number " + std::to_string(a.deck_number), kExitBadInput);
    for (size_t i = 0; i < scenes.size(); ++i)
      add_extras(scenes[i], set.decks[a.deck_number - 1], movie.frames[i]);
  }
  FrameStyle style;
  style.pixels = a.size;
  style.time_label = !a.no_label;
  PictureOutputs out;
  out.fps = a.fps;
  if (!a.svg.empty()) out.svg_dir = a.svg;
  if (!a.png.empty()) out.png_dir = a.png;
  if (!a.gif.empty()) out.gif = a.gif;
  if (!a.video.empty()) out.video = a.video;
  // IAC (Table 36) when nothing was asked for on the command line: 0 prints the thirty points,
  // bit 1 (CRT) PNG frames, bit 2 (movie) a GIF, bits 4 and 8 (plotters) SVG frames.
  const bool any = out.svg_dir || out.png_dir || out.gif || out.video;
  if (!any && a.prompt && settings.iac != 0) {
    const std::string stem = a.movie;
    if (settings.iac & 1) out.png_dir = stem + "-png";
    if (settings.iac & 2) out.gif = stem + ".gif";
    if (settings.iac & 12) out.svg_dir = stem + "-svg";
  }
  if (a.print || (!any && !(a.prompt && settings.iac != 0))) out.printout = &std::cout;
  try {
    const int n = make_pictures(scenes, settings, style, out);
    std::cerr << a.movie << ": " << n << " frame(s)";
    if (out.svg_dir) std::cerr << ", SVG in " << *out.svg_dir;
    if (out.png_dir) std::cerr << ", PNG in " << *out.png_dir;
    if (out.gif) std::cerr << ", GIF " << *out.gif;
    if (out.video) std::cerr << ", video " << *out.video;
    std::cerr << '\n';
  } catch (const std::exception& e) {
    fail(e.what(), kExitBadInput);
  }
}

const RegisterCommand reg(
    "picture", "Stick-figure pictures and movies of a run's movie file (3DP, report part 5)",
    [](CLI::App* sub) {
      auto a = std::make_shared<PictureArgs>();
      sub->add_option("movie", a->movie, "Movie file (report Table 30; R card field 6 = 1 or 3)")
          ->required()
          ->check(CLI::ExistingFile);
      sub->add_flag("--prompt", a->prompt,
                    "Ask the report's questions on stdin ('0 FOR INERTIAL, 1 FOR RELATIVE', ...)");
      auto* rel = sub->add_flag("--relative,!--inertial", a->relative,
                                "Camera coordinates relative to the vehicle (default without "
                                "--peek-file) or inertial");
      sub->add_option("--poi", a->poi, "Point of interest x,y,z (in; simulator axes)")
          ->expected(3)
          ->delimiter(',');
      sub->add_option("--vantage", a->vantage,
                      "Vantage point x,y,z (in; default: 200 in to the right)")
          ->expected(3)
          ->delimiter(',');
      sub->add_option("--focal", a->focal, "Focal length (in); negative = orthographic (default)");
      sub->add_option("--bounds", a->bounds,
                      "Picture boundaries xmin,xmax,ymin,ymax (viewing plane, in)")
          ->expected(4)
          ->delimiter(',');
      sub->add_option("--peek-file", a->peek_file, "PEEK file (Table 31): a moving camera")
          ->check(CLI::ExistingFile);
      sub->add_option("--boundary-file", a->boundary_file, "Picture boundary file (Table 32)")
          ->check(CLI::ExistingFile);
      sub->add_option("--omega", a->omega, "Cross-bar length OMEGA (in, default 3)")
          ->check(CLI::PositiveNumber);
      sub->add_option("--begin", a->begin, "Beginning time (s)");
      sub->add_option("--increment", a->increment, "Time increment (s; 0 = every block)")
          ->check(CLI::NonNegativeNumber);
      sub->add_option("--final", a->final, "Final time (s)");
      sub->add_option("--svg", a->svg, "Folder for SVG frames");
      sub->add_option("--png", a->png, "Folder for PNG frames");
      sub->add_option("--gif", a->gif, "Animated GIF file");
      sub->add_option("--video", a->video, "MP4 or WebM file (needs ffmpeg)");
      sub->add_option("--fps", a->fps, "Animation frames per second (default 10)")
          ->check(CLI::PositiveNumber);
      sub->add_option("--size", a->size, "Picture square in pixels (default 720)")
          ->check(CLI::Range(64, 8192));
      sub->add_flag("--print", a->print, "Print the thirty points of each frame (IAC = 0 output)");
      sub->add_flag("--no-label", a->no_label, "No time label on the frames");
      sub->add_option("--deck", a->deck,
                      "The run's deck or scenario: draw its contact ellipsoids and surfaces")
          ->check(CLI::ExistingFile);
      sub->add_option("--deck-number", a->deck_number, "Which deck of the file (default 1)");
      sub->callback([a, rel] { run(*a, rel->count() > 0); });
    });

}  // namespace
}  // namespace hsri3d::cli
