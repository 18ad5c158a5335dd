#pragma once
// The one catcher of SIGINT and SIGTERM: a long command (md, sweep, flux-surface) installs it for
// its lifetime and polls stop_signal() at moments where it can stop without losing data.
#include <csignal>

namespace granclock {

class StopSignals {
 public:
  // SecondSignal::Kills restores the default action after the first signal (SA_RESETHAND), for a
  // user who cannot wait for the next safe moment; Waits keeps catching.
  enum class SecondSignal { Kills, Waits };
  explicit StopSignals(SecondSignal second = SecondSignal::Waits);
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
  StopSignals(StopSignals&&) = delete;
  StopSignals& operator=(StopSignals&&) = delete;

 private:
  struct Saved;
  Saved* saved_;
};

// The signal caught since the innermost StopSignals was installed, 0 if none.
[[nodiscard]] int stop_signal();

}  // namespace granclock
