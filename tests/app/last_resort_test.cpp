// The last resort of every program (trajlab-cli, trajlab, trajlab-bench): an exception nothing
// else caught ends in a message without library internals and exit status 1.

#include <gtest/gtest.h>

#include <new>
#include <sstream>
#include <stdexcept>

#include "common/last_resort.h"

namespace trajlab {
namespace {

struct Ending {
  int code;
  std::string err;
};

Ending run(const std::function<int()>& body) {
  std::ostringstream err;
  const int code = runWithLastResort("trajlab-cli plan", err, body);
  return {code, err.str()};
}

TEST(LastResort, OutOfMemoryEndsWithAMessageAndExit1) {
  const Ending e = run([]() -> int { throw std::bad_alloc(); });
  EXPECT_EQ(e.code, 1);
  EXPECT_EQ(e.err, "trajlab-cli plan: stopped by out of memory\n");
}

// E.g. nlohmann's out_of_range for 1e400 aborted every subcommand: no internals in the message.
TEST(LastResort, AnyOtherExceptionEndsWithAMessageAndExit1) {
  const std::string expected =
      "trajlab-cli plan: stopped by an unexpected internal error (a bug in TrajLab: please "
      "report it with what you did)\n";
  const Ending library = run([]() -> int {
    throw std::out_of_range("[json.exception.out_of_range.406] number overflow parsing '1e400'");
  });
  EXPECT_EQ(library.code, 1);
  EXPECT_EQ(library.err, expected);
  const Ending other = run([]() -> int { throw 42; });
  EXPECT_EQ(other.code, 1);
  EXPECT_EQ(other.err, expected);
}

TEST(LastResort, ExitStatusOfTheBodyPassesThrough) {
  const Ending e = run([] { return 2; });
  EXPECT_EQ(e.code, 2);
  EXPECT_EQ(e.err, "");
}

}  // namespace
}  // namespace trajlab
