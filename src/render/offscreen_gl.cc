#include "smp/render/offscreen_gl.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <fmt/format.h>

#include <stdexcept>

namespace smp::render {
namespace {

[[noreturn]] void fail(const char* step) {
  throw std::runtime_error(fmt::format(
      "no headless OpenGL: {} failed (EGL error 0x{:04x}); Mesa's EGL and its software "
      "renderer are needed (Debian: libegl-mesa0 libgl1-mesa-dri; scripts/setup.sh installs "
      "them)",
      step, eglGetError()));
}

}  // namespace

OffscreenGl::OffscreenGl() {
  // The surfaceless platform needs no display server (plain eglGetDisplay would look for one).
  const auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (get_platform_display == nullptr) fail("eglGetProcAddress(eglGetPlatformDisplayEXT)");
  EGLDisplay display =
      get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (display == EGL_NO_DISPLAY) fail("eglGetPlatformDisplayEXT(surfaceless)");
  EGLint major = 0, minor = 0;
  if (eglInitialize(display, &major, &minor) != EGL_TRUE) fail("eglInitialize");
  display_ = display;
  // A surface type is asked for although none is made: the default, a window, has no config here.
  const EGLint attributes[] = {EGL_RED_SIZE,
                               8,
                               EGL_GREEN_SIZE,
                               8,
                               EGL_BLUE_SIZE,
                               8,
                               EGL_ALPHA_SIZE,
                               8,
                               EGL_DEPTH_SIZE,
                               24,
                               EGL_STENCIL_SIZE,
                               8,
                               EGL_SURFACE_TYPE,
                               EGL_PBUFFER_BIT,
                               EGL_RENDERABLE_TYPE,
                               EGL_OPENGL_BIT,
                               EGL_NONE};
  EGLConfig config = nullptr;
  EGLint configs = 0;
  if (eglChooseConfig(display, attributes, &config, 1, &configs) != EGL_TRUE || configs < 1) {
    eglTerminate(display);
    fail("eglChooseConfig(RGBA8, depth 24, stencil 8, OpenGL)");
  }
  if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) {
    eglTerminate(display);
    fail("eglBindAPI(OpenGL)");
  }
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, nullptr);
  if (context == EGL_NO_CONTEXT) {
    eglTerminate(display);
    fail("eglCreateContext");
  }
  if (eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context) != EGL_TRUE) {
    eglDestroyContext(display, context);
    eglTerminate(display);
    fail("eglMakeCurrent(no surface)");
  }
  context_ = context;
  const char* vendor = eglQueryString(display, EGL_VENDOR);
  renderer_ = fmt::format("EGL {}.{} ({})", major, minor, vendor != nullptr ? vendor : "?");
}

OffscreenGl::~OffscreenGl() {
  eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(display_, context_);
  eglTerminate(display_);
}

}  // namespace smp::render
