#include "hsri3d/integration/adams_moulton.h"

#include "hsri3d/integration/euler_trapezoid_simpson.h"
#include "hsri3d/integration/rule_coefficients.h"

namespace hsri3d {

using rule::c;

const AdamsForm& adams_moulton_form(int points) {
  // Four-point form:
  //   P' = Z'_0 + dt (c8 Z''_0 + c9 Z''_-1 + c10 Z''_-2 - c11 Z''_-3)
  //   P  = Z_0  + dt (c19 P' + c20 Z'_0 + c21 Z'_-1 + c22 Z'_-2 + c23 Z'_-3)
  //   C' = Z'_0 + dt (c19 P'' + c20 Z''_0 + c21 Z''_-1 + c22 Z''_-2 + c23 Z''_-3)
  //   C  = Z_0  + dt (c19 C' + c20 Z'_0 + c21 Z'_-1 + c22 Z'_-2 + c23 Z'_-3)
  static constexpr AdamsForm four_point{
      4, {c[8], c[9], c[10], -c[11]}, c[19], {c[20], c[21], c[22], c[23]}};
  // Five-point form:
  //   P' = Z'_0 + dt (c15 Z''_0 + c16 Z''_-1 + c17 Z''_-2 + c18 Z''_-3 + c19 Z''_-4)
  //   P  = Z_0  + dt (c24 P' + c25 Z'_0 + c26 Z'_-1 + c27 Z'_-2 + c28 Z'_-3 + c29 Z'_-4)
  //   C' = Z'_0 + dt (c24 P'' + c25 Z''_0 + ... + c29 Z''_-4)
  //   C  = Z_0  + dt (c24 C' + c25 Z'_0 + ... + c29 Z'_-4)
  static constexpr AdamsForm five_point{
      5, {c[15], c[16], c[17], c[18], c[19]}, c[24], {c[25], c[26], c[27], c[28], c[29]}};
  if (points >= 5) return five_point;
  if (points == 4) return four_point;
  return lower_order_form(points);
}

AdamsMoulton::AdamsMoulton(int dimension)
    : PredictorCorrector(dimension), p_(VecX::Zero(dimension)), pd_(VecX::Zero(dimension)) {}

void AdamsMoulton::predict(const EstablishedHistory& h, double dt, VecX& z, VecX& zd) {
  adams_moulton_form(h.size()).predict(h, dt, z, zd);
  p_ = z;
  pd_ = zd;
}

void AdamsMoulton::correct(const EstablishedHistory& h, double dt, const VecX& zdd, VecX& z,
                           VecX& zd) {
  // A failed test sets P, P' to C, C' and applies the corrector again: the caller has already
  // evaluated the accelerations at the trial (z, zd) that the last correction left.
  adams_moulton_form(h.size()).correct(h, dt, zdd, z, zd);
}

void AdamsMoulton::accepted(const VecX& z, const VecX& zd) {
  memory().pcx = p_ - z;
  memory().pcv = pd_ - zd;
}

}  // namespace hsri3d
