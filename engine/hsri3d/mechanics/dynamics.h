#pragma once
// ACCEL of the report (4.6, Table 23): given time, generalized coordinates and velocities,
// the generalized accelerations  zdd = m^-1 Q  (2.2.3) with Q = Q_G + Q_T + Q_C + Q_J + Q_B
// (2.2.4). The stages run in the report's order: vehicle (CARTIN) -> body kinematics ->
// contacts, belts, joints -> mass matrix and solve.
//
// The load-deflection memory of every contact interaction and belt lives here (the run's
// state); it changes only when an evaluation establishes a point.

#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "hsri3d/integration/second_order_system.h"
#include "hsri3d/mechanics/body.h"
#include "hsri3d/mechanics/force_elements.h"
#include "hsri3d/mechanics/vehicle.h"
#include "hsri3d/simulation/time_history.h"

namespace hsri3d {

// Everything one evaluation found, kept for recording the established point.
struct Evaluation {
  double t = 0.0;
  Vec12 z = Vec12::Zero(), zd = Vec12::Zero(), zdd = Vec12::Zero();
  VehicleState vehicle;
  Vec12 QG = Vec12::Zero(), QT = Vec12::Zero(), QC = Vec12::Zero(), QB = Vec12::Zero(),
        QJ = Vec12::Zero();
  ContactOutcome contacts;
  std::array<BeltState, kBeltSegments> belts;
  std::array<JointState, 2> joints;
};

class OccupantDynamics : public SecondOrderSystem {
 public:
  OccupantDynamics(const Model& model, bool literal_negative_force_rule = false,
                   DebugOutput* debug = nullptr);

  int size() const override { return kDof; }
  void accelerations(double t, const VecX& z, const VecX& zd, VecX& zdd, bool establish) override;

  // Generalized coordinates and velocities at t = 0 from the model's (inertial) initial
  // conditions, in the report's order.
  Vec12 initial_z() const;
  Vec12 initial_zd() const;

  // The last established evaluation and what a printer or injury criterion needs of it.
  const Evaluation& established() const { return established_eval_; }
  PrintPoint print_point() const;
  StepSample step_sample() const;

  // Called after every evaluation that establishes a point (in time order; the same time again
  // when a starter improves a point it already established). The driver records there.
  void set_on_establish(std::function<void(const Evaluation&)> f) { on_establish_ = std::move(f); }

  // Warnings raised by established points since the last call (report words, Table 19).
  std::vector<RunMessage> take_messages();

  const BodyGeometry& geometry() const { return geometry_; }
  const VehicleMotion& vehicle() const { return vehicle_; }

 private:
  struct Memory {
    InteractionMemories interactions;  // one per contact pair
    BeltMemories belts{};
  };
  // The vehicle and the contact surfaces at time t: the same for every evaluation at t (the
  // predictor and the corrections of one step), so computed once per time.
  const VehicleState& vehicle_at(double t);
  void evaluate(double t, const Vec12& z, const Vec12& zd, bool establish, Evaluation& ev,
                Memory& next);

  const Model& model_;
  BodyGeometry geometry_;
  VehicleMotion vehicle_;
  bool literal_negative_force_rule_;
  DebugOutput* debug_;
  ContactPairs pairs_;
  double placed_time_ = std::numeric_limits<double>::quiet_NaN();
  VehicleState placed_vehicle_;
  SurfacePlacements placed_;

  std::array<double, kBeltSegments> belt_initial_length_{};
  std::array<Vec3, 2> joint_initial_angles_{};

  Memory memory_;         // established
  Memory memory_before_;  // before the last establish (for re-establishing that time)
  double last_establish_time_ = -1e300;
  bool any_established_ = false;
  Evaluation trial_eval_, established_eval_;
  Memory trial_next_;
  std::vector<RunMessage> messages_;
  std::function<void(const Evaluation&)> on_establish_;
  std::vector<std::pair<int, int>> warned_interactions_;
  std::vector<int> warned_belts_;
  std::vector<int> belt_warnings_;  // of the last evaluation
};

}  // namespace hsri3d
