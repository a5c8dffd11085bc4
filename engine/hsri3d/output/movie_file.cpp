// The movie file of report Table 30 (see movie_file.h and docs/pictures.md).
#include "hsri3d/output/movie_file.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <istream>
#include <ostream>
#include <sstream>

namespace hsri3d {

namespace {

// Table 30: header fields are six columns wide, time-block fields ten.
constexpr int kHeaderWidth = 6;
constexpr int kBlockWidth = 10;
constexpr int kHeaderDecimals = 3;  // thousandths of an inch when they fit (8.375)
constexpr int kHeaderKeepDecimals = 2;
constexpr int kBlockDecimals = 6;  // up to micro-units in ten columns
constexpr int kBlockKeepDecimals = 4;

// A number right-justified in `width` columns with as many decimals (up to `decimals`) as fit.
// A blank column is left in front (readable by eye and by list-directed input) when at least
// `keep` decimals still fit beside it; E-format when no fixed form fits.
std::string fit_number(double v, int width, int decimals, const char* what) {
  if (!std::isfinite(v))
    throw MovieFileError(fmt::format("movie file: {} is not a finite number ({})", what, v));
  const int keep = width == kBlockWidth ? kBlockKeepDecimals : kHeaderKeepDecimals;
  for (int pass = 0; pass < 2; ++pass) {
    const int room = pass == 0 ? width - 1 : width;
    for (int d = decimals; d >= (pass == 0 ? keep : 0); --d) {
      double x = v;
      if (std::abs(x) < 0.5 * std::pow(10.0, -d)) x = 0.0;  // no "-0.00"
      std::string s = fmt::format("{:.{}f}", x, d);
      if (d == 0) s += '.';  // keep the decimal point: Fortran F input without one is scaled
      if (static_cast<int>(s.size()) <= room) return fmt::format("{:>{}}", s, width);
    }
  }
  for (int d = width - 7; d >= 1; --d) {
    std::string s = fmt::format("{:.{}E}", v, d);
    if (static_cast<int>(s.size()) <= width) return fmt::format("{:>{}}", s, width);
  }
  throw MovieFileError(
      fmt::format("movie file: {} = {} does not fit in {} columns", what, v, width));
}

void put3(std::string& line, const Vec3& v, const char* what) {
  for (int i = 0; i < 3; ++i) line += fit_number(v[i], kHeaderWidth, kHeaderDecimals, what);
}

// Yaw, pitch, roll -> the file's yaw, roll, pitch (Table 30 lines 4M+3, 4M+4).
void put_angles(std::string& line, const Vec3& ypr, const char* what) {
  line += fit_number(ypr[0], kBlockWidth, kBlockDecimals, what);
  line += fit_number(ypr[2], kBlockWidth, kBlockDecimals, what);
  line += fit_number(ypr[1], kBlockWidth, kBlockDecimals, what);
}

void put_block3(std::string& line, const Vec3& v, const char* what) {
  for (int i = 0; i < 3; ++i) line += fit_number(v[i], kBlockWidth, kBlockDecimals, what);
}

// The four corners of a contact surface's parallelogram at its first time point (vehicle
// components): Points 1, 2, 3 of the J card and the fourth, P2 + P3 - P1.
std::array<Vec3, 4> surface_corners(const ContactSurface& c) {
  const auto& k = c.keyframes.front().corners_v;
  return {k[0], k[1], k[2], Vec3(k[1] + k[2] - k[0])};
}

// Splits four corners into left and right pairs: the two of smaller y are left (y < 0 is left,
// the inertial/vehicle J axis points right). Ties keep the J-card order.
void split_left_right(std::array<Vec3, 4> c, std::array<Vec3, 2>& left,
                      std::array<Vec3, 2>& right) {
  std::stable_sort(c.begin(), c.end(), [](const Vec3& a, const Vec3& b) { return a.y() < b.y(); });
  left = {c[0], c[1]};
  right = {c[2], c[3]};
}

}  // namespace

MovieHeader movie_header(const Model& model) {
  MovieHeader h;
  for (int k = 0; k < 4; ++k) {
    const BeltSegment& b = model.belts[model_belt_index(k)];
    h.belt_switch[k] = b.used ? 0 : 1;
    if (b.defined) {
      h.belt_anchor_v[k] = b.anchor_v;
      h.belt_attachment_b[k] = b.attachment_b;
    }
  }
  // Seat back (K field 1): top = smaller z (K points down), of each side. Seat cushion (K field
  // 2): front = larger x; only its two front corners are in the file, the back ones being the
  // seat back's bottom corners (Table 34 points 26-29).
  if (const ContactSurface* back = model.contact(model.designations.seat_back);
      back && !back->keyframes.empty()) {
    std::array<Vec3, 2> left, right;
    split_left_right(surface_corners(*back), left, right);
    auto top_first = [](std::array<Vec3, 2>& p) {
      if (p[1].z() < p[0].z()) std::swap(p[0], p[1]);
    };
    top_first(left);
    top_first(right);
    h.seat_corners_v[static_cast<int>(SeatCorner::LeftTopBack)] = left[0];
    h.seat_corners_v[static_cast<int>(SeatCorner::LeftBottomBack)] = left[1];
    h.seat_corners_v[static_cast<int>(SeatCorner::RightBottomBack)] = right[1];
    h.seat_corners_v[static_cast<int>(SeatCorner::RightTopBack)] = right[0];
  }
  if (const ContactSurface* cushion = model.contact(model.designations.seat_cushion);
      cushion && !cushion->keyframes.empty()) {
    std::array<Vec3, 2> left, right;
    split_left_right(surface_corners(*cushion), left, right);
    auto front = [](const std::array<Vec3, 2>& p) { return p[1].x() > p[0].x() ? p[1] : p[0]; };
    h.seat_corners_v[static_cast<int>(SeatCorner::LeftFrontBottom)] = front(left);
    h.seat_corners_v[static_cast<int>(SeatCorner::RightFrontBottom)] = front(right);
  }
  const auto& torso = model.segments[static_cast<int>(Segment::Torso)];
  const auto& head = model.segments[static_cast<int>(Segment::Head)];
  const auto& legs = model.segments[static_cast<int>(Segment::Legs)];
  h.torso_to_neck = torso.upper_joint;
  h.neck_to_head = head.lower_joint;
  h.torso_to_hip = torso.lower_joint;
  h.hip_to_legs = legs.upper_joint;
  h.legs_to_extremity = legs.lower_joint;
  h.head_to_top = head.upper_joint;
  return h;
}

MovieFrame movie_frame(const PrintPoint& p) {
  MovieFrame f;
  f.time = p.time;
  const auto& torso = p.segments[static_cast<int>(Segment::Torso)];
  const auto& head = p.segments[static_cast<int>(Segment::Head)];
  const auto& legs = p.segments[static_cast<int>(Segment::Legs)];
  f.legs = legs.position;
  f.torso = torso.position;
  f.head = head.position;
  f.vehicle = Vec3(p.vehicle.displacement[0], p.vehicle.displacement[1], p.vehicle.displacement[2]);
  f.legs_angles = legs.angles;
  f.torso_angles = torso.angles;
  f.head_angles = head.angles;
  f.vehicle_angles =
      Vec3(p.vehicle.displacement[3], p.vehicle.displacement[4], p.vehicle.displacement[5]);
  return f;
}

std::string format_movie_header(const MovieHeader& h) {
  std::string out;
  // Line 1: switches (columns 1-4), shoulder belts (5-76): anchor, attachment, attachment, anchor.
  for (int k = 0; k < 4; ++k) {
    if (h.belt_switch[k] < 0 || h.belt_switch[k] > 9)
      throw MovieFileError(fmt::format("movie file: belt switch {} is {}, expected one digit",
                                       k + 1, h.belt_switch[k]));
    out += static_cast<char>('0' + h.belt_switch[k]);
  }
  put3(out, h.belt_anchor_v[0], "left shoulder anchor");
  put3(out, h.belt_attachment_b[0], "left shoulder attachment");
  put3(out, h.belt_attachment_b[1], "right shoulder attachment");
  put3(out, h.belt_anchor_v[1], "right shoulder anchor");
  out += '\n';
  // Line 2: right lap anchor, attachment; left lap attachment, anchor.
  put3(out, h.belt_anchor_v[2], "right lap anchor");
  put3(out, h.belt_attachment_b[2], "right lap attachment");
  put3(out, h.belt_attachment_b[3], "left lap attachment");
  put3(out, h.belt_anchor_v[3], "left lap anchor");
  out += '\n';
  // Lines 3-4: the six seat corners, then the distances.
  for (int c = 0; c < 4; ++c) put3(out, h.seat_corners_v[c], "seat corner");
  out += '\n';
  for (int c = 4; c < 6; ++c) put3(out, h.seat_corners_v[c], "seat corner");
  for (double d : {h.torso_to_neck, h.neck_to_head, h.torso_to_hip, h.hip_to_legs,
                   h.legs_to_extremity, h.head_to_top})
    out += fit_number(d, kHeaderWidth, kHeaderDecimals, "segment distance");
  out += '\n';
  return out;
}

std::string format_movie_frame(const MovieFrame& f) {
  std::string out;
  out += fit_number(f.time, kBlockWidth, kBlockDecimals, "time");
  put_block3(out, f.legs, "legs c.g.");
  put_block3(out, f.torso, "torso c.g.");
  out += '\n';
  put_block3(out, f.head, "head c.g.");
  put_block3(out, f.vehicle, "vehicle position");
  out += '\n';
  put_angles(out, f.legs_angles, "legs angle");
  put_angles(out, f.torso_angles, "torso angle");
  out += '\n';
  put_angles(out, f.head_angles, "head angle");
  put_angles(out, f.vehicle_angles, "vehicle angle");
  out += '\n';
  return out;
}

MovieFileWriter::MovieFileWriter(const std::string& path, const Model& model)
    : file_(std::make_unique<std::ofstream>(path + ".partial", std::ios::binary | std::ios::trunc)),
      out_(file_.get()),
      path_(path) {
  if (!*file_)
    throw MovieFileError(fmt::format("{}: cannot open the movie file for writing", partial_path()));
  *out_ << format_movie_header(movie_header(model));
  out_->flush();
}

MovieFileWriter::MovieFileWriter(std::ostream& out, const Model& model)
    : out_(&out), path_("movie file") {
  *out_ << format_movie_header(movie_header(model));
}

void MovieFileWriter::add(const PrintPoint& point) { add(movie_frame(point)); }

void MovieFileWriter::add(const MovieFrame& frame) {
  *out_ << format_movie_frame(frame);
  // Flushed per block so that a run that stops part-way leaves every block it reached.
  out_->flush();
  if (!*out_) throw MovieFileError(fmt::format("{}: write failed", path_));
  ++frames_;
}

void MovieFileWriter::finish() {
  if (!file_) return;
  file_->close();
  if (!*file_) throw MovieFileError(fmt::format("{}: write failed", partial_path()));
  file_.reset();
  std::error_code ec;
  std::filesystem::rename(partial_path(), path_, ec);
  if (ec)
    throw MovieFileError(
        fmt::format("cannot rename '{}' to '{}': {}", partial_path(), path_, ec.message()));
}

void write_movie_file(std::ostream& out, const MovieFile& movie) {
  out << format_movie_header(movie.header);
  for (const auto& f : movie.frames) out << format_movie_frame(f);
}

void write_movie_file(const std::string& path, const RunResult& result) {
  MovieFileWriter writer(path, result.model);
  for (const auto& p : result.points) writer.add(p);
  writer.finish();
}

// ---- Reading ------------------------------------------------------------------------------

std::optional<double> parse_fortran_number(std::string_view field) {
  std::string compact;
  for (char ch : field) {
    if (ch == ' ' || ch == '\t') continue;
    compact += (ch == 'D' || ch == 'd') ? 'E' : ch;
  }
  if (compact.empty()) return 0.0;
  char* end = nullptr;
  double v = std::strtod(compact.c_str(), &end);
  if (end != compact.c_str() + compact.size() || !std::isfinite(v)) return std::nullopt;
  // strtod reads "inf", "nan" and hexadecimal forms, which no Fortran field holds.
  if (compact.find_first_of("xXnN") != std::string::npos) return std::nullopt;
  return v;
}

namespace {

class LineReader {
 public:
  LineReader(const std::string& name, int number, std::string text)
      : name_(name), number_(number), text_(std::move(text)) {}

  // A Fortran F field in columns [first, first + width - 1] (1-based). Blanks are ignored
  // (Fortran BN), an all-blank field is zero, D exponents are read as E.
  double number(int first, int width, const char* what) const {
    std::string field = columns(first, width);
    std::optional<double> v = parse_fortran_number(field);
    if (!v)
      throw error(first, width, fmt::format("expected a number ({}), found '{}'", what, field));
    return *v;
  }
  Vec3 vec3(int first, int width, const char* what) const {
    return Vec3(number(first, width, what), number(first + width, width, what),
                number(first + 2 * width, width, what));
  }
  int digit(int column, const char* what) const {
    std::string field = columns(column, 1);
    if (field == " ") return 0;
    if (field[0] < '0' || field[0] > '9')
      throw error(column, 1, fmt::format("expected a digit ({}), found '{}'", what, field));
    return field[0] - '0';
  }
  // Nothing but blanks may follow the last field.
  void end(int last_column) const {
    if (static_cast<int>(text_.size()) > last_column &&
        text_.find_first_not_of(" \t", last_column) != std::string::npos)
      throw MovieFileError(fmt::format("{}: line {}: unexpected text after column {}: '{}'", name_,
                                       number_, last_column, text_.substr(last_column)));
  }
  MovieFileError error(int first, int width, const std::string& what) const {
    return MovieFileError(fmt::format("{}: line {}, columns {}-{}: {}", name_, number_, first,
                                      first + width - 1, what));
  }

 private:
  // A short line is padded with blanks, as Fortran reads it.
  std::string columns(int first, int width) const {
    std::string s;
    for (int c = first; c < first + width; ++c) {
      size_t i = static_cast<size_t>(c - 1);
      s += i < text_.size() ? text_[i] : ' ';
    }
    return s;
  }
  const std::string& name_;
  int number_;
  std::string text_;
};

}  // namespace

MovieFile read_movie_file(std::istream& in, const std::string& name) {
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(std::move(line));
  }
  // Blank lines at the end of the file are not a block.
  while (!lines.empty() && lines.back().find_first_not_of(" \t") == std::string::npos)
    lines.pop_back();
  if (lines.size() < 4)
    throw MovieFileError(fmt::format(
        "{}: not a movie file: {} line(s), expected the four-line header of report Table 30", name,
        lines.size()));
  if ((lines.size() - 4) % 4 != 0)
    throw MovieFileError(fmt::format(
        "{}: line {}: the last time block is incomplete ({} of its 4 lines; Table 30 lines "
        "4M+1 to 4M+4)",
        name, lines.size(), (lines.size() - 4) % 4));
  auto line = [&](size_t i) { return LineReader(name, static_cast<int>(i + 1), lines[i]); };

  MovieFile movie;
  MovieHeader& h = movie.header;
  {
    LineReader l = line(0);
    for (int k = 0; k < 4; ++k) h.belt_switch[k] = l.digit(k + 1, "belt switch");
    h.belt_anchor_v[0] = l.vec3(5, kHeaderWidth, "left shoulder anchor");
    h.belt_attachment_b[0] = l.vec3(23, kHeaderWidth, "left shoulder attachment");
    h.belt_attachment_b[1] = l.vec3(41, kHeaderWidth, "right shoulder attachment");
    h.belt_anchor_v[1] = l.vec3(59, kHeaderWidth, "right shoulder anchor");
    l.end(76);
  }
  {
    LineReader l = line(1);
    h.belt_anchor_v[2] = l.vec3(1, kHeaderWidth, "right lap anchor");
    h.belt_attachment_b[2] = l.vec3(19, kHeaderWidth, "right lap attachment");
    h.belt_attachment_b[3] = l.vec3(37, kHeaderWidth, "left lap attachment");
    h.belt_anchor_v[3] = l.vec3(55, kHeaderWidth, "left lap anchor");
    l.end(72);
  }
  {
    LineReader l = line(2);
    for (int c = 0; c < 4; ++c)
      h.seat_corners_v[c] = l.vec3(1 + 18 * c, kHeaderWidth, "seat corner");
    l.end(72);
  }
  {
    LineReader l = line(3);
    for (int c = 4; c < 6; ++c)
      h.seat_corners_v[c] = l.vec3(1 + 18 * (c - 4), kHeaderWidth, "seat corner");
    h.torso_to_neck = l.number(37, kHeaderWidth, "torso c.g. to neck");
    h.neck_to_head = l.number(43, kHeaderWidth, "neck to head c.g.");
    h.torso_to_hip = l.number(49, kHeaderWidth, "torso c.g. to hip");
    h.hip_to_legs = l.number(55, kHeaderWidth, "hip to legs c.g.");
    h.legs_to_extremity = l.number(61, kHeaderWidth, "legs c.g. to extremity");
    h.head_to_top = l.number(67, kHeaderWidth, "head c.g. to top of head");
    l.end(72);
  }
  // File order yaw, roll, pitch -> yaw, pitch, roll.
  auto angles = [](const LineReader& l, int first, const char* what) {
    Vec3 yrp = l.vec3(first, kBlockWidth, what);
    return Vec3(yrp[0], yrp[2], yrp[1]);
  };
  for (size_t i = 4; i < lines.size(); i += 4) {
    MovieFrame f;
    LineReader l1 = line(i), l2 = line(i + 1), l3 = line(i + 2), l4 = line(i + 3);
    f.time = l1.number(1, kBlockWidth, "time");
    f.legs = l1.vec3(11, kBlockWidth, "legs c.g.");
    f.torso = l1.vec3(41, kBlockWidth, "torso c.g.");
    l1.end(70);
    f.head = l2.vec3(1, kBlockWidth, "head c.g.");
    f.vehicle = l2.vec3(31, kBlockWidth, "vehicle position");
    l2.end(60);
    f.legs_angles = angles(l3, 1, "legs angles");
    f.torso_angles = angles(l3, 31, "torso angles");
    l3.end(60);
    f.head_angles = angles(l4, 1, "head angles");
    f.vehicle_angles = angles(l4, 31, "vehicle angles");
    l4.end(60);
    if (!movie.frames.empty() && f.time < movie.frames.back().time)
      throw l1.error(1, kBlockWidth,
                     fmt::format("time {} is earlier than the block before it ({})", f.time,
                                 movie.frames.back().time));
    movie.frames.push_back(f);
  }
  return movie;
}

MovieFile read_movie_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw MovieFileError(fmt::format("{}: cannot open the movie file", path));
  return read_movie_file(in, path);
}

}  // namespace hsri3d
