// The encoder's progress line on a terminal: the stage ("3/5 remesh") and, within it, the step
// ("level 2 regions 812/1024"), redrawn in place at most every 0.1 s. Steps arrive from the
// encoder's worker threads, so the line is drawn under a lock.
#pragma once

#include <chrono>
#include <memory>
#include <mutex>
#include <string>

#include "codec/encoder/stream/encode_mesh.h"

namespace semiwave::cli {

class EncodeProgress {
 public:
  // Functions that draw on stderr, for EncodeMeshOptions::step_progress and encode_mesh_file;
  // they share this object, which must outlive the encode.
  stream::ProgressFunction stages();
  parallel::StepProgress steps();

 private:
  void draw(bool force);
  std::mutex lock_;
  std::string stage_, step_;
  int index_ = 0, count_ = 1;
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace semiwave::cli
