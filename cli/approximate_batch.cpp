// `ssv approximate DIR -o OUTDIR [--jobs N]`: every mesh of a folder as an independent job.
// Each job is this executable run as `ssv approximate MESH -o OUTDIR/<stem>.ssv.json --json -q
// ...` in a child process (posix_spawn), its stdout/stderr captured in a private temporary
// folder; a TBB task arena of `jobs` workers runs one child per task. The jobs are pure functions
// of (mesh, options), which is also how a render-farm / workflow engine distributes them
// (docs/commands.md "Batch runs").
#include "approximate_batch.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "commands.h"
#include "ssv/io/mesh_io.h"

extern char** environ;

namespace ssv::cli {
namespace fs = std::filesystem;
namespace {

struct JobResult {
  std::string mesh;    ///< file name inside the folder
  std::string output;  ///< OUTDIR/<stem>.ssv.json
  bool ok = false;
  std::string error;  ///< one line when !ok
  long long triangles = -1;
  long long ssvs = -1;
  double epsOverDiag = -1.0;
  double iou = -1.0;  ///< volume IoU when the job measured it (--iou), else −1
  double seconds = 0.0;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string lastLine(const std::string& text) {
  std::string best;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.find_first_not_of(" \t\r") != std::string::npos) best = line;
  }
  return best;
}

// Runs argv (argv[0] = executable) with stdout/stderr into the given files; returns the wait
// status, or -1 when the process could not be started.
int spawnAndWait(const std::vector<std::string>& args, const std::string& outFile,
                 const std::string& errFile) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, outFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0600);
  posix_spawn_file_actions_addopen(&actions, 2, errFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0600);
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return -1;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return status;
}

void runJob(const std::string& exe, const BatchRequest& req, int threadsPerJob,
            const fs::path& tmpDir, int index, JobResult* job) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::string> args = {exe,  "approximate", (fs::path(req.folder) / job->mesh).string(),
                                   "-o", job->output,   "--json",
                                   "-q"};
  args.insert(args.end(), req.forwarded.begin(), req.forwarded.end());
  if (!req.mjcfFolder.empty()) {
    args.push_back("--mjcf");
    args.push_back(
        (fs::path(req.mjcfFolder) / (fs::path(job->mesh).stem().string() + ".xml")).string());
  }
  if (!req.threadsGiven) {
    args.push_back("--threads");
    args.push_back(std::to_string(threadsPerJob));
  }
  const std::string out = (tmpDir / (std::to_string(index) + ".out")).string();
  const std::string err = (tmpDir / (std::to_string(index) + ".err")).string();
  const int status = spawnAndWait(args, out, err);
  job->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::string errText = slurp(err);
  if (status == -1) {
    job->error = job->mesh + ": could not start a job (" + exe + ")";
    return;
  }
  if (WIFSIGNALED(status)) {
    job->error = job->mesh + ": the job crashed (signal " + std::to_string(WTERMSIG(status)) +
                 "); please report this mesh";
    return;
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    const std::string line = lastLine(errText);
    job->error = line.empty()
                     ? job->mesh + ": failed (exit " + std::to_string(WEXITSTATUS(status)) + ")"
                     : line;
    return;
  }
  const nlohmann::json j = nlohmann::json::parse(lastLine(slurp(out)), nullptr, false);
  if (!j.is_object()) {
    job->error = job->mesh + ": the job printed no summary";
    return;
  }
  job->ok = true;
  job->triangles = j.value("triangles", -1LL);
  job->ssvs = j.value("ssvs", -1LL);
  job->epsOverDiag = j.value("epsilon_over_diag", -1.0);
  if (j.contains("iou") && j["iou"].is_number()) job->iou = j["iou"].get<double>();
  if (j.contains("seconds") && j["seconds"].is_number()) job->seconds = j["seconds"].get<double>();
}

void drawProgress(int done, int total, int failed, double elapsed) {
  const int width = 30;
  const int filled = total > 0 ? done * width / total : width;
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.append(static_cast<std::size_t>(width - filled), '.');
  if (::isatty(2)) {
    std::fprintf(stderr, "\r[ssv approximate] [%s] %d/%d meshes, %d failed, %.0f s", bar.c_str(),
                 done, total, failed, elapsed);
    if (done == total) std::fprintf(stderr, "\n");
  } else {
    std::fprintf(stderr, "[ssv approximate] [%s] %d/%d meshes, %d failed, %.0f s\n", bar.c_str(),
                 done, total, failed, elapsed);
  }
  std::fflush(stderr);
}

std::string executablePath() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : p.string();
}

}  // namespace

std::vector<std::string> batchForwardedOptions(const CLI::App& app, std::string* error) {
  static const char* const kOwn[] = {"output", "jobs", "json", "quiet", "help", "mjcf"};
  static const char* const kSingleFile[] = {"gltf", "bullet", "regions", "edits"};
  std::vector<std::string> out;
  for (const CLI::Option* opt : app.get_options()) {
    if (opt->count() == 0 || opt->get_positional()) continue;
    std::string name;
    if (!opt->get_lnames().empty()) {
      name = opt->get_lnames().front();
    } else if (!opt->get_snames().empty()) {
      name = opt->get_snames().front();
    } else {
      continue;
    }
    if (std::find(std::begin(kOwn), std::end(kOwn), name) != std::end(kOwn)) continue;
    if (std::find(std::begin(kSingleFile), std::end(kSingleFile), name) != std::end(kSingleFile)) {
      *error = "ssv approximate: --" + name +
               " names one file and is not available when MESH is a folder (run each mesh "
               "separately)";
      return {};
    }
    const std::string flag = (name.size() == 1 ? "-" : "--") + name;
    if (opt->get_expected_max() == 0) {  // a flag (CLI11 flags expect no value)
      for (std::size_t i = 0; i < opt->count(); ++i) out.push_back(flag);
    } else {
      for (const std::string& v : opt->results()) {
        out.push_back(flag);
        out.push_back(v);
      }
    }
  }
  return out;
}

namespace {

/// The meshes of req.folder: regular files with a known mesh extension, sorted by name
/// (deterministic). nullopt after printing the one-line error (unlistable or no mesh).
std::optional<std::vector<std::string>> listMeshes(const BatchRequest& req) {
  std::vector<std::string> meshes;
  std::error_code ec;
  for (fs::directory_iterator it(req.folder, ec), end; !ec && it != end; it.increment(ec)) {
    if (!it->is_regular_file()) continue;
    const std::string name = it->path().filename().string();
    if (io::meshFormatFromPath(name)) meshes.push_back(name);
  }
  if (ec) {
    std::fprintf(stderr, "%s: cannot list the folder (%s)\n", req.folder.c_str(),
                 ec.message().c_str());
    return std::nullopt;
  }
  std::sort(meshes.begin(), meshes.end());
  if (meshes.empty()) {
    std::fprintf(stderr,
                 "%s: folder has no mesh files (.off .obj .stl .ply .gltf .glb or a format of the "
                 "Open Asset Import Library); nothing to do\n",
                 req.folder.c_str());
    return std::nullopt;
  }
  return meshes;
}

/// Creates the output folders (req.outFolder, req.mjcfFolder). false after the error line.
bool createOutputFolders(const BatchRequest& req) {
  std::error_code ec;
  for (const std::string& folder : {req.outFolder, req.mjcfFolder}) {
    if (folder.empty()) continue;
    fs::create_directories(folder, ec);
    if (ec || !fs::is_directory(folder)) {
      std::fprintf(stderr, "%s: cannot create the output folder (%s)\n", folder.c_str(),
                   ec ? ec.message().c_str() : "exists and is not a folder");
      return false;
    }
  }
  return true;
}

/// One job per mesh with its output path; a job whose output name repeats an earlier mesh's
/// starts failed (error set), so no output is written twice.
std::vector<JobResult> planJobs(const BatchRequest& req, const std::vector<std::string>& meshes) {
  std::vector<JobResult> jobs(meshes.size());
  std::map<std::string, std::string> byOutput;  // output name → first mesh with it
  for (std::size_t i = 0; i < meshes.size(); ++i) {
    JobResult& j = jobs[i];
    j.mesh = meshes[i];
    const std::string stem = fs::path(j.mesh).stem().string();
    j.output = (fs::path(req.outFolder) / (stem + ".ssv.json")).string();
    auto [pos, inserted] = byOutput.emplace(j.output, j.mesh);
    if (!inserted) {
      j.error = j.mesh + ": same output name " + stem + ".ssv.json as " + pos->second +
                "; rename one of them";
    }
  }
  return jobs;
}

/// Runs every job (children of `exe`, logs in tmpDir) on `workers` at a time, each child with
/// `threadsPerJob` threads unless --threads was given; progress on stderr unless quiet. Returns
/// the number of failed jobs.
int runJobs(const BatchRequest& req, const std::string& exe, const fs::path& tmpDir, int workers,
            int threadsPerJob, std::vector<JobResult>& jobs) {
  const int n = static_cast<int>(jobs.size());
  const auto start = std::chrono::steady_clock::now();
  std::mutex mutex;
  int done = 0, failed = 0;
  if (!req.quiet) drawProgress(0, n, 0, 0.0);
  auto runOne = [&](int i) {
    JobResult& j = jobs[static_cast<std::size_t>(i)];
    if (j.error.empty()) {
      try {  // e.g. std::bad_alloc: this mesh fails, the others go on
        runJob(exe, req, threadsPerJob, tmpDir, i, &j);
      } catch (const std::exception& e) {
        j.ok = false;
        j.error = j.mesh + ": " + e.what();
      }
    }
    std::lock_guard<std::mutex> lock(mutex);
    ++done;
    failed += j.ok ? 0 : 1;
    if (!req.quiet) {
      drawProgress(done, n, failed,
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
  };
  // `workers` jobs at a time, one TBB task per mesh (each mostly waits for its child process):
  // the global limit is raised to `workers` so that --jobs above the core count still runs that
  // many children at once.
  tbb::global_control parallelism(tbb::global_control::max_allowed_parallelism,
                                  static_cast<std::size_t>(workers));
  tbb::task_arena arena(workers);
  arena.execute([&] {
    tbb::parallel_for(
        tbb::blocked_range<int>(0, n, 1),
        [&](const tbb::blocked_range<int>& r) {
          for (int i = r.begin(); i < r.end(); ++i) runOne(i);
        },
        tbb::simple_partitioner());
  });
  return failed;
}

/// --json: every job's result and the totals as one JSON object on stdout.
void printJobsJson(const BatchRequest& req, const std::vector<JobResult>& jobs, int failed,
                   double total) {
  nlohmann::json out = nlohmann::json::object();
  nlohmann::json list = nlohmann::json::array();
  for (const JobResult& j : jobs) {
    nlohmann::json m = {
        {"mesh", (fs::path(req.folder) / j.mesh).string()}, {"ok", j.ok}, {"seconds", j.seconds}};
    if (j.ok) {
      m["output"] = j.output;
      m["triangles"] = j.triangles;
      m["ssvs"] = j.ssvs;
      m["epsilon_over_diag"] = j.epsOverDiag;
      if (j.iou >= 0.0) m["iou"] = j.iou;
    } else {
      m["error"] = j.error;
    }
    list.push_back(m);
  }
  const int n = static_cast<int>(jobs.size());
  out["meshes"] = list;
  out["approximated"] = n - failed;
  out["failed"] = failed;
  out["seconds"] = total;
  std::cout << out.dump() << "\n";
}

/// The table of jobs (mesh, triangles, SSVs, ε/diag, IoU when measured, seconds, result) and
/// the totals line.
void printJobsTable(const std::vector<JobResult>& jobs, int failed, double total, int workers) {
  std::size_t w = 4;
  bool withIou = false;  // an IoU column when the jobs measured it (--iou)
  for (const JobResult& j : jobs) {
    w = std::max(w, j.mesh.size());
    withIou = withIou || j.iou >= 0.0;
  }
  std::printf("%-*s %10s %5s %9s", static_cast<int>(w), "mesh", "triangles", "SSVs", "eps/diag");
  if (withIou) std::printf(" %6s", "IoU");
  std::printf(" %8s  %s\n", "seconds", "result");
  for (const JobResult& j : jobs) {
    if (j.ok) {
      std::printf("%-*s %10lld %5lld %8.3f%%", static_cast<int>(w), j.mesh.c_str(), j.triangles,
                  j.ssvs, 100.0 * j.epsOverDiag);
      if (withIou) {
        if (j.iou >= 0.0)
          std::printf(" %6.3f", j.iou);
        else
          std::printf(" %6s", "-");
      }
      std::printf(" %8.2f  ok\n", j.seconds);
    } else {
      std::printf("%-*s %10s %5s %9s", static_cast<int>(w), j.mesh.c_str(), "-", "-", "-");
      if (withIou) std::printf(" %6s", "-");
      std::printf(" %8.2f  %s\n", j.seconds, j.error.c_str());
    }
  }
  const int n = static_cast<int>(jobs.size());
  std::printf("%d of %d meshes approximated, %d failed, %.1f s, %d jobs\n", n - failed, n, failed,
              total, workers);
}

}  // namespace

int runApproximateBatch(const BatchRequest& req) {
  const std::optional<std::vector<std::string>> meshes = listMeshes(req);
  if (!meshes || !createOutputFolders(req)) return kExitFailure;
  const std::string exe = executablePath();
  if (exe.empty()) {
    std::fprintf(stderr, "ssv approximate: cannot find its own executable (/proc/self/exe)\n");
    return kExitFailure;
  }
  char tmpl[] = "/tmp/ssv_batch_XXXXXX";
  if (::mkdtemp(tmpl) == nullptr) {
    std::fprintf(stderr, "/tmp: cannot create a temporary folder for the job logs\n");
    return kExitFailure;
  }
  const fs::path tmpDir = tmpl;
  std::vector<JobResult> jobs = planJobs(req, *meshes);
  const int n = static_cast<int>(jobs.size());
  const int hw = std::max(1, tbb::info::default_concurrency());
  const int workers = std::clamp(req.jobs > 0 ? req.jobs : hw, 1, n);
  const int threadsPerJob = std::max(1, hw / workers);
  const auto start = std::chrono::steady_clock::now();
  const int failed = runJobs(req, exe, tmpDir, workers, threadsPerJob, jobs);
  std::error_code ec;
  fs::remove_all(tmpDir, ec);
  const double total =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (req.json) {
    printJobsJson(req, jobs, failed, total);
  } else {
    printJobsTable(jobs, failed, total, workers);
  }
  std::fflush(stdout);
  return failed > 0 ? kExitFailure : kExitOk;
}

}  // namespace ssv::cli
