#pragma once
// A program of this build, for the tests that run one: every program goes to the same folder
// (CMAKE_RUNTIME_OUTPUT_DIRECTORY, bin/), so a test finds it beside its own executable. Not a
// compile definition: that would put the checkout's path into the compilation, and a compiler
// cache could then serve no other clone.

#include <filesystem>
#include <string>

namespace trajlab {

// The path of `name` (e.g. "trajlab-ctl-sim") in the folder of the running test executable.
inline std::string builtProgram(const std::string& name) {
  return (std::filesystem::read_symlink("/proc/self/exe").parent_path() / name).string();
}

}  // namespace trajlab
