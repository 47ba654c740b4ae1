#pragma once
// A one-line progress bar on stderr: buckets done / total, the time left and
// an optional note (the farm dispatcher shows its servers there).
#include <chrono>
#include <string>

namespace reyes {

class ProgressBar {
 public:
  explicit ProgressBar(std::string label);
  void update(int done, int total, const std::string& note = {});
  void finish();

 private:
  std::string label_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point lastDraw_;
  bool drawn_ = false;
};

}  // namespace reyes
