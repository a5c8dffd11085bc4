#pragma once
// Responses of a run (docs/studies.md): a channel's maximum, minimum, value at a time or time of
// its peak, at the print points in the channel's unit (output/channels.h); and the injury data
// (injury/injury.h): modern criteria (HIC15, HIC36, 3 ms clips, belt peaks), page 4's peaks,
// the severity index, and the exceedances of page 4's X- and M-card tolerances.

#include <optional>
#include <string>
#include <vector>

#include "hsri3d/injury/injury.h"
#include "hsri3d/model/model.h"
#include "hsri3d/simulation/time_history.h"
#include "hsri3d/study/study.h"

namespace hsri3d::study {

// An injury quantity a response may name, with its unit, as the injury evaluation of a run of
// `model` reports it (the criteria that exist depend on the model: belts used, K card).
struct InjuryQuantity {
  std::string name;  // "HIC15", "CHEST 3 MS CLIP", "NECK PITCH ANGLE"
  std::string unit;  // "G**2.5 SEC", "G", "DEG", ...
  bool modern = false;
};
std::vector<InjuryQuantity> injury_quantities(const Model& model);

// Fills `response.unit` and `definition`, or throws StudyError naming its place when it names
// no channel or injury quantity of the base model.
void resolve_response(Response& response, const Model& base);

// Whether any response needs the injury evaluation (and so the integration steps).
bool needs_injury(const std::vector<Response>& responses);
// The injury evaluation the responses read: the modern criteria they name, no other.
InjuryOptions injury_options(const std::vector<Response>& responses);

// The responses' values of a finished run, in the order of `responses`; nullopt where a value
// does not exist (a criterion the run did not reach, a time outside it).
std::vector<std::optional<double>> evaluate_responses(const std::vector<Response>& responses,
                                                      const RunResult& run,
                                                      const InjuryReport* injury);

}  // namespace hsri3d::study
