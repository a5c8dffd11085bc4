#pragma once
// Test data as hsri3d holds it: channels in SI units on their own uniform time grid, each with
// its ISO/TS 13499 channel code when it has one, read from or written to an ISO-MME data set or
// a CSV file. docs/test-data.md describes the files, the codes and every choice.

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "hsri3d/injury/signal.h"

namespace hsri3d::testdata {

// A data set that cannot be read or written; the message names the file (and line) and says
// what was expected and what was found.
struct TestDataError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct TestChannel {
  std::string code;           // ISO channel code (16 characters), "" when the file gives none
  std::string name;           // "Name of the channel", or the CSV column
  std::string unit;           // SI unit of `series.x`, ISO-MME spelling ("m/(s*s)", "N", ...)
  std::string declared_unit;  // as the file declared it (read) or "" (written)
  int cfc = 0;                // channel frequency class applied, 0 when none
  std::string reference_system = "local";  // "local" (segment axes) or "global"
  injury::Series series;                   // s, SI unit; uniform time steps
  std::string source;                      // file it was read from, for messages
};

struct TestData {
  std::map<std::string, std::string> info;  // .mme fields in order of the keys (Test number, ...)
  std::vector<std::pair<std::string, std::string>> mme_lines;  // .mme as written/read, in order
  std::vector<TestChannel> channels;
  std::string source;  // the folder, .mme file, zip or CSV read

  const TestChannel* find_code(const std::string& code) const;
  const TestChannel* find_name(const std::string& name) const;
};

// ISO/TS 13499 filter class letter of a CFC (1000 A, 600 B, 180 C, 60 D; 0 when unfiltered) and
// back (0 for '0' and for letters that name no CFC).
char filter_class_letter(int cfc);
int cfc_of_filter_class(char letter);

// Writes an ISO-MME data set into `dir`: <name>.mme, Channel/<name>.chn and Channel/<name>.001,
// .002, ... The data set is written into a temporary folder beside `dir` and renamed into place;
// an existing `dir` is replaced only when it holds an ISO-MME data set (a .mme file) or is empty.
// `digits`: significant digits of the values.
void write_mme(const std::string& dir, const std::string& name, const TestData& data,
               int digits = 9);

// Reads an ISO-MME data set: a folder holding a .mme file, the .mme file itself, or a .zip of
// either (read with libzip).
TestData read_mme(const std::string& path);

// Reads a CSV test file: a header line "time [s],<name> [<unit>],..." (the units in brackets),
// then rows of numbers; the time column uniform. A channel name that is an ISO code (16
// characters of letters and digits) is its code.
TestData read_test_csv(const std::string& path);

// read_mme or read_test_csv by what `path` is (a .csv file, else ISO-MME).
TestData read_test_data(const std::string& path);

// Checks that `t` is uniform (every step positive and within 0.1 % of the first step);
// throws TestDataError naming `where` and the first line (first_line + index) that breaks it.
void check_uniform_time(const std::vector<double>& t, const std::string& where, int first_line);

}  // namespace hsri3d::testdata
