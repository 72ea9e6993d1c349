// A one-line progress indicator on stderr ("csgeval: arrangement of 12 operands... 3.2 s"), shown
// only when stderr is a terminal and the work has taken more than a second; cleared when done.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

namespace csgeval::tools {

class Progress {
 public:
  explicit Progress(bool enabled);
  ~Progress();  // stops and clears the line
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  void phase(std::string what);  // thread-safe
  std::string current();         // the phase last set (thread-safe)

 private:
  void loop();

  bool enabled_;
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::string phase_;
  bool stop_ = false, shown_ = false;
  std::thread thread_;
};

}  // namespace csgeval::tools
