#pragma once
// The errors that stop a run, shared by every part that takes part in one: the fatal conditions
// of report Table 19 (SimulationError, with the simulated time it arose at) and hsri3d's own
// STATE NOT FINITE (docs/reliability.md). A run that stops on one keeps what it established
// before it (simulation/run.h).
//
//   AT TIME = [time XX.XXXX] FATAL ERROR, STATE NOT FINITE: [quantity]
//
// Table 19 has no such message for a state that is not finite (the 1971 program printed
// whatever the line printer made of the bits); the name is hsri3d's.

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <string_view>

namespace hsri3d {

// A fatal condition of the run (report Table 19), with the simulated time it arose at.
class SimulationError : public std::runtime_error {
 public:
  SimulationError(double time, const std::string& message)
      : std::runtime_error(message), time_(time) {}
  double time() const { return time_; }

 private:
  double time_;
};

inline constexpr const char* kNonFiniteStateMessage = "FATAL ERROR, STATE NOT FINITE";

// The named fatal error of a state that is no longer finite.
class NonFiniteStateError : public SimulationError {
 public:
  NonFiniteStateError(double t, const std::string& quantity)
      : SimulationError(
            t, fmt::format("AT TIME = {:8.4f} {}: {}", t, kNonFiniteStateMessage, quantity)),
        quantity_(quantity) {}
  const std::string& quantity() const { return quantity_; }

 private:
  std::string quantity_;
};

namespace finite_check {

// Collects the name of the first quantity that is not finite. A name is made of two pieces and
// an index ("HEAD" " ACCELERATION" (2)), put together only when something is found, so that the
// check of a finite step costs no allocation.
class Finder {
 public:
  bool found() const { return !first_.empty(); }
  const std::string& first() const { return first_; }

  void value(double v, std::string_view a, std::string_view b = {}, int index = 0) {
    if (found() || std::isfinite(v)) return;
    first_ = std::string(a) + std::string(b);
    if (index > 0) first_ += fmt::format("({})", index);
  }
  // A vector (Eigen) or an array, its elements numbered from 1.
  template <typename V>
  void vector(const V& v, std::string_view a, std::string_view b = {}) {
    for (int i = 0; i < static_cast<int>(v.size()) && !found(); ++i) value(v[i], a, b, i + 1);
  }

 private:
  std::string first_;
};

}  // namespace finite_check

// The right-hand side's result (ACCEL, 2.2.3): the accelerations and the generalized forces they
// came from, each force element's share named (gravity, velocity terms, contacts, belts, joints).
template <typename V>
void require_finite_accelerations(double t, const V& zdd, const V& QG, const V& QT, const V& QC,
                                  const V& QB, const V& QJ) {
  // The common case costs a pass over the accelerations; names are looked for only when one is
  // bad. Finite accelerations mean finite shares: a share not finite makes that entry of their
  // sum Q not finite (IEEE: inf + x = inf, inf - inf and NaN + x are NaN), and the solve's
  // forward and back substitutions carry it into the same entry of zdd (x_k = (y_k - s) / d_k
  // is not finite when y_k is not, whatever s and d_k > 0).
  if (zdd.allFinite()) return;
  finite_check::Finder f;
  f.vector(QG, "GRAVITY FORCE");
  f.vector(QT, "VELOCITY-PRODUCT FORCE");
  f.vector(QC, "CONTACT FORCE");
  f.vector(QB, "BELT FORCE");
  f.vector(QJ, "JOINT FORCE");
  f.vector(zdd, "GENERALIZED ACCELERATION");
  if (f.found()) throw NonFiniteStateError(t, f.first());
}

}  // namespace hsri3d
