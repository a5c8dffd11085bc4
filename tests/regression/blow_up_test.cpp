// Decks built to blow up (docs/reliability.md): the sample deck with one card changed so that
// the numbers of the run overflow. Where the deck reader refuses the card, the test asserts the
// reader's message; where it lets the card through, the run must stop with a named fatal error
// of Table 19's style at the step where it happened, keep what it established before, and no
// output may carry NaN or Inf.
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <regex>
#include <sstream>

#include "hsri3d/deck/deck.h"
#include "hsri3d/injury/injury.h"
#include "hsri3d/output/injury_pages.h"
#include "hsri3d/output/page.h"
#include "hsri3d/output/printed_input.h"
#include "hsri3d/output/printed_output.h"
#include "hsri3d/output/results_json.h"
#include "hsri3d/simulation/finite_check.h"
#include "hsri3d/simulation/simulate.h"
#include "run_command.h"

namespace hsri3d {
namespace {

namespace fs = std::filesystem;

std::string sample_text() {
  std::ifstream in(std::string(HSRI3D_SOURCE_DIR) + "/examples/a045.deck");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The sample deck with the line that begins `prefix` replaced by `card` (exactly one such line).
std::string sample_with(const std::string& prefix, const std::string& card) {
  std::istringstream in(sample_text());
  std::string line, out;
  int replaced = 0;
  while (std::getline(in, line)) {
    if (line.rfind(prefix, 0) == 0) {
      line = card;
      ++replaced;
    }
    out += line + '\n';
  }
  EXPECT_EQ(replaced, 1) << prefix;
  return out;
}

// The reader's complaint about a deck it refuses ("" when it reads the deck).
std::string reader_error(const std::string& deck) {
  try {
    read_deck_text(deck, "blow_up.deck");
  } catch (const DeckError& e) {
    return e.what();
  }
  return "";
}

// Every "nan" or "inf" word in an output text (case-insensitive, not inside a longer word).
std::vector<std::string> non_finite_words(const std::string& text) {
  static const std::regex word("(^|[^A-Za-z])(-?(nan|inf|infinity))(?=$|[^A-Za-z])",
                               std::regex::icase);
  std::vector<std::string> found;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), word); it != std::sregex_iterator();
       ++it)
    found.push_back((*it)[2]);
  return found;
}

std::string file_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct StoppedRun {
  RunResult run;
  std::string pages;
};

StoppedRun run_deck(const std::string& deck) {
  const Model m = read_deck_text(deck, "blow_up.deck").decks.at(0);
  StoppedRun r{simulate(m), ""};
  std::ostringstream out;
  PageWriter pages(out, m.title, "JAN 1, 1971");
  write_input_pages(pages, m);
  write_output_pages(pages, r.run);
  write_injury_pages(pages, r.run, evaluate_injury(r.run));
  r.pages = out.str();
  return r;
}

// What every stopped run must show: a named fatal error (one message, the last), a stop time
// before T_max, only finite numbers in what it recorded, no NaN or Inf on its pages.
void expect_stopped_cleanly(const StoppedRun& r, const std::string& named) {
  ASSERT_FALSE(r.run.completed);
  ASSERT_FALSE(r.run.messages.empty());
  const RunMessage& last = r.run.messages.back();
  EXPECT_EQ(last.kind, RunMessage::Kind::Fatal);
  EXPECT_NE(last.text.find(named), std::string::npos) << last.text;
  EXPECT_EQ(r.run.stop_reason, last.text);
  EXPECT_LT(r.run.stop_time, r.run.model.switches.t_max);
  EXPECT_GE(last.time, r.run.stop_time);
  for (const auto& p : r.run.points) {
    finite_check::Finder f;
    finite_check::add(f, p);
    EXPECT_FALSE(f.found()) << f.first() << " at " << p.time;
  }
  for (const auto& s : r.run.steps) {
    finite_check::Finder f;
    finite_check::add(f, s);
    EXPECT_FALSE(f.found()) << f.first() << " at " << s.time;
  }
  EXPECT_TRUE(non_finite_words(r.pages).empty()) << non_finite_words(r.pages).front();
}

TEST(BlowUp, TheWordCheckFindsWhatItLooksFor) {
  // The check of the outputs below would pass on anything if it found nothing.
  EXPECT_EQ(non_finite_words("  0.12  NAN -INF 3 inf\n1,nan,2"),
            (std::vector<std::string>{"NAN", "-INF", "inf", "nan"}));
  EXPECT_TRUE(non_finite_words("INFINITE FINAL NANCY INFO STATE NOT FINITE").empty());
}

TEST(BlowUp, TheCheckNamesTheFirstQuantityThatIsNotFinite) {
  StepSample s;
  s.belt_force[2] = NAN;
  s.chest_force = INFINITY;
  const VecX zero = VecX::Zero(12);
  try {
    require_finite_step(0.0125, zero, zero, zero, s, nullptr);
    FAIL() << "no error";
  } catch (const NonFiniteStateError& e) {
    // chest force comes before the belt forces in a step sample
    EXPECT_STREQ(e.what(), "AT TIME =   0.0125 FATAL ERROR, STATE NOT FINITE: CHEST FORCE");
    EXPECT_EQ(e.quantity(), "CHEST FORCE");
    EXPECT_DOUBLE_EQ(e.time(), 0.0125);
  }
  s.chest_force = 0.0;
  PrintPoint p;
  p.segments[1].angle_rates.y() = -INFINITY;
  VecX zd = VecX::Zero(12);
  EXPECT_THROW(require_finite_step(0.01, zero, zd, zero, StepSample{}, &p), NonFiniteStateError);
  try {
    require_finite_step(0.01, zero, zd, zero, StepSample{}, &p);
  } catch (const NonFiniteStateError& e) {
    EXPECT_EQ(e.quantity(), "HEAD ANGLE RATE(2)");
  }
  zd[7] = NAN;
  try {
    require_finite_step(0.01, zero, zd, zero, s, &p);
    FAIL() << "no error";
  } catch (const NonFiniteStateError& e) {
    EXPECT_EQ(e.quantity(), "GENERALIZED VELOCITY(8)");
  }
  // A finite step passes.
  const PrintPoint finite;
  EXPECT_NO_THROW(require_finite_step(0.01, zero, zero, zero, StepSample{}, &finite));
  // The accelerations are checked; when one is not finite, the shares of Q are named before
  // it. (A share that is not finite always makes an acceleration so: the decks below.)
  VecX zdd = zero;
  zdd[4] = NAN;
  try {
    const VecX contact = VecX::Constant(12, INFINITY);
    require_finite_accelerations(0.02, zdd, zero, zero, contact, zero, zero);
    FAIL() << "no error";
  } catch (const NonFiniteStateError& e) {
    EXPECT_EQ(e.quantity(), "CONTACT FORCE(1)");
  }
  try {
    require_finite_accelerations(0.02, zdd, zero, zero, zero, zero, zero);
    FAIL() << "no error";
  } catch (const NonFiniteStateError& e) {
    EXPECT_EQ(e.quantity(), "GENERALIZED ACCELERATION(5)");
  }
  EXPECT_NO_THROW(require_finite_accelerations(0.02, zero, zero, zero, zero, zero, zero));
}

TEST(BlowUp, TheCheckOfAStepThatPassesSeesWhatTheNamingCheckSees) {
  // A step is first checked without names (a sum of v * 0 over its values) and looked at again
  // with names only when that sum is not 0. The extremes of the finite numbers pass it ...
  const VecX zero = VecX::Zero(12);
  StepSample s;
  s.chest_force = std::numeric_limits<double>::max();
  s.belt_force[1] = -std::numeric_limits<double>::max();
  s.head_acceleration.x() = std::numeric_limits<double>::denorm_min();
  s.ellipsoid_force[3] = -0.0;
  PrintPoint p;
  p.interactions.push_back({});
  p.interactions[0].normal.z() = std::numeric_limits<double>::max();
  p.energy.rotational[2] = std::numeric_limits<double>::lowest();
  EXPECT_NO_THROW(require_finite_step(0.01, zero, zero, zero, s, &p));
  // ... and each kind of number that is not finite fails it, wherever it is: in an interaction
  // (its values are checked in a loop of their own), in the last value of a print point (the
  // legs' rotational energy), in the first of a step (the time); the name is the naming
  // check's.
  for (const double bad :
       {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
        -std::numeric_limits<double>::infinity()}) {
    PrintPoint q = p;
    q.interactions[0].ellipsoid = 3;
    q.interactions[0].contact = 7;
    q.interactions[0].normal.z() = bad;
    try {
      require_finite_step(0.01, zero, zero, zero, s, &q);
      ADD_FAILURE() << "no error for " << bad;
    } catch (const NonFiniteStateError& e) {
      EXPECT_EQ(e.quantity(), "ELLIPSOID 3 CONTACT 7 INTERACTION") << bad;
    }
    q = p;
    q.energy.rotational[2] = bad;
    try {
      require_finite_step(0.01, zero, zero, zero, s, &q);
      ADD_FAILURE() << "no error for " << bad;
    } catch (const NonFiniteStateError& e) {
      EXPECT_EQ(e.quantity(), "ROTATIONAL KINETIC ENERGY(3)") << bad;
    }
    try {
      require_finite_step(bad, zero, zero, zero, s, &p);
      ADD_FAILURE() << "no error for " << bad;
    } catch (const NonFiniteStateError& e) {
      EXPECT_EQ(e.quantity(), "TIME") << bad;
    }
  }
}

// A field right-adjusted in its 10 columns (the reader wants E-format numbers so).
std::string field(const std::string& text) { return std::string(10 - text.size(), ' ') + text; }

TEST(BlowUp, ZeroMassAfterADivision) {
  // A positive mass and positive body dimensions each pass the reader, but the moments of
  // inertia computed from them (m (h^2 + w^2) / 12, ...) underflow to zero.
  const std::string deck =
      sample_with("A2.", "A-2.      " + field("1.E-300") + field("1.E-10") + field("1.E-10") +
                             field("1.E-10") + "6.        6.");
  ASSERT_EQ(reader_error(deck), "");
  const StoppedRun r = run_deck(deck);
  expect_stopped_cleanly(r, "AT TIME =   0.0000 FATAL ERROR, MASS MATRIX NOT POSITIVE DEFINITE");
  EXPECT_EQ(r.run.points.size(), 0u);  // nothing established at t = 0
}

TEST(BlowUp, AHeadOfAlmostNoMassRunsWithFiniteNumbers) {
  // A head of 1E-300 lb s^2/in (its moments of inertia as the sample's): the accelerations are
  // large but finite, and the run goes to its end with every number finite.
  const std::string deck = sample_with(
      "A2.", "A2.       " + field("1.E-300") + ".3672     .442      .221      6.        6.");
  ASSERT_EQ(reader_error(deck), "");
  const StoppedRun r = run_deck(deck);
  EXPECT_TRUE(r.run.completed) << r.run.stop_reason;
  EXPECT_EQ(r.run.points.size(), 41u);
  for (const auto& p : r.run.points) {
    finite_check::Finder f;
    finite_check::add(f, p);
    EXPECT_FALSE(f.found()) << f.first() << " at " << p.time;
  }
  EXPECT_TRUE(non_finite_words(r.pages).empty());
}

TEST(BlowUp, AContactOfInfiniteStiffness) {
  // The back seat (contact 1, J card field 4: the linear elastic constant k1, lb/in) made
  // infinitely stiff. Infinity itself is refused by the reader, with its field named ...
  const std::string j1_rest = "5.31      1.57      1.        15.";
  const std::string infinite =
      sample_with("J1.", "J1.       1.        -1.       " + field("1E999") + j1_rest);
  EXPECT_EQ(reader_error(infinite),
            "blow_up.deck:25: error: card J field 4 (linear elastic coefficient k1, lb/in): the "
            "number \"1E999\" is out of range in columns 31-40");
  // ... the largest finite constant is not: the torso reaches the seat back, the forces grow
  // without bound and the step is halved until the report's limit stops the run (Table 19).
  const std::string stiff =
      sample_with("J1.", "J1.       1.        -1.       " + field("1.7E308") + j1_rest);
  ASSERT_EQ(reader_error(stiff), "");
  const StoppedRun r = run_deck(stiff);
  expect_stopped_cleanly(r, "FATAL ERROR, MAXIMUM NUMBER OF INTERVAL SUBDIVISION EXCEEDED.");
  EXPECT_GT(r.run.stop_time, 0.1);
  EXPECT_GE(r.run.points.size(), 20u);  // kept: every print time before
}

TEST(BlowUp, APulseOf1E30g) {
  // The sample's sled pulse up to 0.09 s, then a ramp to 1E30 g at 0.1 s: the run is the
  // sample's up to 0.09 s, then stops with a named error; what it established before is kept.
  const std::string deck = sample_with("N1.       .1 ", "N1.       .1        " + field("-1E30"));
  ASSERT_EQ(reader_error(deck), "");
  const StoppedRun r = run_deck(deck);
  expect_stopped_cleanly(r, "FATAL ERROR, MAXIMUM NUMBER OF INTERVAL SUBDIVISION EXCEEDED.");
  EXPECT_NEAR(r.run.stop_time, 0.09, 1e-9);
  const RunResult sample = simulate(read_deck_text(sample_text(), "a045.deck").decks.at(0));
  ASSERT_EQ(r.run.points.size(), 19u);  // 0 to 0.09 s every 0.005 s
  for (size_t i = 0; i < r.run.points.size(); ++i) {
    EXPECT_DOUBLE_EQ(r.run.points[i].time, sample.points[i].time);
    EXPECT_EQ(r.run.points[i].segments[0].position, sample.points[i].segments[0].position);
  }
}

TEST(BlowUp, ATorsoThrownAt1E150InchesPerSecondStopsAsNotFinite) {
  // E card field 2 (torso x velocity): the kinetic energy (1E299 in lb) is still finite at t = 0,
  // the first step drives the torso 1E146 in into the seat and the contact force (k1 d + k2 d^2
  // + k3 d^3) overflows: the new named error, naming the force element, at that step.
  const std::string deck = sample_with("E19.4", "E19.4     " + field("1E150") +
                                                    "0.        0.        18.       0.        "
                                                    "0.        0.");
  ASSERT_EQ(reader_error(deck), "");
  const StoppedRun r = run_deck(deck);
  expect_stopped_cleanly(r, "AT TIME =   0.0002 FATAL ERROR, STATE NOT FINITE: CONTACT FORCE(1)");
  ASSERT_EQ(r.run.points.size(), 1u);  // t = 0 is kept
  EXPECT_DOUBLE_EQ(r.run.points[0].segments[0].velocity.x(), 1e150);
}

TEST(BlowUp, TheProgramStopsWithExitCode3AndWritesOnlyFiniteFiles) {
  const fs::path dir = fs::temp_directory_path() / ("hsri3d-blow-up-" + std::to_string(getpid()));
  fs::create_directories(dir);
  const std::map<std::string, std::string> decks = {
      {"pulse", sample_with("N1.       .1 ", "N1.       .1        " + field("-1E30"))},
      {"thrown", sample_with("E19.4", "E19.4     " + field("1E150") +
                                          "0.        0.        18.       0.        0.        0.")}};
  for (const auto& [stem, text] : decks) {
    const fs::path deck = dir / (stem + ".deck");
    std::ofstream(deck) << text;
    std::string output;
    const int code = test::run_program(
        "run " + deck.string() + " -q --recording 3 --date 'JAN 1, 1971' -o " + dir.string(),
        output);
    EXPECT_EQ(code, 3) << output;
    EXPECT_NE(output.find(stem == "pulse" ? "MAXIMUM NUMBER OF INTERVAL SUBDIVISION EXCEEDED"
                                          : "STATE NOT FINITE: CONTACT FORCE(1)"),
              std::string::npos)
        << output;
    for (const char* ext : {".txt", ".csv", ".json", ".summary", ".movie"}) {
      const fs::path file = dir / (stem + ext);
      ASSERT_TRUE(fs::exists(file)) << file;
      const std::string text = file_text(file);
      EXPECT_GT(text.size(), 100u) << file;
      const auto words = non_finite_words(text);
      EXPECT_TRUE(words.empty()) << file << ": " << words.front();
    }
    // The pages end with the fatal error; no field of them was too wide to print.
    const std::string pages = file_text(dir / (stem + ".txt"));
    EXPECT_NE(pages.find(" RUN STOPPED AT TIME = "), std::string::npos);
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace hsri3d
