// hsri3d query RESULTS: TALK3 (report 4.5), the questions asked of a finished run's results (the
// CSV + JSON pair of `hsri3d run`, or the summary file of logical unit 2). Three ways to ask:
//
//   hsri3d query run.csv                       the report's conversation on stdin/stdout
//   hsri3d query run.csv --instructions FILE   the report's non-conversational mode (unit 4)
//   hsri3d query run.csv --general 3,11 --from 0 --to 0.1
//   hsri3d query run.csv --contact 2 --ellipsoid 0 --max-lines 10
//   hsri3d query run.csv --complex 105043 --gt 0 --show 3,11
//   hsri3d query run.csv --list | --variables
//
// Bad input (unreadable or foreign results, unknown variables, an interval outside the run, a bad
// instruction) ends with a message and exit code 2. docs/talk3.md has the details.

#include <charconv>
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>

#include "command.h"
#include "hsri3d/output/results_json.h"
#include "hsri3d/query/requests.h"
#include "hsri3d/query/talk3.h"

namespace {

struct QueryOptions {
  std::string results;
  std::string general, show, instructions;
  std::string contact, ellipsoid, max_lines;
  std::string complex, gt, lt;
  std::string from, to;
  bool list = false;
  bool variables = false;
};

[[noreturn]] void bad(const std::string& message) {
  hsri3d::cli::fail(message, hsri3d::cli::kExitBadInput);
}

double seconds(const std::string& option, const std::string& text) {
  if (text.empty()) return hsri3d::query::kWholeRun;
  double v = 0.0;
  const char* b = text.data() + (text[0] == '+' ? 1 : 0);
  auto r = std::from_chars(b, text.data() + text.size(), v);
  if (r.ec != std::errc() || r.ptr != text.data() + text.size() || !std::isfinite(v))
    bad(option + " " + text + ": expected a time in seconds, e.g. 0.1");
  return v;
}

double real(const std::string& option, const std::string& text) {
  double v = 0.0;
  const char* b = text.data() + (!text.empty() && text[0] == '+' ? 1 : 0);
  auto r = std::from_chars(b, text.data() + text.size(), v);
  if (text.empty() || r.ec != std::errc() || r.ptr != text.data() + text.size() ||
      !std::isfinite(v))
    bad(option + " " + text + ": expected a number");
  return v;
}

long whole(const std::string& option, const std::string& text) {
  long v = 0;
  auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || r.ec != std::errc() || r.ptr != text.data() + text.size())
    bad(option + " " + text + ": expected a whole number");
  return v;
}

void run_query(const QueryOptions& o) {
  using namespace hsri3d::query;
  int requests = !o.general.empty() + (!o.contact.empty() || !o.ellipsoid.empty()) +
                 !o.complex.empty() + o.list + o.variables + !o.instructions.empty();
  if (requests > 1)
    bad("give one request: --general, --contact/--ellipsoid, --complex, --list, --variables or "
        "--instructions");
  if (!o.max_lines.empty() && o.contact.empty() && o.ellipsoid.empty())
    bad("--max-lines belongs to a contact request (--contact and/or --ellipsoid)");
  if ((!o.gt.empty() || !o.lt.empty() || !o.show.empty()) && o.complex.empty())
    bad("--gt, --lt and --show belong to a complex request (--complex CODE)");
  if ((!o.from.empty() || !o.to.empty()) &&
      (o.list || o.variables || !o.instructions.empty() || requests == 0))
    bad("--from and --to belong to a general, contact or complex request");

  hsri3d::ResultsFile results;
  try {
    results = hsri3d::read_results(o.results);
  } catch (const hsri3d::ResultsError& e) {
    bad(e.what());
  }
  try {
    const double from = seconds("--from", o.from), to = seconds("--to", o.to);
    if (!o.general.empty()) {
      print(std::cout, general(results, {parse_variable_list(o.general), from, to}));
    } else if (!o.contact.empty() || !o.ellipsoid.empty()) {
      ContactRequest q;
      q.contact = o.contact.empty() ? 0 : static_cast<int>(whole("--contact", o.contact));
      q.ellipsoid = o.ellipsoid.empty() ? 0 : static_cast<int>(whole("--ellipsoid", o.ellipsoid));
      q.max_lines = o.max_lines.empty() ? 0 : static_cast<int>(whole("--max-lines", o.max_lines));
      q.from = from;
      q.to = to;
      print(std::cout, contact(results, q));
    } else if (!o.complex.empty()) {
      if (o.gt.empty() == o.lt.empty())
        bad("a complex request needs one comparison: --gt VALUE or --lt VALUE");
      ComplexRequest q;
      q.decision = whole("--complex", o.complex);
      q.mode = o.gt.empty() ? Comparison::Less : Comparison::Greater;
      q.value = o.gt.empty() ? real("--lt", o.lt) : real("--gt", o.gt);
      if (!o.show.empty()) q.variables = parse_variable_list(o.show);
      q.from = from;
      q.to = to;
      print(std::cout, complex(results, q));
    } else if (o.list) {
      print(std::cout, list(results));
    } else if (o.variables) {
      print_variables(std::cout, results);
    } else if (!o.instructions.empty()) {
      std::ifstream in(o.instructions);
      if (!in) bad("cannot open the instructions file '" + o.instructions + "'");
      follow_instructions(results, in, std::cout, o.instructions);
    } else {
      converse(results, std::cin, std::cout);
    }
  } catch (const QueryError& e) {
    bad(e.what());
  }
}

const hsri3d::cli::RegisterCommand query_command(
    "query",
    "TALK3 (report 4.5): ask a finished run's results (CSV/JSON or summary file) for variables "
    "over time, contacts, the first time a variable passes a value, or the run's contacts and "
    "ellipsoids; with no request, the report's conversation on stdin (exit code 2 on bad input)",
    [](CLI::App* cmd) {
      auto o = std::make_shared<QueryOptions>();
      cmd->add_option("RESULTS", o->results,
                      "results of `hsri3d run`: run.csv or run.json (the pair), or a summary file")
          ->required();
      cmd->add_option("--general", o->general,
                      "general request: 1-5 variables (Table 21 numbers, contact codes 1CCEEQ or "
                      "column names), e.g. 3,11");
      cmd->add_option("--contact", o->contact,
                      "contact request: contact number (0 = every contact)");
      cmd->add_option("--ellipsoid", o->ellipsoid,
                      "contact request: ellipsoid number (0 = every ellipsoid)");
      cmd->add_option(
          "--max-lines", o->max_lines,
          "contact request: at most this many non-zero lines per interaction (0 = all)");
      cmd->add_option(
          "--complex", o->complex,
          "complex request: decision variable, a number or a contact code such as 105043");
      cmd->add_option("--gt", o->gt,
                      "complex request: the first time the decision variable > VALUE");
      cmd->add_option("--lt", o->lt,
                      "complex request: the first time the decision variable < VALUE");
      cmd->add_option("--show", o->show,
                      "complex request: up to 4 variables to print at that time");
      cmd->add_option("--from", o->from,
                      "start of the time interval, s (default: the run's start)");
      cmd->add_option("--to", o->to, "end of the time interval, s (default: the run's end)");
      cmd->add_flag("--list", o->list,
                    "list request: the contact surfaces and ellipsoids of the run");
      cmd->add_flag("--variables", o->variables, "every variable of the results, with its unit");
      cmd->add_option("--instructions", o->instructions,
                      "answers to TALK3's questions from FILE, without prompts (the report's "
                      "non-conversational mode, unit 4)");
      cmd->callback([o] { run_query(*o); });
    });

}  // namespace
