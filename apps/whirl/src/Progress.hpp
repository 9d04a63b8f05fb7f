#pragma once
/// @file Progress.hpp
/// A one-line progress bar for sweeps that take more than a moment:
///
///     Progress bar("Campbell", speeds.size());
///     for (...) { ...; bar.step(); }
///
/// It draws on stderr only when stderr is a terminal (and stays silent otherwise, so
/// logs and pipes get no control characters), appears only after a short delay (quick
/// sweeps never flash), redraws at most every 0.1 s, and erases its line when finished or
/// destroyed, so the report that follows is unchanged. `step()` is a counter increment and
/// a clock read; cheap enough to call once per sweep point.
#include <chrono>
#include <cstddef>
#include <memory>
#include <ostream>
#include <string>

#include "whirl/analysis/Analysis.hpp"
#include "whirl/core/ProgressCallback.hpp"

namespace whirl::app {

class Progress {
 public:
  /// Draws on std::cerr if stderr is a terminal, otherwise nothing.
  Progress(std::string label, std::size_t total);
  /// Draws into `out` (nullptr: nothing) after `delay_seconds`.
  Progress(std::string label, std::size_t total, std::ostream* out, double delay_seconds);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  void step(std::size_t n = 1);
  /// Absolute position (for kernel callbacks that count themselves); `total` may change.
  void update(std::size_t done, std::size_t total);
  /// A kernel ProgressCallback that forwards to update(); valid while this bar lives.
  ProgressCallback callback();
  /// Erases the bar (if drawn). Idempotent.
  void finish();

  /// `stream` if the file descriptor `fd` is a terminal, else nullptr.
  static std::ostream* terminalOrNull(int fd, std::ostream& stream);
  /// The text of the bar, e.g. "Campbell [#######.............]  35% (7/20) 1.2 s".
  static std::string render(const std::string& label, std::size_t done, std::size_t total, double seconds);

 private:
  using Clock = std::chrono::steady_clock;
  void draw(Clock::time_point now);

  std::string label_;
  std::size_t total_ = 0, done_ = 0;
  std::ostream* out_ = nullptr;
  Clock::time_point start_, next_draw_;
  bool drawn_ = false;
  std::size_t drawn_width_ = 0;
};

/// The library's Progress (whirl/analysis/Analysis.hpp) as terminal bars: one bar per task.
class TerminalProgress final : public whirl::Progress {
 public:
  /// `enabled` false: draws nothing (e.g. stdout is redirected).
  explicit TerminalProgress(bool enabled = true) : enabled_(enabled) {}
  void begin(const std::string& label, std::size_t total) override {
    if (enabled_) bar_ = std::make_unique<app::Progress>(label, total);
  }
  void update(std::size_t done, std::size_t total) override {
    if (bar_) bar_->update(done, total);
  }
  void end() override { bar_.reset(); }

 private:
  bool enabled_;
  std::unique_ptr<app::Progress> bar_;
};

}  // namespace whirl::app
