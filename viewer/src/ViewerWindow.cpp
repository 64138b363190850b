#include "viewer/ViewerWindow.h"

#include <EGL/egl.h>
#include <GL/gl.h>
#include <GLFW/glfw3.h>
#define GLFW_EXPOSE_NATIVE_EGL
#include <GLFW/glfw3native.h>

#include <stdexcept>

#include "sim/Scene.h"

namespace slamsim::viewer {

namespace {

std::string glfwProblem() {
  const char* text = nullptr;
  glfwGetError(&text);
  return text ? text : "no reason given";
}

}  // namespace

ViewerWindow::ViewerWindow(const mjModel* model, int width, int height, const std::string& title,
                           int extra_geoms, bool beside_egl)
    : model_(model), egl_(beside_egl) {
  if (!glfwInit()) {
    throw std::runtime_error("cannot open a window (GLFW: " + glfwProblem() +
                             "); run it on a display, or under xvfb-run");
  }
  glfwWindowHint(GLFW_SAMPLES, 0);  // llvmpipe draws multisampled frames several times slower
  // GLX draws and presents twice as fast as EGL on llvmpipe, but refuses to make its context
  // current once an EGL context was: with the RGB-D camera rendering through EGL on the same
  // thread, the window takes an EGL context too.
  if (egl_) glfwWindowHint(GLFW_CONTEXT_CREATION_API, GLFW_EGL_CONTEXT_API);
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!window_) {
    const std::string why = glfwProblem();
    glfwTerminate();
    throw std::runtime_error("cannot open a window (GLFW: " + why + ")");
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(0);  // the session paces itself; vsync would cap "as fast as it goes"
  // Shadows cost 35 of 50 ms a frame on a software renderer: off there, a key away.
  const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  renderer_ = renderer ? renderer : "unknown";
  shadows_ = renderer_.find("llvmpipe") == std::string::npos &&
             renderer_.find("softpipe") == std::string::npos;
  glfwSetWindowUserPointer(window_, this);
  glfwSetKeyCallback(window_, &ViewerWindow::onKey);
  glfwSetMouseButtonCallback(window_, &ViewerWindow::onMouseButton);
  glfwSetCursorPosCallback(window_, &ViewerWindow::onCursor);
  glfwSetScrollCallback(window_, &ViewerWindow::onScroll);

  mjv_defaultCamera(&camera_);
  mjv_defaultOption(&option_);
  // The robot's geoms sit in their own group so that sensors' rays leave them out; show them.
  for (int g = 0; g <= sim::kRobotGeomGroup; ++g) option_.geomgroup[g] = 1;
  mjv_defaultScene(&scene_);
  mjr_defaultContext(&context_);
  extra_geoms_ = extra_geoms;
  try {
    attach(model);
  } catch (...) {
    glfwDestroyWindow(window_);
    glfwTerminate();
    throw;
  }
  freeCamera();
}

void ViewerWindow::attach(const mjModel* model) {
  makeCurrent();
  if (attached_) {
    mjr_freeContext(&context_);
    mjv_freeScene(&scene_);
  }
  model_ = model;
  mjv_makeScene(model, &scene_, model->ngeom + extra_geoms_);
  scene_.flags[mjRND_SHADOW] = shadows_ ? 1 : 0;

  mjr_makeContext(model, &context_, mjFONTSCALE_100);
  mjr_setBuffer(mjFB_WINDOW, &context_);
  attached_ = true;
}

ViewerWindow::~ViewerWindow() {
  makeCurrent();
  mjr_freeContext(&context_);
  mjv_freeScene(&scene_);
  glfwDestroyWindow(window_);
  glfwTerminate();
}

// Beside EGL, asked of EGL rather than of GLFW: the RGB-D camera switches contexts behind
// GLFW's back, so GLFW's own idea of the current context may be stale. Making a context current
// again when it already is costs a frame's worth of time on llvmpipe.
void ViewerWindow::makeCurrent() {
  const bool current = egl_ ? eglGetCurrentContext() == glfwGetEGLContext(window_)
                            : glfwGetCurrentContext() == window_;
  if (current) return;
  if (egl_) eglBindAPI(EGL_OPENGL_API);  // the camera's thread state may have reset the API
  glfwMakeContextCurrent(window_);
}

std::vector<KeyEvent> ViewerWindow::pollKeys() {
  glfwPollEvents();
  std::vector<KeyEvent> out(keys_.begin(), keys_.end());
  keys_.clear();
  return out;
}

bool ViewerWindow::closeRequested() const { return glfwWindowShouldClose(window_) != 0; }

std::optional<GamepadAxes> ViewerWindow::gamepad() const {
  if (!glfwJoystickIsGamepad(GLFW_JOYSTICK_1)) return std::nullopt;
  GLFWgamepadstate state;
  if (!glfwGetGamepadState(GLFW_JOYSTICK_1, &state)) return std::nullopt;
  return GamepadAxes{state.axes[GLFW_GAMEPAD_AXIS_LEFT_X], state.axes[GLFW_GAMEPAD_AXIS_LEFT_Y],
                     state.axes[GLFW_GAMEPAD_AXIS_RIGHT_X]};
}

void ViewerWindow::toggleShadows() {
  shadows_ = !shadows_;
  scene_.flags[mjRND_SHADOW] = shadows_ ? 1 : 0;
}

// Following is a free camera whose target is put on the body every frame: MuJoCo's tracking
// camera eases towards its body, which leaves the robot off centre after a fast frame.
void ViewerWindow::follow(int body) {
  follow_body_ = body;
  camera_.type = mjCAMERA_FREE;
  // Steeply from above, so that indoor walls rarely stand between the camera and the robot.
  camera_.distance = 4.5;
  camera_.elevation = -62.0;
  camera_.azimuth = 200.0;
}

void ViewerWindow::freeCamera() {
  const bool was_following = following();
  follow_body_ = -1;
  camera_.type = mjCAMERA_FREE;
  if (!was_following) {
    // The whole world in view, from above at an angle.
    for (int i = 0; i < 3; ++i) camera_.lookat[i] = model_->stat.center[i];
    camera_.distance = 1.2 * model_->stat.extent;
    camera_.elevation = -55.0;
    camera_.azimuth = 90.0;
  }  // else it stays where it looked
}

mjvScene& ViewerWindow::beginFrame(const mjModel* model, mjData* data) {
  makeCurrent();
  if (follow_body_ >= 0) {
    for (int i = 0; i < 3; ++i) camera_.lookat[i] = data->xpos[3 * follow_body_ + i];
  }
  mjv_updateScene(model, data, &option_, nullptr, &camera_, mjCAT_ALL, &scene_);
  return scene_;
}

void ViewerWindow::render(const FrameText& text) {
  makeCurrent();
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  const mjrRect viewport = {0, 0, w, h};
  mjr_render(viewport, &scene_, &context_);
  if (!text.panel_rgb.empty() && text.panel_size > 0 && text.panel_size < w &&
      text.panel_size < h) {
    const mjrRect panel = {w - text.panel_size - 10, 10, text.panel_size, text.panel_size};
    mjr_drawPixels(text.panel_rgb.data(), nullptr, panel, &context_);
  }
  mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, text.status_left.c_str(),
              text.status_right.c_str(), &context_);
  if (!text.help_left.empty()) {
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPRIGHT, viewport, text.help_left.c_str(),
                text.help_right.c_str(), &context_);
  }
}

std::vector<unsigned char> ViewerWindow::readPixels(int& width, int& height) {
  makeCurrent();
  glfwGetFramebufferSize(window_, &width, &height);
  std::vector<unsigned char> bottom_up(static_cast<size_t>(width) * height * 3);
  mjr_readPixels(bottom_up.data(), nullptr, {0, 0, width, height}, &context_);
  std::vector<unsigned char> top_down(bottom_up.size());
  const size_t row = static_cast<size_t>(width) * 3;
  for (int y = 0; y < height; ++y) {
    std::copy_n(&bottom_up[static_cast<size_t>(height - 1 - y) * row], row, &top_down[y * row]);
  }
  return top_down;
}

void ViewerWindow::present() { glfwSwapBuffers(window_); }

void ViewerWindow::onKey(GLFWwindow* w, int key, int, int action, int) {
  auto* self = static_cast<ViewerWindow*>(glfwGetWindowUserPointer(w));
  if (action == GLFW_PRESS) self->keys_.push_back({key, true});
  if (action == GLFW_RELEASE) self->keys_.push_back({key, false});
}

void ViewerWindow::onMouseButton(GLFWwindow* w, int button, int action, int) {
  auto* self = static_cast<ViewerWindow*>(glfwGetWindowUserPointer(w));
  const bool down = action == GLFW_PRESS;
  if (button == GLFW_MOUSE_BUTTON_LEFT) self->left_down_ = down;
  if (button == GLFW_MOUSE_BUTTON_RIGHT) self->right_down_ = down;
  glfwGetCursorPos(w, &self->last_x_, &self->last_y_);
}

void ViewerWindow::onCursor(GLFWwindow* w, double x, double y) {
  auto* self = static_cast<ViewerWindow*>(glfwGetWindowUserPointer(w));
  const double dx = x - self->last_x_, dy = y - self->last_y_;
  self->last_x_ = x;
  self->last_y_ = y;
  if (!self->left_down_ && !self->right_down_) return;
  int width = 0, height = 0;
  glfwGetWindowSize(w, &width, &height);
  if (height <= 0) return;
  const bool shift = glfwGetKey(w, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ||
                     glfwGetKey(w, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
  const int action = self->right_down_ ? (shift ? mjMOUSE_MOVE_H : mjMOUSE_MOVE_V)
                                       : (shift ? mjMOUSE_ROTATE_H : mjMOUSE_ROTATE_V);
  mjv_moveCamera(self->model_, action, dx / height, dy / height, &self->scene_, &self->camera_);
}

void ViewerWindow::onScroll(GLFWwindow* w, double, double dy) {
  auto* self = static_cast<ViewerWindow*>(glfwGetWindowUserPointer(w));
  mjv_moveCamera(self->model_, mjMOUSE_ZOOM, 0.0, -0.05 * dy, &self->scene_, &self->camera_);
}

}  // namespace slamsim::viewer
