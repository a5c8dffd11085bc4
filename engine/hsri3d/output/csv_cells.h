#pragma once
// A small CSV as text cells: a header row, then rows with the same number of cells (the
// reference tables of data/reference and their slips.csv). Line ends may be CRLF; blank
// lines are skipped. The cells stay text: each reader parses them its own way (printed values
// with their last digit, or plain numbers).

#include <string>
#include <vector>

namespace hsri3d {

struct CsvCells {
  std::string path;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<int> lines;  // line number of each row in the file
};

// Throws std::runtime_error naming the file (and the line) when it cannot be opened, has no
// header row, or a row's number of cells differs from the header's.
CsvCells read_csv_cells(const std::string& path);

}  // namespace hsri3d
