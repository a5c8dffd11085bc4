#pragma once
// The movie file of report Table 30: written by the simulator on logical unit 1 when R card field 6
// is 1 or 3, read by the pictorial output program (3DP, report part 5). A header block of four
// lines (belts, seat corners, segment distances), then four lines per print time (positions and
// Euler angles, inertial). Fixed columns as Table 30 gives them; docs/pictures.md has the choices
// where the table is unclear (number formats, which seat corner is which, belt switch order).
//
// Units: inches and radians, seconds for the time (the file is in internal units, as Table 30).

#include <array>
#include <fstream>
#include <functional>
#include <iosfwd>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "hsri3d/model/model.h"
#include "hsri3d/simulation/time_history.h"

namespace hsri3d {

// Belts in the order of Table 30 and of the GUY points 17-24 (Table 34). Note that the Model's
// belt index order is different (0 left shoulder, 1 right shoulder, 2 left lap, 3 right lap).
enum class MovieBelt : int { LeftShoulder = 0, RightShoulder = 1, RightLap = 2, LeftLap = 3 };
// Model::belts index of a Table 30 belt.
inline int model_belt_index(int movie_belt) {
  static constexpr int map[4] = {0, 1, 3, 2};
  return map[movie_belt];
}

// Seat corners in the order of Table 30 lines 3-4 and GUY points 25-30 (Table 34).
enum class SeatCorner : int {
  LeftTopBack = 0,       // GUY 25
  LeftBottomBack = 1,    // GUY 26
  LeftFrontBottom = 2,   // GUY 27 (front edge of the cushion)
  RightFrontBottom = 3,  // GUY 28
  RightBottomBack = 4,   // GUY 29
  RightTopBack = 5,      // GUY 30
};

// Eigen vectors are not zeroed by std::array's value-initialization ({}): this is.
template <size_t N>
std::array<Vec3, N> zero_vectors() {
  std::array<Vec3, N> a;
  a.fill(Vec3::Zero());
  return a;
}

// Header block (Table 30 lines 1-4).
struct MovieHeader {
  std::array<int, 4> belt_switch{1, 1, 1, 1};  // 0 = attached (belt in use), Table 30 order
  std::array<Vec3, 4> belt_anchor_v = zero_vectors<4>();      // vehicle components, in
  std::array<Vec3, 4> belt_attachment_b = zero_vectors<4>();  // torso components, in
  std::array<Vec3, 6> seat_corners_v = zero_vectors<6>();     // vehicle, in (SeatCorner order)
  double torso_to_neck = 0.0;                                 // rho1, in
  double neck_to_head = 0.0;                                  // rho2, in
  double torso_to_hip = 0.0;                                  // rho3, in
  double hip_to_legs = 0.0;                                   // rho4, in
  double legs_to_extremity = 0.0;                             // legs A field 6, in
  double head_to_top = 0.0;                                   // head A field 7, in
};

// One time block (Table 30 lines 4M+1 .. 4M+4). Angles are stored yaw, pitch, roll (the
// project's order); the file writes them yaw, ROLL, pitch as Table 30 does.
struct MovieFrame {
  double time = 0.0;                   // s
  Vec3 legs = Vec3::Zero();            // c.g., inertial, in
  Vec3 torso = Vec3::Zero();           // c.g., inertial, in
  Vec3 head = Vec3::Zero();            // c.g., inertial, in
  Vec3 vehicle = Vec3::Zero();         // origin of the vehicle system, inertial, in
  Vec3 legs_angles = Vec3::Zero();     // yaw, pitch, roll, inertial, rad
  Vec3 torso_angles = Vec3::Zero();    // rad
  Vec3 head_angles = Vec3::Zero();     // rad
  Vec3 vehicle_angles = Vec3::Zero();  // rad
};

struct MovieFile {
  MovieHeader header;
  std::vector<MovieFrame> frames;
};

// A malformed movie file: the message names the file, line and columns.
class MovieFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A Fortran F/E input field as the 1971 programs read it: blanks ignored (BN), an all-blank field
// is zero, D exponents read as E ("-0.4011E 02" is -40.11). No value when it is not a number.
std::optional<double> parse_fortran_number(std::string_view field);

// The header a Model gives: belts of the L/M cards, seat corners of the K-card seat back and seat
// cushion contacts at their first time point, distances of the A cards.
MovieHeader movie_header(const Model& model);
// The time block of one print point.
MovieFrame movie_frame(const PrintPoint& point);

// Text of the header block (four lines, each ended by '\n') and of one time block.
std::string format_movie_header(const MovieHeader& header);
std::string format_movie_frame(const MovieFrame& frame);

// Writes a movie file as the run goes: the header at construction, one block per print point.
// Use as RunOptions::on_print_point:  options.on_print_point = [&](auto& p) { writer.add(p); };
// Written as the run goes, one block per print point, flushed, so that a run that stops
// part-way keeps every block it reached. A file written to a path grows under
// "<path>.partial" and becomes "<path>" at finish(), so a run killed part-way never leaves a
// truncated movie file under the real name (nor replaces an older good one).
class MovieFileWriter {
 public:
  MovieFileWriter(const std::string& path, const Model& model);  // throws MovieFileError
  explicit MovieFileWriter(std::ostream& out, const Model& model);
  // Closes the file and renames "<path>.partial" to "<path>" (no-op for a stream). Throws
  // MovieFileError.
  void finish();
  std::string partial_path() const { return path_ + ".partial"; }
  void add(const PrintPoint& point);
  void add(const MovieFrame& frame);
  // Callable form for RunOptions::on_print_point.
  std::function<void(const PrintPoint&)> callback() {
    return [this](const PrintPoint& p) { add(p); };
  }
  int frames_written() const { return frames_; }

 private:
  std::unique_ptr<std::ofstream> file_;
  std::ostream* out_;
  std::string path_;
  int frames_ = 0;
};

void write_movie_file(const std::string& path, const RunResult& result);
void write_movie_file(std::ostream& out, const MovieFile& movie);
// Reads a movie file; throws MovieFileError naming file, line and columns on malformed input.
MovieFile read_movie_file(const std::string& path);
MovieFile read_movie_file(std::istream& in, const std::string& name);

}  // namespace hsri3d
