// `ssv edit MESH`: the two-pane approximation editor of Kim et al. Fig. 8 — left the SSV
// approximation (translucent blue over the grey mesh), right the segmentation (region colours,
// medial axis); Shift+drag cuts (§5.1), Ctrl+drag merges (§5.2); undo/redo = edit-list cursor.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <cstring>
#include <numeric>

#include <imgui.h>

#include "app_common.h"
#include "ssv/approx/edit_script.h"
#include "ssv/approx/error.h"
#include "ssv/approx/medial_segmentation.h"
#include "ssv/approx/sketch.h"
#include "ssv/io/edit_script_json.h"
#include "ssv/io/gltf_export.h"
#include "ssv/io/mesh_io.h"
#include "ssv/io/mesh_validate.h"
#include "ssv/io/ssv_json.h"
#include "ssv/viewer/app.h"

namespace ssv::viewer {

namespace {

using approx::Edit;
using approx::EditOp;
using approx::Segmentation;

struct State {
  Segmentation seg;
  std::vector<SSV> ssvs;
  approx::ApproximationError error;
  std::string message;
};

std::string replaceSuffix(const std::string& path, const std::string& suffix) {
  std::string base = path;
  for (const char* ext : {".ssv.json", ".json"})
    if (base.size() > std::strlen(ext) && base.substr(base.size() - std::strlen(ext)) == ext) {
      base.resize(base.size() - std::strlen(ext));
      break;
    }
  return base + suffix;
}

class EditApp {
 public:
  explicit EditApp(const EditorOptions& o) : opt_(o), showMedial_(o.showMedial), maxSSVs_(o.maxSSVs) {
    approx::parseSegmentationLevel(o.level, &level_);
    output_ = o.output.empty() ? std::filesystem::path(o.mesh).stem().string() + ".ssv.json" : o.output;
  }

  int run() {
    std::string error;
    if (!load(&error)) {
      std::fprintf(stderr, "ssv edit: %s\n", error.c_str());
      return 1;
    }
    if (opt_.saveOnExit) {
      std::string e;
      if (!save(&e)) {
        std::fprintf(stderr, "ssv edit: %s\n", e.c_str());
        return 1;
      }
    }
    const bool headless = !opt_.screenshot.empty();
    if (opt_.saveOnExit && !headless) return 0;  // --save without --screenshot: no window
    if (!win_.open(opt_.width, opt_.height, "ssv edit", headless, &error)) {
      std::fprintf(stderr, "ssv edit: %s\n", error.c_str());
      return 1;
    }
    meshGrey_ = uploadTriangles(meshSoup(mesh_, {kMeshGrey}));
    orbit_.fit(mesh_.bounds());
    if (opt_.camera) orbit_.set(*opt_.camera);
    refreshGpu();
    int rc = 0;
    if (headless) {
      rc = renderScreenshot(win_, opt_.width, opt_.height, opt_.screenshot, opt_.showUi, [&](int w, int h) {
        drawPanes(w, h);
        if (opt_.showUi) drawUi();
      });
    } else {
      loop();
    }
    for (GpuBuffer* b : {&meshGrey_, &regions_, &ssvBuf_, &medialBuf_, &strokeBuf_}) b->destroy();
    win_.close();
    return rc;
  }

 private:
  // ---- model ----------------------------------------------------------------------------
  bool load(std::string* error) {
    auto raw = io::readMesh(opt_.mesh);
    if (!raw) {
      *error = raw.error();
      return false;
    }
    inputTriangles_ = raw->numTriangles();
    inputVertices_ = raw->numVertices();
    auto prepared = io::prepareMesh(*raw, opt_.mesh);
    if (!prepared) {
      *error = prepared.error();
      return false;
    }
    for (const std::string& w : prepared->warnings) std::fprintf(stderr, "ssv edit: %s\n", w.c_str());
    mesh_ = std::move(prepared->mesh);
    originalTriangle_ = prepared->originalTriangle;
    if (!opt_.from.empty()) {
      auto a = io::readApproximation(opt_.from);
      if (!a) {
        *error = a.error();
        return false;
      }
      Segmentation s;
      s.triangleRegion.resize(static_cast<std::size_t>(mesh_.numTriangles()));
      for (int t = 0; t < mesh_.numTriangles(); ++t) {
        const int o = originalTriangle_.empty() ? t : originalTriangle_[static_cast<std::size_t>(t)];
        if (o < 0 || o >= static_cast<int>(a->triangleRegion.size())) {
          *error = opt_.from + ": triangle_region does not match " + opt_.mesh;
          return false;
        }
        s.triangleRegion[static_cast<std::size_t>(t)] = a->triangleRegion[static_cast<std::size_t>(o)];
      }
      s.regionCount = static_cast<int>(a->ssvs.size());
      if (a->medialAxis)
        for (std::size_t i = 0; i < a->medialAxis->points.size(); ++i)
          s.medial.push_back({a->medialAxis->points[i], a->medialAxis->radius[i],
                              i < a->medialAxis->region.size() ? a->medialAxis->region[i] : -1});
      s.medialNeighbors.resize(s.medial.size());
      base_ = std::move(s);
      baseName_ = "from " + opt_.from;
    } else {
      resegmentBase();
    }
    if (!opt_.edits.empty()) {
      auto script = io::readEditScript(opt_.edits);
      if (!script) {
        *error = script.error();
        return false;
      }
      history_ = approx::EditHistory(*script);
    }
    states_.clear();
    states_.push_back(makeState(base_, {}, "start: " + baseName_));
    ensureStates();
    return true;
  }

  approx::EditBaseOptions baseOptions() const {
    approx::EditBaseOptions b;
    b.medial = opt_.autoSegment;
    b.medialOptions = approx::medialPreset(level_);
    b.medialOptions.maxSSVs = maxSSVs_;
    b.medialOptions.progress = true;
    b.level = approx::segmentationLevelName(level_);
    return b;
  }

  void resegmentBase() {
    if (opt_.autoSegment)
      std::fprintf(stderr, "ssv edit: medial segmentation (%s, max %d SSVs)...\n",
                   approx::segmentationLevelName(level_), maxSSVs_);
    approx::EditBase b = approx::makeEditBase(mesh_, baseOptions());
    if (!b.warning.empty()) std::fprintf(stderr, "ssv edit: %s\n", b.warning.c_str());
    base_ = std::move(b.segmentation);
    baseName_ = std::move(b.name);
    baseLevel_ = level_;
    baseMaxSSVs_ = maxSSVs_;
  }

  State makeState(const Segmentation& seg, const std::vector<SSV>* previous, std::string msg,
                  const approx::EditOutcome* outcome = nullptr) {
    State s;
    s.seg = seg;
    s.message = std::move(msg);
    if (previous && outcome && outcome->applied && !outcome->oldToNew.empty() &&
        std::none_of(outcome->oldToNew.begin(), outcome->oldToNew.end(), [](int l) { return l < 0; })) {
      s.ssvs.assign(static_cast<std::size_t>(seg.regionCount), SSV(PointSSV{}));
      for (std::size_t l = 0; l < outcome->oldToNew.size() && l < previous->size(); ++l)
        s.ssvs[static_cast<std::size_t>(outcome->oldToNew[l])] = (*previous)[l];
      approx::refitRegions(mesh_, seg, outcome->changedRegions, &s.ssvs);
    } else if (previous && outcome && !outcome->applied) {
      s.ssvs = *previous;
    } else {
      s.ssvs = approx::refitRegions(mesh_, seg);
    }
    approx::ErrorOptions eo;
    eo.samplesPerSSV = 300;
    eo.minSamples = 32;
    s.error = approx::computeError(mesh_, s.ssvs, seg.triangleRegion, eo);
    return s;
  }

  /// states_[k] = the result of the first k edits; computed up to the cursor.
  void ensureStates() {
    while (static_cast<int>(states_.size()) <= history_.cursor()) {
      const int k = static_cast<int>(states_.size()) - 1;
      const State& prev = states_.back();
      approx::EditOptions eo;
      auto r = approx::applyEdit(mesh_, prev.seg, history_.all()[static_cast<std::size_t>(k)], eo);
      if (!r) {
        std::fprintf(stderr, "ssv edit: edit %d: %s\n", k, r.error().c_str());
        states_.push_back(prev);
        states_.back().message = r.error();
        continue;
      }
      std::vector<SSV> prevSsvs = prev.ssvs;
      states_.push_back(makeState(r->segmentation, &prevSsvs, r->outcome.message, &r->outcome));
    }
  }

  const State& current() const { return states_[static_cast<std::size_t>(history_.cursor())]; }

  void pushEdit(const Edit& e) {
    history_.push(e);
    states_.resize(static_cast<std::size_t>(history_.cursor()));
    ensureStates();
    refreshGpu();
  }

  bool save(std::string* error) {
    // The same code as `ssv approximate MESH --edits EDITS.json`: replay the active edits on the
    // base, refit every region, full-quality error.
    auto edited = approx::approximateWithEdits(mesh_, base_, history_.active());
    if (!edited) {
      *error = edited.error();
      return false;
    }
    io::EditSource src;
    src.meshPath = opt_.mesh;
    src.inputTriangles = inputTriangles_;
    src.inputVertices = inputVertices_;
    src.originalTriangle = originalTriangle_;
    src.baseName = baseName_;
    src.level = approx::segmentationLevelName(baseLevel_);
    src.maxSSVs = baseMaxSSVs_;
    const io::ApproximationFile f = io::editedApproximationFile(*edited, src);
    Status st = io::writeApproximation(output_, f);
    if (!st) {
      *error = st.error();
      return false;
    }
    io::GltfBody body;
    body.name = std::filesystem::path(opt_.mesh).stem().string();
    body.mesh = &mesh_;
    body.ssvs = edited->ssvs;
    st = io::writeGltf(replaceSuffix(output_, ".glb"), {body});
    if (!st) {
      *error = st.error();
      return false;
    }
    st = io::writeEditScript(replaceSuffix(output_, ".edits.json"), history_.active());
    if (!st) {
      *error = st.error();
      return false;
    }
    lastSave_ = "saved " + output_ + " (+ .glb, .edits.json)";
    std::fprintf(stderr, "ssv edit: %s\n", lastSave_.c_str());
    return true;
  }

  // ---- drawing ----------------------------------------------------------------------------
  void refreshGpu() {
    const State& s = current();
    std::vector<Color> c(s.seg.triangleRegion.size());
    for (std::size_t t = 0; t < c.size(); ++t) c[t] = regionColor(s.seg.triangleRegion[t]);
    updateTriangles(&regions_, meshSoup(mesh_, c));
    updateTriangles(&ssvBuf_, ssvSoup(s.ssvs, {kSSVBlue}));
    std::vector<LineVertex> pts;
    for (const approx::MedialPoint& p : s.seg.medial) {
      const Color rc = regionColor(p.region);
      pts.push_back({{float(p.position.x()), float(p.position.y()), float(p.position.z())},
                     {rc[0] * 0.6f, rc[1] * 0.6f, rc[2] * 0.6f, 1.0f}});
    }
    updateLines(&medialBuf_, pts);
  }

  approx::Camera paneCamera(int pw, int h) const {
    if (opt_.camera && !userMoved_) {
      approx::Camera c = *opt_.camera;
      c.aspect = double(pw) / std::max(h, 1);
      return c;
    }
    return orbit_.camera(double(pw) / std::max(h, 1));
  }

  void drawPanes(int w, int h) {
    const int pw = w / 2;
    const approx::Camera cam = paneCamera(pw, h);
    Renderer& r = win_.renderer();
    const Mat4f I = Mat4f::Identity();
    // Left: approximation.
    clearViewport(0, 0, pw, h);
    r.drawTriangles(meshGrey_, I, cam, false);
    r.drawTriangles(ssvBuf_, I, cam, true);
    drawStroke(0);
    // Right: segmentation.
    clearViewport(pw, 0, w - pw, h);
    if (showMedial_) {
      r.drawTriangles(regions_, I, cam, true, 0.35f);
      r.drawPoints(medialBuf_, toFloat(cam.projection() * cam.view()), 4.0f);
    } else {
      r.drawTriangles(regions_, I, cam, false);
    }
    drawStroke(1);
    // Divider.
    glViewport(0, 0, w, h);
    std::vector<LineVertex> div{{{0, -1, 0}, {0.05f, 0.05f, 0.05f, 1}}, {{0, 1, 0}, {0.05f, 0.05f, 0.05f, 1}}};
    updateLines(&strokeBuf_, div);
    r.drawLines(strokeBuf_, I, 2.0f);
  }

  void drawStroke(int pane) {
    if (stroke_.empty() || strokePane_ != pane) return;
    std::vector<LineVertex> v;
    const Color c = strokeOp_ == EditOp::kCut ? Color{1.0f, 0.2f, 0.8f, 1.0f} : Color{1.0f, 0.9f, 0.2f, 1.0f};
    auto add = [&](const Vec2& p) { v.push_back({{float(p.x()), float(p.y()), 0.0f}, {c[0], c[1], c[2], c[3]}}); };
    if (strokeOp_ == EditOp::kCut) {
      add(stroke_.front());
      add(stroke_.back());
    } else {
      for (std::size_t i = 1; i < stroke_.size(); ++i) {
        add(stroke_[i - 1]);
        add(stroke_[i]);
      }
    }
    updateLines(&strokeBuf_, v);
    glDisable(GL_DEPTH_TEST);
    win_.renderer().drawLines(strokeBuf_, Mat4f::Identity(), 2.0f);
    glEnable(GL_DEPTH_TEST);
  }

  void drawUi() {
    const State& s = current();
    ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_Always);
    ImGui::SetNextWindowBgAlpha(0.75f);
    ImGui::Begin("ssv edit", nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoMove);
    ImGui::Text("%s: %d triangles", std::filesystem::path(opt_.mesh).filename().string().c_str(), mesh_.numTriangles());
    int kinds[3] = {0, 0, 0};
    for (const SSV& x : s.ssvs) kinds[static_cast<int>(kindOf(x))]++;
    ImGui::Text("SSVs %d (PSS %d, LSS %d, RSS %d)", int(s.ssvs.size()), kinds[0], kinds[1], kinds[2]);
    const double diag = s.error.bboxDiagonal;
    ImGui::Text("epsilon %.4g = %.3f%% of diagonal", s.error.epsilon, diag > 0 ? 100.0 * s.error.epsilon / diag : 0.0);
    ImGui::Text("eps1 %.4g  eps2 %.4g  Hausdorff %.4g", s.error.epsilon1, s.error.epsilon2, s.error.hausdorff);
    if (const auto& u = s.error.unionError) {
      ImGui::Text("union eps %.4g = %.3f%% of diagonal (mesh->SSVs %.4g, SSVs->mesh %.4g)",
                  u->epsilon, diag > 0 ? 100.0 * u->epsilon / diag : 0.0, u->meshToSsv,
                  u->ssvToMesh);
    }
    if (s.error.iou) ImGui::Text("IoU %.3f", *s.error.iou);
    ImGui::Text("edits %d / %d   base: %s", history_.cursor(), int(history_.all().size()), baseName_.c_str());
    ImGui::TextWrapped("%s", s.message.c_str());
    ImGui::Separator();
    int lv = static_cast<int>(level_);
    ImGui::SetNextItemWidth(140);
    ImGui::Combo("tightness", &lv, "tight\0balanced\0coarse\0");
    level_ = static_cast<approx::SegmentationLevel>(lv);
    ImGui::SetNextItemWidth(140);
    ImGui::InputInt("max SSVs (0 = any)", &maxSSVs_);
    maxSSVs_ = std::max(0, maxSSVs_);
    if (ImGui::Button("re-segment + replay edits")) {
      resegmentBase();
      states_.clear();
      states_.push_back(makeState(base_, {}, "start: " + baseName_));
      ensureStates();
      refreshGpu();
    }
    ImGui::SameLine();
    if (ImGui::Button("grow (respect cuts)")) {
      Edit g;
      g.op = EditOp::kGrow;
      g.level = approx::segmentationLevelName(level_);
      g.maxSSVs = maxSSVs_;
      pushEdit(g);
    }
    if (ImGui::Button("undo")) undo();
    ImGui::SameLine();
    if (ImGui::Button("redo")) redo();
    ImGui::SameLine();
    ImGui::Checkbox("medial axis (M)", &showMedial_);
    if (ImGui::Button("save (Ctrl+S)")) {
      std::string e;
      if (!save(&e)) lastSave_ = e;
    }
    ImGui::SameLine();
    ImGui::TextUnformatted(output_.c_str());
    if (!lastSave_.empty()) ImGui::TextWrapped("%s", lastSave_.c_str());
    ImGui::TextDisabled("Shift+drag: cut   Ctrl+drag: merge   ?: help");
    ImGui::End();
    if (help_)
      drawHelpOverlay({{"left drag", "orbit (both panes share the camera)"},
                       {"right / middle drag", "pan"},
                       {"wheel", "zoom"},
                       {"Shift + left drag", "cut: straight line across a part (5.1)"},
                       {"Ctrl + left drag", "merge: curve over the regions to join (5.2)"},
                       {"Ctrl+Z / Ctrl+Y", "undo / redo"},
                       {"Ctrl+S", "save .ssv.json, .glb and .edits.json"},
                       {"M", "toggle medial axis"},
                       {"F", "fit to view"},
                       {"?", "this help"},
                       {"Esc", "quit"}});
  }

  void undo() {
    history_.undo();
    refreshGpu();
  }
  void redo() {
    history_.redo();
    ensureStates();
    refreshGpu();
  }

  void loop() {
    GLFWwindow* w = win_.handle();
    MouseState mouse = pollMouse(w, {});
    while (!win_.shouldClose()) {
      glfwPollEvents();
      int fw = 0, fh = 0, ww = 0, wh = 0;
      win_.framebufferSize(&fw, &fh);
      glfwGetWindowSize(w, &ww, &wh);
      win_.newUiFrame();
      const ImGuiIO& io = ImGui::GetIO();
      mouse = pollMouse(w, mouse);
      const bool shift = mouse.shift, ctrl = mouse.ctrl;
      const int pw = std::max(ww / 2, 1);
      const int pane = mouse.x < pw ? 0 : 1;
      auto ndcAt = [&](double x, double y, int p) {
        return approx::ndcFromViewport(Vec2((x - p * pw) / pw, y / std::max(wh, 1)));
      };
      if (!io.WantCaptureMouse || !stroke_.empty()) {
        if (mouse.pressed() && (shift || ctrl)) {
          strokeOp_ = shift ? EditOp::kCut : EditOp::kMerge;
          strokePane_ = pane;
          stroke_.assign(1, ndcAt(mouse.x, mouse.y, pane));
        } else if (mouse.left && !stroke_.empty()) {
          const Vec2 p = ndcAt(mouse.x, mouse.y, strokePane_);
          if ((p - stroke_.back()).norm() > 0.003) stroke_.push_back(p);
        } else if (mouse.released() && !stroke_.empty()) {
          Edit e;
          e.op = strokeOp_;
          e.camera = paneCamera(pw, wh);
          e.stroke = strokeOp_ == EditOp::kCut ? std::vector<Vec2>{stroke_.front(), stroke_.back()} : stroke_;
          stroke_.clear();
          if (e.stroke.size() >= 2 || e.op == EditOp::kMerge) pushEdit(e);
        }
        if (navigate(&orbit_, mouse, wh, stroke_.empty())) userMoved_ = true;
      }
      if (!io.WantCaptureKeyboard) {
        if (ImGui::IsKeyPressed(GLFW_KEY_ESCAPE, false)) glfwSetWindowShouldClose(w, 1);
        if (ctrl && ImGui::IsKeyPressed(GLFW_KEY_Z, false)) (shift ? redo() : undo());
        if (ctrl && ImGui::IsKeyPressed(GLFW_KEY_Y, false)) redo();
        if (ctrl && ImGui::IsKeyPressed(GLFW_KEY_S, false)) {
          std::string e;
          if (!save(&e)) lastSave_ = e;
        }
        if (!ctrl && ImGui::IsKeyPressed(GLFW_KEY_M, false)) showMedial_ = !showMedial_;
        if (!ctrl && ImGui::IsKeyPressed(GLFW_KEY_F, false)) {
          orbit_.fit(mesh_.bounds());
          userMoved_ = true;
        }
        for (int i = 0; i < io.InputQueueCharacters.Size; ++i)
          if (io.InputQueueCharacters[i] == '?') help_ = !help_;
      }
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
      drawPanes(fw, fh);
      if (opt_.showUi) drawUi();
      win_.renderUi();
      win_.swap();
    }
  }

  EditorOptions opt_;
  AppWindow win_;
  TriangleMesh mesh_;
  std::vector<int> originalTriangle_;
  int inputTriangles_ = 0, inputVertices_ = 0;
  Segmentation base_;
  std::string baseName_;
  approx::EditHistory history_;
  std::vector<State> states_;
  approx::SegmentationLevel level_ = approx::SegmentationLevel::kBalanced;
  approx::SegmentationLevel baseLevel_ = approx::SegmentationLevel::kBalanced;
  int baseMaxSSVs_ = 0;
  bool showMedial_;
  int maxSSVs_;
  std::string output_, lastSave_;
  GpuBuffer meshGrey_, regions_, ssvBuf_, medialBuf_, strokeBuf_;
  Orbit orbit_;
  bool userMoved_ = false, help_ = false;
  std::vector<Vec2> stroke_;
  EditOp strokeOp_ = EditOp::kCut;
  int strokePane_ = 0;
};

}  // namespace

int runEdit(const EditorOptions& options) {
  EditApp app(options);
  return app.run();
}

}  // namespace ssv::viewer
