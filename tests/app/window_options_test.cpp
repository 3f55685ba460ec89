// The window's command line is read with trajlab-cli's rules: an unknown option, an option twice,
// a value that is not a finite number or not one of the words allowed is a usage error (the main
// prints it with the usage and exits 2); it used to be read by QCommandLineParser, which took
// `--time abc` and `--time 1e400` as 0 and infinity (a screenshot, exit 0), `--time nan` as NaN
// (an unexpected internal error) and exited 1 on an unknown option.

#include "window_options.h"

#include <gtest/gtest.h>

#include "cli/args.h"

namespace trajlab {
namespace {

// The UsageError's message, or "accepted".
std::string usageError(const std::vector<std::string>& arguments) {
  try {
    parseWindowOptions(arguments);
  } catch (const cli::UsageError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(WindowOptions, EveryOptionIsRead) {
  const WindowOptions o =
      parseWindowOptions({"--screenshot", "out.png", "--view", "3d", "--time", "1.5", "--set",
                          "knots.s=2", "--set=knots.segments=4", "--recovery", "keep", "a.json"});
  EXPECT_EQ(o.screenshot, "out.png");
  EXPECT_EQ(o.view, "3d");
  EXPECT_EQ(o.time, 1.5);
  EXPECT_EQ(o.sets, (std::vector<std::string>{"knots.s=2", "knots.segments=4"}));
  EXPECT_EQ(o.recovery, "keep");
  EXPECT_EQ(o.file, "a.json");
  EXPECT_FALSE(o.help);
  const WindowOptions none = parseWindowOptions({});
  EXPECT_EQ(none.view, "main");
  EXPECT_FALSE(none.file || none.screenshot || none.time || none.recovery);
  EXPECT_TRUE(parseWindowOptions({"--help"}).help);
  EXPECT_TRUE(parseWindowOptions({"--version"}).version);
}

TEST(WindowOptions, TimeMustBeAFiniteNumber) {
  EXPECT_EQ(usageError({"--time", "nan"}), "--time nan: must be a finite number");
  EXPECT_EQ(usageError({"--time", "NaN"}), "--time NaN: must be a finite number");
  EXPECT_EQ(usageError({"--time", "abc"}), "--time abc: expected a number");
  EXPECT_EQ(usageError({"--time", "1e400"}),
            "--time 1e400: the number is beyond the range of a double (±1.8e308)");
  EXPECT_EQ(usageError({"--time", "inf"}), "--time inf: must be a finite number");
  EXPECT_EQ(usageError({"--time"}), "--time needs a value");
}

TEST(WindowOptions, AnUnknownOptionOrAnOptionTwiceIsAUsageError) {
  EXPECT_EQ(usageError({"--bogus"}), "unknown option --bogus");
  EXPECT_EQ(usageError({"-x"}), "unknown option -x");
  EXPECT_EQ(usageError({"--time", "1", "--time", "2"}),
            "--time is given twice (1, then 2): give it once");
  EXPECT_EQ(usageError({"--screenshot", "a.png", "--screenshot=b.png"}),
            "--screenshot is given twice (a.png, then b.png): give it once");
  EXPECT_EQ(usageError({"a.json", "b.json"}),
            "unexpected argument b.json: the window opens one FILE");
  EXPECT_EQ(usageError({"--version=1"}), "--version takes no value");
}

TEST(WindowOptions, WordsAreOneOfTheirList) {
  EXPECT_EQ(usageError({"--screenshot", "a.png", "--view", "top"}),
            "--view top: must be main, 3d, compare, stream, sweep, explain or tour");
  EXPECT_EQ(usageError({"--recovery", "later"}),
            "--recovery later: must be ask, restore, discard or keep");
  EXPECT_EQ(usageError({"--view", "3d"}),
            "--view says what --screenshot renders: give --screenshot OUT.png");
}

}  // namespace
}  // namespace trajlab
