#pragma once
// A run's Model from the study's base: each parameter's value is written, with its unit, into
// the base scenario's text in place of the value at its key path, and the text is compiled by
// the scenario reader, so that the reader's unit conversion and the deck compiler's range
// checks apply to a study's values exactly as to a user's. The pulse scales act on the compiled
// Model's acceleration tables (N cards). A deck base is first written as its scenario (in the
// report's units, as `hsri3d convert` writes it) and its paths are that scenario's.

#include <string>
#include <vector>

#include "hsri3d/model/model.h"
#include "hsri3d/study/study.h"

namespace hsri3d::study {

class StudyBase {
 public:
  // Reads the base, checks every parameter's paths against it and fills the parameters' units
  // (the unit the base writes at the first path when the study gives none). Throws StudyError.
  explicit StudyBase(Study& study);

  // The base's scenario text and its Model (no parameter changed).
  const std::string& scenario_text() const { return text_; }
  const Model& base_model() const { return base_model_; }

  // The scenario text of a run with these values (one per parameter, in their units).
  std::string scenario_for(const std::vector<double>& values) const;
  // Its Model; throws StudyError naming the parameters' places and the reader's message when
  // the values are not acceptable (a value outside its field's range).
  Model model_for(const std::vector<double>& values) const;

 private:
  struct Span {
    std::size_t begin = 0, size = 0;  // bytes of the value's text in the base scenario
    std::size_t parameter = 0;
  };
  std::vector<Parameter> parameters_;  // with their units
  std::string text_;
  std::string name_;
  std::vector<Span> spans_;  // ordered by position
  Model base_model_;
};

// Multiplies every vehicle pulse's values (amplitude) or times (time) by `factor`.
void scale_pulses(Model& model, double amplitude, double time);

}  // namespace hsri3d::study
