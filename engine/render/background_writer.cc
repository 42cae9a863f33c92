#include "render/background_writer.h"

#include <pthread.h>

#include <csignal>

#include "core/error.h"

namespace shaker::render {

BackgroundWriter::BackgroundWriter(int depth) : depth_(depth < 1 ? 1 : size_t(depth)) {
  worker_ = std::thread([this] { run(); });
}

BackgroundWriter::~BackgroundWriter() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
    jobs_.clear();
  }
  changed_.notify_all();
  worker_.join();
}

void BackgroundWriter::rethrow_error() {
  if (error_) std::rethrow_exception(error_);
}

void BackgroundWriter::submit(std::function<void()> job) {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [this] { return error_ || jobs_.size() < depth_; });
  rethrow_error();
  jobs_.push_back(std::move(job));
  lock.unlock();
  changed_.notify_all();
}

void BackgroundWriter::finish() {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [this] { return error_ || (jobs_.empty() && !busy_); });
  rethrow_error();
}

void BackgroundWriter::run() {
  // Signals stay with the main thread (its interrupt checks); a closed video pipe comes back
  // as EPIPE from write() instead of killing the process.
  sigset_t blocked;
  sigemptyset(&blocked);
  sigaddset(&blocked, SIGPIPE);
  sigaddset(&blocked, SIGINT);
  sigaddset(&blocked, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &blocked, nullptr);
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    changed_.wait(lock, [this] { return stopping_ || !jobs_.empty(); });
    if (stopping_) return;
    std::function<void()> job = std::move(jobs_.front());
    jobs_.pop_front();
    busy_ = true;
    lock.unlock();
    std::exception_ptr failed;
    try {
      job();
    } catch (...) {
      failed = std::current_exception();
    }
    lock.lock();
    busy_ = false;
    if (failed && !error_) {
      error_ = failed;
      jobs_.clear();
    }
    changed_.notify_all();
  }
}

}  // namespace shaker::render
