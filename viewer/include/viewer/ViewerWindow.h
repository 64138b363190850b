#pragma once

#include <mujoco/mujoco.h>

#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "viewer/TeleopInput.h"

struct GLFWwindow;

namespace slamsim::viewer {

// A key going down or up in the window.
struct KeyEvent {
  int key = 0;  // GLFW key code
  bool pressed = false;
};

// The text and panels drawn over the 3D view in one frame.
struct FrameText {
  std::string status_left, status_right;  // top left: simulated time, speed, error, pipeline
  std::string help_left, help_right;      // top right when shown: keys and what they do
  std::vector<unsigned char> panel_rgb;   // bottom right: a square image, rows bottom up
  int panel_size = 0;
};

// The window: GLFW with MuJoCo's own renderer. Owns the OpenGL context, the visual scene and
// the camera; turns mouse drags into camera moves (left: orbit, right: pan, wheel: zoom, with
// shift in the horizontal plane) and queues key events for whoever runs the session.
class ViewerWindow {
 public:
  // Throws std::runtime_error with GLFW's reason when no window can be opened (no display).
  // `beside_egl`: another context of this thread is EGL's (the RGB-D camera's).
  ViewerWindow(const mjModel* model, int width, int height, const std::string& title,
               int extra_geoms, bool beside_egl);
  ~ViewerWindow();
  ViewerWindow(const ViewerWindow&) = delete;
  ViewerWindow& operator=(const ViewerWindow&) = delete;

  // Points the renderer at a model (a reset run builds a new one of the same world).
  void attach(const mjModel* model);

  // Polls GLFW: key events since the last call, in order.
  std::vector<KeyEvent> pollKeys();
  bool closeRequested() const;
  // The first gamepad's sticks, when one is connected.
  std::optional<GamepadAxes> gamepad() const;

  // Camera: following `body` from behind and above, or free (mouse moves it).
  void follow(int body);
  void freeCamera();
  bool following() const { return follow_body_ >= 0; }
  void toggleShadows();
  // The OpenGL renderer's name (llvmpipe on a machine without GPU).
  const std::string& renderer() const { return renderer_; }

  // Fills the visual scene from the simulation (model geoms) for overlays to be appended.
  mjvScene& beginFrame(const mjModel* model, mjData* data);
  // Renders the scene and the text, leaving the image in the back buffer until present().
  void render(const FrameText& text);
  // The rendered image, rows top to bottom, RGB.
  std::vector<unsigned char> readPixels(int& width, int& height);
  void present();

 private:
  static void onKey(GLFWwindow* w, int key, int scancode, int action, int mods);
  static void onMouseButton(GLFWwindow* w, int button, int action, int mods);
  static void onCursor(GLFWwindow* w, double x, double y);
  static void onScroll(GLFWwindow* w, double dx, double dy);
  void makeCurrent();

  GLFWwindow* window_ = nullptr;
  const mjModel* model_;
  mjvScene scene_;
  mjrContext context_;
  mjvCamera camera_;
  mjvOption option_;
  bool egl_;
  int follow_body_ = -1;
  bool shadows_ = true;
  std::string renderer_;
  int extra_geoms_ = 0;
  bool attached_ = false;
  std::deque<KeyEvent> keys_;
  bool left_down_ = false, right_down_ = false;
  double last_x_ = 0.0, last_y_ = 0.0;
};

}  // namespace slamsim::viewer
