// `ssv edit MESH [--from OUT.ssv.json] [--edits EDITS.json] [-o OUT.ssv.json] [--screenshot P]`
#include <cstdio>
#include <string>

#include <CLI/CLI.hpp>

#include "commands.h"

#ifdef SSV_HAVE_VIEWER
#include "ssv/viewer/app.h"
#endif

namespace ssv::cli {

#ifdef SSV_HAVE_VIEWER
bool parseSize(const std::string& s, int* w, int* h);  // view_command.cpp

int runEdit(int argc, char** argv) {
  CLI::App app{"Two-pane SSV approximation editor with sketch cut (Shift+drag) and merge (Ctrl+drag)"};
  viewer::EditorOptions o;
  std::string size, camera;
  bool noUi = false, components = false;
  app.add_option("mesh", o.mesh, "closed triangle mesh")->required();
  app.add_option("--from", o.from, "start from this .ssv.json (its triangle_region)");
  app.add_option("--edits", o.edits, "apply this edit script (JSON list of cut/merge/grow edits)");
  app.add_option("-o,--output", o.output, "save path OUT.ssv.json (also OUT.glb, OUT.edits.json)");
  app.add_option("--level", o.level, "medial segmentation tightness: tight | balanced | coarse")
      ->check(CLI::IsMember({"tight", "balanced", "coarse"}));
  app.add_option("--max-ssvs", o.maxSSVs, "at most this many SSVs from the automatic segmentation (0 = any)");
  app.add_flag("--components", components, "start from connected components (cut before growing)");
  app.add_flag("--medial", o.showMedial, "show the medial axis in the right pane");
  app.add_flag("--save", o.saveOnExit, "save -o after applying --edits (headless unless --screenshot)");
  app.add_option("--screenshot", o.screenshot, "render one frame to this PNG and exit");
  app.add_option("--size", size, "window / screenshot size WxH (default 1600x800)");
  app.add_option("--camera", camera, "camera as JSON or a file (see ssv view)");
  app.add_flag("--no-ui", noUi, "hide the ImGui panels");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  if (!size.empty() && !parseSize(size, &o.width, &o.height)) {
    std::fprintf(stderr, "ssv edit: --size '%s': expected WxH such as 1600x800\n", size.c_str());
    return 2;
  }
  if (!camera.empty()) {
    auto c = viewer::parseCameraArgument(camera);
    if (!c) {
      std::fprintf(stderr, "ssv edit: %s\n", c.error().c_str());
      return 2;
    }
    o.camera = *c;
  }
  o.showUi = !noUi;
  o.autoSegment = !components;
  return viewer::runEdit(o);
}
#else
int runEdit(int, char**) {
  std::fprintf(stderr, "ssv edit: built without the viewer (SSV_BUILD_VIEWER=OFF)\n");
  return 1;
}
#endif

}  // namespace ssv::cli
