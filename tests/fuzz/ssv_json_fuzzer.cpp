// libFuzzer target for the `.ssv.json` parser: refuse, or accept a file whose serialisation
// parses again to the same text (the writer refuses nothing the parser accepted).
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_check.h"
#include "ssv/io/ssv_json.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ssv;
  const std::string text(reinterpret_cast<const char*>(data), size);
  const Result<io::ApproximationFile> file = io::parseApproximation(text, "fuzz.ssv.json");
  if (!file.ok()) {
    SSV_FUZZ_CHECK(file.error().rfind("fuzz.ssv.json", 0) == 0, "error does not name the file: %s",
                   file.error().c_str());
    return 0;
  }
  for (const SSV& s : file->ssvs) {
    const double r = radiusOf(s);
    SSV_FUZZ_CHECK(std::isfinite(r) && r >= 0.0, "accepted radius %g", r);
  }
  for (int r : file->triangleRegion) {
    SSV_FUZZ_CHECK(r >= 0 && r < static_cast<int>(file->ssvs.size()), "region %d", r);
  }
  const std::string once = io::toJsonText(*file);
  const Result<io::ApproximationFile> again = io::parseApproximation(once, "again.ssv.json");
  SSV_FUZZ_CHECK(again.ok(), "own output refused: %s", again.error().c_str());
  SSV_FUZZ_CHECK(io::toJsonText(*again) == once, "round trip changed the text");
  return 0;
}
