#pragma once
// Internal: window + ImGui lifetime, orbit camera, screenshot plumbing shared by view and edit.
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "render.h"
#include "ssv/approx/camera.h"

struct ImDrawData;

namespace ssv::viewer {

/// Orbit camera around `target`, Y up: yaw about Y, pitch above the horizon.
struct Orbit {
  Vec3 target = Vec3::Zero();
  double yaw = 0.6, pitch = 0.35, distance = 5.0, radius = 1.0, fovy = 40.0;
  approx::Camera camera(double aspect) const;
  void fit(const Aabb& box);
  void set(const approx::Camera& c);
  void rotate(double dx, double dy);
  void pan(double dx, double dy, double viewportHeight);
  void zoom(double steps);
};

class AppWindow {
 public:
  /// Opens a GLFW window with an OpenGL 3.3 core context (hidden for screenshots) and ImGui.
  bool open(int width, int height, const char* title, bool hidden, std::string* error);
  void close();
  GLFWwindow* handle() const { return window_; }
  bool shouldClose() const;
  /// Framebuffer size in pixels.
  void framebufferSize(int* w, int* h) const;
  void newUiFrame();
  void renderUi();
  void swap();
  Renderer& renderer() { return renderer_; }

 private:
  GLFWwindow* window_ = nullptr;
  bool imgui_ = false;
  Renderer renderer_;
};

/// Mouse state per frame for navigation/strokes (window pixels, origin top-left); px/py and
/// wasLeft are the previous frame's, pressX/pressY where the left button went down.
struct MouseState {
  double x = 0, y = 0, px = 0, py = 0, pressX = 0, pressY = 0;
  bool left = false, wasLeft = false, right = false, middle = false;
  bool shift = false, ctrl = false;
  double scroll = 0;  ///< wheel steps since the last poll (not over ImGui windows)
  bool pressed() const { return left && !wasLeft; }
  bool released() const { return !left && wasLeft; }
  bool dragging() const { return left && wasLeft; }
  /// A release close to the press position (≤ 3 px, Manhattan): a click.
  bool clicked() const { return released() && std::abs(x - pressX) + std::abs(y - pressY) < 3; }
};

/// Reads cursor, buttons, Shift/Ctrl and the wheel of `w`; `previous` is last frame's state.
MouseState pollMouse(GLFWwindow* w, const MouseState& previous);

/// The shared orbit navigation of view and edit: left drag rotates (only when `rotate`), right
/// or middle drag pans, the wheel zooms. Returns true when the camera moved.
bool navigate(Orbit* orbit, const MouseState& m, int viewportHeight, bool rotate);

/// Installs a scroll callback and returns the accumulated wheel steps since the last call.
double takeScroll(GLFWwindow* w);
void installCallbacks(GLFWwindow* w);

/// Clears a viewport rectangle (pixels, origin bottom-left) to the background gradient colour.
void clearViewport(int x, int y, int w, int h);

/// Draws the ImGui help overlay listing `lines` (key, description).
void drawHelpOverlay(const std::vector<std::pair<const char*, const char*>>& lines);

/// Runs `frame` `frames` times into an off-screen target of w×h and writes the last one as a
/// PNG. Returns 0 or 1 (error printed).
int renderScreenshot(AppWindow& win, int w, int h, const std::string& path, bool ui,
                     const std::function<void(int, int)>& frame);

}  // namespace ssv::viewer
