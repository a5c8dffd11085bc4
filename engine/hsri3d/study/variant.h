#pragma once
// A run's Model from the study's base: each parameter's value is written, with its unit, into
// the base scenario's text in place of the value at its key path, and the text is compiled by
// the scenario reader, so that the reader's unit conversion and the deck compiler's range
// checks apply to a study's values exactly as to a user's. The pulse scales act on the compiled
// Model's acceleration tables (N cards). A deck base is first written as its scenario (in the
// report's units, as `hsri3d convert` writes it) and its paths are that scenario's.
//
// Parsing the run's text was four fifths of building its Model (yaml-cpp, about 23 M
// instructions for the sample deck's scenario: more than half of the run's own simulation). A
// study therefore parses its base once per thread (a Workspace) and sets each run's values, as
// the same text, into that copy's nodes; the reader and compiler then read the nodes. The two
// ways give the same Model (tests/study/variant_workspace_test.cpp).

#include <memory>
#include <string>
#include <vector>

#include "hsri3d/deck/diagnostic.h"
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

  // The base scenario parsed once, for one thread at a time: model_for(values, workspace) sets
  // the values into it (the text scenario_for writes for each) instead of parsing a run's text.
  class Workspace {
   public:
    Workspace();
    ~Workspace();
    Workspace(Workspace&&) noexcept;
    Workspace& operator=(Workspace&&) noexcept;
    bool ready() const { return parsed_ != nullptr; }

   private:
    friend class StudyBase;
    struct Parsed;
    std::unique_ptr<Parsed> parsed_;
  };
  Workspace workspace() const;
  // The same Model as model_for(values), and the same errors.
  Model model_for(const std::vector<double>& values, Workspace& workspace) const;

 private:
  struct Span {
    std::size_t begin = 0, size = 0;  // bytes of the value's text in the base scenario
    std::size_t parameter = 0;
    std::string path;  // its key path in the base
  };
  std::vector<Parameter> parameters_;  // with their units
  std::string text_;
  std::string name_;
  std::vector<Span> spans_;  // ordered by position
  Model base_model_;

  // The text of one value as scenario_for writes it ("1234.5 lb/in").
  std::string value_text(std::size_t parameter, double value) const;
  // The pulse scales of the values, checked (a scale must be positive).
  void pulse_scales(const std::vector<double>& values, double& amplitude, double& time) const;
  // The reader's or compiler's complaint about the values, as the study's error.
  [[noreturn]] void refuse(const std::vector<double>& values, const DeckError& e) const;
};

// Multiplies every vehicle pulse's values (amplitude) or times (time) by `factor`.
void scale_pulses(Model& model, double amplitude, double time);

}  // namespace hsri3d::study
