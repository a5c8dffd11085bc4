#include "hsri3d/output/injury_pages.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace hsri3d {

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

}  // namespace hsri3d
