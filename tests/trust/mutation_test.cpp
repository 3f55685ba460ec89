// A seeded mutation run of the loader: a few hundred corrupted copies of the paper's scenario,
// each of which must end in a result or a clear refusal — exit 0 or 1, a message that names the
// file, is valid UTF-8, short, and shows no library internals; a result without NaN.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "cli/cli.h"
#include "common/message_text.h"
#include "common/resource_dir.h"

namespace trajlab {
namespace {

namespace fs = std::filesystem;

std::string paperText() {
  std::ifstream in(paperExampleFile());
  return {std::istreambuf_iterator<char>(in), {}};
}

// One random corruption of `text`.
std::string mutate(std::string text, std::mt19937& random) {
  static const std::vector<std::string> tokens = {"1e400",
                                                  "-1e400",
                                                  "9223372036854775808",
                                                  "18446744073709551616",
                                                  "-0",
                                                  "1e-320",
                                                  "4294967297",
                                                  "0",
                                                  "-1",
                                                  "1e308",
                                                  "NaN",
                                                  "Infinity",
                                                  "\"x\"",
                                                  "[]",
                                                  "{}",
                                                  "null",
                                                  "true",
                                                  "\"\"",
                                                  std::string(40, '[') + std::string(40, ']'),
                                                  "100000",
                                                  "2.5",
                                                  "\"\xff\"",
                                                  "\"\\u0000\""};
  const auto pick = [&](size_t n) {
    return std::uniform_int_distribution<size_t>(0, n - 1)(random);
  };
  const size_t at = pick(text.size());
  switch (pick(5)) {
    case 0:  // a byte changed
      text[at] = static_cast<char>(pick(256));
      break;
    case 1:  // a piece deleted
      text.erase(at, 1 + pick(20));
      break;
    case 2:  // a piece repeated
      text.insert(at, text.substr(at, 1 + pick(30)));
      break;
    case 3: {  // a number replaced by an extreme
      const size_t start = text.find_first_of("-0123456789", at);
      if (start == std::string::npos) break;
      const size_t end = text.find_first_not_of("-+.e0123456789", start);
      text.replace(start, end - start, tokens[pick(tokens.size())]);
      break;
    }
    default:  // a token inserted
      text.insert(at, tokens[pick(tokens.size())]);
      break;
  }
  return text;
}

TEST(Mutation, EveryCorruptedScenarioEndsInAResultOrAClearRefusal) {
  const fs::path file =
      fs::temp_directory_path() / ("trajlab-mutant-" + std::to_string(::getpid()) + ".json");
  const std::string original = paperText();
  std::mt19937 random(20261216);
  int refused = 0, planned = 0;
  for (int i = 0; i < 300; ++i) {
    std::string text = original;
    for (int k = 0, edits = 1 + i % 3; k < edits; ++k) text = mutate(text, random);
    { std::ofstream(file, std::ios::binary) << text; }
    SCOPED_TRACE("mutant " + std::to_string(i) + ":\n" + printable(text, 2000));

    for (const char* command : {"validate", "compare"}) {
      std::ostringstream out, err;
      std::vector<std::string> argv = {command, file.string()};
      if (std::string(command) == "compare") argv.push_back("--json");
      const int code = cli::run(argv, out, err);
      ASSERT_TRUE(code == 0 || code == 1) << command << " exit " << code << "\n" << err.str();
      if (code == 1) {
        const std::string message = err.str();
        ASSERT_FALSE(message.empty());
        EXPECT_TRUE(isValidUtf8(message)) << message;
        EXPECT_EQ(message.find("json.exception"), std::string::npos) << message;
        EXPECT_LT(message.size(), 4000u) << message;
        EXPECT_EQ(message.rfind(file.string() + ": ", 0), 0u) << message;
        ++refused;
        break;
      }
      if (std::string(command) == "compare") {
        EXPECT_EQ(out.str().find("null"), std::string::npos) << "NaN written as null";
        ++planned;
      }
    }
  }
  fs::remove(file);
  // Both outcomes occur: the mutations are neither all harmless nor all fatal.
  EXPECT_GT(refused, 100);
  EXPECT_GT(planned, 10);
}

}  // namespace
}  // namespace trajlab
