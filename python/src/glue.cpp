// raiseFailure and Poller (python_glue.h).
#include <Python.h>

#include <pybind11/pybind11.h>

#include <condition_variable>
#include <mutex>
#include <thread>

#include "python_glue.h"

namespace py = pybind11;

namespace ssv::python {

void raiseFailure(const std::string& message) {
  static const char* const kFileErrors[] = {
      "cannot open", "cannot write",       "cannot read",  "cannot list",
      "is a folder", "not a regular file", "No such file", "Permission denied"};
  for (const char* k : kFileErrors)
    if (message.find(k) != std::string::npos) {
      PyErr_SetString(PyExc_OSError, message.c_str());
      throw py::error_already_set();
    }
  throw py::value_error(message);
}

Poller::~Poller() {  // may run on a worker thread: drop the Python objects with the GIL
  py::gil_scoped_acquire gil;
  error_.reset();
  progress_ = py::object();
}

namespace {

std::mutex gWorkersMutex;
std::condition_variable gWorkersDone;
int gWorkers = 0;  // running worker threads

}  // namespace

void waitForWorkers() {
  std::unique_lock<std::mutex> lock(gWorkersMutex);
  gWorkersDone.wait(lock, [] { return gWorkers == 0; });
}

void runInterruptible(const std::shared_ptr<Poller>& poller, std::function<void()> work) {
  struct Done {
    std::mutex m;
    std::condition_variable cv;
    bool done = false;
  };
  auto done = std::make_shared<Done>();
  {
    std::lock_guard<std::mutex> lock(gWorkersMutex);
    ++gWorkers;
  }
  std::thread([done, p = std::shared_ptr<Poller>(poller), work = std::move(work)]() mutable {
    work();
    work = nullptr;  // its captures may hold Python-free state only; dropped here
    {
      std::lock_guard<std::mutex> lock(done->m);
      done->done = true;
    }
    done->cv.notify_all();
    p.reset();  // the Poller's destructor takes the GIL itself
    std::lock_guard<std::mutex> lock(gWorkersMutex);
    --gWorkers;
    gWorkersDone.notify_all();
  }).detach();
  for (;;) {
    {
      py::gil_scoped_release release;
      std::unique_lock<std::mutex> lock(done->m);
      if (done->cv.wait_for(lock, std::chrono::milliseconds(50), [&] { return done->done; })) break;
    }
    if (PyErr_CheckSignals() != 0) {
      poller->stop = true;
      throw py::error_already_set();
    }
  }
  poller->rethrow();
}

bool Poller::operator()(const std::string& stage, double fraction) {
  if (stop) return false;
  const auto now = std::chrono::steady_clock::now();
  const bool newStage = stage != lastStage_;
  if (!newStage && fraction < 1.0 && now - lastPoll_ < std::chrono::milliseconds(20)) return true;
  lastPoll_ = now;
  lastStage_ = stage;
  py::gil_scoped_acquire gil;
  if (error_ || stop) return false;
  try {
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    if (!progress_.is_none()) progress_(stage, fraction);
  } catch (py::error_already_set& e) {
    error_.emplace(std::move(e));
    return false;
  }
  return true;
}

void Poller::rethrow() {
  if (!error_) return;
  py::error_already_set e = std::move(*error_);
  error_.reset();
  throw e;
}

}  // namespace ssv::python
