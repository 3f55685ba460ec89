#include "io/tick_file.h"

#include <charconv>
#include <cmath>
#include <sstream>

#include "common/error.h"
#include "common/file_io.h"
#include "common/limits.h"
#include "common/message_text.h"
#include "io/number_text.h"

namespace trajlab {

namespace {

constexpr const char* kMagic = "# TrajLab tick stream 1";

// The lines of a text, one at a time, with their numbers for messages.
class Lines {
 public:
  Lines(const std::string& file, const std::string& text) : file_(file), text_(text) {}

  // The next line; Error "FILE line N: WHAT expected, the file ends" at the end.
  std::string next(const std::string& what) {
    if (at_ >= text_.size())
      throw Error(file_ + " line " + std::to_string(number_ + 1) + ": " + what +
                  " expected, the file ends");
    const std::size_t end = text_.find('\n', at_);
    const std::size_t stop = end == std::string::npos ? text_.size() : end;
    std::string line = text_.substr(at_, stop - at_);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    at_ = stop + 1;
    ++number_;
    return line;
  }
  bool done() const { return at_ >= text_.size(); }
  [[noreturn]] void fail(const std::string& line, const std::string& rule) const {
    throw Error(file_ + " line " + std::to_string(number_) + ": \"" + printable(line) + "\" " +
                rule);
  }

 private:
  const std::string& file_;
  const std::string& text_;
  std::size_t at_ = 0;
  long number_ = 0;
};

// The comma-separated integers of `text` after `key,`, exactly `count` of them within [lo, hi].
bool integers(const std::string& text, const std::string& key, std::size_t count, long long lo,
              long long hi, std::vector<long long>& out) {
  if (text.compare(0, key.size(), key) != 0) return false;
  out.clear();
  const char* p = text.data() + key.size();
  const char* end = text.data() + text.size();
  while (out.size() < count) {
    long long value = 0;
    const auto [next, ec] = std::from_chars(p, end, value);
    if (ec != std::errc() || value < lo || value > hi) return false;
    out.push_back(value);
    p = next;
    if (out.size() < count) {
      if (p == end || *p != ',') return false;
      ++p;
    }
  }
  return p == end;
}

}  // namespace

void saveTickStream(const TickStream& ticks, const std::string& file) {
  AtomicFileWriter writer(file);
  writer.requireSpace(128 + 14.0 * static_cast<double>(ticks.pulses.size()), "the tick stream");
  std::ostream& out = writer.stream();
  out << kMagic << "\n"
      << "timer_period_us," << ticks.timerPeriodUs << "\n"
      << "pulses_per_rad," << exactNumber(ticks.pulsesPerRad[0]) << ","
      << exactNumber(ticks.pulsesPerRad[1]) << "\n"
      << "start_pulses," << ticks.startPulses[0] << "," << ticks.startPulses[1] << "\n"
      << "ticks," << ticks.pulses.size() << "\n"
      << "axis1,axis2\n";
  for (const auto& period : ticks.pulses) out << period[0] << "," << period[1] << "\n";
  writer.commit();
}

TickStream loadTickStream(const std::string& file) {
  return parseTickStream(readFile(file), file);
}

TickStream parseTickStream(const std::string& text, const std::string& source) {
  Lines lines(source, text);
  TickStream ticks;
  std::vector<long long> values;
  // The header.
  const std::string magic = lines.next("\"# TrajLab tick stream 1\"");
  if (magic != kMagic) lines.fail(magic, "is not \"# TrajLab tick stream 1\": not a tick stream");
  std::string line = lines.next("timer_period_us");
  if (!integers(line, "timer_period_us,", 1, 1, 4294967295LL, values))
    lines.fail(line, "must be timer_period_us,N with N an integer from 1 to 4294967295 [us]");
  ticks.timerPeriodUs = static_cast<std::uint32_t>(values[0]);
  line = lines.next("pulses_per_rad");
  {
    std::istringstream in(line.substr(0, 15) == "pulses_per_rad," ? line.substr(15) : "");
    char comma = 0;
    std::string rest;
    if (!(in >> ticks.pulsesPerRad[0] >> comma >> ticks.pulsesPerRad[1]) || comma != ',' ||
        (in >> rest) || !(ticks.pulsesPerRad[0] > 0) || !(ticks.pulsesPerRad[1] > 0) ||
        !std::isfinite(ticks.pulsesPerRad[0]) || !std::isfinite(ticks.pulsesPerRad[1]))
      lines.fail(line, "must be pulses_per_rad,A,B with A and B positive finite numbers");
  }
  line = lines.next("start_pulses");
  if (!integers(line, "start_pulses,", 2, -2147483648LL, 2147483647LL, values))
    lines.fail(line, "must be start_pulses,A,B with A and B 32-bit integers");
  ticks.startPulses = {values[0], values[1]};
  line = lines.next("ticks");
  if (!integers(line, "ticks,", 1, 1, static_cast<long long>(limits::kMaxStreamedSamples), values))
    lines.fail(line, "must be ticks,N with N an integer from 1 to " +
                         countText(limits::kMaxStreamedSamples));
  const auto count = static_cast<std::size_t>(values[0]);
  line = lines.next("axis1,axis2");
  if (line != "axis1,axis2") lines.fail(line, "must be the column names axis1,axis2");
  // The periods, exactly as many as announced.
  ticks.pulses.reserve(std::min<std::size_t>(count, text.size() / 4));
  for (std::size_t k = 0; k < count; ++k) {
    line = lines.next("tick " + std::to_string(k) + " of " + std::to_string(count));
    if (!integers(line, "", 2, -32767, 32767, values))
      lines.fail(line, "is not two integers from -32767 to 32767 (axis1,axis2)");
    ticks.pulses.push_back(
        {static_cast<std::int16_t>(values[0]), static_cast<std::int16_t>(values[1])});
  }
  if (!lines.done()) {
    line = lines.next("");
    lines.fail(line, "follows the " + std::to_string(count) + " ticks the file announces");
  }
  return ticks;
}

}  // namespace trajlab
