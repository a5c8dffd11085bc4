// The modern criteria (HIC15, HIC36, 3 ms clips, peaks) on the integrator's steps, each channel
// filtered with its class (docs/injury.md); those of InjuryOptions::modern_criteria only, when
// it names them.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "hsri3d/injury/evaluation.h"
#include "hsri3d/injury/sample_channels.h"

namespace hsri3d::injury {

void evaluate_modern_criteria(const RunResult& run, const InjuryOptions& opt, InjuryReport& r) {
  const Model& m = run.model;
  const double g = kStandardGravity;
  const double step = opt.filter_step;
  auto wanted = [&](const std::string& name) {
    return !opt.modern_criteria ||
           std::find(opt.modern_criteria->begin(), opt.modern_criteria->end(), name) !=
               opt.modern_criteria->end();
  };
  const double D = opt.clip_duration;
  const int dms = static_cast<int>(std::lround(D * 1000));
  const std::array<double, 2> hic_widths{0.015, 0.036};
  auto hic_name = [](double L) {
    return fmt::format("HIC{}", static_cast<int>(std::lround(L * 1000)));
  };
  const std::string head_clip = fmt::format("HEAD {} MS CLIP", dms);
  const std::string head_cumulative = fmt::format("HEAD {} MS CUMULATIVE", dms);
  const std::string chest_clip = fmt::format("CHEST {} MS CLIP", dms);
  const std::string chest_cumulative = fmt::format("CHEST {} MS CUMULATIVE", dms);
  const bool head_wanted = wanted(hic_name(hic_widths[0])) || wanted(hic_name(hic_widths[1])) ||
                           wanted("HEAD PEAK") || wanted(head_clip) || wanted(head_cumulative);
  const bool chest_wanted = wanted(chest_clip) || wanted(chest_cumulative);
  // The 3 ms clips of a resultant: the level held continuously, and held in all, for D.
  auto add_clips = [&](const Series& a, const std::string& clip, const std::string& cumulative,
                       const std::string& def, int cfc) {
    if (!wanted(clip) && !wanted(cumulative)) return;
    const std::vector<double> levels = injury::clip_levels(a);  // sorted once for both
    if (wanted(clip))
      r.modern.push_back(
          {clip, fmt::format("highest level exceeded continuously for {} ms; {}", dms, def), "G",
           injury::clip_single(a, D, levels), 0, 0, cfc});
    if (wanted(cumulative))
      r.modern.push_back({cumulative,
                          fmt::format("highest level exceeded for a total of {} ms; {}", dms, def),
                          "G", injury::clip_cumulative(a, D, levels), 0, 0, cfc});
  };

  // Modern criteria, on the integrator's steps when recorded. Each channel is filtered only
  // when a criterion that is wanted reads it.
  // The run's steps read where they are (a copy of them was a tenth of this function).
  std::vector<StepSample> from_points;
  const std::vector<StepSample>& fine = injury_samples(run, InjuryBasis::Steps, from_points);
  if (fine.size() < 2) return;
  const std::string hc = opt.head_cfc ? fmt::format("CFC {}", opt.head_cfc) : "unfiltered";
  if (head_wanted) {
    const Series head = resultant(
        fine, [](const StepSample& p) { return p.head_acceleration_b; }, 1.0 / g, opt.head_cfc,
        step);
    const std::string headdef = "a = resultant head c.g. acceleration (g, kinematic), " + hc;
    for (double L : hic_widths) {
      if (!wanted(hic_name(L))) continue;
      const injury::HicResult h = injury::hic(head, L);
      r.modern.push_back(
          {hic_name(L),
           fmt::format("max over t2-t1 <= {} ms of (t2-t1)[(1/(t2-t1)) int a dt]^2.5; {}",
                       static_cast<int>(std::lround(L * 1000)), headdef),
           "G**2.5 SEC", h.value, h.t1, h.t2, opt.head_cfc});
    }
    if (wanted("HEAD PEAK")) {
      const injury::Peak hp = injury::peak_magnitude(head);
      r.modern.push_back(
          {"HEAD PEAK", "max a; " + headdef, "G", hp.value, hp.time, hp.time, opt.head_cfc});
    }
    add_clips(head, head_clip, head_cumulative, headdef, opt.head_cfc);
  }
  if (chest_wanted) {
    const Series chest = resultant(
        fine, [](const StepSample& p) { return p.chest_acceleration_b; }, 1.0 / g, opt.chest_cfc,
        step);
    const std::string cc = opt.chest_cfc ? fmt::format("CFC {}", opt.chest_cfc) : "unfiltered";
    const std::string chestdef = "a = resultant torso c.g. acceleration (g, kinematic), " + cc;
    add_clips(chest, chest_clip, chest_cumulative, chestdef, opt.chest_cfc);
  }
  // Rotational: the resultant of the head angular acceleration (not the Euler pitch
  // acceleration of page 4), the quantity that rotational brain-injury criteria use.
  if (wanted("HEAD ANGULAR ACCEL PEAK")) {
    const Series head_alpha = resultant(
        fine, [](const StepSample& p) { return p.head_angular_acceleration_b; }, 1.0, opt.head_cfc,
        step);
    const injury::Peak ap = injury::peak_magnitude(head_alpha);
    r.modern.push_back({"HEAD ANGULAR ACCEL PEAK",
                        "max |alpha|, alpha = head angular acceleration (resultant), " + hc,
                        "RAD/SEC**2", ap.value, ap.time, ap.time, opt.head_cfc});
  }
  const std::string bc = opt.belt_cfc ? fmt::format("CFC {}", opt.belt_cfc) : "unfiltered";
  for (int b = 0; b < kBeltSegments; ++b) {
    if (!m.belts[b].used || !wanted(belt_label(b) + " PEAK")) continue;
    const Series f = scalar(
        fine, [&](const StepSample& p) { return p.belt_force[b]; }, opt.belt_cfc, step);
    const injury::Peak pk = injury::peak_magnitude(f);
    r.modern.push_back({belt_label(b) + " PEAK", fmt::format("max belt segment force (lb), {}", bc),
                        "LB", pk.value, pk.time, pk.time, opt.belt_cfc});
  }
}

}  // namespace hsri3d::injury
