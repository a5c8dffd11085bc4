// hsri3d export mme RUN -o DIR: the run's occupant channels as an ISO/TS 13499 (ISO-MME) data
// set (docs/test-data.md): SI units, uniform sampling at --rate (default 10 kHz), each channel
// filtered with its class when --filter is given.
#include <fmt/format.h>

#include <chrono>
#include <ctime>
#include <iostream>
#include <memory>

#include "command.h"
#include "hsri3d/testdata/export_channels.h"
#include "run_input.h"

namespace hsri3d::cli {
namespace {

struct ExportArgs {
  std::string run;
  std::string output;
  std::string name;
  int deck_number = 1;
  double rate = 10000.0;
  bool filter = false;
  std::string position = "1";
  int digits = 9;
};

std::string today() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&now, &tm);
  return fmt::format("{:04}-{:02}-{:02}", tm.tm_year + 1900, tm.tm_mon + 1, tm.tm_mday);
}

void run(const ExportArgs& a) {
  if (a.position.size() != 1 || a.position[0] < '0' || a.position[0] > '9')
    fail(fmt::format("--position {}: expected one digit 0-9 (ISO/TS 13499 seat position)",
                     a.position),
         kExitBadInput);
  const RunInput in = load_run_input(a.run, a.deck_number);
  testdata::ExportOptions o;
  o.rate = a.rate;
  o.filter = a.filter;
  o.position = a.position[0];
  testdata::TestData data;
  data.mme_lines = testdata::export_mme_lines(in.table, today());
  const std::string name =
      a.name.empty() ? std::filesystem::path(a.output).filename().string() : a.name;
  data.mme_lines.insert(data.mme_lines.begin() + 2, {"Test number", name});
  try {
    data.channels = testdata::export_channels(in.table, in.run ? &*in.run : nullptr, o);
    if (data.channels.empty())
      fail(a.run + ": none of the exported channels is in the run", kExitBadInput);
    testdata::write_mme(a.output, name, data, a.digits);
  } catch (const testdata::TestDataError& e) {
    fail(e.what(), kExitBadInput);
  }
  std::cout << a.output << ": " << data.channels.size() << " channels at " << a.rate << " Hz ("
            << data.channels.front().series.size() << " samples each)"
            << (a.filter ? ", filtered per channel class" : ", unfiltered") << '\n';
  if (in.run) end_if_stopped(*in.run, a.run);
}

const RegisterCommand reg(
    "export", "Write a run's channels in a test-data format", [](CLI::App* exp) {
      auto args = std::make_shared<ExportArgs>();
      exp->require_subcommand(1);
      CLI::App* sub = exp->add_subcommand(
          "mme", "An ISO/TS 13499 (ISO-MME) data set of the occupant channels, SI units");
      sub->add_option("run", args->run, "Results CSV/JSON, or a deck (which is then run)")
          ->required();
      sub->add_option("-o,--output", args->output, "Folder of the data set")->required();
      sub->add_option("--name", args->name,
                      "Test number and file stem (default: the folder's name)");
      sub->add_option("--deck-number", args->deck_number, "Which deck of the file (default 1)");
      sub->add_option("--rate", args->rate, "Sampling rate, Hz (default 10000)")
          ->check(CLI::PositiveNumber);
      sub->add_flag("--filter", args->filter,
                    "Filter each channel with its class (SAE J211 / ISO 6487; docs/test-data.md)");
      sub->add_option("--position", args->position,
                      "Seat position digit of the channel codes (default 1, front left)");
      sub->add_option("--digits", args->digits, "Significant digits of the values (default 9)")
          ->check(CLI::Range(3, 17));
      sub->callback([args] { run(*args); });
    });

}  // namespace
}  // namespace hsri3d::cli
