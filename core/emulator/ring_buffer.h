#pragma once
// A fixed-capacity first-in first-out buffer in one allocation, as the memory the two CPUs of the
// controller share: the writer appends while there is room, the reader takes from the front.

#include <cstddef>
#include <vector>

namespace trajlab {

template <class T>
class RingBuffer {
 public:
  // A buffer of `capacity` [entries] (≥ 1).
  explicit RingBuffer(std::size_t capacity) : slots_(capacity) {}

  std::size_t capacity() const { return slots_.size(); }  // [entries]
  std::size_t size() const { return size_; }              // entries held
  std::size_t free() const { return slots_.size() - size_; }
  bool empty() const { return size_ == 0; }

  // Appends `value`; false (and nothing kept) when the buffer is full.
  bool push(const T& value) {
    if (size_ == slots_.size()) return false;
    slots_[(head_ + size_) % slots_.size()] = value;
    ++size_;
    return true;
  }
  // The oldest entry; the buffer must not be empty.
  const T& front() const { return slots_[head_]; }
  // Drops the oldest entry; the buffer must not be empty.
  void pop() {
    head_ = (head_ + 1) % slots_.size();
    --size_;
  }
  void clear() { head_ = size_ = 0; }

 private:
  std::vector<T> slots_;
  std::size_t head_ = 0;  // the oldest entry's slot
  std::size_t size_ = 0;  // entries held
};

}  // namespace trajlab
