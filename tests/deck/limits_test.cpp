// The report's limits (4.1, Table 7): 10 ellipsoids, 25 contacts, 300 contact time points in
// all, 100 points per acceleration table, 4 belt segments.

#include <gtest/gtest.h>

#include "deck_test_util.h"

namespace hsri3d {
namespace {

using test::a045_plus;
using test::card;

std::string time_points(int n) {
  std::string s;
  for (int i = 0; i < n; ++i) {
    std::string t = std::to_string(i * 0.001).substr(0, 7);
    t.resize(8, ' ');
    s += "\n" + t + "11.     11.     10.     11.     -11.    10.     22.1    11.     39.9";
  }
  return s;
}

std::string contact_7(int points) {
  return card('J', {"7.", std::to_string(points) + ".", "-1.", "10."}) +
         "\n   EXTRA            .5" + time_points(points);
}

TEST(DeckLimits, ThreeHundredContactTimePointsInAll) {
  // The sample's six contacts have one time point each: 294 more make 300.
  const DeckSet ok = read_deck_text(a045_plus(contact_7(294)), "t.deck");
  ASSERT_EQ(ok.decks.size(), 1u);
  EXPECT_EQ(ok.decks[0].contact(7)->keyframes.size(), 294u);
  const auto e = test::errors_of(a045_plus(contact_7(295)));
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].where.line, 89);  // the J7 card
  EXPECT_NE(e[0].message.find("more than 300 time points"), std::string::npos) << e[0].text();
  const auto one = test::errors_of(a045_plus(card('J', {"7.", "301."})));
  ASSERT_GE(one.size(), 1u);
  EXPECT_NE(one[0].message.find(
                "expected a whole number 0-300 (Table 7: 300 time points at most), found 301."),
            std::string::npos);
}

TEST(DeckLimits, HundredPointsPerTable) {
  auto table2 = [](int extra) {
    std::string s;
    for (int i = 1; i <= extra; ++i)
      s += (s.empty() ? "" : "\n") + card('N', {"2.", std::to_string(0.5 + i * 0.01), "0."});
    return s;
  };
  const DeckSet ok = read_deck_text(a045_plus(table2(98)), "n.deck");  // 2 + 98 = 100
  EXPECT_EQ(ok.decks[0].acceleration_tables[1].points.size(), 100u);
  const auto e = test::errors_of(a045_plus(table2(99)));
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].where.line, 89 + 98);
  EXPECT_NE(e[0].message.find("already has 100 points"), std::string::npos);
}

TEST(DeckLimits, TenEllipsoidsTwentyFiveContactsFourBelts) {
  auto e = test::errors_of(
      a045_plus(card('B', {"11.", "1.", "0.", "0.", "0.", "1.", "1.", "1."}) + "\n   ELEVEN"));
  ASSERT_EQ(e.size(), 1u);
  EXPECT_NE(e[0].message.find(
                "expected a whole number 1-10 (the 1971 model has 10 ellipsoids), found 11."),
            std::string::npos);
  e = test::errors_of(a045_plus(contact_7(1).replace(0, 4, "J26.")));
  ASSERT_EQ(e.size(), 1u);
  EXPECT_NE(e[0].message.find(
                "expected a whole number 1-25 (the 1971 model has 25 contact surfaces), found 26."),
            std::string::npos)
      << e[0].text();
  e = test::errors_of(a045_plus(card('L', {"5.", "0.", "0.", "0."})));
  ASSERT_EQ(e.size(), 1u);
  EXPECT_NE(e[0].message.find(
                "expected a whole number 1-4 (the 1971 model has four belt segments), found 5."),
            std::string::npos);
  // Ten ellipsoids are fine.
  std::string more;
  for (int n = 7; n <= 10; ++n)
    more += card('B', {std::to_string(n) + ".", "1.", "0.", "0.", "0.", "1.", "1.", "1."}) +
            "\n   E" + std::to_string(n) + "\n";
  more.pop_back();
  const DeckSet set = read_deck_text(a045_plus(more), "b.deck");
  EXPECT_NE(set.decks[0].ellipsoid(10), nullptr);
}

TEST(DeckLimits, EdgeConstantBounds) {
  // 0 < lambda <= 0.5: .5 accepted, 0 and -.1 and .5000001 rejected.
  EXPECT_TRUE(test::errors_of(test::a045_with_line(26, "   BACK SEAT        .5")).empty());
  for (const char* bad : {"0.", "-.1", ".5000001"}) {
    const auto e =
        test::errors_of(test::a045_with_line(26, std::string("   BACK SEAT        ") + bad));
    ASSERT_EQ(e.size(), 1u) << bad;
    EXPECT_EQ(e[0].field, 2);
  }
}

}  // namespace
}  // namespace hsri3d
