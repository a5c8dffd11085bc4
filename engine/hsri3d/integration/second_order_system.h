#pragma once
// The contract between the integrators of report 4.4 and what they integrate: a system of
// second-order equations  zdd = f(t, z, zd)  (2.2.3), solved for zdd by ACCEL.

#include <Eigen/Core>

#include "hsri3d/model/run_error.h"

namespace hsri3d {

using VecX = Eigen::VectorXd;

class SecondOrderSystem {
 public:
  virtual ~SecondOrderSystem() = default;
  virtual int size() const = 0;

  // Generalized accelerations at (t, z, zd). `establish` is true exactly when (t, z, zd) is a
  // newly established (accepted) point of the time history: force elements then commit their
  // load-deflection memory (report: UPDATE, commons ULP/ULT). Establishing the same time again
  // (an improvement iteration of a starter) replaces that commit; the system handles it.
  // Throws SimulationError on a fatal condition (e.g. an angle beyond ten radians).
  virtual void accelerations(double t, const VecX& z, const VecX& zd, VecX& zdd,
                             bool establish) = 0;
};

}  // namespace hsri3d
