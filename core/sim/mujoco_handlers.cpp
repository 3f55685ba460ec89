#include "sim/mujoco_handlers.h"

#include <mujoco/mujoco.h>

#include <mutex>
#include <utility>

#include "common/error.h"

namespace trajlab {

namespace {

// The warnings so far, at most kMaxWarnings of them (a warning in every step of a long run must
// not grow without bound).
constexpr size_t kMaxWarnings = 100;
std::mutex warningsMutex;
std::vector<std::string> warnings;

// An exception thrown here unwinds through MuJoCo's frames (x86-64 code carries unwind tables) to
// the caller, as MuJoCo's own Python bindings rely on; tests/sim checks that it does.
void onError(const char* message) {
  throw Error(std::string("MuJoCo: ") + message);
}

void onWarning(const char* message) {
  const std::lock_guard lock(warningsMutex);
  if (warnings.size() < kMaxWarnings) warnings.push_back(std::string("MuJoCo: ") + message);
}

}  // namespace

void installMujocoHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = onError;
    mju_user_warning = onWarning;
  });
}

std::vector<std::string> takeMujocoWarnings() {
  const std::lock_guard lock(warningsMutex);
  return std::exchange(warnings, {});
}

}  // namespace trajlab
