#pragma once
// The message of the trajlab::Error a call throws ("" when it throws none), for exact checks.

#include <string>

#include "common/error.h"

namespace trajlab {

template <class F>
std::string errorOf(F&& run) {
  try {
    run();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace trajlab
