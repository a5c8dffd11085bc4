#include "hsri3d/integration/milne_hamming.h"

namespace hsri3d {

namespace {
constexpr double kModifier = 112.0 / 121.0;  // Hamming's modifier weight
constexpr double kFinal = 9.0 / 121.0;       // Z = c + (9/121)(p - c) = (112 c + 9 p)/121
}  // namespace

MilneHamming::MilneHamming(int dimension)
    : PredictorCorrector(dimension),
      p_(VecX::Zero(dimension)),
      pd_(VecX::Zero(dimension)),
      c_(VecX::Zero(dimension)),
      cd_(VecX::Zero(dimension)) {}

void MilneHamming::modifier_from_history(const EstablishedHistory& h, double dt, VecX& pcx,
                                         VecX& pcv) {
  // (4.4.7 concluded), (4.4.8):
  //   p'_0 - c'_0 = (242/27)(z'_0 - z'_-3) - (121/36) dt (z''_0 + 3 z''_-1 + 3 z''_-2 + z''_-3)
  //   p_0  - c_0  = (242/27)(z_0  - z_-3)  - (121/36) dt (z'_0  + 3 z'_-1  + 3 z'_-2  + z'_-3)
  constexpr double a = 242.0 / 27.0;
  const double b = 121.0 / 36.0 * dt;
  pcv = a * (h[0].zd - h[-3].zd) - b * (h[0].zdd + 3.0 * h[-1].zdd + 3.0 * h[-2].zdd + h[-3].zdd);
  pcx = a * (h[0].z - h[-3].z) - b * (h[0].zd + 3.0 * h[-1].zd + 3.0 * h[-2].zd + h[-3].zd);
}

void MilneHamming::history_changed(const EstablishedHistory& h, double dt) {
  modifier_from_history(h, dt, memory().pcx, memory().pcv);
}

void MilneHamming::predict(const EstablishedHistory& h, double dt, VecX& z, VecX& zd) {
  // PMIL:
  //   p'_1 = z'_-3 + (4 dt/3)(2 z''_0 - z''_-1 + 2 z''_-2),  h'_1 = p'_1 - (112/121)(p'_0 - c'_0)
  //   p_1  = z_-3  + (4 dt/3)(2 z'_0  - z'_-1  + 2 z'_-2),   h_1  = p_1  - (112/121)(p_0  - c_0)
  const double w = 4.0 * dt / 3.0;
  pd_ = h[-3].zd + w * (2.0 * h[0].zdd - h[-1].zdd + 2.0 * h[-2].zdd);
  p_ = h[-3].z + w * (2.0 * h[0].zd - h[-1].zd + 2.0 * h[-2].zd);
  zd = pd_ - kModifier * memory().pcv;
  z = p_ - kModifier * memory().pcx;
}

void MilneHamming::correct(const EstablishedHistory& h, double dt, const VecX& zdd, VecX& z,
                           VecX& zd) {
  // CMIL, with zdd = h''_1:
  //   c'_1 = (1/8)[9 z'_0 - z'_-2 + 3 dt (h''_1 + 2 z''_0 - z''_-1)],  Z'_1 = (112 c'_1 + 9
  //   p'_1)/121 c_1  = (1/8)[9 z_0  - z_-2  + 3 dt (c'_1  + 2 z'_0  - z'_-1)],   Z_1  = (112 c_1  +
  //   9 p_1)/121
  const double w = 3.0 * dt;
  cd_ = 0.125 * (9.0 * h[0].zd - h[-2].zd + w * (zdd + 2.0 * h[0].zdd - h[-1].zdd));
  c_ = 0.125 * (9.0 * h[0].z - h[-2].z + w * (cd_ + 2.0 * h[0].zd - h[-1].zd));
  zd = cd_ + kFinal * (pd_ - cd_);
  z = c_ + kFinal * (p_ - c_);
}

void MilneHamming::accepted(const VecX&, const VecX&) {
  // The modifier of the next step: p_0 - c_0 of this one.
  memory().pcx = p_ - c_;
  memory().pcv = pd_ - cd_;
}

}  // namespace hsri3d
