// A progress bar on stderr for long commands: redrawn in place on a terminal (at most ~10 times a
// second), and on anything else (a CI log, a pipe) one line per 10 % so logs stay short.
#pragma once
#include <chrono>
#include <cstddef>
#include <cstdio>
#include <string>

#include <fmt/format.h>
#include <unistd.h>

namespace nusselt::cli {

class ProgressBar {
 public:
  explicit ProgressBar(std::string label) : label_(std::move(label)), tty_(isatty(fileno(stderr)) != 0) {}
  ~ProgressBar() { finish(); }

  void update(std::size_t done, std::size_t total) {
    if (total == 0 || finished_) return;
    const double fraction = std::min(1.0, double(done) / double(total));
    const auto now = std::chrono::steady_clock::now();
    if (tty_) {
      if (done < total && now - last_ < std::chrono::milliseconds(100)) return;
      last_ = now;
      constexpr int kWidth = 30;
      const int filled = int(fraction * kWidth);
      fmt::print(stderr, "\r{} [{}{}] {:5.1f} % ({}/{}) {:.0f} s", label_, std::string(filled, '#'),
                 std::string(kWidth - filled, '.'), 100 * fraction, done, total, seconds(now));
    } else {
      const int decile = int(fraction * 10);
      if (decile <= last_decile_) return;
      last_decile_ = decile;
      fmt::print(stderr, "{}: {} % ({}/{}) {:.0f} s\n", label_, decile * 10, done, total, seconds(now));
    }
    std::fflush(stderr);
  }

  void finish() {
    if (finished_) return;
    finished_ = true;
    if (tty_ && last_ != std::chrono::steady_clock::time_point{}) fmt::print(stderr, "\n");
  }

 private:
  double seconds(std::chrono::steady_clock::time_point now) const {
    return std::chrono::duration<double>(now - start_).count();
  }
  std::string label_;
  bool tty_;
  bool finished_ = false;
  int last_decile_ = 0;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now(), last_{};
};

}  // namespace nusselt::cli
