#include "tools/semiwave/encode_progress.h"

#include <cstdio>

namespace semiwave::cli {

stream::ProgressFunction EncodeProgress::stages() {
  return [this](const char* stage, int index, int count) {
    std::lock_guard<std::mutex> guard(lock_);
    stage_ = stage;
    step_.clear();
    index_ = index;
    count_ = count;
    draw(true);
    if (index == count) std::fprintf(stderr, "\n");
  };
}

parallel::StepProgress EncodeProgress::steps() {
  return [this](const std::string& step, size_t done, size_t total) {
    std::lock_guard<std::mutex> guard(lock_);
    step_ = step + " " + std::to_string(done) + "/" + std::to_string(total);
    draw(done == total);
  };
}

void EncodeProgress::draw(bool force) {
  const auto now = std::chrono::steady_clock::now();
  if (!force && now - last_ < std::chrono::milliseconds(100)) return;
  last_ = now;
  const int width = 20, filled = count_ > 0 ? width * index_ / count_ : 0;
  std::fprintf(stderr, "\r[%.*s%*s] %d/%d %-18s %-36.36s", filled, "####################",
               width - filled, "", index_, count_, stage_.c_str(), step_.c_str());
  std::fflush(stderr);
}

}  // namespace semiwave::cli
