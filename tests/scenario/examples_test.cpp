// The example scenarios run and show what each is meant to show: a045.yaml is the sample deck
// (its results are the deck's, bit for bit); the lateral sled loads the door; the knee bolster
// that moves loads the knees within the tolerance; more belt slack lets the head go further.
// The program is run as a user runs it (hsri3d run), and its results files are read back.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "every_deck.h"
#include "run_command.h"

namespace fs = std::filesystem;

namespace hsri3d {
namespace {

std::string source(const std::string& relative) {
  return std::string(HSRI3D_SOURCE_DIR) + "/" + relative;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path out_dir(const std::string& name) {
  const fs::path d = fs::path(HSRI3D_BINARY_DIR) / "scenario_examples" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// The largest (or smallest) value of a channel, from the JSON summary.
double peak(const nlohmann::json& summary, const std::string& column, const char* which = "max") {
  for (const auto& c : summary.at("channels"))
    if (c.at("column").get<std::string>().rfind(column + " ", 0) == 0)
      return c.at(which).get<double>();
  ADD_FAILURE() << "no channel " << column;
  return NAN;
}

void run(const std::string& scenario, const fs::path& dir) {
  std::string out;
  ASSERT_EQ(test::run_program("run " + source(scenario) + " -o " + dir.string() + " --quiet", out),
            0)
      << out;
}

TEST(Examples, A045ScenarioGivesTheDeckResultsBitForBit) {
  const fs::path d = out_dir("a045_deck"), y = out_dir("a045_yaml");
  run("examples/a045.deck", d);
  run("examples/a045.yaml", y);
  // The printed pages and the time history are the same; the results name their input file.
  EXPECT_EQ(read_text((d / "a045.txt").string()), read_text((y / "a045.txt").string()));
  auto body = [](const std::string& csv) { return csv.substr(csv.find('\n')); };
  EXPECT_EQ(body(read_text((d / "a045.csv").string())), body(read_text((y / "a045.csv").string())));
  // The summary carries the scenario that produced it.
  const auto j = nlohmann::json::parse(read_text((y / "a045.json").string()));
  EXPECT_EQ(j.at("scenario").at("yaml").get<std::string>(),
            read_text(source("examples/a045.yaml")));
  EXPECT_EQ(j.at("scenario").at("run").get<int>(), 1);
}

TEST(Examples, TheHtmlReportCarriesItsScenario) {
  const fs::path d = out_dir("report");
  std::string out;
  ASSERT_EQ(test::run_program("report " + source("examples/lateral_sled.yaml") + " -o " +
                                  (d / "lateral_sled.html").string(),
                              out),
            0)
      << out;
  const std::string html = read_text((d / "lateral_sled.html").string());
  EXPECT_NE(html.find("<details class=\"scenario\">"), std::string::npos);
  // The scenario as written, HTML-escaped ("&quot;" for its quotes).
  EXPECT_NE(html.find("title: &quot;LATERAL SLED TEST, 15 G, LAP BELT, RIGID DOOR&quot;"),
            std::string::npos);
}

// Every deck of examples/ and tests/fixtures/, converted by `hsri3d convert` to a scenario and
// that scenario converted back to a deck, and all three run: the printed pages, the time
// history and the summary file are the deck's, bit for bit (a CSV's first line names the
// input file). A deck whose Q cards read other logical units (all_cards.deck) gives a
// scenario with their cards inline, so the deck written back runs without its units.
class EveryDeckRun : public ::testing::TestWithParam<test::DeckCase> {};

TEST_P(EveryDeckRun, ItsScenarioAndTheDeckWrittenBackGiveTheSameResults) {
  auto after_first_line = [](const std::string& text) { return text.substr(text.find('\n')); };
  // The summary file names its input file.
  auto without_source = [](const std::string& text) {
    return std::regex_replace(text, std::regex("\"source\":\"[^\"]*\""), "\"source\":\"\"");
  };
  {
    const test::DeckCase& deck = GetParam();
    const std::string stem = fs::path(deck.path).stem().string();
    const fs::path d = out_dir(stem + "_deck"), y = out_dir(stem + "_yaml"),
                   back = out_dir(stem + "_back");
    // A run writes its movie file to unit 1, so the runs read copies of the units.
    std::string units;
    for (const auto& [n, path] : deck.units) {
      const fs::path copy = d / ("unit" + std::to_string(n) + ".deck");
      fs::copy_file(path, copy);
      units += " --unit " + std::to_string(n) + "=" + copy.string();
    }
    const std::string yaml = (y / (stem + ".yaml")).string();
    const std::string deck2 = (back / (stem + ".deck")).string();
    std::string out;
    ASSERT_EQ(test::run_program("convert " + source(deck.path) + " -o " + yaml + units, out), 0)
        << out;
    ASSERT_EQ(test::run_program("convert " + yaml + " -o " + deck2, out), 0) << out;
    EXPECT_EQ(read_text(deck2).find("\nQ"), std::string::npos) << deck2 << ": no Q card";
    // The same exit code (a fatal error stops some of them: code 3).
    const std::string options = " --quiet --date \"JAN 1, 1971\"";
    const int code =
        test::run_program("run " + source(deck.path) + " -o " + d.string() + units + options, out);
    EXPECT_TRUE(code == 0 || code == 3) << deck.path << ": " << out;
    EXPECT_EQ(test::run_program("run " + yaml + " -o " + y.string() + options, out), code) << out;
    EXPECT_EQ(test::run_program("run " + deck2 + " -o " + back.string() + options, out), code)
        << out;
    int compared = 0;
    for (const auto& f : fs::directory_iterator(d)) {
      const std::string name = f.path().filename().string(), ext = f.path().extension().string();
      if (ext != ".txt" && ext != ".csv" && ext != ".debug" && ext != ".summary") continue;
      const std::string want = read_text(f.path().string());
      for (const fs::path& other : {y, back}) {
        const std::string got = read_text((other / name).string());
        if (ext == ".csv")
          EXPECT_EQ(after_first_line(want), after_first_line(got))
              << deck.path << " and " << (other / name).string();
        else if (ext == ".summary")
          EXPECT_EQ(without_source(want), without_source(got))
              << deck.path << " and " << (other / name).string();
        else
          EXPECT_EQ(want, got) << deck.path << " and " << (other / name).string();
      }
      ++compared;
    }
    EXPECT_GE(compared, 2) << deck.path;
  }
}

INSTANTIATE_TEST_SUITE_P(EveryDeck, EveryDeckRun, ::testing::ValuesIn(test::every_deck()),
                         [](const ::testing::TestParamInfo<test::DeckCase>& i) {
                           return test::deck_case_name(i.param);
                         });

// Every subcommand that takes a deck takes a scenario, told apart by its content: the sample
// scenario under a name without .yaml, and the sample deck under a name ending in .yaml.
TEST(Examples, EverySubcommandThatTakesADeckTakesAScenarioWhateverItsName) {
  const fs::path d = out_dir("any_name");
  fs::copy_file(source("examples/a045.yaml"), d / "sample.input");
  fs::copy_file(source("examples/a045.deck"), d / "deck.yaml");
  const std::string scenario = (d / "sample.input").string();
  std::string out;
  for (const std::string& file : {scenario, (d / "deck.yaml").string()})
    EXPECT_EQ(test::run_program("check " + file, out), 0) << file << ": " << out;
  EXPECT_EQ(test::run_program("run " + scenario + " -o " + (d / "run").string() + " --quiet", out),
            0)
      << out;
  EXPECT_TRUE(fs::exists(d / "run" / "sample.txt"));
  EXPECT_EQ(test::run_program("injury " + scenario, out), 0) << out;
  EXPECT_EQ(test::run_program(
                "compare " + scenario + " --reference " + source("data/reference/a045"), out),
            0)
      << out;
  EXPECT_EQ(test::run_program("export mme " + scenario + " -o " + (d / "mme").string(), out), 0)
      << out;
  EXPECT_EQ(test::run_program("correlate " + scenario + " " + source("examples/a045-test"), out), 0)
      << out;
  // The movie of the sample run, drawn with the contacts and ellipsoids of its scenario.
  ASSERT_EQ(test::run_program("run " + source("examples/a045.deck") + " -o " +
                                  (d / "movie").string() + " --quiet --recording 1",
                              out),
            0)
      << out;
  fs::path movie;
  for (const auto& f : fs::directory_iterator(d / "movie"))
    if (f.path().extension() == ".movie") movie = f.path();
  ASSERT_FALSE(movie.empty());
  EXPECT_EQ(test::run_program("picture " + movie.string() + " --deck " + scenario +
                                  " --begin 0 --final 0.01 --svg " + (d / "svg").string(),
                              out),
            0)
      << out;
}

TEST(Examples, LateralSledLoadsTheDoor) {
  const fs::path d = out_dir("lateral_sled");
  run("examples/lateral_sled.yaml", d);
  const auto j = nlohmann::json::parse(read_text((d / "lateral_sled.json").string()));
  // Contact 3 is the door, ellipsoid 5 the left side of the torso (numbered as listed).
  const double door = peak(j, "contact_3_ellipsoid_5_force");
  EXPECT_GT(door, 500.0);    // lb: the door stops the torso
  EXPECT_LT(door, 20000.0);  // lb: a bounded load
  // The torso moves left relative to the sled (the occupant's displacements are printed
  // relative to the vehicle) across the 26.5 mm gap between its side and the door, and into
  // the door by less than the door's penetration limit (0.1 m).
  const double gap = (0.25 - 0.1346 - 0.0889) / 0.0254;  // in
  const double most_left = peak(j, "torso_y_disp", "min");
  EXPECT_LT(most_left, -gap);
  EXPECT_GT(most_left, -(gap + 0.1 / 0.0254));
}

TEST(Examples, MovingKneeBolsterLoadsTheKnees) {
  const fs::path d = out_dir("knee_bolster");
  run("examples/knee_bolster.yaml", d);
  const auto j = nlohmann::json::parse(read_text((d / "knee_bolster.json").string()));
  const double knee = peak(j, "knee_force");
  EXPECT_GT(knee, 1500.0);  // lb: above the report's knee tolerance (X card default)
  // At most the bolster's spring at its penetration limit plus its damping at 48 km/h, in lb.
  const double most = (60e3 * 0.12 + 1000.0 * 48 / 3.6) / 4.4482216152605;
  EXPECT_LT(knee, most);
  // The knee force is the bolster's push on the knee ellipsoid (contact 3, ellipsoid 3).
  EXPECT_NEAR(peak(j, "contact_3_ellipsoid_3_force"), knee, 0.05 * knee);
}

TEST(Examples, MoreBeltSlackLetsTheHeadGoFurther) {
  const fs::path d = out_dir("belt_slack_variants");
  run("examples/belt_slack_variants.yaml", d);
  // The head's forward excursion relative to the car: each 50 mm of slack lets it go about
  // that much further (at least an inch more each time).
  double last = 0.0;
  for (int run = 1; run <= 3; ++run) {
    const auto j = nlohmann::json::parse(
        read_text((d / ("belt_slack_variants-" + std::to_string(run) + ".json")).string()));
    const double forward = peak(j, "head_x_disp");
    if (run > 1) {
      EXPECT_GT(forward, last + 1.0) << "run " << run;
    }
    last = forward;
  }
}

}  // namespace
}  // namespace hsri3d
