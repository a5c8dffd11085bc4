#include "hsri3d/injury/injury.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>

#include "hsri3d/mechanics/rotation.h"

namespace hsri3d {

using injury::ExceedMode;
using injury::Excursion;
using injury::Series;

namespace {

constexpr double kRadToDeg = 180.0 / kPi;

// ------------------------------------------------------------------------------------------
// Input checks

std::string at(const SourceLocation& w) {
  if (w.file.empty() && w.line == 0) return {};
  return fmt::format("{}:{}: ", w.file, w.line);
}

const char* const kAxis[3] = {"yaw", "pitch", "roll"};
const char* const kNumberWord[3] = {"one", "two", "three"};

// ------------------------------------------------------------------------------------------
// Channels

using Extract = std::function<double(const StepSample&)>;

Series channel(const std::vector<StepSample>& s, const Extract& f) {
  Series out;
  out.t.reserve(s.size());
  out.x.reserve(s.size());
  for (const auto& p : s) {
    out.t.push_back(p.time);
    out.x.push_back(f(p));
  }
  return out;
}

// A vector channel: each component filtered with `cfc` (0: none), then the resultant, scaled.
Series resultant(const std::vector<StepSample>& s, const std::function<Vec3(const StepSample&)>& v,
                 double scale, int cfc, double step) {
  std::array<Series, 3> c;
  for (int i = 0; i < 3; ++i) {
    c[i] = channel(s, [&](const StepSample& p) { return v(p)[i] * scale; });
    c[i] = injury::filter_series(c[i], cfc, step);
  }
  Series r;
  r.t = c[0].t;
  r.x.resize(r.t.size());
  for (std::size_t k = 0; k < r.t.size(); ++k)
    r.x[k] = std::sqrt(c[0].x[k] * c[0].x[k] + c[1].x[k] * c[1].x[k] + c[2].x[k] * c[2].x[k]);
  return r;
}

Series scalar(const std::vector<StepSample>& s, const Extract& f, int cfc, double step) {
  return injury::filter_series(channel(s, f), cfc, step);
}

// "LEFT SHOULDER BELT", "LEFT SEAT BELT": belt_name with "BELT" once.
std::string belt_label(int b) {
  const std::string n = belt_name(b);
  return n.size() >= 4 && n.compare(n.size() - 4, 4, "BELT") == 0 ? n : n + " BELT";
}

std::string mode_name(ExceedMode m) {
  switch (m) {
    case ExceedMode::Above:
      return "above";
    case ExceedMode::Below:
      return "below";
    case ExceedMode::Magnitude:
      return "magnitude above";
  }
  return "?";
}

}  // namespace

// ------------------------------------------------------------------------------------------

AngleLimits default_angle_limits(bool flexible) {
  AngleLimits a;
  a.lower = flexible ? kFlexibleTorsoAngleLower : kStiffTorsoAngleLower;
  a.upper = flexible ? kFlexibleTorsoAngleUpper : kStiffTorsoAngleUpper;
  return a;
}

double combined_belt_tolerance(const Model& model, int pair) {
  double sum = 0.0;
  for (int b = 2 * pair; b < 2 * pair + 2; ++b)
    if (model.belts[b].used && model.belts[b].tolerance > 0.0) sum += model.belts[b].tolerance;
  if (sum > 0.0) return sum;
  return pair == 0 ? kDefaultShoulderBeltTolerance : kDefaultLapBeltTolerance;
}

InjuryInputError::InjuryInputError(std::vector<std::string> m)
    : std::runtime_error([&] {
        std::string s = "injury input:";
        for (const auto& x : m) s += "\n  " + x;
        return s;
      }()),
      messages(std::move(m)) {}

std::vector<std::string> injury_input_errors(const Model& m) {
  std::vector<std::string> e;
  // Y card: probabilities must lie in 0..1 (Table 7).
  if (m.probabilities.given)
    for (int i = 0; i < 3; ++i) {
      const double p = m.probabilities.p[i];
      if (!(p >= 0.0 && p <= 1.0))
        e.push_back(
            fmt::format("Y card, field {} (probability of event {}{}): {} is outside 0 to 1", i + 1,
                        kNumberWord[i],
                        m.probabilities.names[i].empty() ? std::string()
                                                         : ", \"" + m.probabilities.names[i] + "\"",
                        p));
    }
  // X card form 0: tolerances must not be negative.
  const InjuryTolerances& t = m.tolerances;
  const std::pair<double, const char*> scalars[7] = {
      {t.severity_index, "severity index limit"},
      {t.pitch_concussion, "pitch concussion, rad/s^2"},
      {t.head_side_accel, "head side acceleration, g"},
      {t.chest_force, "chest force, lb"},
      {t.knee_force, "knee force, lb"},
      {t.chest_ap_accel, "forward chest acceleration, g"},
      {t.chest_si_accel, "chest S-I g-load, g"}};
  for (int f = 0; f < 7; ++f)
    if (!(scalars[f].first >= 0.0))
      e.push_back(fmt::format("X card (field 1 = 0), field {} ({}): {} is negative", f + 2,
                              scalars[f].second, scalars[f].first));
  // X card forms 1 and 2: each lower limit at or below its upper limit.
  for (int j = 0; j < 2; ++j)
    for (int a = 0; a < 3; ++a)
      if (t.angle_lower[j][a] > t.angle_upper[j][a])
        e.push_back(fmt::format(
            "X card (field 1 = 1), field {} ({} {} lower limit): {} deg is above the upper limit "
            "{} deg (X card with field 1 = 2, field {})",
            2 + 3 * j + a, j == 0 ? "neck" : "hip", kAxis[a], t.angle_lower[j][a],
            t.angle_upper[j][a], 2 + 3 * j + a));
  // M card field 8.
  for (int b = 0; b < kBeltSegments; ++b)
    if (m.belts[b].tolerance < 0.0)
      e.push_back(
          fmt::format("{}M card for belt {} ({}), field 8 (injury tolerance): {} lb is "
                      "negative",
                      at(m.belts[b].where), b + 1, belt_name(b), m.belts[b].tolerance));
  // K card: designations must name defined contacts and ellipsoids.
  const Designations& d = m.designations;
  auto contact = [&](int n, int field, const char* what) {
    if (n != 0 && !m.contact(n))
      e.push_back(fmt::format("K card, field {} ({}): contact {} is not defined (no J card)", field,
                              what, n));
  };
  auto ellipsoid = [&](int n, int field, const char* what) {
    if (n != 0 && !m.ellipsoid(n))
      e.push_back(fmt::format("K card, field {} ({}): ellipsoid {} is not defined (no B card)",
                              field, what, n));
  };
  contact(d.seat_back, 1, "seat back contact");
  contact(d.seat_cushion, 2, "seat cushion contact");
  ellipsoid(d.chest, 3, "chest ellipsoid");
  ellipsoid(d.knee, 4, "knee ellipsoid");
  for (std::size_t i = 0; i < d.forward_contacts.size(); ++i)
    contact(d.forward_contacts[i], static_cast<int>(5 + i), "forward vehicle structure contact");
  return e;
}

void validate_injury_input(const Model& model) {
  auto e = injury_input_errors(model);
  if (!e.empty()) throw InjuryInputError(std::move(e));
}

// ------------------------------------------------------------------------------------------

StepSample sample_from_print_point(const Model& model, const PrintPoint& p) {
  StepSample s;
  s.time = p.time;
  const auto& torso = p.segments[static_cast<int>(Segment::Torso)];
  const auto& head = p.segments[static_cast<int>(Segment::Head)];
  s.head_acceleration = head.acceleration;
  s.head_acceleration_b = euler_matrix(head.angles) * head.acceleration;
  s.chest_acceleration_b = euler_matrix(torso.angles) * torso.acceleration;
  s.head_angular_acceleration_b = head.angular_acceleration_b;
  s.head_angle_accelerations = head.angle_accelerations;
  for (const auto& i : p.interactions)
    if (i.ellipsoid >= 1 && i.ellipsoid <= kMaxEllipsoids)
      s.ellipsoid_force[i.ellipsoid - 1] += i.force;
  const int chest = model.designations.chest;
  s.chest_force = chest >= 1 && chest <= kMaxEllipsoids ? s.ellipsoid_force[chest - 1] : 0.0;
  for (int b = 0; b < kBeltSegments; ++b) s.belt_force[b] = p.belts[b].force;
  for (int j = 0; j < 2; ++j) s.relative_angles[j] = p.joints[j].relative_angles;
  return s;
}

std::vector<StepSample> injury_samples(const RunResult& run, InjuryBasis basis) {
  if (basis == InjuryBasis::Steps && !run.steps.empty()) return run.steps;
  std::vector<StepSample> out;
  out.reserve(run.points.size());
  for (const auto& p : run.points) {
    // the step sample recorded at this print time, when the run has one
    auto it = std::lower_bound(run.steps.begin(), run.steps.end(), p.time - 1e-9,
                               [](const StepSample& s, double t) { return s.time < t; });
    if (it != run.steps.end() && std::abs(it->time - p.time) <= 1e-9)
      out.push_back(*it);
    else
      out.push_back(sample_from_print_point(run.model, p));
  }
  return out;
}

// ------------------------------------------------------------------------------------------

InjuryReport evaluate_injury(const RunResult& run, const InjuryOptions& opt) {
  const Model& m = run.model;
  validate_injury_input(m);
  InjuryReport r;
  r.options = opt;
  r.basis = (opt.basis == InjuryBasis::Steps && !run.steps.empty()) ? InjuryBasis::Steps
                                                                    : InjuryBasis::PrintPoints;
  const std::vector<StepSample> s = injury_samples(run, r.basis);
  r.samples = s.size();
  const InjuryTolerances& tol = m.tolerances;
  r.flexible_torso = tol.flexible_torso;
  r.angle_limits.lower = tol.angle_lower;
  r.angle_limits.upper = tol.angle_upper;
  r.belt_tolerances = {combined_belt_tolerance(m, 0), combined_belt_tolerance(m, 1)};
  const double g = kStandardGravity;
  const int rc = opt.report_cfc;
  const double step = opt.filter_step;

  // EXCES's debug printout (switch 16 level 2): IQT IE TOL F, then TIM(i) QT(i).
  auto debug_history = [&](int iqt, int ie, double tol_value, ExceedMode mode, const Series& x) {
    if (opt.debug == nullptr || !opt.debug->on(16, 2)) return;
    opt.debug->line(16, iqt, {double(ie), tol_value, double(static_cast<int>(mode))});
    std::vector<double> pairs;
    pairs.reserve(2 * x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
      pairs.push_back(x.t[i]);
      pairs.push_back(x.x[i]);
    }
    opt.debug->line(16, iqt, pairs.data(), static_cast<int>(pairs.size()));
  };
  auto add = [&](std::string q, std::string unit, const Series& x, double t, ExceedMode mode,
                 int wc) {
    debug_history(static_cast<int>(r.checks.size()) + 1, wc, t, mode, x);
    ToleranceCheck c;
    c.quantity = std::move(q);
    c.unit = std::move(unit);
    c.tolerance = t;
    c.mode = mode;
    c.weighting = wc;
    c.peak = injury::peak_magnitude(x);
    c.excursions = injury::excursions(x, t, mode, opt.crossing);
    r.checks.push_back(std::move(c));
  };

  if (!s.empty()) {
    // 1. Severity index (Gadd): running integral of a^2.5, a in g.
    const Series head_g =
        opt.severity_from_resultant
            ? resultant(
                  s, [](const StepSample& p) { return p.head_acceleration_b; }, 1.0 / g, rc, step)
            : scalar(
                  s, [&](const StepSample& p) { return p.head_acceleration_b.x() / g; }, rc, step);
    const Series si = injury::severity_index_history(head_g);
    r.severity_index = si.x.empty() ? 0.0 : si.x.back();
    add("SEVERITY INDEX", "G**2.5 SEC", si, tol.severity_index, ExceedMode::Above, 22);

    // 2-3. Neck and hip relative angles against their lower and upper limits (X forms 1, 2).
    for (int j = 0; j < 2; ++j)
      for (int a : {0, 1, 2}) {
        const Series ang = scalar(
            s, [&](const StepSample& p) { return p.relative_angles[j][a] * kRadToDeg; }, rc, step);
        debug_history(static_cast<int>(r.checks.size()) + 1, 0, tol.angle_upper[j][a],
                      ExceedMode::Above, ang);
        ToleranceCheck c;
        c.quantity = fmt::format("{} {} ANGLE", j == 0 ? "NECK" : "HIP",
                                 a == 0   ? "YAW"
                                 : a == 1 ? "PITCH"
                                          : "ROLL");
        c.unit = "DEG";
        c.tolerance = tol.angle_upper[j][a];
        c.mode = ExceedMode::Above;
        c.weighting = 0;
        c.peak = injury::peak_magnitude(ang);
        c.excursions = injury::excursions(ang, tol.angle_upper[j][a], ExceedMode::Above);
        auto low = injury::excursions(ang, tol.angle_lower[j][a], ExceedMode::Below);
        c.excursions.insert(c.excursions.end(), low.begin(), low.end());
        std::stable_sort(
            c.excursions.begin(), c.excursions.end(),
            [](const Excursion& l, const Excursion& rr) { return l.start < rr.start; });
        c.range = true;
        c.lower = tol.angle_lower[j][a];
        r.checks.push_back(std::move(c));
      }

    // 4. Head pitch acceleration, compared in deg/s^2 as the report (DONTOL): the second
    // derivative of the head's pitch angle (the report's), or about the head's j2 axis.
    const bool euler_pitch = opt.head_pitch == HeadPitch::EulerAngle;
    add("HEAD PITCH ACCELERATION", "DEG/SEC**2",
        scalar(
            s,
            [&](const StepSample& p) {
              return (euler_pitch ? p.head_angle_accelerations.y()
                                  : p.head_angular_acceleration_b.y()) *
                     kRadToDeg;
            },
            rc, step),
        tol.pitch_concussion * kRadToDeg, ExceedMode::Magnitude, 12);
    // 5. Head lateral acceleration (SPY's YHPP), head j2 component.
    add("HEAD SIDE ACCELERATION", "G",
        scalar(
            s, [&](const StepSample& p) { return p.head_acceleration_b.y() / g; }, rc, step),
        tol.head_side_accel, ExceedMode::Magnitude, 1);
    // 6. Chest anterior-posterior acceleration (SPY's XCPP), torso i1 component.
    add("CHEST FORWARD ACCELERATION", "G",
        scalar(
            s, [&](const StepSample& p) { return p.chest_acceleration_b.x() / g; }, rc, step),
        tol.chest_ap_accel, ExceedMode::Magnitude, 4);
    // 7. Chest load: contact force on the K-card chest ellipsoid.
    if (const int ch = m.designations.chest; ch >= 1 && ch <= kMaxEllipsoids)
      add("CHEST LOAD", "LB",
          scalar(
              s, [&](const StepSample& p) { return p.ellipsoid_force[ch - 1]; }, rc, step),
          tol.chest_force, ExceedMode::Above, 13);
    // 8-9. Combined shoulder-belt and lap-belt loads (SUMRY's SBEL) against the pair tolerances.
    const char* pair_name[2] = {"SHOULDER BELT LOAD", "PELVIC BELT LOAD"};
    for (int pair = 0; pair < 2; ++pair) {
      if (!m.belts[2 * pair].used && !m.belts[2 * pair + 1].used) continue;
      add(pair_name[pair], "LB",
          scalar(
              s,
              [&](const StepSample& p) {
                return p.belt_force[2 * pair] + p.belt_force[2 * pair + 1];
              },
              rc, step),
          r.belt_tolerances[pair], ExceedMode::Above, 1);
    }
    // 10. Each belt with its own M field 8 tolerance, when given.
    for (int b = 0; b < kBeltSegments; ++b)
      if (m.belts[b].used && m.belts[b].tolerance > 0.0)
        add(belt_label(b) + " LOAD", "LB",
            scalar(
                s, [&](const StepSample& p) { return p.belt_force[b]; }, rc, step),
            m.belts[b].tolerance, ExceedMode::Above, 1);
    // 11. Knee load: contact force on the K-card knee ellipsoid.
    if (const int kn = m.designations.knee; kn >= 1 && kn <= kMaxEllipsoids)
      add("KNEE LOAD", "LB",
          scalar(
              s, [&](const StepSample& p) { return p.ellipsoid_force[kn - 1]; }, rc, step),
          tol.knee_force, ExceedMode::Above, 12);
    // 12. Chest superior-inferior acceleration (SPY's ZCPP), torso k1 component.
    add("CHEST S-I ACCELERATION", "G",
        scalar(
            s, [&](const StepSample& p) { return p.chest_acceleration_b.z() / g; }, rc, step),
        tol.chest_si_accel, ExceedMode::Magnitude, 16);
  }

  // Page 5: product of the three Y-card probabilities (PAGE4's PR).
  r.probability_given = m.probabilities.given;
  r.probabilities = m.probabilities.p;
  r.event_names = m.probabilities.names;
  r.probability = r.probabilities[0] * r.probabilities[1] * r.probabilities[2];

  // Modern criteria, on the integrator's steps when recorded.
  const std::vector<StepSample> fine =
      run.steps.empty() ? injury_samples(run, InjuryBasis::PrintPoints) : run.steps;
  if (fine.size() >= 2) {
    const Series head = resultant(
        fine, [](const StepSample& p) { return p.head_acceleration_b; }, 1.0 / g, opt.head_cfc,
        step);
    const Series chest = resultant(
        fine, [](const StepSample& p) { return p.chest_acceleration_b; }, 1.0 / g, opt.chest_cfc,
        step);
    const std::string hc = opt.head_cfc ? fmt::format("CFC {}", opt.head_cfc) : "unfiltered";
    const std::string cc = opt.chest_cfc ? fmt::format("CFC {}", opt.chest_cfc) : "unfiltered";
    const std::string headdef = "a = resultant head c.g. acceleration (g, kinematic), " + hc;
    for (double L : {0.015, 0.036}) {
      const injury::HicResult h = injury::hic(head, L);
      r.modern.push_back(
          {fmt::format("HIC{}", static_cast<int>(std::lround(L * 1000))),
           fmt::format("max over t2-t1 <= {} ms of (t2-t1)[(1/(t2-t1)) int a dt]^2.5; {}",
                       static_cast<int>(std::lround(L * 1000)), headdef),
           "G**2.5 SEC", h.value, h.t1, h.t2, opt.head_cfc});
    }
    const double D = opt.clip_duration;
    const int dms = static_cast<int>(std::lround(D * 1000));
    const injury::Peak hp = injury::peak_magnitude(head);
    r.modern.push_back(
        {"HEAD PEAK", "max a; " + headdef, "G", hp.value, hp.time, hp.time, opt.head_cfc});
    r.modern.push_back(
        {fmt::format("HEAD {} MS CLIP", dms),
         fmt::format("highest level exceeded continuously for {} ms; {}", dms, headdef), "G",
         injury::clip_single(head, D), 0, 0, opt.head_cfc});
    r.modern.push_back(
        {fmt::format("HEAD {} MS CUMULATIVE", dms),
         fmt::format("highest level exceeded for a total of {} ms; {}", dms, headdef), "G",
         injury::clip_cumulative(head, D), 0, 0, opt.head_cfc});
    const std::string chestdef = "a = resultant torso c.g. acceleration (g, kinematic), " + cc;
    r.modern.push_back(
        {fmt::format("CHEST {} MS CLIP", dms),
         fmt::format("highest level exceeded continuously for {} ms; {}", dms, chestdef), "G",
         injury::clip_single(chest, D), 0, 0, opt.chest_cfc});
    r.modern.push_back(
        {fmt::format("CHEST {} MS CUMULATIVE", dms),
         fmt::format("highest level exceeded for a total of {} ms; {}", dms, chestdef), "G",
         injury::clip_cumulative(chest, D), 0, 0, opt.chest_cfc});
    // Rotational: the resultant of the head angular acceleration (not the Euler pitch
    // acceleration of page 4), the quantity that rotational brain-injury criteria use.
    const Series head_alpha = resultant(
        fine, [](const StepSample& p) { return p.head_angular_acceleration_b; }, 1.0, opt.head_cfc,
        step);
    const injury::Peak ap = injury::peak_magnitude(head_alpha);
    r.modern.push_back({"HEAD ANGULAR ACCEL PEAK",
                        "max |alpha|, alpha = head angular acceleration (resultant), " + hc,
                        "RAD/SEC**2", ap.value, ap.time, ap.time, opt.head_cfc});
    const std::string bc = opt.belt_cfc ? fmt::format("CFC {}", opt.belt_cfc) : "unfiltered";
    for (int b = 0; b < kBeltSegments; ++b) {
      if (!m.belts[b].used) continue;
      const Series f = scalar(
          fine, [&](const StepSample& p) { return p.belt_force[b]; }, opt.belt_cfc, step);
      const injury::Peak pk = injury::peak_magnitude(f);
      r.modern.push_back({belt_label(b) + " PEAK",
                          fmt::format("max belt segment force (lb), {}", bc), "LB", pk.value,
                          pk.time, pk.time, opt.belt_cfc});
    }
  }
  return r;
}

// ------------------------------------------------------------------------------------------
// Pages

namespace {

std::vector<std::string> wrap(const std::string& text, std::size_t width) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string word, line;
  while (in >> word) {
    if (!line.empty() && line.size() + 1 + word.size() > width) {
      lines.push_back(line);
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
  }
  if (!line.empty()) lines.push_back(line);
  if (lines.empty()) lines.emplace_back();
  return lines;
}

long as_int(double v) { return std::lround(v); }

// Table 15 page 2 rows: quantity, maximum acceptable value, nature of injury or data, code.
struct Row {
  std::string quantity, value, nature;
  int code;
};

std::vector<Row> tolerance_rows(const InjuryReport& r, const InjuryTolerances& t) {
  return {
      {"SEVERITY INDEX", fmt::format("{}", as_int(t.severity_index)),
       "INTERNAL HEAD INJURY. DANGEROUS TO LIFE.", 22},
      {"HEAD PITCH ACCELERATION", fmt::format("{} RAD/SEC/SEC", as_int(t.pitch_concussion)),
       "50% CHANCE OF CEREBRAL CONCUSSION.", 12},
      {"HEAD LATERAL G-LEVEL", fmt::format("{} G PEAK", as_int(t.head_side_accel)),
       "HUMAN VOLUNTEER SUBJECT EXPERIENCED HEADACHE AND SORE NECK FOR 3 DAYS.", 1},
      {"CHEST LOAD", fmt::format("{} LB", as_int(t.chest_force)), "RIB FRACTURE OF CADAVER.", 13},
      {"SHOULDER BELT LOAD", fmt::format("{} LB COMBINED", as_int(r.belt_tolerances[0])),
       "PREDICTED TOLERANCE LEVEL WITHOUT INJURY.", 1},
      {"PELVIC BELT LOAD", fmt::format("{} LB COMBINED", as_int(r.belt_tolerances[1])),
       "MAXIMUM VOLUNTARY LOAD.", 1},
      {"KNEE LOAD (EACH)", fmt::format("{} LB", as_int(t.knee_force)),
       "COMMINUTED PATELLA FRACTURE.", 12},
      {"CHEST A-P G-LOAD", fmt::format("{} G PEAK", as_int(t.chest_ap_accel)),
       "VOLUNTEER DATA WITH NO INJURY. (DURATION= .09 SEC, RISE TIME = 500 G/SEC) HIGHER RISE "
       "TIMES OR LONGER DURATIONS CAN DECREASE THIS VALUE SIGNIFICANTLY.",
       4},
      {"CHEST S-I G-LOAD", fmt::format("{} G PEAK", as_int(t.chest_si_accel)),
       "VOLUNTEER DATA. FRACTURED VERTEBRAE OBSERVED AT THIS LEVEL.", 16},
  };
}

const char* const kReferences[9] = {
    "GADD, C.W., \"USE OF A WEIGHTED-IMPULSE CRITERION FOR ESTIMATING INJURY HAZARD\", PROC. "
    "10TH. STAPP CAR CRASH CONF., NOV. 1966, P. 95-100.",
    "OMMAYA, A.K. ET AL, \"COMPARATIVE TOLERANCES FOR CEREBRAL CONCUSSION BY HEAD IMPACT AND "
    "WHIPLASH INJURY IN PRIMATES\", 1970 INTERNATIONAL AUTOMOBILE SAFETY CONFERENCE COMPENDIUM, "
    "SAE PUB. NO. P-30, P. 808-817.",
    "ZABOROWSKI, A.B., \"HUMAN TOLERANCE TO LATERAL IMPACT WITH LAP BELT ONLY\", PROC. 8TH. "
    "STAPP CAR CRASH CONF., OCT. 1964, P. 34-71.",
    "GADD, C.W. AND PATRICK, L.H., \"SYSTEM VERSUS LABORATORY IMPACT TESTS FOR ESTIMATING INJURY "
    "HAZARD\", SAE PAPER NO. 680053, JAN. 1968.",
    "ESTIMATED PROBABLE THRESHOLD OF INJURY BY BIOMECHANICS TASK FORCE OF SAE OCCUPANT RESTRAINT "
    "SYSTEMS SUBCOMMITTEE.",
    "STAPP, J.P. AND ENFIELD, D.L., \"EVALUATION OF THE LAP-TYPE AUTOMOBILE SAFETY BELT WITH "
    "REFERENCE TO HUMAN TOLERANCE\", SAE PAPER NO. 62A, 1958.",
    "SNYDER, R.G., \"HUMAN IMPACT TOLERANCE\", 1970 INTERNATIONAL AUTOMOBILE SAFETY CONFERENCE "
    "COMPENDIUM, SAE PUB. NO. P-30, P. 712-782.",
    "IBID.",
    "IBID.",
};

void page_tolerances(PageWriter& pw, const RunResult& run, const InjuryReport& r) {
  pw.new_page("INJURY DATA");
  auto& o = pw.out();
  o << " SUMMARY OF TOLERANCE DATA USED IN INJURY CRITERIA\n\n";
  o << fmt::format(" {:<30}{:<26}{:<52}{}\n\n", "QUANTITY", "MAXIMUM ACCEPTABLE VALUE",
                   "NATURE OF INJURY OR DATA", "WEIGHTING CODE");
  int i = 1;
  for (const Row& row : tolerance_rows(r, run.model.tolerances)) {
    const auto nature = wrap(row.nature, 48);
    for (std::size_t k = 0; k < nature.size(); ++k) {
      if (k == 0)
        o << fmt::format(" {:<30}{:<26}{:<52}{}\n", fmt::format("{}. {}", i, row.quantity),
                         fmt::format("{}. {}", i, row.value), fmt::format("{}. {}", i, nature[k]),
                         fmt::format("{}. {}/26", i, row.code));
      else
        o << fmt::format(" {:<30}{:<26}   {}\n", "", "", nature[k]);
    }
    ++i;
  }
  o << "\n LIST OF REFERENCES\n\n";
  for (int k = 0; k < 9; ++k) {
    const auto lines = wrap(kReferences[k], 110);
    for (std::size_t l = 0; l < lines.size(); ++l)
      o << (l == 0 ? fmt::format(" {:>2}. ", k + 1) : std::string("     ")) << lines[l] << '\n';
  }
  o << '\n';
  for (const auto& l :
       wrap("NOTE: THE WEIGHTING CODE IS BASED ON VAN KIRK, D.J. AND LANGE, W.A., \"A DETAILED "
            "INJURY SCALE FOR ACCIDENT INVESTIGATION\", PROC. OF THE 12TH. STAPP CAR CRASH "
            "CONFERENCE, OCT. 1968, P. 240-259. MINOR INJURY = 1-4/26, MODERATE INJURY = "
            "8-10/26, MODERATELY SEVERE INJURY = 12-14/26, SEVERE INJURY = 16-18/26, CRITICAL "
            "INJURY = 20-22/26, FATAL INJURY = 24-26/26.",
            115))
    o << ' ' << l << '\n';
}

std::string range_text(double lower, double upper) {
  if (lower == -upper) return fmt::format("{} DEG", as_int(upper));
  return fmt::format("{} DEG (LIMITS {} TO {})", as_int(std::max(std::abs(lower), std::abs(upper))),
                     as_int(lower), as_int(upper));
}

void page_angles(PageWriter& pw, const InjuryReport& r) {
  pw.new_page("INJURY DATA");
  auto& o = pw.out();
  const auto& lo = r.angle_limits.lower;
  const auto& up = r.angle_limits.upper;
  o << " SUMMARY OF ANGULAR MOTION LIMITS USED IN INJURY CRITERIA\n\n";
  o << fmt::format(" {:<12}{:<10}{:<20}{}\n\n", "JOINT", "MOTION", "DIRECTION",
                   r.flexible_torso ? "FLEXIBLE TORSO" : "STIFF TORSO");
  // Neck: positive relative head pitch is nose-up (extension), so hyperextension is the upper
  // limit and flexion minus the lower one. Hip: the relative legs pitch is about -90 deg when
  // standing erect, so both are measured from -90 (docs/injury.md).
  auto row = [&](const char* joint, const char* motion, const char* dir, const std::string& v) {
    o << fmt::format(" {:<12}{:<10}{:<20}{}\n", joint, motion, dir, v);
  };
  row("1. NECK", "PITCH", "HYPEREXTENSION", fmt::format("{} DEG", as_int(up[0][1])));
  row("", "PITCH", "FLEXION", fmt::format("{} DEG", as_int(-lo[0][1])));
  row("", "ROLL", "LATERAL FLEXION", range_text(lo[0][2], up[0][2]));
  row("", "YAW", "ROTATION", range_text(lo[0][0], up[0][0]));
  row("2. HIP", "PITCH", "HYPEREXTENSION", fmt::format("{} DEG", as_int(-(lo[1][1] + 90.0))));
  row("", "PITCH", "FLEXION", fmt::format("{} DEG", as_int(up[1][1] + 90.0)));
  row("", "ROLL", "LATERAL FLEXION", range_text(lo[1][2], up[1][2]));
  row("", "YAW", "LEG SPREAD", range_text(lo[1][0], up[1][0]));
  o << "\n NOTE: ALL QUANTITIES MEASURED FROM AN ERECT STANDING POSITION EXCEPT LEG SPREAD\n";
  o << "\n NOTE: THESE DATA ARE DERIVED FROM SAE 1963 AND REPRESENT VOLUNTARY MOTION RANGES.\n";
  o << "\n RELATIVE EULER ANGLE LIMITS TESTED (DEG, HEAD AND LEGS RELATIVE TO TORSO, SECTION "
       "2.7)\n";
  o << fmt::format("\n {:<8}{:>10}{:>10}{:>10}{:>10}{:>10}{:>10}\n", "", "YAW LOW", "YAW UP",
                   "PITCH LOW", "PITCH UP", "ROLL LOW", "ROLL UP");
  for (int j = 0; j < 2; ++j)
    o << fmt::format(" {:<8}{:>10.2f}{:>10.2f}{:>10.2f}{:>10.2f}{:>10.2f}{:>10.2f}\n",
                     j == 0 ? "NECK" : "HIP", lo[j][0], up[j][0], lo[j][1], up[j][1], lo[j][2],
                     up[j][2]);
}

void page_exceedances(PageWriter& pw, const InjuryReport& r) {
  pw.new_page("INJURY DATA");
  auto& o = pw.out();
  o << " SUMMARY OF QUANTITIES EXCEEDING TOLERANCES\n\n";
  o << fmt::format(" {:<28}{:>14} {:<12}{:>12}{:>10}{:>10}{:>10}{:>11}\n", "QUANTITY", "PEAK",
                   "UNITS", "TIME OF", "DURATION", "TIME", "TIME", "WEIGHTING");
  o << fmt::format(" {:<28}{:>14} {:<12}{:>12}{:>10}{:>10}{:>10}{:>11}\n\n", "", "", "",
                   "OCCURRENCE", "", "START", "END", "CODE");
  int lines = 0;
  for (const auto& c : r.checks)
    for (const auto& e : c.excursions) {
      o << fmt::format(" {:<28}{:>14.1f} {:<12}{:>12.4f}{:>10.4f}{:>10.4f}{:>10.4f}{:>11}\n",
                       c.quantity, e.peak, c.unit, e.t_peak, e.duration(), e.start, e.end,
                       c.weighting);
      ++lines;
    }
  if (lines == 0) o << " NO QUANTITY EXCEEDED ITS TOLERANCE.\n";
  o << fmt::format("\n NOTE: {} SAMPLES ({}); {}; TIMES IN SEC.\n", r.samples,
                   r.basis == InjuryBasis::Steps ? "EVERY INTEGRATION STEP"
                                                 : "PRINT POINTS, AS THE 1971 PROGRAM",
                   r.options.crossing == injury::Crossing::Linear
                       ? "START AND END INTERPOLATED LINEARLY TO THE CROSSING OF THE TOLERANCE"
                       : "START AND END AS THE 1971 EXCES COMPUTED THEM");
  o << fmt::format(" NOTE: HEAD PITCH ACCELERATION IS {}.\n",
                   r.options.head_pitch == HeadPitch::EulerAngle
                       ? "THE SECOND DERIVATIVE OF THE HEAD PITCH ANGLE (AS THE REPORT)"
                       : "THE HEAD ANGULAR ACCELERATION ABOUT ITS LATERAL AXIS J2");
  o << fmt::format(
      " NOTE: ACCELERATIONS ARE KINEMATIC (GRAVITY NOT INCLUDED), IN SEGMENT COMPONENTS; {}; "
      "SEVERITY "
      "INDEX OF THE HEAD {}.\n",
      r.options.report_cfc ? fmt::format("CHANNELS FILTERED CFC {}", r.options.report_cfc)
                           : std::string("CHANNELS UNFILTERED"),
      r.options.severity_from_resultant ? "RESULTANT ACCELERATION"
                                        : "ANTERIOR-POSTERIOR ACCELERATION");
}

std::string trimmed(const std::string& s) {
  const auto b = s.find_first_not_of(' ');
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(' ') - b + 1);
}

void page_probability(PageWriter& pw, const InjuryReport& r) {
  pw.new_page("INJURY DATA");
  auto& o = pw.out();
  o << " PROBABILITY OF OCCURRENCE\n\n";
  o << " THE PROBABILITY OF OCCURRENCE IS BASED ON:\n\n";
  for (int i = 0; i < 3; ++i)
    o << fmt::format("   {}. PROBABILITY OF {} - {:.4f}\n", i + 1, trimmed(r.event_names[i]),
                     r.probabilities[i]);
  o << fmt::format("\n   PROBABILITY OF OCCURRENCE - {:.4f}\n", r.probability);
}

void page_modern(PageWriter& pw, const InjuryReport& r) {
  pw.new_page("INJURY DATA");
  auto& o = pw.out();
  o << " MODERN INJURY CRITERIA (NOT PART OF THE 1971 PROGRAM; DEFINITIONS IN DOCS/INJURY.MD)\n\n";
  o << fmt::format(" {:<28}{:>12} {:<11}{:>10}{:>10}{:>6}  {}\n", "CRITERION", "VALUE", "UNITS",
                   "T1 (SEC)", "T2 (SEC)", "CFC", "DEFINITION");
  o << '\n';
  for (const auto& c : r.modern) {
    const auto def = wrap(c.definition, 40);
    for (std::size_t k = 0; k < def.size(); ++k) {
      if (k == 0)
        o << fmt::format(" {:<28}{:>12.1f} {:<11}{:>10.4f}{:>10.4f}{:>6}  {}\n", c.name, c.value,
                         c.unit, c.t1, c.t2, c.cfc, def[k]);
      else
        o << fmt::format(" {:<28}{:>12} {:<11}{:>10}{:>10}{:>6}  {}\n", "", "", "", "", "", "",
                         def[k]);
    }
  }
  if (r.modern.empty()) o << " NO CRITERIA: THE RUN RECORDED FEWER THAN TWO SAMPLES.\n";
  o << "\n NOTE: CLIPS HAVE T1 = T2 = 0; PEAKS GIVE THEIR TIME AS T1 = T2. SAE J211/1 FILTERS RUN "
       "FORWARD AND BACKWARD ON\n       THE STEPS RESAMPLED TO A UNIFORM STEP (LINEAR "
       "INTERPOLATION).\n";
}

}  // namespace

void write_injury_pages(PageWriter& pw, const RunResult& run, const InjuryReport& r) {
  page_tolerances(pw, run, r);
  page_angles(pw, r);
  page_exceedances(pw, r);
  if (r.probability_given) page_probability(pw, r);
  page_modern(pw, r);
}

nlohmann::json injury_to_json(const InjuryReport& r) {
  using nlohmann::json;
  json j;
  j["units"] = {{"time", "s"}, {"note", "each value carries its own unit"}};
  j["basis"] = r.basis == InjuryBasis::Steps ? "integration steps" : "print points";
  j["samples"] = r.samples;
  j["severity_index"] = {
      {"value", r.severity_index},
      {"unit", "g^2.5 s"},
      {"definition", r.options.severity_from_resultant
                         ? "integral of a^2.5 dt, a = head resultant (g)"
                         : "integral of |a|^2.5 dt, a = head A-P component (g)"}};
  j["head_pitch_acceleration"] = r.options.head_pitch == HeadPitch::EulerAngle
                                     ? "second derivative of the head pitch angle (report)"
                                     : "head angular acceleration about its lateral axis j2";
  j["excursion_start"] = r.options.crossing == injury::Crossing::Linear
                             ? "linear crossing of the tolerance"
                             : "1971 EXCES arithmetic (tol - |x[k-1]|) / |x[k] - x[k-1]|";
  json checks = json::array();
  for (const auto& c : r.checks) {
    json e = json::array();
    for (const auto& x : c.excursions)
      e.push_back({{"peak", x.peak},
                   {"time_of_peak_s", x.t_peak},
                   {"start_s", x.start},
                   {"end_s", x.end},
                   {"duration_s", x.duration()}});
    json cj = {{"quantity", c.quantity},
               {"unit", c.unit},
               {"tolerance", c.tolerance},
               {"test", c.range ? "below lower or above upper limit" : mode_name(c.mode)},
               {"weighting_code", c.weighting},
               {"peak", {{"value", c.peak.value}, {"time_s", c.peak.time}}},
               {"excursions", e}};
    if (c.range) cj["lower_limit"] = c.lower;
    checks.push_back(cj);
  }
  j["checks"] = checks;
  j["angle_limits_deg"] = {{"flexible_torso", r.flexible_torso},
                           {"lower", r.angle_limits.lower},
                           {"upper", r.angle_limits.upper}};
  j["belt_tolerances_lb"] = {{"combined_shoulder", r.belt_tolerances[0]},
                             {"combined_lap", r.belt_tolerances[1]}};
  if (r.probability_given)
    j["probability"] = {
        {"events", r.event_names}, {"probabilities", r.probabilities}, {"product", r.probability}};
  json modern = json::array();
  for (const auto& c : r.modern)
    modern.push_back({{"name", c.name},
                      {"value", c.value},
                      {"unit", c.unit},
                      {"t1_s", c.t1},
                      {"t2_s", c.t2},
                      {"cfc", c.cfc},
                      {"definition", c.definition}});
  j["modern"] = modern;
  return j;
}

}  // namespace hsri3d
