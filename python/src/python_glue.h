#pragma once
// Shared helpers of the binding files (python/src/*.cpp).
#include <pybind11/pybind11.h>

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "ssv/approx/medial_segmentation.h"

namespace ssv::python {

void bindMesh(pybind11::module_& m);
void bindApproximation(pybind11::module_& m);
void bindQueries(pybind11::module_& m);
void bindSimulate(pybind11::module_& m);

/// Raises the toolkit's one-line message as OSError (files that cannot be opened, read or
/// written) or ValueError (everything else: bad input).
[[noreturn]] void raiseFailure(const std::string& message);

/// The progress callback of one long call made with the GIL released: re-acquires the GIL to
/// poll PyErr_CheckSignals and to call `progress(stage, fraction)` (when not None) at every new
/// stage, at the end (fraction 1) and otherwise at most every 20 ms. A pending signal or an
/// exception of `progress` cancels the call; rethrow() then raises it (KeyboardInterrupt for
/// Ctrl+C) with the GIL held.
class Poller {
 public:
  explicit Poller(pybind11::object progress) : progress_(std::move(progress)) {}
  ~Poller();
  /// For approx::ProgressCallback (called on the thread running the work, without the GIL).
  /// Returns false without touching Python once `stop` is set.
  bool operator()(const std::string& stage, double fraction);
  /// With the GIL held: raises the pending exception, if any.
  void rethrow();
  approx::ProgressCallback callback() {
    return [this](const std::string& s, double f) { return (*this)(s, f); };
  }

 private:
  pybind11::object progress_;
  std::optional<pybind11::error_already_set> error_;

 public:
  std::atomic<bool> stop{false};  ///< set by runInterruptible on Ctrl+C: cancel, no Python

 private:
  std::string lastStage_;
  std::chrono::steady_clock::time_point lastPoll_{};
};

/// Runs `work` on a worker thread while the calling thread (holding the GIL) polls Ctrl+C every
/// 50 ms with the GIL released in between. On a signal it sets poller->stop (the work's progress
/// callback then cancels at its next call), leaves the worker to finish on its own (it must own
/// everything it uses, e.g. through shared_ptr captures) and raises KeyboardInterrupt at once.
/// Otherwise it waits for the work, then raises what `poller` caught (an exception of the
/// user's progress). waitForWorkers() (registered with atexit) lets abandoned workers end
/// before the interpreter does.
void runInterruptible(const std::shared_ptr<Poller>& poller, std::function<void()> work);

/// Blocks (without the GIL) until every worker runInterruptible abandoned has ended.
void waitForWorkers();

}  // namespace ssv::python
