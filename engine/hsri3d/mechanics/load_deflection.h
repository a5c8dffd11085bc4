#pragma once
// The load-deflection law of report 2.4, (2.4.11)-(2.4.12) and Figure 7 (NEWLOF): a cubic spring
// and a linear damper on the deflection beyond the permanent set, the damping ramped in over
// delta_0, negative force clipped to zero, and saturation at F_max with unloading along the
// slope D. Its memory (permanent set, saturation) changes only at established points
// (commons ULP = established, ULT = trial).
//
// Rules where the report's text is thin (docs/mechanics.md, data/reference/a045/NOTES.md):
// - Negative force is clipped to zero WITHOUT adding the deflection to the permanent set
//   (the literal rule is an option: it disables the k1 = 0.1 edge surfaces of the sample run).
// - Saturation: the force is held at F_max while the deflection grows; unloading follows
//   F = D (d' - eps'), eps' = omega - F_max / D, omega the largest deflection reached while
//   saturated; reloading below F_max follows the ordinary law (damping included) from the
//   shifted origin eps'; complete unloading adds eps' to the permanent set.

#include <algorithm>
#include <string>

#include "hsri3d/model/model.h"

namespace hsri3d {

struct LoadDeflectionMemory {
  enum class Phase { Loading, Saturated, Unloading };
  Phase phase = Phase::Loading;
  double permanent_set = 0.0;   // Omega
  double turning_point = 0.0;   // omega, deflection beyond Omega at which unloading began
  double unloading_zero = 0.0;  // eps'
  double force = 0.0;           // force at the last established point (OLDF)
};

struct LoadDeflectionResult {
  double force = 0.0;
  double spring = 0.0;                          // |S F| before clipping
  double damping = 0.0;                         // |D F| before clipping
  bool negative_permanent_deformation = false;  // eps' < 0 predicted (warning of Table 19)
  LoadDeflectionMemory next;                    // the memory if this point is established
};

namespace load_deflection_detail {

// (2.4.12): ordinary law at effective deflection d (beyond the current origin).
inline void ordinary(const LoadDeflectionLaw& law, double d, double rate, double& spring,
                     double& damp) {
  if (d < 0.0) {
    spring = damp = 0.0;
    return;
  }
  spring = d * (law.k1 + d * (law.k2 + d * law.k3));
  // damping coefficient K ramps from 0 at d = 0 to 1 at d = delta_0 (segment MA -> OA)
  const double K = law.damping_full_on > 0.0 ? std::min(1.0, d / law.damping_full_on) : 1.0;
  damp = K * law.damping * rate;
}

}  // namespace load_deflection_detail

// Force at deflection delta and rate delta_dot from the established memory `last`. Inline: every
// contact pair and belt segment calls it at every evaluation.
inline LoadDeflectionResult load_deflection(const LoadDeflectionLaw& law,
                                            const LoadDeflectionMemory& last, double delta,
                                            double delta_dot, bool literal_negative_rule) {
  using load_deflection_detail::ordinary;
  using Phase = LoadDeflectionMemory::Phase;
  LoadDeflectionResult r;
  r.next = last;
  LoadDeflectionMemory& m = r.next;
  const double d = delta - last.permanent_set;  // delta' = delta - Omega

  if (m.phase == Phase::Saturated && delta_dot < 0.0) {
    // Unloading begins at the turning point omega: eps' = omega - F_max / D.
    m.turning_point = std::max(m.turning_point, d);
    m.unloading_zero = m.turning_point - law.fmax / law.unloading_slope;
    if (m.unloading_zero < 0.0) {
      r.negative_permanent_deformation = true;
      m.unloading_zero = 0.0;
    }
    m.phase = Phase::Unloading;
  }

  switch (m.phase) {
    case Phase::Saturated:
      // Held at F_max while the deflection grows.
      m.turning_point = std::max(m.turning_point, d);
      r.force = law.fmax;
      break;
    case Phase::Unloading:
      if (d <= m.unloading_zero) {
        // Complete unloading: eps' joins the permanent set; the ordinary law starts again.
        m.permanent_set += m.unloading_zero;
        m.phase = Phase::Loading;
        m.turning_point = m.unloading_zero = 0.0;
        r.force = 0.0;
      } else if (delta_dot >= 0.0) {
        // Reloading: the ordinary law from the shifted origin eps' (which becomes the set).
        m.permanent_set += m.unloading_zero;
        m.phase = Phase::Loading;
        const double dr = d - m.unloading_zero;
        m.turning_point = m.unloading_zero = 0.0;
        ordinary(law, dr, delta_dot, r.spring, r.damping);
        r.force = std::max(0.0, r.spring + r.damping);
        if (r.force >= law.fmax) {
          r.force = law.fmax;
          m.phase = Phase::Saturated;
          m.turning_point = dr;
        }
      } else {
        r.force = std::min(law.fmax, law.unloading_slope * (d - m.unloading_zero));
      }
      break;
    case Phase::Loading: {
      ordinary(law, d, delta_dot, r.spring, r.damping);
      const double f = r.spring + r.damping;
      if (d < 0.0) {
        r.force = 0.0;
      } else if (f < 0.0) {
        r.force = 0.0;
        // The report's literal rule: the deflection at which the force first goes zero joins
        // the permanent deformation.
        if (literal_negative_rule) m.permanent_set = delta;
      } else if (law.saturates() && f >= law.fmax && delta_dot >= 0.0) {
        r.force = law.fmax;
        m.phase = Phase::Saturated;
        m.turning_point = d;
      } else {
        r.force = law.saturates() ? std::min(f, law.fmax) : f;
      }
      break;
    }
  }
  m.force = r.force;
  return r;
}

}  // namespace hsri3d
