// Golden runs: the sample run (examples/a045.deck) and the fixture decks (tests/fixtures/decks/)
// as they were before the run's code was reorganized for speed, stored in tests/fixtures/golden/.
// Every channel of every golden run must agree with a run today to 1e-9 relative (1e-12
// absolute near zero):
//   <deck>/channels.csv  every channel of the run (output/channels.h) at every print point, and
//                        every injury channel (StepSample) at every established step, written
//                        with 17 significant digits (a double read back exactly);
//   <deck>/injury.json   the injury evaluation (every number at full precision);
//   <deck>/run.txt, run.csv, run.json  what `hsri3d run` writes (printed pages, results files).
// The printed pages and results files round their numbers (to the printed digits, or 10
// significant digits): there a number may also differ by one unit of its last printed digit
// (a value within 1e-9 of a rounding boundary may round the other way); integers (counts, step
// numbers) and all text must be equal. docs/performance.md says how the files were made.
//
// HSRI3D_WRITE_GOLDEN=1 writes the files anew instead of comparing (only when a change of
// results is intended and explained).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "hsri3d/deck/deck.h"
#include "hsri3d/injury/injury.h"
#include "hsri3d/output/channels.h"
#include "hsri3d/simulation/simulate.h"
#include "run_command.h"

namespace fs = std::filesystem;

namespace hsri3d {
namespace {

const fs::path kSource = HSRI3D_SOURCE_DIR;
const fs::path kGolden = kSource / "tests/fixtures/golden";

struct GoldenDeck {
  std::string name;       // folder under tests/fixtures/golden
  fs::path deck;          // the deck
  std::string unit_args;  // extra arguments of hsri3d run (input units)
  std::map<int, std::string> units;
};

// all_cards_unit1.deck is not a deck of its own: all_cards.deck reads it as input unit 1.
std::vector<GoldenDeck> golden_decks() {
  const fs::path decks = kSource / "tests/fixtures/decks";
  const std::string unit1 = (decks / "all_cards_unit1.deck").string();
  return {
      {"a045", kSource / "examples/a045.deck", "", {}},
      {"all_cards", decks / "all_cards.deck", "--unit 1=" + unit1, {{1, unit1}}},
      {"energy_conservation", decks / "energy_conservation.deck", "", {}},
  };
}

void PrintTo(const GoldenDeck& g, std::ostream* os) { *os << g.name; }

bool writing() {
  const char* w = std::getenv("HSRI3D_WRITE_GOLDEN");
  return w != nullptr && std::string(w) == "1";
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_text(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

std::string full(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// Every channel of the run at full precision: the print-point channels, then the step samples.
std::string channels_text(const RunResult& run) {
  std::ostringstream o;
  const auto chans = channels::run_channels(run);
  o << "time";
  for (const auto& c : chans) o << ',' << c.column();
  o << '\n';
  for (const auto& p : run.points) {
    o << full(p.time);
    for (const auto& c : chans) o << ',' << full(channels::channel_value(c, p, run.model));
    o << '\n';
  }
  o << "step time,head_a_x,head_a_y,head_a_z,head_ab_x,head_ab_y,head_ab_z,chest_ab_x,chest_ab_y,"
       "chest_ab_z,head_alpha_x,head_alpha_y,head_alpha_z,head_angle_acc_yaw,head_angle_acc_pitch,"
       "head_angle_acc_roll,chest_force,ellipsoid_force_1..10,belt_force_1..8,neck_angles_3,"
       "hip_angles_3\n";
  for (const auto& s : run.steps) {
    o << full(s.time);
    auto v3 = [&](const Vec3& v) {
      for (int i = 0; i < 3; ++i) o << ',' << full(v[i]);
    };
    v3(s.head_acceleration);
    v3(s.head_acceleration_b);
    v3(s.chest_acceleration_b);
    v3(s.head_angular_acceleration_b);
    v3(s.head_angle_accelerations);
    o << ',' << full(s.chest_force);
    for (double f : s.ellipsoid_force) o << ',' << full(f);
    for (double f : s.belt_force) o << ',' << full(f);
    v3(s.relative_angles[0]);
    v3(s.relative_angles[1]);
    o << '\n';
  }
  o << "completed," << run.completed << ",stop_time," << full(run.stop_time) << ",steps,"
    << run.statistics.steps << ",evaluations," << run.statistics.evaluations << '\n';
  for (const auto& m : run.messages) o << "message," << full(m.time) << ',' << m.text << '\n';
  return o.str();
}

// A number token: its value, whether it is an integer (no point, no exponent), and the unit of
// its last printed digit.
struct Number {
  double value = 0.0;
  bool integer = true;
  double last_digit = 1.0;
};

bool starts_number(const std::string& s, size_t i) {
  auto digit = [&](size_t k) { return k < s.size() && std::isdigit((unsigned char)s[k]); };
  if (digit(i)) return true;
  if (s[i] == '.' && digit(i + 1)) return true;
  if ((s[i] == '-' || s[i] == '+') && (digit(i + 1) || (s[i + 1] == '.' && digit(i + 2))))
    return true;
  return false;
}

Number scan_number(const std::string& s, size_t& i) {
  Number n;
  const char* begin = s.c_str() + i;
  char* end = nullptr;
  n.value = std::strtod(begin, &end);
  const std::string tok(begin, static_cast<size_t>(end - begin));
  i += tok.size();
  int decimals = 0, exponent = 0;
  const size_t e = tok.find_first_of("eE");
  const std::string mantissa = tok.substr(0, e);
  if (e != std::string::npos) {
    n.integer = false;
    exponent = std::atoi(tok.c_str() + e + 1);
  }
  const size_t dot = mantissa.find('.');
  if (dot != std::string::npos) {
    n.integer = false;
    decimals = static_cast<int>(mantissa.size() - dot - 1);
  }
  n.last_digit = std::pow(10.0, exponent - decimals);
  return n;
}

// Compares two texts token by token. Returns "" when they agree, else where they first differ.
std::string compare_text(const std::string& golden, const std::string& now, bool rounded) {
  size_t i = 0, j = 0;
  int line = 1;
  while (i < golden.size() && j < now.size()) {
    if (starts_number(golden, i) && starts_number(now, j)) {
      const size_t i0 = i, j0 = j;
      const Number a = scan_number(golden, i), b = scan_number(now, j);
      const std::string ta = golden.substr(i0, i - i0), tb = now.substr(j0, j - j0);
      bool ok;
      if (a.integer && b.integer) {
        ok = ta == tb;
      } else {
        double tol = std::max(1e-12, 1e-9 * std::max(std::abs(a.value), std::abs(b.value)));
        if (rounded) tol = std::max(tol, 1.0001 * std::max(a.last_digit, b.last_digit));
        ok = std::abs(a.value - b.value) <= tol || (std::isnan(a.value) && std::isnan(b.value));
      }
      if (!ok) return "line " + std::to_string(line) + ": golden " + ta + ", now " + tb;
      continue;
    }
    // Runs of blanks are one separator: a printed column right-aligns its number, so a value
    // printed as 0.0 in one run and 0.1900E-14 in the other differs in its leading blanks.
    if (golden[i] == ' ' && now[j] == ' ') {
      while (i < golden.size() && golden[i] == ' ') ++i;
      while (j < now.size() && now[j] == ' ') ++j;
      continue;
    }
    if (golden[i] != now[j]) {
      const size_t ls = golden.rfind('\n', i);
      const size_t b = ls == std::string::npos ? 0 : ls + 1;
      return "line " + std::to_string(line) + ": text differs: golden \"" +
             golden.substr(b, golden.find('\n', i) - b) + "\"";
    }
    if (golden[i] == '\n') ++line;
    ++i;
    ++j;
  }
  if (i < golden.size() || j < now.size())
    return "line " + std::to_string(line) + ": one text is longer";
  return "";
}

void check_or_write(const fs::path& golden_file, const std::string& now, bool rounded) {
  if (writing()) {
    write_text(golden_file, now);
    return;
  }
  ASSERT_TRUE(fs::exists(golden_file)) << golden_file;
  const std::string diff = compare_text(read_text(golden_file), now, rounded);
  EXPECT_EQ(diff, "") << golden_file;
}

class GoldenRun : public ::testing::TestWithParam<GoldenDeck> {};

TEST_P(GoldenRun, EveryChannelAgreesWithTheGoldenFiles) {
  const GoldenDeck& g = GetParam();
  const DeckSet set = read_deck_file(g.deck.string(), g.units);
  ASSERT_FALSE(set.decks.empty());
  std::string channels;
  nlohmann::json injury = nlohmann::json::array();
  for (const Model& m : set.decks) {
    const RunResult run = simulate(m);
    channels += channels_text(run);
    injury.push_back(injury_to_json(evaluate_injury(run)));
  }
  const fs::path dir = kGolden / g.name;
  check_or_write(dir / "channels.csv", channels, false);
  check_or_write(dir / "injury.json", injury.dump(1) + "\n", false);
}

TEST_P(GoldenRun, WhatTheProgramWritesAgreesWithTheGoldenFiles) {
  const GoldenDeck& g = GetParam();
  const fs::path out = fs::path(HSRI3D_BINARY_DIR) / "golden_test" / g.name;
  fs::remove_all(out);
  fs::create_directories(out);
  // The deck is copied to the name "run" so that the output files are run.txt, run.csv, ...
  fs::copy_file(g.deck, out / "run.deck");
  std::string log;
  const int code =
      test::run_program("run " + (out / "run.deck").string() + " -q -o " + out.string() +
                            " --recording 0 --date \"FEB 23, 1971\" " + g.unit_args,
                        log);
  ASSERT_TRUE(code == 0 || code == 3) << log;
  const fs::path dir = kGolden / g.name;
  for (const char* f : {"run.txt", "run.csv", "run.json"}) {
    if (!fs::exists(out / f)) {
      EXPECT_FALSE(fs::exists(dir / f)) << f << " is no longer written";
      continue;
    }
    std::string text = read_text(out / f);
    // The results files name the program's version and the deck's path, and hold a fingerprint
    // (a hash of the CSV's text, whose numbers are compared themselves): none is a result.
    if (std::string(f) != "run.txt") {
      for (const std::string& what : {out.string() + "/", std::string(HSRI3D_VERSION)}) {
        for (size_t p = text.find(what); p != std::string::npos; p = text.find(what, p))
          text.replace(p, what.size(), "");
      }
      text = std::regex_replace(text, std::regex("\"fingerprint\": ?\"[0-9a-f]*\""),
                                "\"fingerprint\":\"\"");
    }
    check_or_write(dir / f, text, true);
  }
}

INSTANTIATE_TEST_SUITE_P(Decks, GoldenRun, ::testing::ValuesIn(golden_decks()),
                         [](const auto& info) { return info.param.name; });

TEST(GoldenComparison, AcceptsAgreementAndFindsDifferences) {
  // Full-precision files: 1e-9 relative, 1e-12 absolute.
  EXPECT_EQ(compare_text("a,1.0000000001,2e-13\n", "a,1.0000000002,-5e-13\n", false), "");
  EXPECT_NE(compare_text("a,1.000000001\n", "a,1.000000003\n", false), "");
  EXPECT_NE(compare_text("a,0\n", "a,2e-12\n", false), "");
  EXPECT_NE(compare_text("x 1.0\n", "y 1.0\n", false), "");
  // Rounded files: one unit of the last printed digit, but integers exactly.
  EXPECT_EQ(compare_text(" 12.345 -1.234E+02\n", " 12.346 -1.235E+02\n", true), "");
  EXPECT_NE(compare_text(" 12.345\n", " 12.347\n", true), "");
  EXPECT_NE(compare_text(" KNTOT 583\n", " KNTOT 584\n", true), "");
  EXPECT_NE(compare_text("1.5\n", "1.5\n2\n", true), "");
  // Blanks before a right-aligned number; a number near zero printed in E format.
  EXPECT_EQ(compare_text("  1.0        0.0  2.0\n", "  1.0 0.1900E-14  2.0\n", true), "");
  EXPECT_NE(compare_text("  1.0 2.0\n", "  1.02.0\n", true), "");
}

}  // namespace
}  // namespace hsri3d
