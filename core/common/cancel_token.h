#pragma once
// Cooperative cancellation and progress of a long computation (compare-all on a large scenario):
// the caller keeps the token, may cancel it from any thread, and hears how far the work got. The
// work checks it between steps and stops with Cancelled, which is not an Error (nothing is wrong
// with the input).

#include <atomic>
#include <exception>
#include <functional>
#include <utility>

namespace trajlab {

struct Cancelled : std::exception {
  const char* what() const noexcept override { return "cancelled"; }
};

class CancelToken {
 public:
  // `onProgress(fraction)` is called from the worker threads, fraction in [0, 1].
  explicit CancelToken(std::function<void(double)> onProgress = {})
      : onProgress_(std::move(onProgress)) {}

  void cancel() { cancelled_ = true; }
  bool cancelled() const { return cancelled_; }
  // Throws Cancelled once cancel() was called.
  void check() const {
    if (cancelled_) throw Cancelled();
  }
  void report(double fraction) const {
    if (onProgress_) onProgress_(fraction);
  }

 private:
  std::atomic<bool> cancelled_{false};
  std::function<void(double)> onProgress_;
};

}  // namespace trajlab
