// A thread of a board link's own that carries out the link's jobs in the order they are
// given, a few ahead of the host at most; the host waits for it where it reads the board.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <utility>

namespace tailor::gl {

template <class Job>
class ordered_worker {
 public:
  // `carry_out` runs on the thread, a job at a time, in order; `finished` after it, under
  // the worker's lock (to hand the job's storage back: see locked()). An exception a job
  // throws reaches the host at its next submit() or wait().
  ordered_worker(std::function<void(Job&)> carry_out, std::function<void(Job&)> finished, std::size_t limit)
      : carry_out_(std::move(carry_out)), finished_(std::move(finished)), limit_(limit), thread_([this] { serve(); }) {}
  ordered_worker(const ordered_worker&) = delete;
  ordered_worker& operator=(const ordered_worker&) = delete;
  // Carries out the jobs still queued, then stops.
  ~ordered_worker() {
    {
      std::lock_guard lock(mutex_);
      stopping_ = true;
    }
    wake_.notify_all();
    thread_.join();
  }

  // Queues a job, first waiting while `limit` are queued (the host runs at most that far ahead).
  void submit(Job job) {
    std::unique_lock lock(mutex_);
    idle_.wait(lock, [&] { return queue_.size() < limit_; });
    rethrow();
    queue_.push_back(std::move(job));
    lock.unlock();
    wake_.notify_one();
  }
  // Waits for every job queued; what the jobs wrote is the host's to read after.
  void wait() {
    std::unique_lock lock(mutex_);
    idle_.wait(lock, [&] { return queue_.empty() && !busy_; });
    rethrow();
  }
  // Runs `f` under the worker's lock (beside `finished`).
  template <class F>
  decltype(auto) locked(F&& f) {
    std::lock_guard lock(mutex_);
    return f();
  }

 private:
  void serve() {
    std::unique_lock lock(mutex_);
    for (;;) {
      wake_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
      if (queue_.empty()) return;
      Job job = std::move(queue_.front());
      busy_ = true;
      lock.unlock();
      std::exception_ptr error;
      try {
        carry_out_(job);
      } catch (...) {
        error = std::current_exception();
      }
      lock.lock();
      queue_.pop_front();
      busy_ = false;
      if (error && !error_) error_ = error;
      finished_(job);
      idle_.notify_all();
    }
  }
  void rethrow() {
    if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
  }

  std::function<void(Job&)> carry_out_, finished_;
  std::size_t limit_;
  std::mutex mutex_;
  std::condition_variable wake_, idle_;
  std::deque<Job> queue_;  // the front is the one carried out while busy_
  bool busy_ = false, stopping_ = false;
  std::exception_ptr error_;
  std::thread thread_;  // last: it starts once the rest is built
};

}  // namespace tailor::gl
