# slamsim_viewer: `slamsim view`, a window on a running scenario (GLFW and MuJoCo's renderer)
# with overlays, teleop, scripted input and hand-driven sessions saved as scenarios.
add_library(slamsim_viewer
  src/OverlayScene.cpp
  src/SessionScenario.cpp
  src/TeleopInput.cpp
  src/ViewerScript.cpp
  src/ViewerSession.cpp
  src/ViewerWindow.cpp
)
target_include_directories(slamsim_viewer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(slamsim_viewer PUBLIC slamsim_harness slamsim_config mujoco::mujoco
                      PRIVATE glfw OpenGL::EGL OpenGL::OpenGL yaml-cpp)
