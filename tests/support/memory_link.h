#pragma once
// Two ByteLinks joined in memory, for tests: what one end writes the other reads, thread-safe,
// and closing either end closes both (the reader still gets what was already written).

#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <utility>

#include "link/byte_link.h"

namespace trajlab {

class MemoryLink : public ByteLink {
 public:
  // One direction of the pair.
  struct Pipe {
    std::mutex mutex;
    std::condition_variable arrived;
    std::deque<std::uint8_t> bytes;
    bool closed = false;
  };

  MemoryLink(std::string name, std::shared_ptr<Pipe> in, std::shared_ptr<Pipe> out)
      : name_(std::move(name)), in_(std::move(in)), out_(std::move(out)) {}
  ~MemoryLink() override { close(); }

  // The two ends of a new pair.
  static std::pair<std::unique_ptr<MemoryLink>, std::unique_ptr<MemoryLink>> pair() {
    auto a = std::make_shared<Pipe>(), b = std::make_shared<Pipe>();
    return {std::make_unique<MemoryLink>("memory:host", a, b),
            std::make_unique<MemoryLink>("memory:controller", b, a)};
  }

  std::string name() const override { return name_; }

  void write(std::span<const std::uint8_t> bytes) override {
    std::lock_guard lock(out_->mutex);
    if (out_->closed) throw LinkClosed("link " + name_ + " closed");
    out_->bytes.insert(out_->bytes.end(), bytes.begin(), bytes.end());
    out_->arrived.notify_all();
  }

  std::vector<std::uint8_t> read(int waitMs) override {
    std::unique_lock lock(in_->mutex);
    in_->arrived.wait_for(lock, std::chrono::milliseconds(waitMs),
                          [&] { return !in_->bytes.empty() || in_->closed; });
    if (in_->bytes.empty() && in_->closed)
      throw LinkClosed("link " + name_ + " closed by the peer");
    std::vector<std::uint8_t> bytes(in_->bytes.begin(), in_->bytes.end());
    in_->bytes.clear();
    return bytes;
  }

  void close() override {
    for (const auto& pipe : {in_, out_}) {
      std::lock_guard lock(pipe->mutex);
      pipe->closed = true;
      pipe->arrived.notify_all();
    }
  }

 private:
  std::string name_;
  std::shared_ptr<Pipe> in_, out_;
};

}  // namespace trajlab
