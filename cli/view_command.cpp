// `ssv view FILE [--screenshot OUT.png] [--time T] [--size WxH] [--camera JSON|FILE] ...`
#include <cstdio>
#include <string>

#include <CLI/CLI.hpp>

#include "commands.h"

#ifdef SSV_HAVE_VIEWER
#include "ssv/viewer/app.h"
#endif

namespace ssv::cli {

#ifdef SSV_HAVE_VIEWER
/// Parses "WxH" (e.g. 1280x800). Returns false on anything else.
bool parseSize(const std::string& s, int* w, int* h) {
  const auto x = s.find_first_of("xX");
  if (x == std::string::npos) return false;
  try {
    *w = std::stoi(s.substr(0, x));
    *h = std::stoi(s.substr(x + 1));
  } catch (...) {
    return false;
  }
  return *w >= 16 && *h >= 16 && *w <= 16384 && *h <= 16384;
}

int runView(int argc, char** argv) {
  CLI::App app{"Show a mesh, an .ssv.json approximation (with its mesh) or a replay .glb"};
  viewer::ViewerOptions o;
  std::string size, camera, show = "both";
  bool noUi = false, noGrid = false;
  app.add_option("file", o.file, "mesh, .ssv.json or replay .glb")->required();
  app.add_option("--screenshot", o.screenshot, "render one frame to this PNG and exit");
  app.add_option("--time", o.time, "replay time of the frame (s)");
  app.add_option("--size", size, "window / screenshot size WxH (default 1280x800)");
  app.add_option("--camera", camera, "camera as JSON {\"eye\":[..],\"target\":[..],...} or a file");
  app.add_option("--show", show, "mesh | proxies | both")->check(CLI::IsMember({"mesh", "proxies", "both"}));
  app.add_flag("--no-ui", noUi, "hide the ImGui panels");
  app.add_flag("--no-grid", noGrid, "hide the ground grid");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  if (!size.empty() && !parseSize(size, &o.width, &o.height)) {
    std::fprintf(stderr, "ssv view: --size '%s': expected WxH such as 1280x800\n", size.c_str());
    return 2;
  }
  if (!camera.empty()) {
    auto c = viewer::parseCameraArgument(camera);
    if (!c) {
      std::fprintf(stderr, "ssv view: %s\n", c.error().c_str());
      return 2;
    }
    o.camera = *c;
  }
  o.showUi = !noUi;
  o.grid = !noGrid;
  o.display = show == "mesh" ? viewer::ProxyDisplay::kMesh
              : show == "proxies" ? viewer::ProxyDisplay::kProxies
                                  : viewer::ProxyDisplay::kBoth;
  return viewer::runView(o);
}
#else
int runView(int, char**) {
  std::fprintf(stderr, "ssv view: built without the viewer (SSV_BUILD_VIEWER=OFF)\n");
  return 1;
}
#endif

}  // namespace ssv::cli
