// Studies of the sample run (examples/a045.yaml) through the engine and the program: the study
// file's errors with their lines and keys, responses against a single run, a run stopped by a
// fatal error, and results identical whatever the number of threads.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "hsri3d/injury/injury.h"
#include "hsri3d/output/channels.h"
#include "hsri3d/scenario/scenario.h"
#include "hsri3d/simulation/simulate.h"
#include "hsri3d/study/database.h"
#include "hsri3d/study/responses.h"
#include "hsri3d/study/runner.h"
#include "hsri3d/study/study_file.h"
#include "prerequisite.h"
#include "run_command.h"
#include "study_files.h"

namespace fs = std::filesystem;
using namespace hsri3d;
using namespace hsri3d::study;

namespace {

const std::string kBase = std::string(HSRI3D_SOURCE_DIR) + "/examples/a045.yaml";

fs::path scratch(const std::string& name) { return test::fresh_folder("study_" + name); }

std::string study_text(const std::string& parameters, const std::string& design,
                       const std::string& responses = "  hic15: {criterion: HIC15}\n") {
  return test::sample_study(parameters, design, responses);
}

// The message of the StudyError that reading and preparing `text` throws ("" when none).
std::string error_of(const std::string& text) {
  try {
    PreparedStudy p = prepare_study(read_study_text(text, "s.yaml"));
    check_runs(p, p.runs, 1);
  } catch (const StudyError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

// The study's fingerprint (kept in its database, so that a database of another study is
// refused) is FNV-1a over the study file's text and the base's, each followed by a 0xff byte:
// here against that hash written out, and changed by a change of either text.
TEST(StudyFile, FingerprintIsTheHashOfBothTexts) {
  const PreparedStudy prepared = prepare_study(
      read_study_text(study_text("  k: {path: contacts.seat_cushion.k1, range: [1, 2]}\n",
                                 "{type: sobol, runs: 2}"),
                      "s.yaml"));
  const Study& st = prepared.study;
  ASSERT_FALSE(st.file_text.empty());
  ASSERT_FALSE(st.base_text.empty());
  std::uint64_t h = 14695981039346656037ull;
  for (const std::string* text : {&st.file_text, &st.base_text}) {
    for (unsigned char c : *text) h = (h ^ c) * 1099511628211ull;
    h = (h ^ 0xffu) * 1099511628211ull;
  }
  char expected[17];
  std::snprintf(expected, sizeof expected, "%016llx", static_cast<unsigned long long>(h));
  EXPECT_EQ(study_fingerprint(st), expected);
  Study other = st;
  other.base_text += " ";
  EXPECT_NE(study_fingerprint(other), study_fingerprint(st));
}

TEST(StudyFile, ErrorsNameTheLineAndKey) {
  // An unknown path, with the key that is there.
  EXPECT_EQ(error_of(study_text("  k: {path: contacts.seat_cushon.k1, range: [1, 2]}\n",
                                "{type: sobol, runs: 4}")),
            "s.yaml:4:3: parameters.k: unknown path contacts.seat_cushon.k1: the base has no "
            "\"seat_cushon\" under contacts (did you mean seat_cushion?)");
  // A value outside its field's range (the deck compiler's check, equation 2.5.2).
  const std::string range = error_of(
      study_text("  edge: {path: contacts.seat_cushion.edge_constant, range: [0.1, 0.9]}\n",
                 "{type: latin_hypercube, runs: 8, seed: 1}"));
  EXPECT_EQ(range.rfind("s.yaml:4:3: parameters.edge: the values edge = ", 0), 0u) << range;
  EXPECT_NE(range.find("contacts.seat_cushion.edge_constant: must be above 0 and at most 0.5 "
                       "(equation 2.5.2), found .507442504 (run 1)"),
            std::string::npos)
      << range;
  // A design with no runs.
  EXPECT_EQ(error_of(study_text("  k: {path: contacts.seat_cushion.k1, range: [1, 2]}\n",
                                "{type: monte_carlo, runs: 0}")),
            "s.yaml:5:35: design.runs: a design with no runs");
  // A design too large to plan (every run is planned before the first is made).
  EXPECT_EQ(error_of(study_text("  k: {path: contacts.seat_cushion.k1, range: [1, 2]}\n",
                                "{type: latin_hypercube, runs: 20000000}")),
            "s.yaml:5:9: design: the design has 20000000 runs, more than the 10000000 a study "
            "may have");
  // A unit of another quantity.
  EXPECT_EQ(error_of(study_text("  k: {path: belts.left_shoulder.slack, unit: lb, range: [0, 1]}\n",
                                "{type: sobol, runs: 2}")),
            "s.yaml:4:3: parameters.k: unit lb is no length (the base's belts.left_shoulder.slack "
            "is in in)");
  // An injury quantity the base has not.
  const std::string crit =
      error_of(study_text("  k: {path: contacts.seat_cushion.k1, range: [1, 2]}\n",
                          "{type: sobol, runs: 2}", "  x: {criterion: HIC25}\n"));
  EXPECT_EQ(crit.rfind("s.yaml:7:3: responses.x: the base run has no injury quantity \"HIC25\"; it "
                       "has HIC15, HIC36",
                       0),
            0u)
      << crit;
  // Distributions whose values a double cannot hold: e^(700 + 8.2 sigma) at the greatest draw
  // (e^(700 - 8.2 sigma) at the least is finite), and a uniform range whose width overflows.
  EXPECT_EQ(error_of(study_text(
                "  k: {path: contacts.seat_cushion.k1, distribution: {lognormal: {mu: 700, "
                "sigma: 2}}}\n",
                "{type: monte_carlo, runs: 2}")),
            "s.yaml:4:53: parameters.k.distribution: its values reach inf at the probability 1 - "
            "2^-53, the greatest a design draws; a value must lie within +-1.8e308 (a double): "
            "narrow the distribution");
  EXPECT_EQ(error_of(study_text("  k: {path: contacts.seat_cushion.k1, range: [-1e308, 1e308]}\n",
                                "{type: sobol, runs: 2}")),
            "s.yaml:4:46: parameters.k.range: its values reach inf at the probability 2^-54, the "
            "least a design draws; a value must lie within +-1.8e308 (a double): narrow the "
            "distribution");
  // Unknown keys, with the nearest one.
  EXPECT_EQ(error_of(study_text("  k: {path: contacts.seat_cushion.k1, rnage: [1, 2]}\n",
                                "{type: sobol, runs: 2}")),
            "s.yaml:4:39: parameters.k.rnage: unknown key \"rnage\" (did you mean range?)");
}

TEST(StudyFile, UnitsDefaultToTheBaseAndConvert) {
  // The same belt slack in millimetres and in inches gives the same Model.
  PreparedStudy mm =
      prepare_study(read_study_text(study_text("  s: {path: belts.left_shoulder.slack, unit: mm}\n",
                                               "{type: cases, cases: [{s: 25.4}]}"),
                                    "s.yaml"));
  PreparedStudy in = prepare_study(read_study_text(
      study_text("  s: {path: belts.left_shoulder.slack}\n", "{type: cases, cases: [{s: 1}]}"),
      "s.yaml"));
  EXPECT_EQ(in.study.parameters[0].unit, "in");
  const Model a = mm.base->model_for({25.4}), b = in.base->model_for({1.0});
  EXPECT_DOUBLE_EQ(a.belts[0].slack, 1.0);
  EXPECT_DOUBLE_EQ(b.belts[0].slack, 1.0);
}

TEST(StudyFile, PathsMovedTogetherAndPulseScales) {
  PreparedStudy p = prepare_study(read_study_text(
      study_text("  s: {paths: [belts.left_shoulder.slack, belts.right_shoulder.slack]}\n"
                 "  amp: {pulse_scale: amplitude}\n  dur: {pulse_scale: time}\n",
                 "{type: cases, cases: [{s: 2, amp: 1.5, dur: 2}]}"),
      "s.yaml"));
  const Model m = p.base->model_for(p.runs[0].values);
  const Model& base = p.base->base_model();
  EXPECT_DOUBLE_EQ(m.belts[0].slack, 2.0);
  EXPECT_DOUBLE_EQ(m.belts[1].slack, 2.0);
  EXPECT_DOUBLE_EQ(m.belts[2].slack, base.belts[2].slack);
  const auto& x = m.acceleration_tables[0].points;
  const auto& x0 = base.acceleration_tables[0].points;
  ASSERT_EQ(x.size(), x0.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    EXPECT_DOUBLE_EQ(x[i].first, 2.0 * x0[i].first);
    EXPECT_DOUBLE_EQ(x[i].second, 1.5 * x0[i].second);
  }
}

TEST(Responses, InjuryQuantitiesAreThoseTheEvaluationReports) {
  const DeckSet set = read_model_file(kBase);
  const RunResult run = simulate(set.decks[0]);
  const InjuryReport report = evaluate_injury(run);
  std::vector<std::pair<std::string, std::string>> evaluated, listed;
  for (const auto& c : report.modern) evaluated.emplace_back(c.name, c.unit);
  for (const auto& c : report.checks) evaluated.emplace_back(c.quantity, c.unit);
  for (const auto& q : injury_quantities(set.decks[0])) listed.emplace_back(q.name, q.unit);
  std::sort(evaluated.begin(), evaluated.end());
  std::sort(listed.begin(), listed.end());
  EXPECT_EQ(listed, evaluated);
}

TEST(Responses, ChannelAndInjuryValuesOfOneRun) {
  const DeckSet set = read_model_file(kBase);
  const RunResult run = simulate(set.decks[0]);
  const InjuryReport report = evaluate_injury(run);
  std::vector<Response> rs(5);
  rs[0].kind = Response::Kind::ChannelMax;
  rs[0].channel = 31;
  rs[1].kind = Response::Kind::ChannelAt;
  rs[1].channel = 31;
  rs[1].time = 0.0525;  // halfway between two print points (5 ms)
  rs[2].kind = Response::Kind::Criterion;
  rs[2].target = "HIC15";
  rs[3].kind = Response::Kind::ExceedCount;
  rs[3].target = "CHEST FORWARD ACCELERATION";
  rs[4].kind = Response::Kind::ChannelPeakTime;
  rs[4].channel = 31;
  const auto v = evaluate_responses(rs, run, &report);
  const auto ch = *channels::find_channel(31L);
  double most = -1e300, most_t = 0, most_abs = 0;
  double at_050 = 0, at_055 = 0;
  for (const auto& p : run.points) {
    const double x = channels::channel_value(ch, p, run.model);
    most = std::max(most, x);
    if (std::abs(x) > most_abs) most_abs = std::abs(x), most_t = p.time;
    if (std::abs(p.time - 0.050) < 1e-9) at_050 = x;
    if (std::abs(p.time - 0.055) < 1e-9) at_055 = x;
  }
  EXPECT_EQ(*v[0], most);
  EXPECT_NEAR(*v[1], 0.5 * (at_050 + at_055), 1e-9 * std::abs(at_050) + 1e-12);
  for (const auto& c : report.modern)
    if (c.name == "HIC15") {
      EXPECT_EQ(*v[2], c.value);
    }
  for (const auto& c : report.checks)
    if (c.quantity == "CHEST FORWARD ACCELERATION") {
      EXPECT_EQ(*v[3], double(c.excursions.size()));
    }
  EXPECT_EQ(*v[4], most_t);
}

TEST(Runner, SameResultsWhateverTheNumberOfThreadsAndStoppedRunsRecorded) {
  const fs::path dir = scratch("threads");
  // Run 3's negative belt stiffness stops the run with a fatal error (Table 19).
  const std::string text =
      study_text("  k1: {path: belts.left_shoulder.k1}\n  amp: {pulse_scale: amplitude}\n",
                 "{type: cases, cases: [{k1: 350, amp: 1}, {k1: 300, amp: 1.1}, {k1: -5, amp: 1}, "
                 "{k1: 400, amp: 0.9}, {k1: 250, amp: 1.2}]}",
                 "  hic15: {criterion: HIC15}\n  head_x: {channel: head_x_disp, of: max}\n");
  const PreparedStudy p = prepare_study(read_study_text(text, (dir / "s.yaml").string()));
  RunnerOptions one, two;
  two.jobs = 2;
  const StudySummary s1 = run_study(p, (dir / "one.sqlite").string(), one);
  const StudySummary s2 = run_study(p, (dir / "two.sqlite").string(), two);
  EXPECT_EQ(s1.done, 4);
  EXPECT_EQ(s1.stopped, 1);
  EXPECT_EQ(s2.done, 4);
  test::expect_same_runs((dir / "one.sqlite").string(), (dir / "two.sqlite").string());
  const auto a = Database::open((dir / "one.sqlite").string()).rows();
  ASSERT_EQ(a.size(), 5u);
  EXPECT_EQ(a[2].status, "stopped");
  EXPECT_NE(a[2].message.find("FATAL ERROR"), std::string::npos) << a[2].message;
  EXPECT_FALSE(a[2].responses[0].has_value());
  EXPECT_TRUE(a[0].responses[0].has_value());
  // The first case is the base itself: its responses are the single run's.
  const RunResult base = simulate(read_model_file(kBase).decks[0]);
  const InjuryReport injury = evaluate_injury(base);
  for (const auto& c : injury.modern)
    if (c.name == "HIC15") {
      EXPECT_EQ(*a[0].responses[0], c.value);
    }
  // A larger pulse throws the head further.
  EXPECT_GT(*a[4].responses[1], *a[0].responses[1]);
  EXPECT_GT(*a[0].responses[1], *a[3].responses[1]);
}

TEST(Runner, DatabaseOfAnotherStudyIsAnError) {
  const fs::path dir = scratch("other");
  const auto make = [&](const std::string& cases) {
    return prepare_study(read_study_text(
        study_text("  k1: {path: belts.left_shoulder.k1}\n", "{type: cases, cases: " + cases + "}"),
        (dir / "s.yaml").string()));
  };
  const std::string db = (dir / "s.sqlite").string();
  run_study(make("[{k1: 350}]"), db, {});
  try {
    run_study(make("[{k1: 300}]"), db, {});
    FAIL() << "no error";
  } catch (const StudyError& e) {
    EXPECT_NE(std::string(e.what()).find("the database is of another study"), std::string::npos)
        << e.what();
  }
}

TEST(Program, BadStudyIsExitCodeTwoAndNothingIsRun) {
  HSRI3D_REQUIRE(fs::exists(HSRI3D_BINARY), "the hsri3d program is not built");
  const fs::path dir = scratch("program");
  std::ofstream(dir / "s.yaml") << study_text(
      "  edge: {path: contacts.seat_cushion.edge_constant, range: [0.1, 0.9]}\n",
      "{type: latin_hypercube, runs: 8, seed: 1}");
  std::string out;
  EXPECT_EQ(test::run_program("study run " + (dir / "s.yaml").string(), out), 2) << out;
  EXPECT_NE(out.find("s.yaml:4:3: parameters.edge"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(dir / "s.sqlite"));
}

TEST(Program, RunStatusExport) {
  HSRI3D_REQUIRE(fs::exists(HSRI3D_BINARY), "the hsri3d program is not built");
  const fs::path dir = scratch("export");
  std::ofstream(dir / "s.yaml") << study_text(
      "  k1: {path: contacts.seat_cushion.k1, range: [200, 300]}\n", "{type: sobol, runs: 3}",
      "  hic15: {criterion: HIC15}\n  si: {severity_index: true}\n");
  std::string out;
  ASSERT_EQ(test::run_program("study run " + (dir / "s.yaml").string() + " --jobs 2", out), 0)
      << out;
  ASSERT_EQ(test::run_program("study status " + (dir / "s.sqlite").string(), out), 0) << out;
  EXPECT_NE(out.find("3 done, 0 stopped by a fatal error, 0 failed, 0 to run"), std::string::npos)
      << out;
  ASSERT_EQ(
      test::run_program(
          "study export " + (dir / "s.sqlite").string() + " -o " + (dir / "s.csv").string(), out),
      0)
      << out;
  std::ifstream csv(dir / "s.csv");
  std::string header, row;
  std::getline(csv, header);
  EXPECT_EQ(header,
            "run,status,k1 [lb/in],hic15 [G**2.5 SEC],si [G**2.5 SEC],message,wall_time [s]");
  std::getline(csv, row);
  // Sobol point 1 is the middle of the range.
  EXPECT_EQ(row.rfind("1,done,250,", 0), 0u) << row;
  const auto rows = Database::open((dir / "s.sqlite").string()).rows();
  // The CSV's numbers read back bit for bit.
  const std::string hic = row.substr(11, row.find(',', 11) - 11);
  EXPECT_EQ(std::stod(hic), *rows[0].responses[0]);
}

TEST(Example, TheSampleStudyReadsAndEveryRunsModelIsAcceptable) {
  const PreparedStudy p =
      prepare_study(read_study_file(std::string(HSRI3D_SOURCE_DIR) + "/examples/a045_study.yaml"));
  EXPECT_EQ(p.runs.size(), 200u);
  EXPECT_EQ(p.study.design.kind, Design::Kind::LatinHypercube);
  ASSERT_EQ(p.study.parameters.size(), 3u);
  EXPECT_EQ(p.study.parameters[0].unit, "lb/in");
  EXPECT_EQ(p.study.responses.size(), 7u);
  EXPECT_EQ(p.study.responses[4].unit, "LB");
  EXPECT_NO_THROW(check_runs(p, p.runs, 2));
}

namespace {

// Every connection that writes a study's database, the one that made it and the one a resumed
// study opens, logs ahead (WAL) and syncs the log only at checkpoints (synchronous NORMAL, 1):
// a commit then survives the program being killed (docs/studies.md), and a run's commit costs
// no sync of the disk.
TEST(StudyDatabase, WritingConnectionsLogAheadAndSyncAtCheckpoints) {
  const auto dir = test::fresh_folder("database_settings");
  const PreparedStudy p = prepare_study(
      read_study_text(test::sample_study("  k: {path: contacts.seat_cushion.k1}\n",
                                         "{type: cases, cases: [{k: 200}, {k: 300}]}"),
                      (dir / "s.yaml").string()));
  const std::string path = (dir / "s.sqlite").string();
  {
    const Database made = Database::for_study(path, p.study, p.runs, Shard{});
    EXPECT_EQ(made.setting("journal_mode"), "wal");
    EXPECT_EQ(made.setting("synchronous"), "1");
  }
  const Database resumed = Database::for_study(path, p.study, p.runs, Shard{});
  EXPECT_EQ(resumed.setting("journal_mode"), "wal");
  EXPECT_EQ(resumed.setting("synchronous"), "1");
  // A connection that only reads keeps SQLite's default (FULL, 2): it writes nothing.
  EXPECT_EQ(Database::open(path, false).setting("synchronous"), "2");
}

}  // namespace
