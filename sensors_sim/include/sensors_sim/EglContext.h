#pragma once

#include <string>

namespace slamsim::sensors {

// A headless OpenGL context through EGL, current on the calling thread, for MuJoCo's
// offscreen rendering. Tries an EGL device (a GPU) first when one is listed, else Mesa's
// surfaceless platform (llvmpipe on a machine without GPU or display). Throws sim::SimError
// with one clear message when neither works.
class EglContext {
 public:
  EglContext();
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  const std::string& description() const { return description_; }
  // Makes the context current again on the calling thread, after another (a viewer's window)
  // was made current. Throws sim::SimError when EGL refuses.
  void makeCurrent();

 private:
  void* display_ = nullptr;
  void* context_ = nullptr;
  std::string description_;
};

}  // namespace slamsim::sensors
