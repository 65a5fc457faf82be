#include "app_common.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include "ssv/io/atomic_file.h"
#include "ssv/io/edit_script_json.h"
#include "ssv/viewer/app.h"

namespace ssv::viewer {

approx::Camera Orbit::camera(double aspect) const {
  approx::Camera c;
  const Vec3 dir(std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw));
  c.target = target;
  c.eye = target + distance * dir;
  c.up = Vec3::UnitY();
  c.fovyDegrees = fovy;
  c.aspect = aspect > 0 ? aspect : 1.0;
  c.nearPlane = std::max(distance * 0.01, distance - 3.0 * radius);
  c.nearPlane = std::max(c.nearPlane, 1e-4 * radius);
  c.farPlane = distance + 4.0 * radius + 1.0;
  return c;
}

void Orbit::fit(const Aabb& box) {
  if (box.empty()) return;
  target = box.center();
  radius = std::max(0.5 * box.diagonal(), 1e-6);
  distance = radius / std::sin(0.5 * fovy * std::numbers::pi / 180.0) * 1.1;
}

void Orbit::set(const approx::Camera& c) {
  target = c.target;
  const Vec3 d = c.eye - c.target;
  distance = std::max(d.norm(), 1e-9);
  pitch = std::asin(std::clamp(d.y() / distance, -1.0, 1.0));
  yaw = std::atan2(d.x(), d.z());
  fovy = c.fovyDegrees;
}

void Orbit::rotate(double dx, double dy) {
  yaw -= dx * 0.008;
  pitch = std::clamp(pitch + dy * 0.008, -1.55, 1.55);
}

void Orbit::pan(double dx, double dy, double viewportHeight) {
  const approx::Camera c = camera(1.0);
  const double scale = 2.0 * distance * std::tan(0.5 * fovy * std::numbers::pi / 180.0) /
                       std::max(viewportHeight, 1.0);
  target += (-dx * c.right() + dy * c.trueUp()) * scale;
}

void Orbit::zoom(double steps) { distance = std::max(distance * std::pow(0.88, steps), 1e-4 * radius); }

namespace {
double gScroll = 0.0;
void scrollCallback(GLFWwindow* w, double xo, double yo) {
  ImGui_ImplGlfw_ScrollCallback(w, xo, yo);
  if (!ImGui::GetIO().WantCaptureMouse) gScroll += yo;
}
}  // namespace

double takeScroll(GLFWwindow*) {
  const double s = gScroll;
  gScroll = 0.0;
  return s;
}

void installCallbacks(GLFWwindow* w) { glfwSetScrollCallback(w, scrollCallback); }

MouseState pollMouse(GLFWwindow* w, const MouseState& previous) {
  MouseState m;
  m.px = previous.x;
  m.py = previous.y;
  m.wasLeft = previous.left;
  glfwGetCursorPos(w, &m.x, &m.y);
  m.left = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
  m.right = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
  m.middle = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS;
  m.shift = glfwGetKey(w, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS || glfwGetKey(w, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
  m.ctrl = glfwGetKey(w, GLFW_KEY_LEFT_CONTROL) == GLFW_PRESS || glfwGetKey(w, GLFW_KEY_RIGHT_CONTROL) == GLFW_PRESS;
  m.scroll = takeScroll(w);
  if (m.pressed()) {
    m.pressX = m.x;
    m.pressY = m.y;
  } else {
    m.pressX = previous.pressX;
    m.pressY = previous.pressY;
  }
  return m;
}

bool navigate(Orbit* orbit, const MouseState& m, int viewportHeight, bool rotate) {
  bool moved = false;
  const double dx = m.x - m.px, dy = m.y - m.py;
  if (rotate && m.dragging() && (dx != 0 || dy != 0)) {
    orbit->rotate(dx, dy);
    moved = true;
  }
  if (m.right || m.middle) {
    orbit->pan(dx, dy, viewportHeight);
    moved = true;
  }
  if (m.scroll != 0) {
    orbit->zoom(m.scroll);
    moved = true;
  }
  return moved;
}

bool AppWindow::open(int width, int height, const char* title, bool hidden, std::string* error) {
  if (!glfwInit()) {
    *error = "cannot initialise GLFW (no display? run under xvfb-run for screenshots)";
    return false;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_VISIBLE, hidden ? GLFW_FALSE : GLFW_TRUE);
  glfwWindowHint(GLFW_SAMPLES, hidden ? 0 : 4);
  window_ = glfwCreateWindow(width, height, title, nullptr, nullptr);
  if (!window_) {
    *error = "cannot create an OpenGL 3.3 core window";
    glfwTerminate();
    return false;
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(1);
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini next to the user's files
  ImGui::StyleColorsDark();
  ImGui::GetStyle().WindowRounding = 4.0f;
  ImGui_ImplGlfw_InitForOpenGL(window_, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
  imgui_ = true;
  installCallbacks(window_);
  if (!renderer_.init(error)) return false;
  return true;
}

void AppWindow::close() {
  renderer_.destroy();
  if (imgui_) {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    imgui_ = false;
  }
  if (window_) glfwDestroyWindow(window_);
  window_ = nullptr;
  glfwTerminate();
}

bool AppWindow::shouldClose() const { return glfwWindowShouldClose(window_); }
void AppWindow::framebufferSize(int* w, int* h) const { glfwGetFramebufferSize(window_, w, h); }

void AppWindow::newUiFrame() {
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
}

void AppWindow::renderUi() {
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

void AppWindow::swap() { glfwSwapBuffers(window_); }

void clearViewport(int x, int y, int w, int h) {
  glViewport(x, y, w, h);
  glEnable(GL_SCISSOR_TEST);
  glScissor(x, y, w, h);
  glClearColor(0.13f, 0.14f, 0.16f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
}

void drawHelpOverlay(const std::vector<std::pair<const char*, const char*>>& lines) {
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x * 0.5f, io.DisplaySize.y * 0.5f), ImGuiCond_Always,
                          ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowBgAlpha(0.85f);
  ImGui::Begin("Keyboard and mouse (? to close)", nullptr,
               ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse);
  if (ImGui::BeginTable("help", 2)) {
    for (const auto& [k, d] : lines) {
      ImGui::TableNextRow();
      ImGui::TableSetColumnIndex(0);
      ImGui::TextColored(ImVec4(0.6f, 0.8f, 1.0f, 1.0f), "%s", k);
      ImGui::TableSetColumnIndex(1);
      ImGui::TextUnformatted(d);
    }
    ImGui::EndTable();
  }
  ImGui::End();
}

int renderScreenshot(AppWindow& win, int w, int h, const std::string& path, bool ui,
                     const std::function<void(int, int)>& frame) {
  OffscreenTarget target;
  if (!target.create(w, h)) {
    std::fprintf(stderr, "%s: cannot create a %dx%d off-screen framebuffer\n", path.c_str(), w, h);
    return 1;
  }
  // ImGui lays windows out over the first frames: render a few, keep the last.
  const int frames = ui ? 3 : 1;
  for (int i = 0; i < frames; ++i) {
    glBindFramebuffer(GL_FRAMEBUFFER, target.fbo);
    win.newUiFrame();
    ImGui::GetIO().DisplaySize = ImVec2(float(w), float(h));
    ImGui::GetIO().DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
    frame(w, h);
    if (ui) {
      win.renderUi();
    } else {
      ImGui::EndFrame();
    }
  }
  glFinish();
  const std::vector<unsigned char> px = target.read();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  target.destroy();
  std::string error;
  if (!writePng(path, w, h, px, &error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  std::fprintf(stderr, "wrote %s (%dx%d)\n", path.c_str(), w, h);
  return 0;
}

Result<approx::Camera> parseCameraArgument(const std::string& text) {
  std::string body = text;
  if (!text.empty() && text.front() != '{') {
    auto file = io::readFile(text);
    if (!file) return Result<approx::Camera>::failure("--camera: " + file.error());
    body = *file;
  }
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(body);
  } catch (const std::exception& e) {
    return Result<approx::Camera>::failure("--camera: not a JSON camera object (" + std::string(e.what()) + ")");
  }
  return io::cameraFromJson(j, "--camera");
}

}  // namespace ssv::viewer
