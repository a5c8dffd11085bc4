#include "hsri3d/query/talk3.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <tuple>

#include "hsri3d/query/answer_format.h"

namespace hsri3d::query {
namespace {

// The prompts are the report's (4.5); the answer boxes are laid out so that an answer typed
// under them lands in the format's columns: "(   )" is 1X,I3,1X; "FROM(" is 5X, ")TO(" 4X.
const char* kTypePrompt = "ENTER 1 IF GENERAL, 2 IF CONTACT, 3 IF COMPLEX, 4 IF LIST, 5 IF DONE";
const char* kIntervalBox = "FROM(       )TO(       )";
const char* kContactIntervalBox =
    "FROM(       )TO(       ) - (   ) = MAX. NO OF LINES TO BE PRINTED";

struct EndOfInput {
  std::string what;  // the question left unanswered
};

// A bad instruction of the non-conversational mode, already naming its line.
class InstructionError : public QueryError {
 public:
  using QueryError::QueryError;
};

using Check = std::function<std::string(const std::vector<double>&)>;

// A whole-number answer as an integer. The answers are read as doubles, and one beyond the
// range of the integer (a fuzzed "777777777777777" lines) would make the conversion undefined:
// it is clamped to +-2^62, which no check accepts. Messages quote the answer itself
// (fmt's shortest form: "7", "777777777777777", "1e+20").
long whole(double x) {
  constexpr double kLimit = 4611686018427387904.0;  // 2^62
  return std::isnan(x) ? 0 : static_cast<long>(std::clamp(x, -kLimit, kLimit));
}

std::string variable_check(const std::vector<double>& v) {
  for (double x : v) {
    std::string why = channels::why_not_a_channel(whole(x));
    // Beyond the clamp the message names the answer, not the clamped number ("<n> is not ...").
    if (!why.empty() && std::abs(x) >= 1e15) why = fmt::format("{}", x) + why.substr(why.find(' '));
    if (!why.empty()) return why;
  }
  return "";
}

Check range(long lo, long hi, std::string what) {
  return [lo, hi, what](const std::vector<double>& v) -> std::string {
    if (v[0] < lo || v[0] > hi) return fmt::format("{} is not {}", v[0], what);
    return "";
  };
}

class Session {
 public:
  Session(const ResultsFile& r, std::istream& in, std::ostream& out, bool conversational,
          std::string name)
      : r_(r), in_(in), out_(out), conversational_(conversational), name_(std::move(name)) {}

  void run() {
    while (true) {
      std::vector<double> type;
      try {
        type = ask({kTypePrompt}, "(I1)", 1, range(1, 5, "1, 2, 3, 4 or 5"), kTypePrompt);
      } catch (const EndOfInput&) {
        return;  // the end of the input is DONE
      }
      int t = static_cast<int>(type[0]);
      if (t == 5) return;
      const char* kinds[] = {"", "general", "contact", "complex", "list"};
      kind_ = kinds[t];
      first_line_ = line_;
      try {
        if (t == 1) general();
        if (t == 2) contact();
        if (t == 3) complex();
        if (t == 4) print(out_, list(r_));
        out_ << '\n';
      } catch (const EndOfInput& e) {
        if (conversational_) return;
        throw InstructionError(fmt::format(
            "{} ends in the middle of a {} request (no answer to '{}')", name_, kind_, e.what));
      } catch (const InstructionError&) {
        throw;
      } catch (const QueryError& e) {
        if (!conversational_)
          throw QueryError(fmt::format("{}, the {} request of lines {}-{}: {}", name_, kind_,
                                       first_line_, line_, e.what()));
        out_ << " ?? " << e.what() << "\n\n";
      }
    }
  }

 private:
  std::optional<std::string> next_line() {
    std::string l;
    if (!std::getline(in_, l)) return std::nullopt;
    ++line_;
    return l;
  }

  std::vector<double> ask(const std::vector<std::string>& prompt, const std::string& format,
                          size_t wanted, const Check& check, const std::string& what) {
    while (true) {
      if (conversational_)
        for (const auto& p : prompt) out_ << p << '\n';
      out_.flush();
      auto l = next_line();
      if (!l) throw EndOfInput{what};
      try {
        std::vector<double> v = read_answer(*l, format, wanted);
        if (check) {
          std::string bad = check(v);
          if (!bad.empty()) throw AnswerError(bad);
        }
        return v;
      } catch (const AnswerError& e) {
        if (!conversational_)
          throw InstructionError(fmt::format("{} line {}: {} (the answer to '{}', format {})",
                                             name_, line_, e.what(), what, format));
        out_ << " ?? " << e.what() << " - ANSWER AGAIN\n";
      }
    }
  }

  std::vector<long> ask_variables(size_t n, const char* format, const char* box) {
    std::string boxes;
    for (size_t k = 0; k < n; ++k) boxes += box;
    std::vector<double> v =
        ask({"ENTER VARIABLE NUMBERS", boxes}, format, n, variable_check, "ENTER VARIABLE NUMBERS");
    return {v.begin(), v.end()};
  }

  std::pair<double, double> ask_interval() {
    auto v = ask({"ENTER TIME INTERVAL", kIntervalBox}, "(5X,F7.5,4X,F7.5)", 2, nullptr,
                 "ENTER TIME INTERVAL");
    return {v[0], v[1]};
  }

  void general() {
    GeneralRequest q;
    auto n = ask({"HOW MANY VARIABLES"}, "(I1)", 1,
                 range(1, 5, "a number of variables from 1 to 5"), "HOW MANY VARIABLES");
    q.variables = ask_variables(static_cast<size_t>(n[0]), "(5(1X,I3,1X))", "(   )");
    std::tie(q.from, q.to) = ask_interval();
    print(out_, query::general(r_, q));
  }

  void contact() {
    ContactRequest q;
    q.contact = static_cast<int>(
        ask({"ENTER CONTACT NUMBER"}, "(I2)", 1,
            range(0, kMaxContacts, fmt::format("a contact number from 0 to {}", kMaxContacts)),
            "ENTER CONTACT NUMBER")[0]);
    q.ellipsoid = static_cast<int>(ask(
        {"ENTER ELLIPSOID NUMBER"}, "(I2)", 1,
        [&](const std::vector<double>& v) -> std::string {
          if (v[0] < 0 || v[0] > kMaxEllipsoids)
            return fmt::format("{} is not an ellipsoid number from 0 to {}", v[0], kMaxEllipsoids);
          if (v[0] == 0 && q.contact == 0)
            return "the contact number and the ellipsoid number cannot both be 0";
          return "";
        },
        "ENTER ELLIPSOID NUMBER")[0]);
    auto v = ask(
        {"ENTER TIME INTERVAL", kContactIntervalBox}, "(5X,F7.5,4X,F7.5,5X,I3)", 3,
        [](const std::vector<double>& x) -> std::string {
          if (x[2] < 0) return "the maximum number of lines cannot be negative";
          // The report's I3 field: at most 999 lines (0: no limit).
          if (x[2] > 999) return fmt::format("{} lines: the most an I3 field holds is 999", x[2]);
          return "";
        },
        "ENTER TIME INTERVAL");
    q.from = v[0];
    q.to = v[1];
    q.max_lines = static_cast<int>(whole(v[2]));
    print(out_, query::contact(r_, q));
  }

  void complex() {
    ComplexRequest q;
    q.decision = whole(
        ask({"ENTER DECISION VARIABLE"}, "(I10)", 1, variable_check, "ENTER DECISION VARIABLE")[0]);
    q.value = ask({"ENTER COMPARISON VALUE"}, "(F15.8)", 1, nullptr, "ENTER COMPARISON VALUE")[0];
    q.mode = static_cast<Comparison>(
        static_cast<int>(ask({"ENTER COMPARISON MODE - 1 IF GT, 2 IF LT"}, "(I1)", 1,
                             range(1, 2, "1 (greater) or 2 (less)"), "ENTER COMPARISON MODE")[0]));
    auto n = ask({"HOW MANY VARIABLES"}, "(I1)", 1,
                 range(0, 4, "a number of variables from 0 to 4"), "HOW MANY VARIABLES");
    if (n[0] > 0)
      q.variables = ask_variables(static_cast<size_t>(n[0]), "(4(1X,I6,1X))", "(      )");
    std::tie(q.from, q.to) = ask_interval();
    print(out_, query::complex(r_, q));
  }

  const ResultsFile& r_;
  std::istream& in_;
  std::ostream& out_;
  bool conversational_;
  std::string name_;
  int line_ = 0;
  int first_line_ = 0;
  std::string kind_;
};

}  // namespace

void converse(const ResultsFile& results, std::istream& terminal, std::ostream& out,
              std::istream* instructions, const std::string& instructions_name) {
  int mode = 0;
  while (mode == 0) {
    out << "ENTER 6 IF CONVERSATIONAL, 7 IF NOT\n";
    out.flush();
    std::string l;
    if (!std::getline(terminal, l)) return;
    try {
      double v = read_answer(l, "(I1)", 1)[0];
      if (v == 6 || v == 7)
        mode = static_cast<int>(v);
      else
        out << fmt::format(" ?? {} is neither 6 nor 7 - ANSWER AGAIN\n", v);
    } catch (const AnswerError& e) {
      out << " ?? " << e.what() << " - ANSWER AGAIN\n";
    }
  }
  if (mode == 6) {
    Session(results, terminal, out, true, "terminal").run();
    return;
  }
  if (instructions)
    Session(results, *instructions, out, false, instructions_name).run();
  else
    Session(results, terminal, out, false, "the terminal input").run();
}

void follow_instructions(const ResultsFile& results, std::istream& instructions, std::ostream& out,
                         const std::string& instructions_name) {
  Session(results, instructions, out, false, instructions_name).run();
}

}  // namespace hsri3d::query
