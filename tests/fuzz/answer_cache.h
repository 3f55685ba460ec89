#pragma once
// What a fuzz target makes once and reuses across inputs: the answers of a costly step whose
// inputs most fuzz inputs share (a stream job by HELLO, a MuJoCo model by MJCF), a value or the
// trajlab::Error it threw, thrown again. Determinism is kept: an answer depends only on its key.

#include <cstddef>
#include <map>
#include <string>
#include <utility>
#include <variant>

#include "common/error.h"

namespace trajlab::fuzz {

template <class Key, class Value>
class AnswerCache {
 public:
  // Keeps at most `capacity` answers (all dropped when full, so that memory stays bounded).
  explicit AnswerCache(std::size_t capacity) : capacity_(capacity) {}

  // make() for `key`, made on first use; throws the Error it threw. The reference stays valid
  // until the next call.
  template <class Make>
  Value& answer(const Key& key, Make make) {
    auto found = answers_.find(key);
    if (found == answers_.end()) {
      if (answers_.size() == capacity_) answers_.clear();
      std::variant<Value, std::string> made = std::string();
      try {
        made = make();
      } catch (const Error& e) {
        made = std::string(e.what());
      }
      found = answers_.emplace(key, std::move(made)).first;
    }
    if (const auto* refusal = std::get_if<std::string>(&found->second)) throw Error(*refusal);
    return std::get<Value>(found->second);
  }

 private:
  std::size_t capacity_;
  std::map<Key, std::variant<Value, std::string>> answers_;
};

}  // namespace trajlab::fuzz
