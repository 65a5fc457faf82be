#pragma once
/// \file
/// Entry points of `ssv view` and `ssv edit` (GLFW + OpenGL 3.3 core + Dear ImGui). With a
/// screenshot path they render one frame into an off-screen framebuffer of a hidden window
/// (works under `xvfb-run` with Mesa llvmpipe), write a PNG and return.

#include <optional>
#include <string>

#include "ssv/approx/camera.h"

namespace ssv::viewer {

enum class ProxyDisplay { kMesh, kProxies, kBoth };

struct ViewerOptions {
  std::string file;        ///< mesh (any readable format), .ssv.json or replay .glb/.gltf
  std::string screenshot;  ///< non-empty: render one frame to this PNG and exit
  double time = 0.0;       ///< replay time of the screenshot (s)
  int width = 1280, height = 800;
  std::optional<approx::Camera> camera;  ///< overrides the fitted camera (aspect is replaced)
  bool showUi = true;      ///< draw the ImGui panels (also in screenshots)
  bool grid = true;
  ProxyDisplay display = ProxyDisplay::kBoth;
};

/// Returns the process exit code (0 ok, 1 error — printed on stderr as one line).
int runView(const ViewerOptions& options);

struct EditorOptions {
  std::string mesh;        ///< the mesh to approximate
  std::string from;        ///< optional .ssv.json to start from (its triangle_region)
  std::string edits;       ///< optional edit script applied on start
  std::string output;      ///< save path OUT.ssv.json (also writes OUT.glb, OUT.edits.json)
  std::string screenshot;  ///< non-empty: render one frame to this PNG and exit
  std::string level = "balanced";  ///< medial segmentation preset: tight | balanced | coarse
  int maxSSVs = 0;         ///< 0 = no limit
  int width = 1600, height = 800;
  std::optional<approx::Camera> camera;
  bool showUi = true;
  bool showMedial = false;
  bool autoSegment = true;  ///< false: start from one region per component (cut before grow)
  bool saveOnExit = false;  ///< headless: save `output` after applying the edits
};

int runEdit(const EditorOptions& options);

/// Parses a --camera argument: a JSON object (camera.h format) or a path to a file holding
/// one. Errors name the argument.
Result<approx::Camera> parseCameraArgument(const std::string& text);

}  // namespace ssv::viewer
