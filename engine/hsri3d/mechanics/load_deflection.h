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

// Force at deflection delta and rate delta_dot from the established memory `last`.
LoadDeflectionResult load_deflection(const LoadDeflectionLaw& law, const LoadDeflectionMemory& last,
                                     double delta, double delta_dot, bool literal_negative_rule);

}  // namespace hsri3d
