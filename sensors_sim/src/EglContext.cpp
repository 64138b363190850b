#include "sensors_sim/EglContext.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <map>

#include "sim/MujocoModel.h"

namespace slamsim::sensors {
namespace {

std::string eglErrorText() {
  char text[32];
  std::snprintf(text, sizeof(text), "0x%04x", eglGetError());
  return text;
}

// An EGL device (GPU) display, or EGL_NO_DISPLAY when the extension or a device is missing.
EGLDisplay deviceDisplay() {
  auto query_devices =
      reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  auto platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (query_devices == nullptr || platform_display == nullptr) return EGL_NO_DISPLAY;
  EGLDeviceEXT devices[8];
  EGLint count = 0;
  if (!query_devices(8, devices, &count)) return EGL_NO_DISPLAY;
  for (EGLint i = 0; i < count; ++i) {
    // Mesa lists its software device too; it is what the surfaceless platform gives anyway.
    auto query_string = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(
        eglGetProcAddress("eglQueryDeviceStringEXT"));
    const char* ext = query_string ? query_string(devices[i], EGL_EXTENSIONS) : nullptr;
    if (ext != nullptr && std::string(ext).find("EGL_MESA_device_software") != std::string::npos) {
      continue;
    }
    EGLDisplay d = platform_display(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
    if (d != EGL_NO_DISPLAY && eglInitialize(d, nullptr, nullptr)) return d;
  }
  return EGL_NO_DISPLAY;
}

EGLDisplay surfacelessDisplay() {
  auto platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (platform_display == nullptr) return EGL_NO_DISPLAY;
  EGLDisplay d = platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (d != EGL_NO_DISPLAY && eglInitialize(d, nullptr, nullptr)) return d;
  return EGL_NO_DISPLAY;
}

// Contexts alive on each display. A display handle is the same for every context of a process
// on one device or platform, and eglTerminate ends all of them, so only the last one goes.
std::map<EGLDisplay, int>& displayUsers() {
  static std::map<EGLDisplay, int> users;
  return users;
}

void retainDisplay(EGLDisplay d) { ++displayUsers()[d]; }

// Whether this was the display's last context (and the display is now terminated).
bool releaseDisplay(EGLDisplay d) {
  auto it = displayUsers().find(d);
  if (it == displayUsers().end() || --it->second > 0) return false;
  displayUsers().erase(it);
  eglTerminate(d);
  return true;
}

}  // namespace

EglContext::EglContext() {
  EGLDisplay display = deviceDisplay();
  description_ = "EGL device";
  if (display == EGL_NO_DISPLAY) {
    display = surfacelessDisplay();
    description_ = "EGL Mesa surfaceless";
  }
  if (display != EGL_NO_DISPLAY) retainDisplay(display);
  if (display == EGL_NO_DISPLAY) {
    throw sim::SimError("rgbd: no EGL display for headless rendering (" + eglErrorText() +
                        "); install Mesa's EGL (libegl-mesa0, libgl1-mesa-dri) or disable "
                        "sensors.rgbd");
  }
  // No window exists: ask for pbuffer-capable configs (the default, a window bit, matches none
  // on the surfaceless platform). MuJoCo renders into its own framebuffer object.
  const EGLint config_attributes[] = {EGL_RED_SIZE,
                                      8,
                                      EGL_GREEN_SIZE,
                                      8,
                                      EGL_BLUE_SIZE,
                                      8,
                                      EGL_DEPTH_SIZE,
                                      24,
                                      EGL_SURFACE_TYPE,
                                      EGL_PBUFFER_BIT,
                                      EGL_RENDERABLE_TYPE,
                                      EGL_OPENGL_BIT,
                                      EGL_NONE};
  EGLConfig config;
  EGLint count = 0;
  if (!eglChooseConfig(display, config_attributes, &config, 1, &count) || count < 1 ||
      !eglBindAPI(EGL_OPENGL_API)) {
    releaseDisplay(display);
    throw sim::SimError("rgbd: EGL offers no desktop OpenGL configuration (" + eglErrorText() +
                        ")");
  }
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, nullptr);
  if (context == EGL_NO_CONTEXT ||
      !eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
    releaseDisplay(display);
    throw sim::SimError("rgbd: cannot create a headless OpenGL context (" + eglErrorText() + ")");
  }
  display_ = display;
  context_ = context;
  const char* vendor = eglQueryString(display, EGL_VENDOR);
  if (vendor != nullptr) description_ += std::string(", ") + vendor;
}

void EglContext::makeCurrent() {
  if (eglGetCurrentContext() == context_) return;
  if (!eglBindAPI(EGL_OPENGL_API) ||
      !eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
    throw sim::SimError("rgbd: cannot make the headless OpenGL context current (" + eglErrorText() +
                        ")");
  }
}

EglContext::~EglContext() {
  if (display_ != nullptr) {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context_ != nullptr) eglDestroyContext(display_, context_);
    // The thread's EGL state (current API, error) lives until released or until exit; it is
    // released with the last context, not under another still in use.
    if (releaseDisplay(display_)) eglReleaseThread();
  }
}

}  // namespace slamsim::sensors
