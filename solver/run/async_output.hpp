#pragma once
// Writes output frames on a background thread, so that encoding and disk I/O of a large frame overlap
// with the next steps. One frame is in flight at a time; an error in the writer is raised at the next
// submit() or at wait().
#include <exception>
#include <functional>
#include <thread>

namespace porosph {

class AsyncOutput {
 public:
  AsyncOutput() = default;
  AsyncOutput(const AsyncOutput&) = delete;
  AsyncOutput& operator=(const AsyncOutput&) = delete;
  ~AsyncOutput() {
    if (worker_.joinable()) worker_.join();
  }

  void submit(std::function<void()> job) {
    wait();
    worker_ = std::thread([this, job = std::move(job)] {
      try {
        job();
      } catch (...) {
        error_ = std::current_exception();
      }
    });
  }

  void wait() {
    if (worker_.joinable()) worker_.join();
    if (error_) {
      auto e = error_;
      error_ = nullptr;
      std::rethrow_exception(e);
    }
  }

 private:
  std::thread worker_;
  std::exception_ptr error_;
};

}  // namespace porosph
