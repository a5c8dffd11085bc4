#include "hsri3d/testdata/export_channels.h"

#include <fmt/format.h>

#include <cmath>
#include <sstream>

#include "hsri3d/testdata/units.h"

namespace hsri3d::testdata {

namespace {

// Our g: the report's 386.4 in/s^2 (model.h), so that a value printed in g converts back to the
// acceleration the run computed; a test file's "g" is the standard 9.80665 m/s^2 (units.h).
constexpr double kRunG = kStandardGravity * kInch;  // m/s^2
constexpr double kInPerS2 = kInch;                  // m/s^2 per in/s^2

std::string code(char position, const char* location, const char* dimension, char direction) {
  // location: main location (4) + fine locations 1-3 (2 each), 10 characters
  return fmt::format("1{}{}{}{}0", position, location, dimension, direction);
}

// Linear and angular accelerations of the head, torso, legs and vehicle.
void add_acceleration_specs(char p, std::vector<ExportSpec>& s) {
  const char xyz[3] = {'X', 'Y', 'Z'};
  const char* axis_name[3] = {"X", "Y", "Z"};
  // Head and chest (torso c.g.) accelerations in segment axes: the injury channels 202-209.
  const char* head_keys[3] = {"head_ap_accel", "head_lateral_accel", "head_si_accel"};
  const char* chest_keys[3] = {"chest_ap_accel", "chest_lateral_accel", "chest_si_accel"};
  for (int a = 0; a < 3; ++a)
    s.push_back({code(p, "HEAD000000", "AC", xyz[a]),
                 fmt::format("Head c.g. acceleration {} (head axes)", axis_name[a]), head_keys[a],
                 "m/(s*s)", kRunG, 1000, "local",
                 [a](const StepSample& q) { return q.head_acceleration_b[a] * kInPerS2; }});
  s.push_back({code(p, "HEAD000000", "AC", 'R'), "Head c.g. acceleration resultant",
               "head_resultant_accel", "m/(s*s)", kRunG, 1000, "local",
               [](const StepSample& q) { return q.head_acceleration_b.norm() * kInPerS2; }});
  for (int a = 0; a < 3; ++a)
    s.push_back({code(p, "CHST000000", "AC", xyz[a]),
                 fmt::format("Chest (torso c.g.) acceleration {} (torso axes)", axis_name[a]),
                 chest_keys[a], "m/(s*s)", kRunG, 180, "local",
                 [a](const StepSample& q) { return q.chest_acceleration_b[a] * kInPerS2; }});
  s.push_back({code(p, "CHST000000", "AC", 'R'), "Chest (torso c.g.) acceleration resultant",
               "chest_resultant_accel", "m/(s*s)", kRunG, 180, "local",
               [](const StepSample& q) { return q.chest_acceleration_b.norm() * kInPerS2; }});
  // Torso c.g. in vehicle axes (Table 11, print step only): fine location 1 CG tells it from the
  // torso-axes channel above.
  for (int a = 0; a < 3; ++a)
    s.push_back({code(p, "CHSTCG0000", "AC", xyz[a]),
                 fmt::format("Torso c.g. acceleration {} (vehicle axes)", axis_name[a]),
                 fmt::format("torso_{}_accel", "xyz"[a]),
                 "m/(s*s)",
                 kRunG,
                 180,
                 "global",
                 {}});
  // Legs c.g. (Table 11's legs columns: vehicle axes, print step only).
  for (int a = 0; a < 3; ++a)
    s.push_back({code(p, "FEMRCG0000", "AC", xyz[a]),
                 fmt::format("Legs c.g. acceleration {} (vehicle axes)", axis_name[a]),
                 fmt::format("legs_{}_accel", "xyz"[a]),
                 "m/(s*s)",
                 kRunG,
                 180,
                 "global",
                 {}});
  // Vehicle (sled) acceleration, test object 1, position 0.
  for (int a = 0; a < 3; ++a) {
    ExportSpec v{fmt::format("10VEHC000000AC{}0", xyz[a]),
                 fmt::format("Vehicle acceleration {}", axis_name[a]),
                 fmt::format("vehicle_{}_accel", "xyz"[a]),
                 "m/(s*s)",
                 kRunG,
                 60,
                 "global",
                 {}};
    s.push_back(v);
  }
  // Head angular acceleration about its lateral axis j2 (channel 205).
  s.push_back({code(p, "HEAD000000", "AA", 'Y'), "Head angular acceleration about j2 (head axes)",
               "head_pitch_angular_accel", "rad/(s*s)", 1.0, 1000, "local",
               [](const StepSample& q) { return q.head_angular_acceleration_b.y(); }});
}

// Relative angles, joint moments, belt forces and contact forces.
void add_joint_belt_contact_specs(char p, std::vector<ExportSpec>& s) {
  const char xyz[3] = {'X', 'Y', 'Z'};
  // Relative Euler angles (Table 12): head to torso at the neck, legs to torso at the hip;
  // roll about X, pitch about Y, yaw about Z.
  const char* angle_keys[3] = {"roll", "pitch", "yaw"};
  const int angle_index[3] = {2, 1, 0};  // StepSample::relative_angles holds yaw, pitch, roll
  for (int j = 0; j < 2; ++j)
    for (int a = 0; a < 3; ++a) {
      const int idx = angle_index[a];
      s.push_back({code(p, j == 0 ? "NECK000000" : "FEMRUP0000", "AN", xyz[a]),
                   fmt::format("{} relative {} angle", j == 0 ? "Head (neck)" : "Legs (hip)",
                               angle_keys[a]),
                   fmt::format("relative_{}_{}", j == 0 ? "head" : "legs", angle_keys[a]), "rad",
                   kDegree, 60, "local",
                   [j, idx](const StepSample& q) { return q.relative_angles[j][idx]; }});
    }
  // Joint moments (Table 13): elastic + stop moment of the neck and the hip.
  for (int j = 0; j < 2; ++j)
    for (int a = 0; a < 3; ++a) {
      const char* jk = j == 0 ? "neck" : "hip";
      s.push_back({code(p, j == 0 ? "NECK000000" : "FEMRUP0000", "MO", xyz[a]),
                   fmt::format("{} joint moment {} (elastic + stop)", j == 0 ? "Neck" : "Hip",
                               angle_keys[a]),
                   fmt::format("joint_elastic_{}_{}+joint_stop_{}_{}", jk, angle_keys[a], jk,
                               angle_keys[a]),
                   "Nm",
                   kInchPound,
                   600,
                   "local",
                   {}});
    }
  // Belt forces (Table 13): shoulder belts at the upper diagonal (B3), lap belts outside (B6),
  // left and right in fine location 1.
  const char* belt_loc[4] = {"SEBELE00B3", "SEBERI00B3", "SEBELE00B6", "SEBERI00B6"};
  const char* belt_key[4] = {"left_shoulder", "right_shoulder", "left_seat", "right_seat"};
  const char* belt_name[4] = {"Left shoulder belt", "Right shoulder belt", "Left lap belt",
                              "Right lap belt"};
  for (int b = 0; b < 4; ++b)
    s.push_back({code(p, belt_loc[b], "FO", '0'), std::string(belt_name[b]) + " force",
                 std::string("belt_load_") + belt_key[b], "N", kPoundForce, 60, "local",
                 [b](const StepSample& q) { return q.belt_force[b] * kPoundForce; }});
  // Contact forces on the K-card chest and knee ellipsoids (Table 14).
  s.push_back({code(p, "CHST000000", "FO", '0'), "Chest contact force (K-card chest ellipsoid)",
               "chest_force", "N", kPoundForce, 600, "local",
               [](const StepSample& q) { return q.chest_force * kPoundForce; }});
  s.push_back({code(p, "KNEE000000", "FO", '0'),
               "Knee contact force (K-card knee ellipsoid)",
               "knee_force",
               "N",
               kPoundForce,
               600,
               "local",
               {}});
}

}  // namespace

std::vector<ExportSpec> export_specs(char p) {
  std::vector<ExportSpec> s;
  add_acceleration_specs(p, s);
  add_joint_belt_contact_specs(p, s);
  return s;
}

std::vector<TestChannel> export_channels(const ResultsFile& table, const RunResult* run,
                                         const ExportOptions& o) {
  std::vector<TestChannel> out;
  if (!(o.rate > 0.0)) throw TestDataError("export: the sampling rate must be positive");
  const double dt = 1.0 / o.rate;
  const bool steps = run != nullptr && run->steps.size() >= 2;
  for (const ExportSpec& spec : export_specs(o.position)) {
    injury::Series src;
    if (steps && spec.step) {
      for (const auto& q : run->steps) {
        src.t.push_back(q.time);
        src.x.push_back(spec.step(q));
      }
    } else {
      std::vector<int> cols;
      std::stringstream keys(spec.key);
      std::string k;
      while (std::getline(keys, k, '+')) {
        const auto ch = channels::find_channel(std::string_view(k));
        const int col = ch ? table.column(ch->number) : -1;
        if (col >= 0) cols.push_back(col);
      }
      if (cols.empty()) continue;
      src.t = table.times;
      for (const auto& row : table.rows) {
        double v = 0.0;
        for (int c : cols) v += row[static_cast<std::size_t>(c)];
        src.x.push_back(v * spec.factor);
      }
    }
    if (src.size() < 2) continue;
    TestChannel c;
    c.code = spec.code;
    c.name = spec.name;
    c.unit = spec.unit;
    c.reference_system = spec.reference_system;
    c.source = steps && spec.step ? "integration steps" : "print steps";
    c.series = injury::resample_uniform(src, dt);
    if (o.filter && spec.cfc > 0) {
      c.series = injury::filter_series(c.series, spec.cfc, dt);
      c.cfc = spec.cfc;
      c.code[15] = filter_class_letter(spec.cfc);
    }
    out.push_back(std::move(c));
  }
  return out;
}

std::vector<std::pair<std::string, std::string>> export_mme_lines(const ResultsFile& table,
                                                                  const std::string& date) {
  std::string title = table.title;
  while (!title.empty() && title.back() == ' ') title.pop_back();
  return {
      {"Data format", "ISO-MME"},
      {"Version", "1.6"},
      {"Laboratory name", "NOVALUE"},
      {"Laboratory test ref. number", "NOVALUE"},
      {"Title", title.empty() ? "NOVALUE" : title},
      {"Date of the test", date},
      {"Type of the test", "calculation (hsri3d, HSRI Three-Dimensional Crash Victim Simulator)"},
      {"Subtype of the test", "sled"},
      {"Comments", "computed by hsri3d " + table.hsri3d_version},
      {"Comments",
       "source: " + (table.deck_source.empty() ? std::string("NOVALUE") : table.deck_source)},
      {"Comments", "channels in SI units, sampled uniformly from the run"},
      {"Number of test objects", "1"},
      {"Name of test object 1", "occupant and vehicle"}};
}

}  // namespace hsri3d::testdata
