// Each class of bad card is rejected with a message naming file, line, card, field and what was
// expected; all errors of a deck come together and a bad deck yields no Model.

#include <gtest/gtest.h>

#include "deck_test_util.h"

namespace hsri3d {
namespace {

using test::a045_plus;
using test::a045_with_line;
using test::card;
using test::errors_of;

// The single error of `text`, which must have exactly one (all are listed when not).
DeckDiagnostic one_error(const std::string& text) {
  const auto e = errors_of(text);
  EXPECT_EQ(e.size(), 1u);
  if (e.size() != 1u)
    for (const auto& d : e) ADD_FAILURE() << "error: " << d.text();
  return e.empty() ? DeckDiagnostic{} : e.front();
}

TEST(DeckErrors, NotANumber) {
  const auto d = one_error(
      a045_with_line(44, card('L', {"1.", "1,4", "-9.5", "0.", "0.", "-2.5", "-11.", "1."})));
  EXPECT_EQ(d.text(),
            "test.deck:44: error: card L field 2 (anchor x in the vehicle, in): expected a "
            "number (e.g. 12.5, -.25, 1.5D-03, or a right-adjusted integer), found \"1,4\" in "
            "columns 11-20");
  EXPECT_EQ(d.where.line, 44);
  EXPECT_EQ(d.where.column_begin, 11);
  EXPECT_EQ(d.card, 'L');
  EXPECT_EQ(d.field, 2);
}

TEST(DeckErrors, LeftAdjustedIntegerAndDFormat) {
  auto d = one_error(a045_with_line(80, "R.0005    .005      1         1.        .0000001"));
  EXPECT_EQ(d.where.line, 80);
  EXPECT_EQ(d.field, 3);
  EXPECT_NE(d.message.find("an integer without a decimal point must be right-adjusted"),
            std::string::npos)
      << d.text();
  d = one_error(a045_with_line(80, "R.0005    .005      1.        1.        1.D-07"));
  EXPECT_EQ(d.field, 5);
  EXPECT_NE(d.message.find("D- or E-format number must be right-adjusted"), std::string::npos);
  EXPECT_NE(d.field_meaning.find("acceleration minimum magnitude"), std::string::npos);
}

TEST(DeckErrors, IndexOutOfRange) {
  // A4.: no such segment; and since segment 3 then has no A card, the Z card says so.
  const auto all = errors_of(a045_with_line(3, card('A', {"4.", ".13"})));
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[0].where.line, 3);
  EXPECT_EQ(all[0].field, 1);
  EXPECT_NE(all[0].message.find(
                "expected a whole number 1-3 (the 1971 model has three segments), found 4."),
            std::string::npos)
      << all[0].text();
  EXPECT_EQ(all[1].where.line, 89);
  EXPECT_NE(all[1].message.find("no A card for segment 3 (LEGS)"), std::string::npos);
  auto d = one_error(a045_with_line(16, card('C', {"3.", "600."})));
  EXPECT_NE(d.text().find("card C field 1 (joint index (1 neck, 2 hip)): expected a whole number "
                          "1-2 (the 1971 model has two joints), found 3."),
            std::string::npos)
      << d.text();
  d = one_error(a045_with_line(24, card('I', {"0.", "0.", "90.", "0.", "0.", "0."})));
  EXPECT_EQ(d.field, 3);
  EXPECT_NE(d.message.find("90 degrees"), std::string::npos);
}

TEST(DeckErrors, ContactSpecialCards) {
  // Edge constant out of (0, .5] on the name card (line 26).
  auto d = one_error(a045_with_line(26, "   BACK SEAT        .6"));
  EXPECT_EQ(
      d.text().rfind("test.deck:26: error: card J name card field 2 (edge constant lambda): ", 0),
      0u)
      << d.text();
  EXPECT_NE(d.message.find("must be above 0 and at most 0.5 (equation 2.5.2), found .6"),
            std::string::npos);
  // Blank edge constant: the report requires one for every contact.
  d = one_error(a045_with_line(26, "   BACK SEAT"));
  EXPECT_NE(d.message.find("found a blank"), std::string::npos) << d.text();
  // First time point not at zero.
  d = one_error(a045_with_line(27,
                               ".1      11.     11.     10.     11.     -11.    10.     22.1   "
                               " 11.     39.9"));
  EXPECT_EQ(d.where.line, 27);
  EXPECT_EQ(d.card_kind, "time-point card");
  EXPECT_NE(d.message.find("must be at time 0"), std::string::npos);
  // Corners on one line.
  d = one_error(a045_with_line(27,
                               "0.      11.     11.     10.     12.     11.     10.     13.    "
                               " 11.     10."));
  EXPECT_NE(d.message.find("do not span a parallelogram"), std::string::npos) << d.text();
  // Two time points out of order.
  d = one_error(a045_with_line(
      25, card('J', {"1.", "2.", "-1.", "37.21", "5.31", "1.57", "1.", "15."}) +
              "\n   BACK SEAT        .455\n"
              "0.      11.     11.     10.     11.     -11.    10.     22.1    11.     39.9\n"
              "0.      11.     11.     10.     11.     -11.    10.     22.1    11.     39.9\n"
              "#"));
  // The last line replaces the deck's own time-point card (line 27) and is skipped.
  EXPECT_EQ(d.where.line, 28);
  EXPECT_NE(d.message.find("ascending order"), std::string::npos) << d.text();
  // Origin side zero.
  d = one_error(
      a045_with_line(25, card('J', {"1.", "1.", "0.", "37.21", "5.31", "1.57", "1.", "15."})));
  EXPECT_EQ(d.field, 3);
  EXPECT_NE(d.message.find("expected a negative or a positive number, found 0."),
            std::string::npos);
}

TEST(DeckErrors, DesignationNamingMissingEllipsoidOrContact) {
  auto d = one_error(a045_with_line(43, card('K', {"1.", "2.", "7.", "3.", "5."})));
  EXPECT_EQ(d.where.line, 43);
  EXPECT_EQ(d.field, 3);
  EXPECT_NE(d.message.find("names ellipsoid 7, which is not defined"), std::string::npos);
  d = one_error(a045_with_line(43, card('K', {"1.", "2.", "1.", "3.", "5.", "9."})));
  EXPECT_EQ(d.field, 6);
  EXPECT_NE(d.message.find("names contact 9"), std::string::npos);
}

TEST(DeckErrors, ControlsAndSwitches) {
  auto d = one_error(a045_with_line(80, card('R', {".0005", ".0052", "1.", "1."})));
  EXPECT_EQ(d.field, 2);
  EXPECT_NE(d.message.find("integral multiple of the maximum time step"), std::string::npos);
  d = one_error(a045_with_line(82, "0.    0.    0."));
  EXPECT_EQ(d.where.line, 82);
  EXPECT_EQ(d.card_kind, "weights card");
  EXPECT_NE(d.message.find("all zero"), std::string::npos);
  d = one_error(a045_with_line(83, card('T', {"0.", "32.2"})));
  EXPECT_EQ(d.field, 1);
  EXPECT_NE(d.message.find("must be positive, found 0."), std::string::npos);
  d = one_error(a045_with_line(83, card('T', {".2", "32.2", "0.", "4."})));
  EXPECT_NE(d.message.find("expected a whole number 0-3, found 4."), std::string::npos);
  // No T card at all: the Z card says what is missing.
  d = one_error(a045_with_line(83, ""));
  EXPECT_EQ(d.where.line, 89);
  EXPECT_EQ(d.card, 'Z');
  EXPECT_NE(d.message.find("no T card"), std::string::npos);
}

TEST(DeckErrors, ProbabilitiesAndTolerances) {
  auto d = one_error(a045_with_line(87, card('Y', {".39", "1.2", ".046"})));
  EXPECT_EQ(d.where.line, 87);
  EXPECT_EQ(d.field, 2);
  EXPECT_NE(d.message.find("range 0 to 1"), std::string::npos);
  d = one_error(a045_plus(card('X', {"0.", "1000.", "-5."})));
  EXPECT_EQ(d.field, 3);
  EXPECT_EQ(d.field_meaning, "pitch concussion limit, rad/s^2");
  EXPECT_NE(d.message.find("must not be negative"), std::string::npos);
  d = one_error(a045_plus(card('X', {"1.", "80."})));
  EXPECT_NE(d.message.find("neck yaw lower limit 80 deg is above its upper limit 70"),
            std::string::npos)
      << d.text();
}

TEST(DeckErrors, TablesAndDebugWords) {
  auto d = one_error(a045_plus(card('N', {"7.", "0.", "0."})));
  EXPECT_NE(d.message.find("give its words on P cards"), std::string::npos) << d.text();
  d = one_error(a045_plus(card('O', {"1.", ".2", ".1"})));
  EXPECT_NE(d.message.find("below the lowest time"), std::string::npos);
  d = one_error(a045_with_line(77, "          0.        0000000X"));
  EXPECT_EQ(d.where.line, 77);
  EXPECT_EQ(d.field, 3);
  EXPECT_NE(d.message.find("8-digit hexadecimal"), std::string::npos);
  d = one_error(a045_with_line(78, "          0.        00000000"));
  EXPECT_NE(d.message.find("ascending order of time"), std::string::npos);
  // A table that does not start at t=0.
  d = one_error(a045_with_line(66, card('N', {"2.", ".1", "0."})));
  EXPECT_EQ(d.where.line, 66);
  EXPECT_NE(d.message.find("first point must be at time 0"), std::string::npos) << d.text();
}

TEST(DeckErrors, MalformedLines) {
  auto d =
      one_error(a045_with_line(2, "A2.\t.0408     .3672     .442      .221      6.        6."));
  EXPECT_EQ(d.where.line, 2);
  EXPECT_EQ(d.where.column_begin, 4);
  EXPECT_NE(d.message.find("tab character in column 4"), std::string::npos);
  std::string long_card = test::a045_lines()[0];
  long_card.resize(80, ' ');
  d = one_error(a045_with_line(1, long_card + "12"));
  EXPECT_EQ(d.where.line, 1);
  EXPECT_NE(d.message.find("text in columns 81-82; cards have 80 columns"), std::string::npos)
      << d.text();
}

TEST(DeckErrors, SequencesCutShortAndMissingZ) {
  auto lines = test::a045_lines();
  lines.resize(85);  // ends with the V card: its title card is missing
  auto e = errors_of(test::join_lines(lines));
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0].where.line, 85);
  EXPECT_NE(e[0].message.find("ends inside this card's special reading sequence"),
            std::string::npos);
  EXPECT_NE(e[1].message.find("no Z card"), std::string::npos);
  EXPECT_EQ(e[1].where.line, 1);
  // The P sequence without its negative-time terminator runs to the end of the input.
  lines = test::a045_lines();
  lines.resize(78);
  e = errors_of(test::join_lines(lines));
  ASSERT_GE(e.size(), 1u);
  EXPECT_NE(e[0].message.find("ended by one with a negative time"), std::string::npos);
  // Nothing at all.
  e = errors_of("\n\n");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_NE(e[0].message.find("no data deck"), std::string::npos);
}

TEST(DeckErrors, AllErrorsOfADeckTogether) {
  auto lines = test::a045_lines();
  lines[43] = card('L', {"1.", "x"});           // line 44
  lines[86] = card('Y', {"2.", ".292", "3."});  // line 87: two fields
  try {
    read_deck_text(test::join_lines(lines), "bad.deck");
    FAIL() << "a bad deck gave a Model";
  } catch (const DeckError& e) {
    EXPECT_EQ(e.error_count(), 3);
    const std::string what = e.what();
    EXPECT_NE(what.find("bad.deck:44: error: card L field 2"), std::string::npos) << what;
    EXPECT_NE(what.find("bad.deck:87: error: card Y field 1"), std::string::npos) << what;
    EXPECT_NE(what.find("bad.deck:87: error: card Y field 3"), std::string::npos) << what;
  }
}

TEST(DeckWarnings, IllegalCardSkipped) {
  const DeckSet set = read_deck_text(a045_with_line(76, "0\nP"), "a.deck");
  ASSERT_EQ(set.warnings.size(), 1u);
  EXPECT_EQ(set.warnings[0].text(), "a.deck:76: warning: ILLEGAL CARD SKIPPED 0");
  EXPECT_EQ(set.decks.size(), 1u);
  // An unused field holding a number is ignored with a warning (the scan's N1. 0. 0. 0. 1.).
  const DeckSet n =
      read_deck_text(a045_with_line(55, card('N', {"1.", "0.", "0.", "0.", "1."})), "a.deck");
  ASSERT_EQ(n.warnings.size(), 2u);
  EXPECT_EQ(n.warnings[0].where.line, 55);
  EXPECT_EQ(n.warnings[0].field, 4);
  EXPECT_EQ(n.warnings[1].field, 5);
  EXPECT_EQ(n.warnings[1].text(),
            "a.deck:55: warning: card N field 5: card N does not use field 5; its value 1. is "
            "ignored");
}

TEST(DeckErrors, UnitNotMapped) {
  auto d = one_error(a045_with_line(
      24, card('Q', {"3.", "0."}) + "\n" + card('I', {"0.", "0.", "0.", "0.", "0.", "0."})));
  EXPECT_EQ(d.where.line, 24);
  EXPECT_EQ(d.card, 'Q');
  EXPECT_NE(d.message.find("unit 3 is not mapped to a file"), std::string::npos);
}

TEST(DeckErrors, CannotOpenFile) {
  try {
    read_deck_file("/nonexistent/deck.deck");
    FAIL();
  } catch (const DeckError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/deck.deck:0: error: cannot open"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace hsri3d
