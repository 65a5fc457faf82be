// `ssv view FILE`: meshes, .ssv.json approximations and replay .glb files.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <imgui.h>

#include "app_common.h"
#include "ssv/approx/sketch.h"
#include "ssv/io/asset_path.h"
#include "ssv/io/mesh_io.h"
#include "ssv/io/ssv_json.h"
#include "ssv/viewer/app.h"
#include "ssv/viewer/replay.h"

namespace ssv::viewer {

namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
  if (s.size() < suffix.size()) return false;
  std::string tail = s.substr(s.size() - suffix.size());
  std::transform(tail.begin(), tail.end(), tail.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return tail == suffix;
}

struct GpuBody {
  GpuBuffer mesh, regions, proxies;
};

class ViewApp {
 public:
  explicit ViewApp(const ViewerOptions& o)
      : opt_(o), display_(o.display), grid_(o.grid), time_(o.time) {}

  bool load(std::string* error) {
    const std::string& f = opt_.file;
    if (endsWith(f, ".glb") || endsWith(f, ".gltf")) {
      auto r = loadReplay(f);
      if (!r) {
        *error = r.error();
        return false;
      }
      replay_ = std::move(*r);
      isReplay_ = replay_.duration > 0.0;
      hasStatic_ = std::any_of(replay_.bodies.begin(), replay_.bodies.end(),
                               [](const ReplayBody& b) { return b.isStatic; });
      return true;
    }
    ReplayBody body;
    body.name = std::filesystem::path(f).filename().string();
    if (endsWith(f, ".json")) {
      auto a = io::readApproximation(f);
      if (!a) {
        *error = a.error();
        return false;
      }
      // Only a regular file in the JSON's folder or the current directory
      // (io::resolveReferencedMesh: a hostile file names no path outside them).
      const Result<std::filesystem::path> meshPath =
          io::resolveReferencedMesh(std::filesystem::path(f).parent_path(), a->sourcePath);
      if (!meshPath) {
        *error = f + ": source.path " + meshPath.error();
        return false;
      }
      auto m = io::readMesh(meshPath->string());
      if (!m) {
        *error = f + ": cannot read its mesh: " + m.error();
        return false;
      }
      body.mesh = std::move(*m);
      for (Vec3& v : body.mesh.vertices) v *= a->sourceScale;  // as `approximate --scale` did
      body.ssvs = a->ssvs;
      if (static_cast<int>(a->triangleRegion.size()) == body.mesh.numTriangles())
        regions_ = a->triangleRegion;
      epsilon_ = a->error.epsilon;
      diagonal_ = a->error.bboxDiagonal;
    } else {
      auto m = io::readMesh(f);
      if (!m) {
        *error = m.error();
        return false;
      }
      body.mesh = std::move(*m);
    }
    replay_.bodies.push_back(std::move(body));
    return true;
  }

  void upload() {
    for (const ReplayBody& b : replay_.bodies) {
      GpuBody g;
      g.mesh = uploadTriangles(meshSoup(b.mesh, {kMeshGrey}));
      if (!regions_.empty()) {
        std::vector<Color> c(regions_.size());
        for (std::size_t t = 0; t < regions_.size(); ++t) c[t] = regionColor(regions_[t]);
        g.regions = uploadTriangles(meshSoup(b.mesh, c));
      }
      std::vector<Vertex> proxies = ssvSoup(b.ssvs, {kSSVBlue});
      for (const TriangleMesh& h : b.hullProxies) {
        std::vector<Vertex> hv = meshSoup(h, {kSSVBlue});
        proxies.insert(proxies.end(), hv.begin(), hv.end());
      }
      g.proxies = uploadTriangles(proxies);
      gpu_.push_back(g);
    }
  }

  // Fits the bodies as they are at the shown time (a replay's screenshot at --time T frames the
  // bodies where they are then, not where they started).
  void fitView() {
    const Aabb box = replayBounds(replay_, time_);
    orbit_.fit(box);
    ground_ = box.empty() ? 0.0 : box.min.y();
  }

  void drawScene(int x, int y, int w, int h) {
    clearViewport(x, y, w, h);
    const approx::Camera cam = currentCamera(double(w) / std::max(h, 1));
    if (grid_) {
      const double ext = std::max(orbit_.radius * 2.0, 1e-3);
      renderer().drawGrid(cam, orbit_.target.x(), orbit_.target.z(), ground_, ext);
    }
    const bool mesh = display_ != ProxyDisplay::kProxies, prox = display_ != ProxyDisplay::kMesh;
    for (std::size_t i = 0; i < replay_.bodies.size(); ++i) {
      if (replay_.bodies[i].isStatic)
        continue;  // drawn last, translucent (walls would hide the pile)
      const Mat4f M = poseMatrix(bodyPose(replay_.bodies[i], time_));
      if (mesh)
        renderer().drawTriangles(
            showRegions_ && gpu_[i].regions.count ? gpu_[i].regions : gpu_[i].mesh, M, cam, false);
    }
    for (std::size_t i = 0; i < replay_.bodies.size(); ++i) {
      const Mat4f M = poseMatrix(bodyPose(replay_.bodies[i], time_));
      // Proxies drawn alone are opaque-ish so their shape reads; over the mesh translucent.
      if (prox) renderer().drawTriangles(gpu_[i].proxies, M, cam, true, mesh ? 1.0f : 1.8f);
      if (static_cast<int>(i) == picked_ && mesh)
        renderer().drawTriangles(gpu_[i].proxies, M, cam, true, 0.6f);
    }
    for (std::size_t i = 0; i < replay_.bodies.size() && showWorld_; ++i) {
      if (replay_.bodies[i].isStatic)
        renderer().drawTriangles(gpu_[i].mesh, poseMatrix(bodyPose(replay_.bodies[i], time_)), cam,
                                 true, 0.5f);
    }
  }

  approx::Camera currentCamera(double aspect) const {
    if (opt_.camera && !userMoved_) {
      approx::Camera c = *opt_.camera;
      c.aspect = aspect;
      return c;
    }
    return orbit_.camera(aspect);
  }

  /// The panel: file and counts, display toggles, the replay controls, the picked body.
  void drawUi(int w, int h) {
    ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_Always);
    ImGui::SetNextWindowBgAlpha(0.75f);
    ImGui::Begin("ssv view", nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoMove);
    drawSummaryAndToggles();
    if (isReplay_) drawReplayControls();
    if (picked_ >= 0 && picked_ < static_cast<int>(replay_.bodies.size())) drawPickedBody();
    ImGui::TextDisabled("press ? for help");
    ImGui::End();
    if (help_)
      drawHelpOverlay({{"left drag", "orbit"},
                       {"right / middle drag", "pan"},
                       {"wheel", "zoom"},
                       {"click", "pick a body (shows its stats)"},
                       {"F", "fit to view"},
                       {"1 / 2 / 3", "render mesh / SSV proxies / both"},
                       {"G", "toggle ground grid"},
                       {"R", "toggle region colours (.ssv.json)"},
                       {"W", "toggle the static world (replay ground and walls)"},
                       {"space", "play / pause"},
                       {"left / right", "step one frame"},
                       {"home", "rewind"},
                       {"?", "this help"},
                       {"Q / Esc", "quit"}});
    (void)w;
    (void)h;
  }

  /// The file, body / triangle / proxy counts, ε, the display toggles and "fit view".
  void drawSummaryAndToggles() {
    ImGui::Text("%s", std::filesystem::path(opt_.file).filename().string().c_str());
    int tris = 0, ssvs = 0;
    for (const ReplayBody& b : replay_.bodies) {
      tris += b.mesh.numTriangles();
      ssvs += static_cast<int>(b.ssvs.size() + b.hullProxies.size());
    }
    ImGui::Text("bodies %d   triangles %d   proxies %d", int(replay_.bodies.size()), tris, ssvs);
    if (epsilon_ > 0)
      ImGui::Text("epsilon %.4g (%.3f%% of diagonal)", epsilon_,
                  diagonal_ > 0 ? 100 * epsilon_ / diagonal_ : 0.0);
    int d = static_cast<int>(display_);
    ImGui::RadioButton("mesh", &d, 0);
    ImGui::SameLine();
    ImGui::RadioButton("proxies", &d, 1);
    ImGui::SameLine();
    ImGui::RadioButton("both", &d, 2);
    display_ = static_cast<ProxyDisplay>(d);
    ImGui::Checkbox("grid", &grid_);
    if (hasStatic_) {
      ImGui::SameLine();
      ImGui::Checkbox("static world", &showWorld_);
    }
    if (!regions_.empty()) {
      ImGui::SameLine();
      ImGui::Checkbox("region colours", &showRegions_);
    }
    if (ImGui::Button("fit view (F)")) {
      fitView();
      userMoved_ = true;
    }
  }

  /// Play / pause, frame steps, the time and speed sliders, loop.
  void drawReplayControls() {
    ImGui::Separator();
    if (ImGui::Button(playing_ ? "pause" : "play")) playing_ = !playing_;
    ImGui::SameLine();
    if (ImGui::Button("<")) step(-1);
    ImGui::SameLine();
    if (ImGui::Button(">")) step(1);
    ImGui::SameLine();
    ImGui::Text("frame %d / %d", frame(), replay_.frameCount() - 1);
    float t = static_cast<float>(time_);
    ImGui::SetNextItemWidth(320);
    if (ImGui::SliderFloat("time (s)", &t, 0.0f, static_cast<float>(replay_.duration), "%.3f"))
      time_ = t;
    float sp = static_cast<float>(speed_);
    ImGui::SetNextItemWidth(320);
    if (ImGui::SliderFloat("speed", &sp, 0.05f, 4.0f, "%.2fx", ImGuiSliderFlags_Logarithmic))
      speed_ = sp;
    ImGui::Checkbox("loop", &loop_);
  }

  /// The picked body's name, SSVs by kind, mass, position, speed and rotation at time_.
  void drawPickedBody() {
    const ReplayBody& b = replay_.bodies[static_cast<std::size_t>(picked_)];
    ImGui::Separator();
    ImGui::Text("picked: %s", b.name.c_str());
    int kinds[3] = {0, 0, 0};
    for (const SSV& s : b.ssvs) kinds[static_cast<int>(kindOf(s))]++;
    ImGui::Text("triangles %d   SSVs %d (PSS %d, LSS %d, RSS %d)   hulls %d", b.mesh.numTriangles(),
                int(b.ssvs.size()), kinds[0], kinds[1], kinds[2], int(b.hullProxies.size()));
    if (b.mass > 0) ImGui::Text("mass %.4g kg", b.mass);
    const Transform x = bodyPose(b, time_);
    const Transform x2 = bodyPose(b, time_ + 1.0 / replay_.frameRate);
    const Vec3 v = (x2.p - x.p) * replay_.frameRate;
    ImGui::Text("position (%.3f, %.3f, %.3f) m", x.p.x(), x.p.y(), x.p.z());
    ImGui::Text("speed %.3f m/s   rotation %.1f deg", v.norm(),
                Eigen::AngleAxisd(x.R).angle() * 180.0 / 3.14159265358979);
  }

  int frame() const { return static_cast<int>(std::lround(time_ * replay_.frameRate)); }
  void step(int d) {
    playing_ = false;
    time_ = std::clamp((frame() + d) / replay_.frameRate, 0.0, replay_.duration);
  }

  void pick(double mx, double my, int w, int h) {
    const approx::Camera cam = currentCamera(double(w) / std::max(h, 1));
    const approx::Ray ray = cam.unproject(approx::ndcFromViewport(Vec2(mx / w, my / h)));
    double best = 1e300;
    picked_ = -1;
    for (std::size_t i = 0; i < replay_.bodies.size(); ++i) {
      const ReplayBody& b = replay_.bodies[i];
      if (b.isStatic) continue;  // the ground and walls are not picked
      const Transform x = bodyPose(b, time_);
      const approx::Ray local{x.R.transpose() * (ray.origin - x.p),
                              x.R.transpose() * ray.direction};
      double t = 0;
      if (approx::raycastMesh(b.mesh, local, &t) >= 0 && t < best) {
        best = t;
        picked_ = static_cast<int>(i);
      }
    }
  }

  int run() {
    std::string error;
    if (!load(&error)) {
      std::fprintf(stderr, "ssv view: %s\n", error.c_str());
      return 1;
    }
    const bool headless = !opt_.screenshot.empty();
    if (!win_.open(opt_.width, opt_.height, "ssv view", headless, &error)) {
      std::fprintf(stderr, "ssv view: %s\n", error.c_str());
      return 1;
    }
    upload();
    fitView();
    if (opt_.camera) orbit_.set(*opt_.camera);
    int rc = 0;
    if (headless) {
      rc = renderScreenshot(win_, opt_.width, opt_.height, opt_.screenshot, opt_.showUi,
                            [&](int w, int h) {
                              drawScene(0, 0, w, h);
                              if (opt_.showUi) drawUi(w, h);
                            });
    } else {
      loop();
    }
    for (GpuBody& g : gpu_) {
      g.mesh.destroy();
      g.regions.destroy();
      g.proxies.destroy();
    }
    win_.close();
    return rc;
  }

  void loop() {
    GLFWwindow* w = win_.handle();
    double last = glfwGetTime();
    MouseState mouse = pollMouse(w, {});
    while (!win_.shouldClose()) {
      glfwPollEvents();
      const double now = glfwGetTime();
      const double dt = now - last;
      last = now;
      int fw = 0, fh = 0, ww = 0, wh = 0;
      win_.framebufferSize(&fw, &fh);
      glfwGetWindowSize(w, &ww, &wh);
      win_.newUiFrame();
      const ImGuiIO& io = ImGui::GetIO();
      mouse = pollMouse(w, mouse);
      if (!io.WantCaptureMouse) {
        if (navigate(&orbit_, mouse, wh, true)) userMoved_ = true;
        if (mouse.clicked()) pick(mouse.x, mouse.y, ww, wh);
      }
      if (!io.WantCaptureKeyboard) {
        if (ImGui::IsKeyPressed(GLFW_KEY_ESCAPE, false) || ImGui::IsKeyPressed(GLFW_KEY_Q, false))
          glfwSetWindowShouldClose(w, 1);
        if (ImGui::IsKeyPressed(GLFW_KEY_F, false)) {
          fitView();
          userMoved_ = true;
        }
        if (ImGui::IsKeyPressed(GLFW_KEY_1, false)) display_ = ProxyDisplay::kMesh;
        if (ImGui::IsKeyPressed(GLFW_KEY_2, false)) display_ = ProxyDisplay::kProxies;
        if (ImGui::IsKeyPressed(GLFW_KEY_3, false)) display_ = ProxyDisplay::kBoth;
        if (ImGui::IsKeyPressed(GLFW_KEY_G, false)) grid_ = !grid_;
        if (ImGui::IsKeyPressed(GLFW_KEY_R, false)) showRegions_ = !showRegions_;
        if (ImGui::IsKeyPressed(GLFW_KEY_W, false)) showWorld_ = !showWorld_;
        if (ImGui::IsKeyPressed(GLFW_KEY_SPACE, false) && isReplay_) playing_ = !playing_;
        if (ImGui::IsKeyPressed(GLFW_KEY_RIGHT) && isReplay_) step(1);
        if (ImGui::IsKeyPressed(GLFW_KEY_LEFT) && isReplay_) step(-1);
        if (ImGui::IsKeyPressed(GLFW_KEY_HOME, false)) time_ = 0;
        if (io.InputQueueCharacters.Size > 0)
          for (int i = 0; i < io.InputQueueCharacters.Size; ++i)
            if (io.InputQueueCharacters[i] == '?') help_ = !help_;
      }
      if (playing_ && isReplay_) {
        time_ += dt * speed_;
        if (time_ > replay_.duration) {
          time_ = loop_ ? 0.0 : replay_.duration;
          if (!loop_) playing_ = false;
        }
      }
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
      drawScene(0, 0, fw, fh);
      if (opt_.showUi) drawUi(fw, fh);
      win_.renderUi();
      win_.swap();
    }
  }

  Renderer& renderer() { return win_.renderer(); }

 private:
  ViewerOptions opt_;
  AppWindow win_;
  Replay replay_;
  bool isReplay_ = false;
  std::vector<int> regions_;
  double epsilon_ = 0, diagonal_ = 0;
  std::vector<GpuBody> gpu_;
  Orbit orbit_;
  double ground_ = 0;
  ProxyDisplay display_;
  bool grid_;
  bool showRegions_ = false;
  bool hasStatic_ = false;  ///< the replay carries a static world (ground, walls)
  bool showWorld_ = true;   ///< draw it (panel checkbox, W)
  double time_;
  bool playing_ = false, loop_ = true, help_ = false, userMoved_ = false;
  double speed_ = 1.0;
  int picked_ = -1;
};

}  // namespace

int runView(const ViewerOptions& options) {
  ViewApp app(options);
  return app.run();
}

}  // namespace ssv::viewer
