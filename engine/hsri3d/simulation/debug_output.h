#pragma once
// Debug printout of report 4.3: sixteen switches of four levels (Table 16), set in time by the
// P-card control words (two bits per switch from the left; a word takes effect at the first
// step beyond its effective time), printed to the debug stream (logical unit 6) in the formats
// of Table 17: each line starts with the switch number, then an index label where Table 17 has
// one. The mechanics print to it through DebugSink (mechanics/debug_sink.h).

#include <fmt/format.h>

#include <cstdint>
#include <initializer_list>
#include <ostream>
#include <string>
#include <vector>

#include "hsri3d/mechanics/debug_sink.h"
#include "hsri3d/model/model.h"

namespace hsri3d {

class DebugOutput final : public DebugSink {
 public:
  DebugOutput() = default;
  DebugOutput(std::ostream* out, std::vector<DebugWord> words)
      : out_(out), words_(std::move(words)) {}

  // Called by the driver at every new step with the step's time: selects the control word whose
  // effective time has been passed (time > effective time + epsilon).
  void set_time(double t) {
    // The switch takes the level of the last word whose effective time lies before t.
    std::uint32_t w = 0;
    for (const auto& d : words_)
      if (t > d.time) w = d.word;
    word_ = w;
    for (int s = 1; s <= 16; ++s) levels_[s - 1] = static_cast<int>((w >> (2 * (16 - s))) & 3u);
  }

  // Level of switch s (1..16) now.
  int level(int s) const { return s >= 1 && s <= 16 ? levels_[s - 1] : 0; }
  bool on(int s, int lvl) const override { return out_ != nullptr && level(s) >= lvl; }

  // One line of Table 17: the switch number, an optional integer label (index such as a belt or
  // contact number; pass -1 for none) and the values in E-format.
  void line(int s, int label, const double* values, int n) override {
    if (out_ == nullptr) return;
    std::string l = fmt::format("{:3d}", s);
    if (label >= 0) l += fmt::format("{:5d}", label);
    for (int i = 0; i < n; ++i) {
      if (i > 0 && i % 8 == 0) l += "\n        ";
      l += fmt::format(" {:13.6E}", values[i]);
    }
    *out_ << l << '\n';
  }
  using DebugSink::line;
  void text(const std::string& s) {
    if (out_ != nullptr) *out_ << s << '\n';
  }

  std::uint32_t word() const { return word_; }

 private:
  std::ostream* out_ = nullptr;
  std::vector<DebugWord> words_;
  std::uint32_t word_ = 0;
  int levels_[16] = {};
};

}  // namespace hsri3d
