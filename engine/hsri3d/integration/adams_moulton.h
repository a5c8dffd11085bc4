#pragma once
// The Adams-Moulton predictor-corrector (R card field 4 = 0), equation (4.4.2): PRED and CORK of
// Table 23. The four-point form when four established points are available at the current
// spacing, the five-point form when five or more are; with fewer points the forms of (4.4.4).
// Up to ten corrections are permitted before the step is halved.

#include "hsri3d/integration/adams_form.h"
#include "hsri3d/integration/method.h"

namespace hsri3d {

// The (4.4.2) form for 4 or 5 points, or the (4.4.4) form for 1..3.
const AdamsForm& adams_moulton_form(int points);

class AdamsMoulton final : public PredictorCorrector {
 public:
  static constexpr int kMaxCorrections = 10;

  explicit AdamsMoulton(int dimension);
  const char* name() const override { return "ADAMS-MOULTON"; }
  int max_corrections() const override { return kMaxCorrections; }
  void history_changed(const EstablishedHistory&, double) override {}
  void predict(const EstablishedHistory& h, double dt, VecX& z, VecX& zd) override;
  void correct(const EstablishedHistory& h, double dt, const VecX& zdd, VecX& z, VecX& zd) override;
  void accepted(const VecX& z, const VecX& zd) override;

 private:
  VecX p_, pd_;  // the first prediction of the current step
};

}  // namespace hsri3d
