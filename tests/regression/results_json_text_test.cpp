// The JSON summary written as it goes (results_json_text, output/json_writer.h) against the
// summary as it was built before: a tree of nlohmann values dumped with indent 1 (kept here as
// the reference). The same bytes for the sample run, for a run that stopped with messages, and
// for titles and values the escaping and the number formatting must handle.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "hsri3d/deck/deck.h"
#include "hsri3d/injury/injury.h"
#include "hsri3d/output/results_json.h"
#include "hsri3d/simulation/simulate.h"

namespace hsri3d {
namespace {

nlohmann::json number(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

// The summary as write_results_json built it until the writer replaced the tree.
std::string reference_text(const ResultsFile& t, const std::string& csv_name,
                           const std::string& fingerprint) {
  nlohmann::ordered_json j;
  j["format"] = "hsri3d-results-json";
  j["format_version"] = kResultsFormatVersion;
  j["hsri3d_version"] = t.hsri3d_version;
  j["title"] = t.title;
  j["deck"] = {{"source", t.deck_source}, {"number", t.deck_number}};
  j["units"] = "inches, degrees, pounds, seconds; linear accelerations in g (386.4 in/s^2)";
  j["time_history"] = {
      {"file", csv_name},
      {"rows", t.times.size()},
      {"columns", t.channels.size() + 1},
      {"fingerprint", fingerprint},
      {"first_time_s", t.times.empty() ? nlohmann::json(nullptr) : number(t.times.front())},
      {"last_time_s", t.times.empty() ? nlohmann::json(nullptr) : number(t.times.back())}};
  j["controls"] = t.controls;
  if (!t.scenario.empty()) j["scenario"] = {{"run", t.deck_number}, {"yaml", t.scenario}};
  j["run"] = {{"completed", t.completed},
              {"stop_time_s", number(t.stop_time)},
              {"stop_reason", t.stop_reason},
              {"statistics", t.statistics}};
  nlohmann::ordered_json messages = nlohmann::ordered_json::array();
  for (const auto& m : t.messages)
    messages.push_back({{"kind", m.kind}, {"time_s", number(m.time)}, {"text", m.text}});
  j["messages"] = messages;
  nlohmann::ordered_json contacts = nlohmann::ordered_json::array();
  for (const auto& c : t.contacts) contacts.push_back({{"number", c.number}, {"name", c.name}});
  j["contacts"] = contacts;
  nlohmann::ordered_json ellipsoids = nlohmann::ordered_json::array();
  for (const auto& e : t.ellipsoids)
    ellipsoids.push_back({{"number", e.number}, {"name", e.name}, {"segment", e.segment}});
  j["ellipsoids"] = ellipsoids;
  nlohmann::ordered_json chans = nlohmann::ordered_json::array();
  for (size_t c = 0; c < t.channels.size(); ++c) {
    const auto& ch = t.channels[c];
    nlohmann::ordered_json o = {{"column", ch.column()},
                                {"number", ch.number},
                                {"group", ch.group},
                                {"name", ch.name},
                                {"unit", ch.unit}};
    const ChannelPeaks k = channel_peaks(t, c);
    if (k.found) {
      o["max"] = k.max;
      o["max_time_s"] = k.max_time;
      o["min"] = k.min;
      o["min_time_s"] = k.min_time;
      o["peak"] = k.peak;
      o["peak_time_s"] = k.peak_time;
    }
    chans.push_back(o);
  }
  j["channels"] = chans;
  j["injury"] = t.injury;
  if (!t.correlation.is_null()) j["correlation"] = t.correlation;
  return j.dump(1) + "\n";
}

ResultsFile sample_table() {
  const Model m =
      read_deck_file(std::string(HSRI3D_SOURCE_DIR) + "/examples/a045.deck").decks.at(0);
  const RunResult run = simulate(m);
  ResultsFile t = tabulate(run);
  t.injury = injury_to_json(evaluate_injury(run));
  return t;
}

TEST(ResultsJsonText, SampleRunSameBytesAsTheTreeDump) {
  const ResultsFile t = sample_table();
  ASSERT_EQ(t.channels.size(), 293u);
  const std::string text = results_json_text(t, "a045.csv", "04a0d839a9ca944b");
  EXPECT_GT(text.size(), 80000u);
  EXPECT_EQ(text, reference_text(t, "a045.csv", "04a0d839a9ca944b"));
}

TEST(ResultsJsonText, StoppedRunsEscapesAndNonFiniteValuesSameBytes) {
  ResultsFile t = sample_table();
  t.title = "TAB\tQUOTE\" BACKSLASH\\ \xc3\xa9T\xc3\xa9 \x01";
  t.scenario = "occupant:\n  name: \"sled\"\n";
  t.completed = false;
  t.stop_time = std::numeric_limits<double>::quiet_NaN();
  t.stop_reason = "AT TIME =   0.0650 FATAL ERROR";
  t.messages = {{"warning", 0.01, "NEGATIVE SET"}, {"fatal", 0.065, "line\nbreak"}};
  t.rows.at(2).at(5) = std::numeric_limits<double>::infinity();  // skipped by the peaks
  t.correlation = {{"rating", 0.87}, {"channels", {"head_x_accel [g]"}}};
  EXPECT_EQ(results_json_text(t, "r.csv", ""), reference_text(t, "r.csv", ""));
  t.times.clear();
  t.rows.clear();
  t.channels.clear();
  t.messages.clear();
  t.contacts.clear();
  t.controls = nlohmann::json::object();
  EXPECT_EQ(results_json_text(t, "r.csv", ""), reference_text(t, "r.csv", ""));
}

}  // namespace
}  // namespace hsri3d
