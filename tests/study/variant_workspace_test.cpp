// A run's Model from the thread's parsed copy of the base (StudyBase::Workspace) against the
// Model from the run's own scenario text: the same Model (the same scenario, the same results
// to the bit), the same errors, and a workspace reused run after run keeps no value of the run
// before.
#include <gtest/gtest.h>

#include <string>

#include "hsri3d/output/results_csv.h"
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
    EXPECT_EQ(node.scenario, text.scenario) << "run " << i;
    EXPECT_EQ(node.contacts[1].law.k1, text.contacts[1].law.k1) << "run " << i;
    EXPECT_EQ(node.belts[0].slack, text.belts[0].slack) << "run " << i;
    EXPECT_EQ(node.belts[1].slack, text.belts[1].slack) << "run " << i;
    EXPECT_EQ(node.acceleration_tables[0].points, text.acceleration_tables[0].points);
    EXPECT_EQ(results_of(node), results_of(text)) << "run " << i;
  }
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
