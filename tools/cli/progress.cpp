#include "tools/cli/progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace csgeval::tools {

Progress::Progress(bool enabled) : enabled_(enabled && isatty(STDERR_FILENO)), start_(std::chrono::steady_clock::now()) {
  if (enabled_) thread_ = std::thread([this] { loop(); });
}

Progress::~Progress() {
  if (!enabled_) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
  if (shown_) std::fputs("\r\033[K", stderr);
}

void Progress::phase(std::string what) {
  std::lock_guard<std::mutex> lock(mutex_);
  phase_ = std::move(what);
}

std::string Progress::current() {
  std::lock_guard<std::mutex> lock(mutex_);
  return phase_;
}

void Progress::loop() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!wake_.wait_for(lock, std::chrono::milliseconds(250), [this] { return stop_; })) {
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (t < 1.0) continue;
    std::fprintf(stderr, "\r\033[Kcsgeval: %s %.1f s", phase_.c_str(), t);
    std::fflush(stderr);
    shown_ = true;
  }
}

}  // namespace csgeval::tools
