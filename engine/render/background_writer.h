// One worker thread that writes the frame outputs (PNG encoding, the video pipe) while the
// renderer draws the next frame: encoding costs about half of drawing, so overlapping the two
// is most of a preview's speed-up. Jobs run in submission order; at most `depth` wait, so
// memory stays bounded. The first job that throws stops the rest and its error is rethrown
// by the next submit() or by finish(). The bytes written do not depend on the timing.
#pragma once

#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

namespace shaker::render {

class BackgroundWriter {
 public:
  explicit BackgroundWriter(int depth = 2);
  // Discards the jobs still waiting and joins the worker (the job running finishes).
  ~BackgroundWriter();
  BackgroundWriter(const BackgroundWriter&) = delete;
  BackgroundWriter& operator=(const BackgroundWriter&) = delete;

  // Queues a job, waiting while `depth` are queued; rethrows an earlier job's error.
  void submit(std::function<void()> job);
  // Waits until every queued job ran; rethrows the first error.
  void finish();

 private:
  void run();
  void rethrow_error();

  const size_t depth_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::function<void()>> jobs_;
  bool busy_ = false;
  bool stopping_ = false;
  std::exception_ptr error_;
  std::thread worker_;
};

}  // namespace shaker::render
