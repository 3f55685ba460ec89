// The message table (link/message_table.h) against the protocol spec and the fuzz dictionaries:
// every type byte, name, direction, payload size and sequencing as the spec's "Messages" table
// writes them, the NAK reasons and fault bits as its tables list them (link/message_names.h), the
// method codes as its CONFIG section lists them, and every type byte in both link dictionaries. A
// message, reason or bit added to one and not the other fails here.

#include <gtest/gtest.h>

#include <cctype>
#include <cstdio>
#include <iterator>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "common/error.h"
#include "common/file_io.h"
#include "common/resource_dir.h"
#include "link/frame.h"
#include "link/message_names.h"
#include "link/message_type.h"
#include "link/messages.h"
#include "link/method_code.h"
#include "plan/method_info.h"

namespace trajlab {
namespace {

std::string specText() {
  return readFile(resourceDir() + "/protocol/trajlab-controller-protocol.md");
}

// The body rows of the first table after `title` in the spec (rows beginning "| " + a digit),
// cells trimmed.
std::vector<std::vector<std::string>> specTableRows(const std::string& title) {
  const std::string spec = specText();
  const size_t start = spec.find(title);
  EXPECT_NE(start, std::string::npos) << title;
  std::istringstream in(spec.substr(start));
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.size() < 3 || line.rfind("| ", 0) != 0 || !std::isdigit(line[2])) {
      if (!rows.empty()) break;  // the table's end
      continue;
    }
    std::vector<std::string> cells;
    std::istringstream cellsIn(line.substr(1));
    std::string cell;
    while (std::getline(cellsIn, cell, '|')) {
      const size_t a = cell.find_first_not_of(' '), b = cell.find_last_not_of(' ');
      cells.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
    }
    rows.push_back(cells);
  }
  return rows;
}

std::string directionText(MessageDirection direction) {
  switch (direction) {
    case MessageDirection::HostToController:
      return "host → controller";
    case MessageDirection::ControllerToHost:
      return "controller → host";
    case MessageDirection::Both:
      return "both";
  }
  return "?";
}

std::string sizeText(const PayloadSize& size) {
  if (size.entry == 0) return std::to_string(size.fixed);
  if (size.minEntries == 0)  // HELLO: version 1's, or version 2's with its tail
    return std::to_string(size.fixed) + " (version 1) or " +
           std::to_string(size.fixed + size.entry) + " (version 2)";
  return std::to_string(size.fixed) + " + " + std::to_string(size.entry) + "·k, k = 1 … " +
         std::to_string(size.maxEntries);
}

TEST(MessageTable, EveryRowIsTheSpecs) {
  const auto rows = specTableRows("## Messages");
  ASSERT_EQ(rows.size(), kMessageCount);
  for (std::size_t i = 0; i < kMessageCount; ++i) {
    const MessageDescriptor& m = kMessages[i];
    SCOPED_TRACE(std::string(m.name));
    ASSERT_EQ(rows[i].size(), 5u);
    EXPECT_EQ(rows[i][0], typeByteText(static_cast<std::uint8_t>(m.type)));
    EXPECT_EQ(rows[i][1], m.name);
    EXPECT_EQ(rows[i][2], directionText(m.direction));
    EXPECT_EQ(rows[i][3], sizeText(m.size));
    // "no (acted on at once)": the spec may say why.
    EXPECT_EQ(rows[i][4].substr(0, m.sequenced ? 3 : 2), m.sequenced ? "yes" : "no");
    // A section heading names the message with its type byte ("### START (0x05), STOP (0x06)").
    const std::regex heading("\\n### [^\\n]*\\b" + std::string(m.name) + " \\(" +
                             typeByteText(static_cast<std::uint8_t>(m.type)) + "\\)");
    EXPECT_TRUE(std::regex_search(specText(), heading));
  }
}

TEST(MessageTable, ThePayloadRuleIsTheTables) {
  for (const MessageDescriptor& m : kMessages) {
    SCOPED_TRACE(std::string(m.name));
    EXPECT_EQ(messageTypeOf(static_cast<std::uint8_t>(m.type)), m.type);
    EXPECT_EQ(messageName(m.type), m.name);
    if (m.size.entry == 0) {
      EXPECT_TRUE(payloadSizeFits(m.type, m.size.fixed));
      EXPECT_FALSE(payloadSizeFits(m.type, m.size.fixed + 1));
      if (m.size.fixed > 0) {
        EXPECT_FALSE(payloadSizeFits(m.type, m.size.fixed - 1));
      }
      continue;
    }
    if (m.size.minEntries == 0) {  // HELLO: 44 or 60, nothing else
      EXPECT_TRUE(payloadSizeFits(m.type, m.size.fixed));
      EXPECT_TRUE(payloadSizeFits(m.type, m.size.fixed + m.size.entry));
      EXPECT_FALSE(payloadSizeFits(m.type, m.size.fixed + 2 * m.size.entry));
      EXPECT_FALSE(payloadSizeFits(m.type, m.size.fixed + 1));
      EXPECT_EQ(m.size.maxEntries, 1u);
      continue;
    }
    EXPECT_FALSE(payloadSizeFits(m.type, m.size.fixed));  // k ≥ 1
    EXPECT_TRUE(payloadSizeFits(m.type, m.size.fixed + m.size.entry));
    EXPECT_FALSE(payloadSizeFits(m.type, m.size.fixed + m.size.entry + 1));
    EXPECT_TRUE(payloadSizeFits(m.type, m.size.fixed + m.size.entry * m.size.maxEntries));
    // One entry more than the most a frame holds is more than the largest payload.
    EXPECT_GT(m.size.fixed + m.size.entry * (m.size.maxEntries + 1), kMaxPayloadSize);
  }
  EXPECT_EQ(messageTypeOf(0x00), std::nullopt);
  EXPECT_EQ(messageTypeOf(static_cast<std::uint8_t>(kMessageCount + 1)), std::nullopt);
}

// The spec's "NAK reasons" table: code and name, row for row, as kNakReasonNames; and the codec
// takes exactly these codes.
TEST(MessageTable, TheNakReasonsAreTheSpecs) {
  const auto rows = specTableRows("NAK reasons:");
  ASSERT_EQ(rows.size(), std::size(kNakReasonNames));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& [reason, name] = kNakReasonNames[i];
    ASSERT_EQ(rows[i].size(), 3u);
    EXPECT_EQ(rows[i][0], std::to_string(static_cast<int>(reason)));
    EXPECT_EQ(rows[i][1], name);
    EXPECT_EQ(nakReasonName(reason), std::string(name));
    EXPECT_EQ(decodeNak(encodePayload(Nak{0, reason, 0})).reason, reason);
  }
  std::vector<std::uint8_t> payload = encodePayload(Nak{});
  payload[2] = static_cast<std::uint8_t>(rows.size() + 1);
  EXPECT_THROW(decodeNak(payload), Error);
}

// The spec's "Fault bits" table: bit and name, row for row, as kFaultBitNames; the known bits
// are exactly these.
TEST(MessageTable, TheFaultBitsAreTheSpecs) {
  const auto rows = specTableRows("Fault bits (");
  ASSERT_EQ(rows.size(), std::size(kFaultBitNames));
  std::uint16_t all = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& [bit, name] = kFaultBitNames[i];
    ASSERT_EQ(rows[i].size(), 3u);
    char hex[8];
    std::snprintf(hex, sizeof hex, "0x%04X", bit);
    EXPECT_EQ(rows[i][0], hex);
    EXPECT_EQ(rows[i][1], name);
    EXPECT_EQ(faultNames(bit), std::vector<std::string>{name});
    all |= bit;
  }
  EXPECT_EQ(all, kFaultsKnown);
}

TEST(MessageTable, TheMethodCodesAreTheSpecs) {
  // "Method codes (TrajLab's `--method` ids): 1 linear, 2 cubic, …, 14 spline-block."
  const std::string spec = specText();
  const size_t start = spec.find("Method codes (");
  ASSERT_NE(start, std::string::npos);
  const std::string list = spec.substr(start, spec.find("\n\n", start) - start);
  std::string fromDescriptors;
  for (int code = 1; code <= maxMethodCode(); ++code) {
    const std::optional<Method> method = methodOfCode(static_cast<std::uint8_t>(code));
    ASSERT_TRUE(method) << "code " << code << " has no method (the spec lists 1 … max)";
    fromDescriptors +=
        (code == 1 ? "" : ", ") + std::to_string(code) + " " + std::string(methodInfo(*method).id);
  }
  std::string flat = std::regex_replace(list.substr(list.find("): ") + 3), std::regex("\\s+"), " ");
  EXPECT_EQ(flat, fromDescriptors + ".");
  EXPECT_NE(spec.find("method code 1 … " + std::to_string(maxMethodCode()) + " (below)"),
            std::string::npos);
}

TEST(MessageTable, BothLinkDictionariesHoldEveryTypeByte) {
  for (const char* target : {"host_link", "emulator_link"}) {
    const std::string dict = readFile(resourceDir() + "/../tests/fuzz/" + target + ".dict");
    for (const MessageDescriptor& m : kMessages) {
      const std::string byte = typeByteText(static_cast<std::uint8_t>(m.type)).substr(2);
      EXPECT_NE(dict.find("type_" + byte + "=\"\\x" + byte + "\""), std::string::npos)
          << target << ".dict lacks " << m.name;
    }
  }
}

}  // namespace
}  // namespace trajlab
