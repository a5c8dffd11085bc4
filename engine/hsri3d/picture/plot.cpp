// Time-history charts through cairo (report Figures 20-39).
#include "hsri3d/picture/plot.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "hsri3d/optional/cairo_library.h"
#include "hsri3d/output/channels.h"
#include "hsri3d/output/csv_cells.h"
#include "hsri3d/output/movie_file.h"
#include "hsri3d/output/reference_tables.h"

namespace hsri3d::picture {

namespace {

std::string slug(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (std::isalnum(static_cast<unsigned char>(c)))
      out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    else if (!out.empty() && out.back() != '-')
      out += '-';
  }
  while (!out.empty() && out.back() == '-') out.pop_back();
  return out;
}

std::string upper(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

// What a unit measures, for chart titles.
std::string quantity_of(const std::string& unit) {
  static const std::map<std::string, std::string> names = {
      {"in", "displacement"}, {"in/s", "velocity"},          {"g", "acceleration"},
      {"deg", "angle"},       {"deg/s", "angular velocity"}, {"deg/s^2", "angular acceleration"},
      {"lb", "force"},        {"in-lb", "moment"},           {"rad/s^2", "angular acceleration"},
      {"in lb", "energy"}};
  auto it = names.find(unit);
  return it == names.end() ? unit : it->second;
}

}  // namespace

std::vector<Chart> run_charts(const RunResult& run) {
  const auto channels = channels::run_channels(run);
  std::vector<Chart> charts;
  std::map<std::string, size_t> index;
  std::vector<double> t;
  for (const auto& p : run.points) t.push_back(p.time);
  static const char* kContactQuantity[6] = {"",         "force",   "deflection", "deflection rate",
                                            "impact X", "impact Y"};
  for (const auto& c : channels) {
    std::string key = c.group + "|" + c.unit;
    std::string title = c.group + " " + quantity_of(c.unit);
    if (c.kind == channels::Kind::Contact) {
      key += fmt::format("|{}", static_cast<int>(c.quantity));
      title = std::string("Contact ") + kContactQuantity[static_cast<int>(c.quantity)];
    }
    if (c.group == "Hip Position") title = "Hip position";
    auto it = index.find(key);
    if (it == index.end()) {
      Chart ch;
      ch.group = c.group;
      ch.unit = c.unit;
      ch.title = upper(title);
      ch.id = slug(c.group + " " + c.unit +
                   (c.kind == channels::Kind::Contact
                        ? std::string(" ") + kContactQuantity[static_cast<int>(c.quantity)]
                        : std::string()));
      ch.run_title = run.model.title;
      it = index.emplace(key, charts.size()).first;
      charts.push_back(ch);
    }
    Series s;
    s.name = c.kind == channels::Kind::Contact
                 ? fmt::format("contact {} / ellipsoid {}", c.contact, c.ellipsoid)
                 : c.name;
    s.t = t;
    for (const auto& p : run.points) s.v.push_back(channels::channel_value(c, p, run.model));
    charts[it->second].series.push_back(std::move(s));
  }
  return charts;
}

int CsvTable::column(const std::string& n) const {
  for (size_t i = 0; i < header.size(); ++i)
    if (header[i] == n) return static_cast<int>(i);
  return -1;
}

CsvTable read_reference_csv(const std::string& path) {
  CsvCells cells;
  try {
    cells = read_csv_cells(path);
  } catch (const std::runtime_error& e) {
    throw PlotError(e.what());
  }
  CsvTable t;
  t.name = std::filesystem::path(path).stem().string();
  t.header = cells.header;
  for (size_t r = 0; r < cells.rows.size(); ++r) {
    std::vector<double> row;
    for (size_t i = 0; i < cells.rows[r].size(); ++i) {
      auto v = parse_fortran_number(cells.rows[r][i]);
      if (!v)
        throw PlotError(fmt::format("{}: line {}, column {} ({}): '{}' is not a number", path,
                                    cells.lines[r], i + 1, t.header[i], cells.rows[r][i]));
      row.push_back(*v);
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

std::vector<Chart> reference_charts(const RunResult& run, const std::string& dir) {
  std::vector<Chart> charts;
  for (const ReferenceTable& table : reference_tables()) {
    const std::string path = dir + "/" + table.name + ".csv";
    if (!std::filesystem::exists(path)) continue;
    const CsvTable csv = read_reference_csv(path);
    const int tcol = csv.column("time");
    if (tcol < 0) throw PlotError(fmt::format("{}: no 'time' column", path));
    for (const Column& col : table.columns) {
      const int c = csv.column(col.name);
      if (c < 0 || col.name == "time") continue;
      Chart ch;
      ch.group = table.name;
      ch.id = slug("reference " + table.name + " " + col.name);
      ch.title = upper(table.name + ": " + col.name);
      ch.unit = col.unit;
      ch.run_title = run.model.title;
      Series computed{"this run", {}, {}, false};
      for (const auto& p : run.points) {
        computed.t.push_back(p.time);
        computed.v.push_back(col.value(p));
      }
      Series ref{"report (printed)", {}, {}, true};
      for (const auto& row : csv.rows) {
        ref.t.push_back(row[tcol]);
        ref.v.push_back(row[c]);
      }
      ch.series = {computed, ref};
      charts.push_back(std::move(ch));
    }
  }
  return charts;
}

std::vector<double> nice_ticks(double lo, double hi, int count) {
  if (!(hi > lo)) {
    const double pad = std::max(1.0, std::abs(lo) * 0.1);
    lo -= pad;
    hi += pad;
  }
  const double raw = (hi - lo) / std::max(1, count - 1);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * mag >= raw) {
      step = m * mag;
      break;
    }
  // Multiples of the step (not a running sum, which drifts), cleaned to the step's digits.
  std::vector<double> ticks;
  const double digits = std::pow(10.0, std::max(0.0, -std::floor(std::log10(step)) + 2));
  for (long k = static_cast<long>(std::floor(lo / step + 1e-9));
       k <= static_cast<long>(std::ceil(hi / step - 1e-9)); ++k)
    ticks.push_back(std::round(k * step * digits) / digits);
  return ticks;
}

namespace {

struct Rgb {
  double r, g, b;
};
const Rgb kColors[] = {{0.12, 0.35, 0.75}, {0.85, 0.33, 0.05}, {0.10, 0.55, 0.25},
                       {0.60, 0.15, 0.65}, {0.75, 0.10, 0.15}, {0.30, 0.30, 0.30},
                       {0.05, 0.60, 0.65}, {0.65, 0.55, 0.05}};

void draw_chart(cairo_t* cr, const Chart& ch, int w, int h) {
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  const double left = 80, right = 20, top = 58, bottom = 70;
  const double pw = w - left - right, ph = h - top - bottom;
  double t0 = 1e300, t1 = -1e300, v0 = 1e300, v1 = -1e300;
  for (const auto& s : ch.series)
    for (size_t i = 0; i < s.t.size() && i < s.v.size(); ++i) {
      if (!std::isfinite(s.v[i])) continue;
      t0 = std::min(t0, s.t[i]);
      t1 = std::max(t1, s.t[i]);
      v0 = std::min(v0, s.v[i]);
      v1 = std::max(v1, s.v[i]);
    }
  if (t0 > t1) t0 = 0, t1 = 1, v0 = -1, v1 = 1;
  const auto tt = nice_ticks(t0, t1, 6);
  const auto vt = nice_ticks(v0, v1, 6);
  const double ta = tt.front(), tb = tt.back(), va = vt.front(), vb = vt.back();
  auto X = [&](double t) { return left + (t - ta) / (tb - ta) * pw; };
  auto Y = [&](double v) { return top + ph - (v - va) / (vb - va) * ph; };

  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
  cairo_set_font_size(cr, 14);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_move_to(cr, left, 22);
  cairo_show_text(cr, ch.title.c_str());
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, 11);
  cairo_move_to(cr, left, 40);
  cairo_show_text(cr, ch.run_title.c_str());

  // Grid and ticks.
  cairo_set_line_width(cr, 0.5);
  cairo_set_font_size(cr, 10);
  cairo_text_extents_t ext;
  for (double t : tt) {
    cairo_set_source_rgb(cr, 0.85, 0.85, 0.85);
    cairo_move_to(cr, X(t), top);
    cairo_line_to(cr, X(t), top + ph);
    cairo_stroke(cr);
    const std::string label = fmt::format("{:g}", t);
    cairo_text_extents(cr, label.c_str(), &ext);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_move_to(cr, X(t) - ext.width / 2, top + ph + 15);
    cairo_show_text(cr, label.c_str());
  }
  for (double v : vt) {
    cairo_set_source_rgb(cr, 0.85, 0.85, 0.85);
    cairo_move_to(cr, left, Y(v));
    cairo_line_to(cr, left + pw, Y(v));
    cairo_stroke(cr);
    const std::string label = fmt::format("{:g}", v);
    cairo_text_extents(cr, label.c_str(), &ext);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_move_to(cr, left - ext.width - 6, Y(v) + 3.5);
    cairo_show_text(cr, label.c_str());
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, left, top, pw, ph);
  cairo_stroke(cr);
  cairo_set_font_size(cr, 11);
  const std::string xlabel = "TIME (s)";
  cairo_text_extents(cr, xlabel.c_str(), &ext);
  cairo_move_to(cr, left + pw / 2 - ext.width / 2, top + ph + 32);
  cairo_show_text(cr, xlabel.c_str());
  const std::string ylabel = upper(quantity_of(ch.unit)) + " (" + ch.unit + ")";
  cairo_text_extents(cr, ylabel.c_str(), &ext);
  cairo_save(cr);
  cairo_move_to(cr, 18, top + ph / 2 + ext.width / 2);
  cairo_rotate(cr, -kPi / 2);
  cairo_show_text(cr, ylabel.c_str());
  cairo_restore(cr);

  // Curves, clipped to the plot area.
  cairo_save(cr);
  cairo_rectangle(cr, left, top, pw, ph);
  cairo_clip(cr);
  for (size_t k = 0; k < ch.series.size(); ++k) {
    const auto& s = ch.series[k];
    const Rgb c = s.reference ? Rgb{0, 0, 0} : kColors[k % std::size(kColors)];
    cairo_set_source_rgb(cr, c.r, c.g, c.b);
    cairo_set_line_width(cr, s.reference ? 1.0 : 1.6);
    if (s.reference) {
      const double dash[] = {4.0, 3.0};
      cairo_set_dash(cr, dash, 2, 0);
    } else {
      cairo_set_dash(cr, nullptr, 0, 0);
    }
    bool pen = false;
    for (size_t i = 0; i < s.t.size() && i < s.v.size(); ++i) {
      if (!std::isfinite(s.v[i])) {
        pen = false;
        continue;
      }
      if (pen)
        cairo_line_to(cr, X(s.t[i]), Y(s.v[i]));
      else
        cairo_move_to(cr, X(s.t[i]), Y(s.v[i]));
      pen = true;
    }
    cairo_stroke(cr);
  }
  cairo_restore(cr);
  cairo_set_dash(cr, nullptr, 0, 0);

  // Legend under the axis label.
  double lx = left;
  const double ly = h - 14;
  cairo_set_font_size(cr, 10);
  for (size_t k = 0; k < ch.series.size(); ++k) {
    const auto& s = ch.series[k];
    const Rgb c = s.reference ? Rgb{0, 0, 0} : kColors[k % std::size(kColors)];
    cairo_set_source_rgb(cr, c.r, c.g, c.b);
    cairo_rectangle(cr, lx, ly - 7, 14, 3);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_move_to(cr, lx + 18, ly);
    cairo_show_text(cr, s.name.c_str());
    cairo_text_extents(cr, s.name.c_str(), &ext);
    lx += 18 + ext.x_advance + 14;
    if (lx > w - 120) break;
  }
}

void check(cairo_surface_t* s, const std::string& path) {
  if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS) {
    const std::string why = cairo_status_to_string(cairo_surface_status(s));
    cairo_surface_destroy(s);
    throw PlotError(fmt::format("{}: cannot write the chart ({})", path, why));
  }
}

}  // namespace

void write_chart_svg(const std::string& path, const Chart& chart, int width, int height) {
  cairo_surface_t* s = cairo_svg_surface_create(path.c_str(), width, height);
  check(s, path);
  cairo_t* cr = cairo_create(s);
  draw_chart(cr, chart, width, height);
  cairo_destroy(cr);
  cairo_surface_finish(s);
  check(s, path);
  cairo_surface_destroy(s);
}

void write_chart_png(const std::string& path, const Chart& chart, int width, int height) {
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height);
  check(s, path);
  cairo_t* cr = cairo_create(s);
  draw_chart(cr, chart, width, height);
  cairo_destroy(cr);
  const cairo_status_t st = cairo_surface_write_to_png(s, path.c_str());
  cairo_surface_destroy(s);
  if (st != CAIRO_STATUS_SUCCESS)
    throw PlotError(
        fmt::format("{}: cannot write the chart ({})", path, cairo_status_to_string(st)));
}

}  // namespace hsri3d::picture
