#pragma once
// Where the shipped resources are: the source tree's resources/ (scenarios, the SCARA model
// template). The one place that knows the path, so that no other file's compilation depends on
// where the tree was checked out (a compiler cache then serves every clone).

#include <string>

namespace trajlab {

// The resources folder [absolute path, no trailing slash].
const std::string& resourceDir();

// resourceDir() + "/scenarios/paper-fig6.json": the paper's Fig. 6 example as a file.
std::string paperExampleFile();

}  // namespace trajlab
