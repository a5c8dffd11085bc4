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
// the same text, into that copy's nodes; the reader and compiler then read the nodes. Reading
// the nodes was still 9.6 M instructions (1.6 ms, a third of a run of the sample deck), most of
// it the reader's walk over every key, for the same card records but the few fields a study
// varies. So the base's card records are kept, with the fields each path fills: a run writes
// its values into copies of those records as the reader writes them (the value converted to
// the field's unit, in the field's columns) and compiles the records (0.3 M instructions). A
// value the compiler refuses goes the reader's way, whose message names the key. A base of
// several runs, or a path that fills no plain number field (a name, a choice without a unit),
// goes that way always. The three ways give the same Model (tests/study/
// variant_workspace_test.cpp).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hsri3d/deck/card.h"
#include "hsri3d/deck/diagnostic.h"
#include "hsri3d/deck/fields.h"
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
    // Runs built from the base's card records, and by the reader (every refused run included).
    std::size_t from_cards() const;
    std::size_t by_the_reader() const;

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
  // A card field a span's value fills: the record's place among the base's records (and in its
  // special sequence, -1 for the record itself), the field's place in the record.
  struct FieldTarget {
    std::size_t card = 0;
    int special = -1;
    std::size_t field = 0;
    const FieldSpec* spec = nullptr;
    std::size_t copy = 0;  // its record's place among the workspace's copies (target_cards_)
  };
  std::vector<CardRecord> base_cards_;             // empty: every run goes the reader's way
  std::vector<std::vector<FieldTarget>> targets_;  // one list per span
  std::vector<std::size_t> target_cards_;          // the records they rewrite, ascending

  // Finds each span's fields among the base's records; leaves base_cards_ empty when a span
  // fills none, or one that is no plain number.
  void find_targets(std::vector<CardRecord> cards);
  // The Model from the base's records with the values written in; nullopt when a value is not
  // taken or the compiler refuses it (the reader's way then says so).
  std::optional<Model> model_from_cards(const std::vector<double>& values,
                                        Workspace& workspace) const;
  // The reader's way on the workspace's parsed copy of the base.
  Model model_from_nodes(const std::vector<double>& values, Workspace& workspace) const;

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
