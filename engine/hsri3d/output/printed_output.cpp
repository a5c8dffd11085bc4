#include "hsri3d/output/printed_output.h"

#include <algorithm>
#include <string>
#include <utility>

#include "hsri3d/output/number_format.h"
#include "hsri3d/output/reference_tables.h"

namespace hsri3d {

namespace {

const char* const kPart = "OUTPUT DATA";

// A column of a page: what it prints (shared with the reference tables), its field width and
// its heading on the last heading line.
struct PageColumn {
  Column column;
  int width = 0;
  std::string heading;
};

// A heading spanning `width` characters, centred (group headings such as "YAW" over DISP.,
// VEL., ACCEL.).
struct Span {
  std::string text;
  int width = 0;
};

std::string span_line(const std::vector<Span>& spans) {
  std::string s;
  for (const auto& sp : spans) s += center(sp.text, sp.width);
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

std::string column_line(const std::vector<PageColumn>& columns) {
  std::string s;
  for (const auto& c : columns) s += right_justify(c.heading, c.width);
  return s;
}

struct TablePage {
  std::vector<std::string> titles;    // lines under the page heading
  std::vector<std::string> headings;  // group heading lines above the column headings
  std::vector<PageColumn> columns;    // the time column first
};

// Every line starts in print position 2, as the page heading does (position 1 was the FORTRAN
// carriage control character).
void write_line(PageWriter& pages, const std::string& text) {
  std::string s = " " + text;
  while (!s.empty() && s.back() == ' ') s.pop_back();
  pages.out() << s << '\n';
}

void write_table_page(PageWriter& pages, const TablePage& page, const RunResult& run,
                      PointRange range) {
  pages.new_page(kPart);
  for (const auto& t : page.titles) write_line(pages, t);
  if (!page.titles.empty()) write_line(pages, "");
  for (const auto& h : page.headings) write_line(pages, h);
  write_line(pages, column_line(page.columns));
  for (std::size_t i = range.first; i <= range.last && i < run.points.size(); ++i) {
    const PrintPoint& p = run.points[i];
    std::string line;
    for (const auto& c : page.columns) append_right_justified(line, c.column.printed(p), c.width);
    write_line(pages, line);
  }
}

constexpr int kTimeWidth = 9;

PageColumn time_page_column(int width = kTimeWidth) { return {time_column(), width, "TIME"}; }

// Attaches widths and headings to shared column definitions, in order.
std::vector<PageColumn> with_headings(std::vector<Column> columns,
                                      const std::vector<std::string>& headings, int width) {
  std::vector<PageColumn> out{time_page_column()};
  for (std::size_t i = 0; i < columns.size(); ++i)
    out.push_back({std::move(columns[i]), width, i < headings.size() ? headings[i] : ""});
  return out;
}

// Table 10 page 1 / Table 11 page 1 column headings.
const std::vector<std::string> kLinearHeadings = {"X-DISP.", "X-VEL.", "X-ACCEL.",
                                                  "Y-DISP.", "Y-VEL.", "Y-ACCEL.",
                                                  "Z-DISP.", "Z-VEL.", "Z-ACCEL."};
const std::vector<std::string> kAngularHeadings = {"DISP.",  "VEL.",  "ACCEL.", "DISP.", "VEL.",
                                                   "ACCEL.", "DISP.", "VEL.",   "ACCEL."};
const char* const kGNote = "LINEAR ACCELERATIONS IN G-UNITS (1 G = 386.4 IN/SEC/SEC)";
constexpr int kKinematicsWidth = 12;

std::vector<std::string> angular_spans() {
  return {span_line({{"", kTimeWidth},
                     {"YAW", 3 * kKinematicsWidth},
                     {"PITCH", 3 * kKinematicsWidth},
                     {"ROLL", 3 * kKinematicsWidth}})};
}

// Table 10.
void write_vehicle_pages(PageWriter& pages, const RunResult& run, PointRange range) {
  write_table_page(pages,
                   {{"VEHICLE KINEMATICS", kGNote},
                    {},
                    with_headings(vehicle_linear_columns(), kLinearHeadings, kKinematicsWidth)},
                   run, range);
  write_table_page(pages,
                   {{"VEHICLE KINEMATICS"},
                    angular_spans(),
                    with_headings(vehicle_angular_columns(), kAngularHeadings, kKinematicsWidth)},
                   run, range);
}

// Table 11 (torso; head and legs alike).
void write_body_pages(PageWriter& pages, const RunResult& run, PointRange range, Segment s,
                      bool angles) {
  write_table_page(pages,
                   {{"BODY KINEMATICS", segment_name(s), kGNote},
                    {},
                    with_headings(segment_linear_columns(s), kLinearHeadings, kKinematicsWidth)},
                   run, range);
  if (!angles) return;
  write_table_page(pages,
                   {{"BODY KINEMATICS", segment_name(s)},
                    angular_spans(),
                    with_headings(segment_angular_columns(s), kAngularHeadings, kKinematicsWidth)},
                   run, range);
}

// Table 12 page 1: each column as wide as its heading and two blanks.
void write_belt_load_page(PageWriter& pages, const RunResult& run, PointRange range) {
  const std::vector<std::string> headings = {"LEFT SHOULDER",
                                             "RIGHT SHOULDER",
                                             "LEFT SEAT BELT",
                                             "RIGHT SEAT BELT",
                                             "SUM OF SHOULDER RESTRAINTS",
                                             "SUM OF SEAT BELTS"};
  std::vector<PageColumn> columns{time_page_column()};
  auto belts = belt_load_columns();
  for (std::size_t i = 0; i < belts.size(); ++i)
    columns.push_back({std::move(belts[i]), static_cast<int>(headings[i].size()) + 2, headings[i]});
  write_table_page(pages, {{"BELT LOADS"}, {}, std::move(columns)}, run, range);
}

constexpr int kNarrowWidth = 9;

// Table 12 page 2.
void write_belt_angle_page(PageWriter& pages, const RunResult& run, PointRange range) {
  std::vector<Span> spans{{"", kTimeWidth}};
  for (int b = 0; b < kBeltSegments; ++b) spans.push_back({belt_name(b), 3 * kNarrowWidth});
  write_table_page(
      pages,
      {{"BELT ANGLES"},
       {span_line(spans)},
       with_headings(belt_angle_columns(),
                     {"X", "Y", "Z", "X", "Y", "Z", "X", "Y", "Z", "X", "Y", "Z"}, kNarrowWidth)},
      run, range);
}

// Table 13 pages 1 and 2.
void write_joint_pages(PageWriter& pages, const RunResult& run, PointRange range) {
  const std::vector<std::string> ypr = {"YAW", "PITCH", "ROLL", "YAW", "PITCH", "ROLL",
                                        "YAW", "PITCH", "ROLL", "YAW", "PITCH", "ROLL"};
  const int group = 3 * kNarrowWidth;
  write_table_page(
      pages,
      {{"JOINT FORCES"},
       {span_line({{"", kTimeWidth},
                   {"MOMENTS DUE TO JOINT ELASTICITY", 2 * group},
                   {"MOMENTS DUE TO JOINT STOP", 2 * group}}),
        span_line(
            {{"", kTimeWidth}, {"NECK", group}, {"HIP", group}, {"NECK", group}, {"HIP", group}})},
       with_headings(joint_moment_columns(), ypr, kNarrowWidth)},
      run, range);
  write_table_page(pages,
                   {{},
                    {span_line({{"", kTimeWidth},
                                {"RELATIVE EULER ANGLES", 2 * group},
                                {"RELATIVE HIP POSITION", group}}),
                     span_line({{"", kTimeWidth}, {"HEAD", group}, {"LEGS", group}})},
                    with_headings(relative_angle_columns(),
                                  {"YAW", "PITCH", "ROLL", "YAW", "PITCH", "ROLL", "X", "Y", "Z"},
                                  kNarrowWidth)},
                   run, range);
}

std::string trimmed(const std::string& s) {
  const auto b = s.find_first_not_of(' ');
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(' ') - b + 1);
}

std::string ellipsoid_label(const Model& m, int number) {
  const Ellipsoid* e = m.ellipsoid(number);
  const std::string name = e ? trimmed(e->name) : "";
  return name.empty() ? "ELLIPSOID " + std::to_string(number) : name;
}

std::string contact_label(const Model& m, int number) {
  const ContactSurface* c = m.contact(number);
  const std::string name = c ? trimmed(c->name) : "";
  return name.empty() ? "CONTACT " + std::to_string(number) : name;
}

// Table 14: one interaction is FORCE, DEFLECTION VALUE and RATE, IMPACT X and Y; four of them
// and the time fill 131 print positions.
constexpr int kContactTimeWidth = 7;
constexpr int kForceWidth = 7;
constexpr int kContactFieldWidth = 6;
constexpr int kInteractionWidth = kForceWidth + 4 * kContactFieldWidth;

void write_contact_page(PageWriter& pages, const RunResult& run, PointRange range,
                        const std::vector<ReportedInteraction>& group) {
  std::vector<std::string> names;
  bool fits = true;
  for (const auto& i : group) {
    names.push_back(ellipsoid_label(run.model, i.ellipsoid) + " AT " +
                    contact_label(run.model, i.contact));
    fits = fits && static_cast<int>(names.back().size()) < kInteractionWidth;
  }
  std::vector<std::string> headings;
  if (fits) {
    std::vector<Span> spans{{"", kContactTimeWidth}};
    for (const auto& n : names) spans.push_back({n, kInteractionWidth});
    headings.push_back(span_line(spans));
  } else {
    // Names too long for one line: the ellipsoid on the first, the contact on the second.
    std::vector<Span> first{{"", kContactTimeWidth}}, second{{"", kContactTimeWidth}};
    for (const auto& i : group) {
      first.push_back({ellipsoid_label(run.model, i.ellipsoid) + " AT", kInteractionWidth});
      second.push_back({contact_label(run.model, i.contact), kInteractionWidth});
    }
    headings.push_back(span_line(first));
    headings.push_back(span_line(second));
  }
  std::vector<Span> kinds{{"", kContactTimeWidth}};
  std::vector<PageColumn> columns{time_page_column(kContactTimeWidth)};
  // FORCE stands on the line of DEFLECTION and IMPACT, as in the report.
  const char* const field_headings[5] = {"", "VALUE", "RATE", "X", "Y"};
  const int widths[5] = {kForceWidth, kContactFieldWidth, kContactFieldWidth, kContactFieldWidth,
                         kContactFieldWidth};
  for (const auto& i : group) {
    kinds.push_back({right_justify("FORCE", kForceWidth), kForceWidth});
    kinds.push_back({"DEFLECTION", 2 * kContactFieldWidth});
    kinds.push_back({"IMPACT", 2 * kContactFieldWidth});
    auto cols = interaction_columns(i.ellipsoid, i.contact, "");
    for (int f = 0; f < 5; ++f)
      columns.push_back({std::move(cols[f]), widths[f], field_headings[f]});
  }
  headings.push_back(span_line(kinds));
  write_table_page(pages, {{}, std::move(headings), std::move(columns)}, run, range);
}

// Table 15 page 1.
void write_energy_page(PageWriter& pages, const RunResult& run, PointRange range) {
  const int group = 4 * kNarrowWidth;
  write_table_page(
      pages,
      {{"BODY KINETIC ENERGY"},
       {span_line(
           {{"", kTimeWidth}, {"TRANSLATIONAL", group}, {"ROTATIONAL", group}, {"TOTAL", group}})},
       with_headings(kinetic_energy_columns(),
                     {"TORSO", "HEAD", "LEGS", "ALL", "TORSO", "HEAD", "LEGS", "ALL", "TORSO",
                      "HEAD", "LEGS", "ALL"},
                     kNarrowWidth)},
      run, range);
}

}  // namespace

std::vector<PointRange> page_sets(std::size_t points) {
  std::vector<PointRange> sets;
  if (points == 0) return sets;
  std::size_t first = 0;
  for (;;) {
    const std::size_t last = std::min(first + kPointsPerPageSet - 1, points - 1);
    sets.push_back({first, last});
    if (last == points - 1) break;
    first = last;  // the last point of a set is the first of the next, for continuity (4.2)
  }
  return sets;
}

std::vector<ReportedInteraction> reported_interactions(const RunResult& run) {
  std::vector<ReportedInteraction> out;
  for (std::size_t i = 0; i < run.points.size(); ++i) {
    std::vector<ReportedInteraction> fresh;
    for (const auto& s : run.points[i].interactions) {
      if (!s.producing_force || run.model.inhibition(s.ellipsoid, s.contact) > 0) continue;
      auto known = [&s](const ReportedInteraction& r) {
        return r.ellipsoid == s.ellipsoid && r.contact == s.contact;
      };
      if (std::any_of(out.begin(), out.end(), known) ||
          std::any_of(fresh.begin(), fresh.end(), known))
        continue;
      fresh.push_back({s.ellipsoid, s.contact, i});
    }
    std::sort(fresh.begin(), fresh.end(), [](const auto& a, const auto& b) {
      return std::pair(a.ellipsoid, a.contact) < std::pair(b.ellipsoid, b.contact);
    });
    for (const auto& r : fresh) {
      if (static_cast<int>(out.size()) == kMaxReportedInteractions) return out;
      out.push_back(r);
    }
  }
  return out;
}

void write_output_page_set(PageWriter& pages, const RunResult& run, PointRange range,
                           const std::vector<ReportedInteraction>& interactions) {
  // T card field 4: 1 leaves out the belt angle page, 2 also the vehicle pages, 3 also the body
  // angle pages.
  const int inhibition = run.model.switches.summary_inhibition;
  if (inhibition < 2) write_vehicle_pages(pages, run, range);
  for (int s = 0; s < kSegments; ++s)
    write_body_pages(pages, run, range, static_cast<Segment>(s), inhibition < 3);
  write_belt_load_page(pages, run, range);
  if (inhibition < 1) write_belt_angle_page(pages, run, range);
  write_joint_pages(pages, run, range);

  std::vector<ReportedInteraction> shown;
  for (const auto& i : interactions)
    if (i.first_point <= range.last) shown.push_back(i);
  for (std::size_t g = 0; g < shown.size(); g += kInteractionsPerPage) {
    const auto end = std::min(shown.size(), g + kInteractionsPerPage);
    write_contact_page(pages, run, range,
                       std::vector<ReportedInteraction>(shown.begin() + g, shown.begin() + end));
  }

  if (run.model.switches.energy) write_energy_page(pages, run, range);
}

void write_output_pages(PageWriter& pages, const RunResult& run) {
  const auto interactions = reported_interactions(run);
  for (const auto& range : page_sets(run.points.size()))
    write_output_page_set(pages, run, range, interactions);
}

}  // namespace hsri3d
