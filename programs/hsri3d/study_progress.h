#pragma once
// The progress bar of `hsri3d study run` on a terminal: runs done of total, runs per second and
// time left, redrawn on one line of stderr at most ten times a second; nothing when stderr is
// not a terminal (a log file or a batch system's output stays clean).

#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <string>

#include "hsri3d/study/runner.h"

namespace hsri3d::cli {

class StudyProgressBar {
 public:
  explicit StudyProgressBar(bool terminal) : terminal_(terminal) {}

  void show(const study::Progress& p) {
    if (!terminal_) return;
    const auto now = std::chrono::steady_clock::now();
    if (shown_ && p.done < p.total && now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    shown_ = true;
    const double rate = p.elapsed > 0 ? static_cast<double>(p.done_now) / p.elapsed : 0.0;
    const double left = rate > 0 ? static_cast<double>(p.total - p.done) / rate : 0.0;
    constexpr int kWidth = 30;
    const int filled =
        p.total > 0 ? static_cast<int>(kWidth * static_cast<double>(p.done) / p.total) : kWidth;
    const std::string bar = std::string(filled, '#') + std::string(kWidth - filled, '.');
    std::fprintf(stderr, "\r[%s] %lld/%lld runs  %.1f runs/s  %s left  ", bar.c_str(),
                 static_cast<long long>(p.done), static_cast<long long>(p.total), rate,
                 duration(left).c_str());
    std::fflush(stderr);
  }
  void clear() {
    if (!terminal_ || !shown_) return;
    std::fprintf(stderr, "\r%80s\r", "");
    std::fflush(stderr);
    shown_ = false;
  }

 private:
  static std::string duration(double s) {
    const long t = static_cast<long>(s + 0.5);
    if (t >= 3600) return fmt::format("{}h{:02}m", t / 3600, t / 60 % 60);
    return fmt::format("{}m{:02}s", t / 60, t % 60);
  }
  bool terminal_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace hsri3d::cli
