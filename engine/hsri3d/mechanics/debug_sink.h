#pragma once
// Where the mechanics print the debug lines of report 4.3 (switches 8, 11, 12, 15, 16 of
// Table 17): an observer the run passes in, or none. The run's P-card debug stream
// (simulation/debug_output.h) is one; the mechanics know only this interface, so that they
// depend on nothing of the run.

#include <initializer_list>

namespace hsri3d {

class DebugSink {
 public:
  virtual ~DebugSink() = default;
  // Whether switch s (1..16) is at level lvl or above now.
  virtual bool on(int s, int lvl) const = 0;
  // One line of Table 17: the switch number, an optional integer label (pass -1 for none) and
  // the values.
  virtual void line(int s, int label, const double* values, int n) = 0;
  void line(int s, int label, std::initializer_list<double> values) {
    line(s, label, values.begin(), static_cast<int>(values.size()));
  }
};

}  // namespace hsri3d
