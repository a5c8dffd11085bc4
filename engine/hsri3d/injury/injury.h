#pragma once
// The injury data of the report (4.2 end, Table 15 pages 2-5; subroutines STASH, SPX, SPY,
// EXCES, DESCPT and PAGE4 of Table 23; reference 28) and the modern criteria (HIC, 3 ms clip,
// SAE J211/1 channel filtering). Inputs: a RunResult (time_history.h) and its Model (X card
// tolerances, K card designations, M card belt tolerances, Y card probabilities).
// docs/injury.md states every definition, default and choice. The files: tolerances.cpp (X and M
// card defaults, input checks), samples.cpp (the samples and their channels), report_checks.cpp
// (page 4's tolerance tests), modern_criteria.cpp, evaluate.cpp, injury_json.cpp; the printed
// pages are output/injury_pages.h.

#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "hsri3d/injury/criteria.h"
#include "hsri3d/injury/signal.h"
#include "hsri3d/model/model.h"
#include "hsri3d/simulation/debug_output.h"
#include "hsri3d/simulation/time_history.h"

namespace hsri3d {

// ---------------------------------------------------------------------------------------------
// Defaults of the X card (Table 7) and of the belts (Table 15 page 2).

struct AngleLimits {
  // [joint neck=0/hip=1][yaw, pitch, roll], degrees
  std::array<std::array<double, 3>, 2> lower;
  std::array<std::array<double, 3>, 2> upper;
};
// Table 7, X card forms 1 and 2: single brackets stiff torso, double brackets flexible torso.
AngleLimits default_angle_limits(bool flexible_torso);
inline constexpr double kDefaultShoulderBeltTolerance = 1800.0;  // lb, combined (Table 15 p. 2)
inline constexpr double kDefaultLapBeltTolerance = 5000.0;       // lb, combined (Table 15 p. 2)

// Combined tolerance of the two shoulder belts (pair 0) or the two lap belts (pair 1): the sum of
// the M field 8 tolerances of the pair's used belts when any is positive, else the default.
double combined_belt_tolerance(const Model& model, int pair);

// ---------------------------------------------------------------------------------------------
// Bad input. Every message names the card and field ("Y card, field 2 (probability of event
// two): 1.3 is outside 0 to 1"), with the file and line where the Model knows them.

std::vector<std::string> injury_input_errors(const Model& model);
struct InjuryInputError : std::runtime_error {
  std::vector<std::string> messages;
  explicit InjuryInputError(std::vector<std::string> m);
};
// Throws InjuryInputError listing every problem; evaluate_injury calls it first.
void validate_injury_input(const Model& model);

// ---------------------------------------------------------------------------------------------
// Options.

enum class InjuryBasis {
  Steps,       // every established integration step (RunResult::steps); default
  PrintPoints  // the print points only, as the 1971 program (EXCES on its print-page storage)
};

// Which angular acceleration page 4's HEAD PITCH ACCELERATION is.
enum class HeadPitch {
  EulerAngle,  // second derivative of the head's pitch angle theta_2 (the report's; default)
  BodyAxis     // head angular acceleration about its own lateral axis j2
};

struct InjuryOptions {
  // Samples of the report's quantities (page 4). Steps falls back to PrintPoints when the run
  // recorded no steps.
  InjuryBasis basis = InjuryBasis::Steps;
  // Severity index of the head resultant acceleration (true) or, as the 1971 program's STASH
  // accumulated it from SPX's XHPP, of the head anterior-posterior component (false).
  bool severity_from_resultant = true;
  // Page 4's head pitch acceleration: the report's page 4 prints the head's Euler pitch
  // acceleration (its three lines agree with it to 0.01-0.2 %, docs/injury.md).
  HeadPitch head_pitch = HeadPitch::EulerAngle;
  // Start of a magnitude excursion: the linear crossing, or the 1971 EXCES arithmetic that the
  // report's page 4 shows (criteria.h).
  injury::Crossing crossing = injury::Crossing::Linear;
  // CFC applied to the channels of the report's quantities before the tolerance checks; 0: none
  // (the 1971 program filtered nothing).
  int report_cfc = 0;
  // Modern criteria: class of each channel (0: unfiltered).
  int head_cfc = 1000;           // head c.g. acceleration (HIC15, HIC36, head 3 ms clip)
  int chest_cfc = 180;           // torso c.g. acceleration (chest 3 ms clip)
  int belt_cfc = 60;             // belt forces (peak belt loads)
  double clip_duration = 0.003;  // s
  // Uniform step for filtering (s); 0: injury::uniform_step of each channel.
  double filter_step = 0.0;
  // The modern criteria to evaluate, by the names they are reported under ("HIC15", "CHEST 3
  // MS CLIP", "LEFT SHOULDER BELT PEAK"); nullopt: all. A study asks only for its responses'
  // (HIC36 alone costs as much as a fifth of the run's simulation); the report's checks (page
  // 4) are always made.
  std::optional<std::vector<std::string>> modern_criteria;
  // Debug switch 16 level 2 (EXCES, Table 17): each tolerance test's index, weighting code,
  // tolerance and mode, then its time history (TIM, QT pairs). Optional.
  DebugOutput* debug = nullptr;
};

// ---------------------------------------------------------------------------------------------
// Results.

// One quantity of the report with its tolerance test (page 4 rows come from these).
struct ToleranceCheck {
  std::string quantity;    // as page 4 prints it, e.g. "NECK PITCH ANGLE"
  std::string unit;        // unit of peak and tolerance, e.g. "DEG", "G", "LB", "DEG/SEC**2"
  double tolerance = 0.0;  // the upper limit for the angles
  injury::ExceedMode mode = injury::ExceedMode::Above;
  bool range = false;  // angles: excursions below `lower` or above `tolerance`
  double lower = 0.0;
  int weighting = 0;  // x/26 (Van Kirk and Lange), 0 for the angles (as the report)
  injury::Peak peak;  // largest magnitude over the run (signed), in `unit`
  std::vector<injury::Excursion> excursions;
};

// A modern criterion with its definition and unit.
struct ModernCriterion {
  std::string name;        // "HIC15"
  std::string definition;  // one line, with the channel and its class
  std::string unit;        // "G**2.5 S", "G", "LB"
  double value = 0.0;
  double t1 = 0.0, t2 = 0.0;  // s: window (HIC) or time of the peak (t1 == t2); 0 when none
  int cfc = 0;
};

struct InjuryReport {
  InjuryBasis basis = InjuryBasis::Steps;  // the basis actually used
  std::size_t samples = 0;                 // samples of the report's quantities
  std::vector<ToleranceCheck> checks;      // page 4 order
  double severity_index = 0.0;             // whole run, g^2.5 s
  bool flexible_torso = false;
  AngleLimits angle_limits{};               // degrees, as used
  std::array<double, 2> belt_tolerances{};  // combined shoulder, combined lap, lb
  // page 5
  bool probability_given = false;
  std::array<double, 3> probabilities{};
  std::array<std::string, 3> event_names;
  double probability = 0.0;  // product of the three
  // modern criteria
  std::vector<ModernCriterion> modern;
  InjuryOptions options;
};

InjuryReport evaluate_injury(const RunResult& run, const InjuryOptions& options = {});

// Machine-readable summary: every number with its unit and definition.
nlohmann::json injury_to_json(const InjuryReport& report);

// ---------------------------------------------------------------------------------------------
// Channels (internal units converted as named), for the report's quantities and for users.

// The samples the report's quantities use: RunResult::steps (basis Steps, when recorded), or one
// sample per print point (the step sample at that time when there is one, else built from the
// PrintPoint: head acceleration rotated into head components with (2.3.3), forces summed per
// ellipsoid over the interactions).
std::vector<StepSample> injury_samples(const RunResult& run, InjuryBasis basis);
// The same without a copy of the steps: the run's own when they are the samples, else those made
// from the print points into `made`.
const std::vector<StepSample>& injury_samples(const RunResult& run, InjuryBasis basis,
                                              std::vector<StepSample>& made);
// A StepSample built from one PrintPoint alone.
StepSample sample_from_print_point(const Model& model, const PrintPoint& p);

}  // namespace hsri3d
