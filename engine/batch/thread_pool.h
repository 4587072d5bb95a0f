// A fixed-size pool of worker threads running queued tasks in submission order.
#pragma once

#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace photomodel {

class ThreadPool {
 public:
  // `threads` <= 0: std::thread::hardware_concurrency().
  explicit ThreadPool(int threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const { return static_cast<int>(workers_.size()); }
  void Submit(std::function<void()> task);
  // Blocks until every submitted task has finished. If a task threw, the remaining queued tasks
  // are dropped and the first exception is rethrown here.
  void Wait();

  static int DefaultThreads();

 private:
  void Work();
  std::vector<std::thread> workers_;
  std::deque<std::function<void()>> queue_;
  std::mutex mutex_;
  std::condition_variable work_ready_, idle_;
  int running_ = 0;
  bool stopping_ = false;
  std::exception_ptr error_;
};

}  // namespace photomodel
