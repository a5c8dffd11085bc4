// The modern criteria (HIC15, HIC36, 3 ms clips, peaks) on the integrator's steps, each channel
// filtered with its class (docs/injury.md).
#include <fmt/format.h>

#include <cmath>

#include "hsri3d/injury/evaluation.h"
#include "hsri3d/injury/sample_channels.h"

namespace hsri3d::injury {

void evaluate_modern_criteria(const RunResult& run, const InjuryOptions& opt, InjuryReport& r) {
  const Model& m = run.model;
  const double g = kStandardGravity;
  const double step = opt.filter_step;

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
}

}  // namespace hsri3d::injury
