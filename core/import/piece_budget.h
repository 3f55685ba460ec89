#pragma once
// The count of pieces (lines and arcs, those curves are flattened into included) one drawing may
// hold: limits::kMaxPathPoints, checked as each piece is made, so that no file makes more.

#include <cstddef>
#include <string>

namespace trajlab {

class PieceBudget {
 public:
  // `file`: the file's name, for the message.
  explicit PieceBudget(std::string file) : file_(std::move(file)) {}
  // Counts `count` more pieces; throws Error "FILE: WHERE: the drawing needs more than 100000
  // pieces (lines and arcs, with those curves are flattened into); TrajLab reads at most 100000".
  void take(std::size_t count, const std::string& where);
  std::size_t used() const { return used_; }

 private:
  std::string file_;
  std::size_t used_ = 0;
};

}  // namespace trajlab
