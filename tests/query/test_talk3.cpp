// TALK3's dialogue (report 4.5.1): the prompts and the answers in the report's formats, in the
// conversational mode (6) and from an instructions file (7), fed from strings.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "hsri3d/output/results_json.h"
#include "hsri3d/query/answer_format.h"
#include "hsri3d/query/talk3.h"
#include "sample_run.h"

namespace hsri3d {
namespace {

using namespace query;

ResultsFile sample_results() {
  auto dir = testing::scratch_dir("talk3");
  write_results((dir / "run").string(), testing::sample_run());
  return read_results((dir / "run.json").string());
}

// `text` placed so that it begins in column `col` (1-based) of a line of blanks.
std::string at(int col, const std::string& text, std::string line = "") {
  if (static_cast<int>(line.size()) < col - 1) line.resize(col - 1, ' ');
  return line + text;
}

TEST(AnswerFormat, ParsesTheReportsFormats) {
  auto f = parse_answer_format("(4(1X,I6,1X))");
  ASSERT_EQ(f.size(), 4u);
  EXPECT_EQ(f[0].first, 1);
  EXPECT_EQ(f[1].first, 9);
  EXPECT_EQ(f[3].first, 25);
  EXPECT_EQ(f[3].width, 6);
  EXPECT_TRUE(f[3].integer);
  auto t = parse_answer_format("(5X,F7.5,4X,F7.5,5X,I3)");
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[1].first, 16);
  EXPECT_FALSE(t[1].integer);
  EXPECT_EQ(t[2].first, 28);
  EXPECT_THROW(parse_answer_format("(5A4)"), AnswerError);
}

TEST(AnswerFormat, ExactColumnsAndFreeFormReadTheSame) {
  const std::string vars = "(5(1X,I3,1X))";
  EXPECT_EQ(read_answer("  3   11", vars, 2), (std::vector<double>{3, 11}));
  EXPECT_EQ(read_answer("(  3)( 11)", vars, 2), (std::vector<double>{3, 11}));
  EXPECT_EQ(read_answer("3,11", vars, 2), (std::vector<double>{3, 11}));
  EXPECT_EQ(read_answer("3 11", vars, 2), (std::vector<double>{3, 11}));
  // A contact code does not fit I3 in exact columns; free form takes it.
  EXPECT_EQ(read_answer("105043 3", vars, 2), (std::vector<double>{105043, 3}));
  const std::string interval = "(5X,F7.5,4X,F7.5)";
  EXPECT_EQ(read_answer("     0.00500    0.01500", interval, 2),
            (std::vector<double>{0.005, 0.015}));
  EXPECT_EQ(read_answer("FROM(0.005  )TO(0.015  )", interval, 2),
            (std::vector<double>{0.005, 0.015}));
  EXPECT_EQ(read_answer("FROM 0.005 TO 0.015", interval, 2), (std::vector<double>{0.005, 0.015}));
  EXPECT_EQ(read_answer("0 .1", interval, 2), (std::vector<double>{0, 0.1}));
  // The contact line with its maximum number of lines, and the prompt's decoration.
  EXPECT_EQ(read_answer("FROM(0.0    )TO(0.1    ) - (  5) = MAX", "(5X,F7.5,4X,F7.5,5X,I3)", 3),
            (std::vector<double>{0, 0.1, 5}));
  EXPECT_EQ(read_answer("0 0.1 5", "(5X,F7.5,4X,F7.5,5X,I3)", 3), (std::vector<double>{0, 0.1, 5}));
}

TEST(AnswerFormat, BlankFieldsReadZeroAndRealsHaveNoImpliedPoint) {
  EXPECT_EQ(read_answer("", "(I1)", 1), (std::vector<double>{0}));
  EXPECT_EQ(read_answer("     0.0", "(5X,F7.5,4X,F7.5)", 2), (std::vector<double>{0, 0}));
  EXPECT_EQ(read_answer("5", "(F15.8)", 1), (std::vector<double>{5}));  // not 5E-8
  EXPECT_EQ(read_answer("-1.5D2", "(F15.8)", 1), (std::vector<double>{-150}));
  EXPECT_EQ(read_answer("    105043", "(I10)", 1), (std::vector<double>{105043}));
}

TEST(AnswerFormat, BadAnswersSayWhatWasExpected) {
  try {
    read_answer("3.5", "(I1)", 1);
    FAIL();
  } catch (const AnswerError& e) {
    EXPECT_EQ(std::string(e.what()),
              "'3.5' is not a whole number (expected 1 number in the format (I1) or separated by "
              "blanks)");
  }
  try {
    read_answer("1 2", "(I1)", 1);
    FAIL();
  } catch (const AnswerError& e) {
    EXPECT_EQ(std::string(e.what()).find("2 numbers given where 1 was asked"), 0u);
  }
  EXPECT_THROW(read_answer("0.1 zero", "(5X,F7.5,4X,F7.5)", 2), AnswerError);
  EXPECT_THROW(read_answer("1 2 3", "(5X,F7.5,4X,F7.5)", 2), AnswerError);
}

TEST(Talk3, ConversationalGeneralRequest) {
  ResultsFile r = sample_results();
  std::istringstream in("6\n1\n2\n  3   11\nFROM(0.005  )TO(0.015  )\n5\n");
  std::ostringstream out;
  converse(r, in, out);
  EXPECT_EQ(out.str(),
            "ENTER 6 IF CONVERSATIONAL, 7 IF NOT\n"
            "ENTER 1 IF GENERAL, 2 IF CONTACT, 3 IF COMPLEX, 4 IF LIST, 5 IF DONE\n"
            "HOW MANY VARIABLES\n"
            "ENTER VARIABLE NUMBERS\n"
            "(   )(   )\n"
            "ENTER TIME INTERVAL\n"
            "FROM(       )TO(       )\n"
            " GENERAL REQUEST: 2 VARIABLES FROM 0.005 TO 0.015 S\n"
            "       TIME  3 TORSO X-DISP  11 TORSO X-ACCEL\n"
            "        [s]            [in]               [g]\n"
            "      0.005            19.5                -1\n"
            "       0.01            19.6                -2\n"
            "      0.015            19.7                -3\n"
            "\n"
            "ENTER 1 IF GENERAL, 2 IF CONTACT, 3 IF COMPLEX, 4 IF LIST, 5 IF DONE\n");
}

TEST(Talk3, ConversationAsksABadAnswerAgain) {
  ResultsFile r = sample_results();
  std::istringstream in("8\n6\n9\n2\n0\n0\n4\nFROM(0.0    )TO(0.02   ) - (  1)\n5\n");
  std::ostringstream out;
  converse(r, in, out);
  const std::string s = out.str();
  EXPECT_NE(s.find(" ?? 8 is neither 6 nor 7 - ANSWER AGAIN\nENTER 6 IF CONVERSATIONAL"),
            std::string::npos);
  EXPECT_NE(s.find(" ?? 9 is not 1, 2, 3, 4 or 5 - ANSWER AGAIN\nENTER 1 IF GENERAL"),
            std::string::npos);
  EXPECT_NE(s.find(" ?? the contact number and the ellipsoid number cannot both be 0 - ANSWER "
                   "AGAIN\nENTER ELLIPSOID NUMBER"),
            std::string::npos);
  EXPECT_NE(s.find("FROM(       )TO(       ) - (   ) = MAX. NO OF LINES TO BE PRINTED\n"),
            std::string::npos);
  EXPECT_NE(s.find(" CONTACT 5 DOOR - ELLIPSOID 4 RIGHT SIDE\n"), std::string::npos);
  EXPECT_NE(s.find("(MAXIMUM OF 1 LINES REACHED)"), std::string::npos);
}

TEST(Talk3, ConversationExplainsARequestItCannotAnswerAndGoesOn) {
  ResultsFile r = sample_results();
  std::istringstream in("6\n1\n1\n3\n1.0 2.0\n4\n");
  std::ostringstream out;
  converse(r, in, out);  // the input ends after the list request: DONE
  const std::string s = out.str();
  EXPECT_NE(s.find(" ?? the time interval 1 to 2 s lies outside the run, whose print times run "
                   "from 0 to 0.02 s\n"),
            std::string::npos);
  EXPECT_NE(s.find(" CONTACT SURFACES OF THE RUN\n"), std::string::npos);
}

TEST(Talk3, NotConversationalReadsTheInstructionsInTheReportsColumns) {
  ResultsFile r = sample_results();
  // The report's complex request for 105043 in exact columns: (I1), (I10), (F15.8), (I1), (I1),
  // (4(1X,I6,1X)), (5X,F7.5,4X,F7.5).
  std::string insts = "3\n" + at(5, "105043") + "\n" + at(1, "0.0") + "\n1\n2\n" +
                      at(10, "    62", at(2, "     3")) + "\n" + at(17, "0.02", at(6, "0.0")) +
                      "\n5\n";
  std::istringstream terminal("7\n");
  std::istringstream instructions(insts);
  std::ostringstream out;
  converse(r, terminal, out, &instructions, "INSTS");
  const std::string s = out.str();
  EXPECT_EQ(s.find("ENTER 6 IF CONVERSATIONAL, 7 IF NOT\n COMPLEX REQUEST:"), 0u) << s;
  EXPECT_EQ(s.find("HOW MANY"), std::string::npos);  // no prompts
  EXPECT_NE(s.find("CROSSING AT 0.00833333 S, INTERPOLATED LINEARLY BETWEEN THE PRINT TIMES "
                   "0.005 AND 0.01 S"),
            std::string::npos);
  EXPECT_NE(s.find("PRINT TIME 0.01"), std::string::npos);
}

TEST(Talk3, InstructionsInFreeForm) {
  ResultsFile r = sample_results();
  std::istringstream in("2\n5\n0\n0 0.02 2\n1\n1\n105043\n0.015, 0.02\n4\n5\n");
  std::ostringstream out;
  follow_instructions(r, in, out, "insts.txt");
  const std::string s = out.str();
  EXPECT_NE(s.find(" CONTACT REQUEST: CONTACT 5 WITH EVERY ELLIPSOID FROM 0 TO 0.02 S, AT MOST 2 "
                   "LINES EACH\n"),
            std::string::npos);
  EXPECT_NE(s.find(" GENERAL REQUEST: 1 VARIABLE FROM 0.015 TO 0.02 S\n"), std::string::npos);
  EXPECT_NE(s.find(" ELLIPSOIDS OF THE RUN\n"), std::string::npos);
}

std::string instruction_error(const std::string& insts) {
  ResultsFile r = sample_results();
  std::istringstream in(insts);
  std::ostringstream out;
  try {
    follow_instructions(r, in, out, "insts.txt");
  } catch (const QueryError& e) {
    return e.what();
  }
  return "";
}

TEST(Talk3, BadInstructionsStopWithTheLine) {
  EXPECT_EQ(instruction_error("1\n2\n3 abc\n"),
            "insts.txt line 3: 'abc' is not a whole number (expected 2 numbers in the format "
            "(5(1X,I3,1X)) or separated by blanks) (the answer to 'ENTER VARIABLE NUMBERS', "
            "format (5(1X,I3,1X)))");
  EXPECT_EQ(instruction_error("1\n1\n110\n")
                .find("insts.txt line 3: 110 is not a variable number: use 1-109"),
            0u);
  EXPECT_EQ(instruction_error("1\n2\n"),
            "insts.txt ends in the middle of a general request (no answer to 'ENTER VARIABLE "
            "NUMBERS')");
  EXPECT_EQ(instruction_error("4\n1\n1\n3\n0.5 0.6\n"),
            "insts.txt, the general request of lines 2-5: the time interval 0.5 to 0.6 s lies "
            "outside the run, whose print times run from 0 to 0.02 s");
  EXPECT_EQ(instruction_error("7\n"),
            "insts.txt line 1: 7 is not 1, 2, 3, 4 or 5 (the answer to 'ENTER 1 IF GENERAL, 2 IF "
            "CONTACT, 3 IF COMPLEX, 4 IF LIST, 5 IF DONE', format (I1))");
  EXPECT_EQ(instruction_error("2\n7\n1\n0 0.02 0\n"),
            "insts.txt, the contact request of lines 1-4: contact 7 is not a contact surface of "
            "this run (the list request shows them)");
  EXPECT_EQ(instruction_error("4\n5\n"), "");  // a good file: no error
}

TEST(Talk3, TheEndOfTheTerminalInputIsDone) {
  ResultsFile r = sample_results();
  std::istringstream in("6\n1\n2\n");
  std::ostringstream out;
  EXPECT_NO_THROW(converse(r, in, out));
  EXPECT_NE(out.str().find("ENTER VARIABLE NUMBERS\n(   )(   )\n"), std::string::npos);
}

}  // namespace
}  // namespace hsri3d

namespace hsri3d {
namespace {

using namespace query;

// Found by the talk3 fuzzer (docs/reliability.md): a contact request's maximum number of lines
// of 777777777777777 was converted to int, undefined beyond its range. The I3 field holds at
// most 999; the answer is refused and asked again (conversational) or stops the file (line
// named), and no other answer's number is converted before its range is checked.
TEST(Talk3, AMaximumOfLinesBeyondTheI3FieldIsRefused) {
  const ResultsFile r =
      read_results(std::string(HSRI3D_SOURCE_DIR) + "/tests/fixtures/results/a045_short.json");
  std::ifstream found(std::string(HSRI3D_SOURCE_DIR) +
                      "/tests/fixtures/fuzz/talk3/max_lines_beyond_int.txt");
  std::stringstream in;
  in << found.rdbuf();
  ASSERT_FALSE(in.str().empty());
  std::ostringstream out;
  EXPECT_NO_THROW(converse(r, in, out));
  EXPECT_NE(out.str().find("777777777777777 lines: the most an I3 field holds is 999"),
            std::string::npos)
      << out.str();
  EXPECT_EQ(instruction_error("2\n5\n0\n0 0.02 1000\n"),
            "insts.txt line 4: 1000 lines: the most an I3 field holds is 999 (the answer to "
            "'ENTER TIME INTERVAL', format (5X,F7.5,4X,F7.5,5X,I3))");
  EXPECT_EQ(instruction_error("1\n1\n99999999999999999\n")
                .find("insts.txt line 3: 1e+17 is not a variable number: use 1-109"),
            0u);
  EXPECT_EQ(instruction_error("99999999999999999\n")
                .find("insts.txt line 1: 1e+17 is not 1, 2, 3, 4 or 5"),
            0u);
}

}  // namespace
}  // namespace hsri3d
