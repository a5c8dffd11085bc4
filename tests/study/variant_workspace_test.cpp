// A run's Model from the thread's parsed copy of the base (StudyBase::Workspace) against the
// Model from the run's own scenario text: the same Model (the same scenario, the same results
// to the bit), the same errors, and a workspace reused run after run keeps no value of the run
// before.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <string>

#include "hsri3d/output/results_csv.h"
#include "hsri3d/scenario/scenario.h"
#include "hsri3d/scenario/units.h"
#include "hsri3d/simulation/simulate.h"
#include "hsri3d/study/runner.h"
#include "hsri3d/study/study_file.h"
#include "study_files.h"

using namespace hsri3d;
using namespace hsri3d::study;

namespace {

PreparedStudy sample_study() {
  return prepare_study(
      read_study_file(std::string(HSRI3D_SOURCE_DIR) + "/examples/a045_study.yaml"));
}

// The message of the StudyError of a run's values ("" when accepted): from the run's text, or
// from the workspace.
std::string error_of(const PreparedStudy& p, const std::vector<double>& values) {
  try {
    (void)p.base->model_for(values);
  } catch (const StudyError& e) {
    return e.what();
  }
  return "";
}
std::string error_of(const PreparedStudy& p, const std::vector<double>& values,
                     StudyBase::Workspace& w) {
  try {
    (void)p.base->model_for(values, w);
  } catch (const StudyError& e) {
    return e.what();
  }
  return "";
}

// Everything a run gives its outputs, as the results table's text.
std::string results_of(const Model& m) { return csv_rows(tabulate(simulate(m))); }

TEST(StudyWorkspace, SameModelAsFromTheRunsText) {
  const PreparedStudy p = sample_study();
  ASSERT_EQ(p.runs.size(), 200u);
  StudyBase::Workspace w;  // made at the first run, then reused
  for (std::size_t i = 0; i < p.runs.size(); i += 23) {
    const Model text = p.base->model_for(p.runs[i].values);
    const Model node = p.base->model_for(p.runs[i].values, w);
    ASSERT_TRUE(w.ready());
    EXPECT_TRUE(node == text) << "run " << i;  // every member of the Model
    EXPECT_EQ(node.scenario, text.scenario) << "run " << i;
    EXPECT_EQ(node.contacts[1].law.k1, text.contacts[1].law.k1) << "run " << i;
    EXPECT_EQ(node.belts[0].slack, text.belts[0].slack) << "run " << i;
    EXPECT_EQ(node.belts[1].slack, text.belts[1].slack) << "run " << i;
    EXPECT_EQ(node.acceleration_tables[0].points, text.acceleration_tables[0].points);
    EXPECT_EQ(results_of(node), results_of(text)) << "run " << i;
  }
  EXPECT_EQ(w.from_cards(), (p.runs.size() + 22) / 23);  // all from the base's card records
}

TEST(StudyWorkspace, ValuesDoNotCarryOverAndErrorsAreTheSame) {
  const PreparedStudy p = sample_study();
  StudyBase::Workspace w = p.base->workspace();
  const std::vector<double> first = {300.0, 1.25, 1.1}, base = {250.0, 0.5, 1.0};
  (void)p.base->model_for(first, w);
  const Model again = p.base->model_for(base, w);
  EXPECT_EQ(again.contacts[1].law.k1, p.base->base_model().contacts[1].law.k1);
  EXPECT_EQ(again.belts[0].slack, p.base->base_model().belts[0].slack);
  EXPECT_EQ(results_of(again), results_of(p.base->base_model()));
  // A pulse scale that is not positive.
  EXPECT_EQ(error_of(p, {250.0, 0.5, 0.0}, w), error_of(p, {250.0, 0.5, 0.0}));
}

TEST(StudyWorkspace, AValueOutsideItsRangeIsRefusedAlike) {
  const PreparedStudy p = prepare_study(
      read_study_text(test::sample_study("  edge: {path: contacts.seat_cushion.edge_constant}\n",
                                         "{type: cases, cases: [{edge: 0.2}]}"),
                      "s.yaml"));
  StudyBase::Workspace w;
  const std::string refused = error_of(p, {0.9}, w);
  EXPECT_NE(refused.find("contacts.seat_cushion.edge_constant: must be above 0 and at most 0.5"),
            std::string::npos)
      << refused;
  EXPECT_EQ(refused, error_of(p, {0.9}));
  // After a refused run the workspace gives an accepted one as its text does.
  EXPECT_EQ(results_of(p.base->model_for({0.2}, w)), results_of(p.base->model_for({0.2})));
}

}  // namespace

namespace {

// Every key path of the scenario `node` whose value is a number written plainly (with or
// without its unit), with that number.
void numeric_paths(const YAML::Node& node, const std::string& path,
                   std::vector<std::pair<std::string, double>>& out) {
  if (node.IsMap()) {
    for (auto it = node.begin(); it != node.end(); ++it)
      numeric_paths(it->second, (path.empty() ? "" : path + ".") + it->first.Scalar(), out);
  } else if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i)
      numeric_paths(node[i], path + "[" + std::to_string(i) + "]", out);
  } else if (node.IsScalar() && node.Tag() == "?" && path != kScenarioKey) {  // plain, unquoted
    std::string problem;
    if (const auto v = parse_value_with_unit(node.Scalar(), problem))
      out.emplace_back(path, v->value);
  }
}

// Every number of the sample run's scenario varied alone, one run each: the Model from the base's
// card records equals, member by member, the Model from the run's text, and a value that is
// refused is refused with the same message. The records' way is taken for every accepted run.
TEST(StudyWorkspace, EveryNumberOfTheBaseFromItsCardsAsFromItsText) {
  const std::string base = std::string(HSRI3D_SOURCE_DIR) + "/examples/a045.yaml";
  std::vector<std::pair<std::string, double>> paths;
  numeric_paths(YAML::LoadFile(base), "", paths);
  // The numbers of named ellipsoids and contacts fill no card field (they say which card is
  // whose): a study that varies one goes the reader's way (the next test).
  std::erase_if(paths, [](const auto& p) { return p.first.ends_with(".number"); });
  ASSERT_GT(paths.size(), 150u);  // the sample run's segments, ellipsoids, surfaces, belts...
  std::string parameters;
  for (std::size_t k = 0; k < paths.size(); ++k)
    parameters += "  p" + std::to_string(k) + ": {path: \"" + paths[k].first + "\"}\n";
  std::string case_values;
  for (std::size_t k = 0; k < paths.size(); ++k)
    case_values +=
        (k ? ", p" : "p") + std::to_string(k) + ": " + fmt::format("{}", paths[k].second);
  const PreparedStudy p = prepare_study(read_study_text(
      test::sample_study(parameters, "{type: cases, cases: [{" + case_values + "}]}"), "s.yaml"));
  std::vector<double> values;
  for (const auto& [path, v] : paths) values.push_back(v);
  StudyBase::Workspace w;
  std::size_t accepted = 0, refused = 0;
  // Every third path against the run's text (the text's way costs 30 M instructions a run).
  for (std::size_t k = 0; k < paths.size(); k += 3) {
    std::vector<double> run = values;
    run[k] = values[k] == 0.0 ? 0.125 : values[k] * 1.0625;
    const std::string text_error = error_of(p, run);
    const std::string card_error = error_of(p, run, w);
    EXPECT_EQ(card_error, text_error) << paths[k].first;
    if (!text_error.empty()) {
      ++refused;
      continue;
    }
    ++accepted;
    const Model from_text = p.base->model_for(run);
    const Model from_cards = p.base->model_for(run, w);
    EXPECT_TRUE(from_cards == from_text) << paths[k].first;
    EXPECT_FALSE(from_cards == p.base->base_model()) << paths[k].first << " changed nothing";
  }
  EXPECT_GT(accepted, 40u);
  // Each accepted run was built twice (error_of, then the comparison) from the records.
  EXPECT_EQ(w.from_cards(), 2 * accepted);
  EXPECT_EQ(w.by_the_reader(), refused);
}

// A study that varies what fills no card field (the number of a named ellipsoid) builds its
// runs the reader's way, and they are the runs of their text.
TEST(StudyWorkspace, ANumberOfANameGoesTheReadersWay) {
  const PreparedStudy p = prepare_study(read_study_text(
      test::sample_study(
          "  n: {path: ellipsoids.head.number}\n  k: {path: contacts.seat_cushion.k1}\n",
          "{type: cases, cases: [{n: 4, k: 300}]}"),
      "s.yaml"));
  StudyBase::Workspace w;
  const Model from_nodes = p.base->model_for({4.0, 300.0}, w);
  EXPECT_TRUE(from_nodes == p.base->model_for({4.0, 300.0}));
  EXPECT_EQ(w.from_cards(), 0u);
  EXPECT_EQ(w.by_the_reader(), 1u);
  // The same run with the ellipsoid's number as the base has it (4), from the cards of a study
  // that varies only the stiffness.
  const PreparedStudy k =
      prepare_study(read_study_text(test::sample_study("  k: {path: contacts.seat_cushion.k1}\n",
                                                       "{type: cases, cases: [{k: 300}]}"),
                                    "s.yaml"));
  StudyBase::Workspace wk;
  EXPECT_TRUE(k.base->model_for({300.0}, wk) == p.base->model_for({4.0, 300.0}));
  EXPECT_EQ(wk.from_cards(), 1u);
}

}  // namespace
