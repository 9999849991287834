#pragma once
// An OpenGL context with no display and no window: EGL's surfaceless platform on Mesa (its
// software renderer, llvmpipe, where there is no GPU), current on the thread that made it.
// MuJoCo's renderer draws into its own offscreen framebuffer in it.
#include <string>

namespace smp::render {

class OffscreenGl {
 public:
  // @throw std::runtime_error "no headless OpenGL: ..." with EGL's error and what to install.
  OffscreenGl();
  ~OffscreenGl();
  OffscreenGl(const OffscreenGl&) = delete;
  OffscreenGl& operator=(const OffscreenGl&) = delete;

  const std::string& renderer() const noexcept { return renderer_; }  // "EGL 1.5 (Mesa ...)"

 private:
  void* display_ = nullptr;  // EGLDisplay
  void* context_ = nullptr;  // EGLContext
  std::string renderer_;
};

}  // namespace smp::render
