#pragma once
// Batch mode of `ssv approximate`: MESH is a folder (see approximate_batch.cpp).
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace ssv::cli {

struct BatchRequest {
  std::string folder;     ///< input folder (its mesh files, not recursive)
  std::string outFolder;  ///< OUTDIR: one <stem>.ssv.json per mesh (created when missing)
  int jobs = 0;           ///< meshes in parallel (0 = hardware concurrency)
  bool json = false;      ///< summary as one JSON object on stdout instead of a table
  bool quiet = false;     ///< no progress bar on stderr
  /// Per-mesh options forwarded verbatim to every job (e.g. {"--method", "medial"}).
  std::vector<std::string> forwarded;
  bool threadsGiven = false;  ///< --threads was given (else each job gets cores / jobs)
  /// --mjcf MJDIR: every job also writes MJDIR/<stem>.xml (and its .stl; MJDIR is created).
  std::string mjcfFolder;
};

/// The forwarded per-mesh options of a parsed `ssv approximate` command line: every option
/// that was given except the positional MESH, -o/--output, --jobs, --json, -q/--quiet and
/// --mjcf (a folder in batch mode, see BatchRequest::mjcfFolder).
/// Sets *error (and returns {}) when an option that names one output file (--gltf, --bullet,
/// --regions, --edits) was given, as those make no sense for a folder.
std::vector<std::string> batchForwardedOptions(const CLI::App& app, std::string* error);

/// Runs every mesh of the folder as an independent `ssv approximate MESH -o OUT --json -q
/// <forwarded>` job (a child process of this executable; a crash of one job cannot take the
/// others down), `jobs` at a time; prints a progress bar on stderr and a summary table (per
/// mesh: triangles, SSVs, ε/diag, seconds, or the error line) on stdout. Outputs do not depend
/// on `jobs` (each job is deterministic and independent). Returns 0 when every mesh was
/// approximated, 1 when any failed (the others are still written) or the folder has no mesh.
int runApproximateBatch(const BatchRequest& request);

}  // namespace ssv::cli
