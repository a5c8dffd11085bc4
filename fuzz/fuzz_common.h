#pragma once
// What every fuzz target shares (docs/reliability.md). A target feeds libFuzzer's bytes to one
// reader. The property checked is the project's rule for bad input: a reader either reads the
// input or throws its own named error (the one its header promises, with a message that names
// the file); any other exception, a crash, a hang or a sanitizer report is a finding.

#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace hsri3d::fuzz {

inline std::string as_text(const uint8_t* data, size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// A finding that is not a sanitizer's: print what was broken and abort, so libFuzzer keeps the
// input as a crash.
[[noreturn]] inline void finding(const std::string& what) {
  std::fprintf(stderr, "hsri3d fuzz finding: %s\n", what.c_str());
  std::fflush(stderr);
  std::abort();
}

// An exception other than the reader's own named error escaped.
[[noreturn]] inline void unexpected_exception() {
  try {
    throw;
  } catch (const std::exception& e) {
    finding(std::string("unexpected exception: ") + e.what());
  } catch (...) {
    finding("unexpected exception of unknown type");
  }
}

// A folder of this process's own for readers that take a path; removed at exit.
inline const std::filesystem::path& scratch_dir() {
  static const std::filesystem::path dir = [] {
    std::filesystem::path d = std::filesystem::temp_directory_path() /
                              ("hsri3d-fuzz-" + std::to_string(static_cast<long>(getpid())));
    std::filesystem::create_directories(d);
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(scratch_dir(), ec);
    });
    return d;
  }();
  return dir;
}

// Writes `bytes` to scratch_dir()/name and returns the path.
inline std::string scratch_file(const std::string& name, std::string_view bytes) {
  const std::string path = (scratch_dir() / name).string();
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return path;
}

// A seed file of the repository (fuzz targets are run from anywhere).
inline std::string source_file(const std::string& relative) {
  return std::string(HSRI3D_SOURCE_DIR) + "/" + relative;
}

}  // namespace hsri3d::fuzz
