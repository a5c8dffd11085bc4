#pragma once
// Milne's method as modified by Hamming (R card field 4 = 1), equation (4.4.1), after the SSP
// routine HPCG: PMIL (predictor and modifier) and CMIL (corrector and final value) of Table 23.
// One correction; if the test (4.4.5) fails (N-hat = 1, Z' against H') the step is halved.
//
// (4.4.1) with the scan's slips mended (docs/integration.md), for each k:
//   p'_1 = z'_-3 + (4 dt/3) (2 z''_0 - z''_-1 + 2 z''_-2)
//   p_1  = z_-3  + (4 dt/3) (2 z'_0  - z'_-1  + 2 z'_-2)
//   h'_1 = p'_1 - (112/121) (p'_0 - c'_0)
//   h_1  = p_1  - (112/121) (p_0  - c_0)
//   c'_1 = (1/8) [9 z'_0 - z'_-2 + 3 dt (h''_1 + 2 z''_0 - z''_-1)]
//   c_1  = (1/8) [9 z_0  - z_-2  + 3 dt (c'_1  + 2 z'_0  - z'_-1)]
//   Z'_1 = (1/121) (112 c'_1 + 9 p'_1)
//   Z_1  = (1/121) (112 c_1  + 9 p_1)
// h''_1 are the accelerations at (h_1, h'_1). The modifier terms p_0 - c_0 are those of the last
// accepted step; after the history changes (start, halving, doubling) they are recomputed from
// the history by (4.4.7 concluded) and (4.4.8):
//   p'_0 - c'_0 = (242/27) (z'_0 - z'_-3) - (121/36) dt (z''_0 + 3 z''_-1 + 3 z''_-2 + z''_-3)
//   p_0  - c_0  = (242/27) (z_0  - z_-3)  - (121/36) dt (z'_0  + 3 z'_-1  + 3 z'_-2  + z'_-3)

#include "hsri3d/integration/method.h"

namespace hsri3d {

class MilneHamming final : public PredictorCorrector {
 public:
  explicit MilneHamming(int dimension);
  const char* name() const override { return "MILNE-HAMMING"; }
  int max_corrections() const override { return 1; }
  void history_changed(const EstablishedHistory& h, double dt) override;
  void predict(const EstablishedHistory& h, double dt, VecX& z, VecX& zd) override;
  void correct(const EstablishedHistory& h, double dt, const VecX& zdd, VecX& z, VecX& zd) override;
  void accepted(const VecX& z, const VecX& zd) override;

  // The modifier terms p_0 - c_0 from the history by the formula above.
  static void modifier_from_history(const EstablishedHistory& h, double dt, VecX& pcx, VecX& pcv);

 private:
  VecX p_, pd_;  // Milne predictor p_1, p'_1
  VecX c_, cd_;  // Milne corrector c_1, c'_1
};

}  // namespace hsri3d
