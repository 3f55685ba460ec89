// The firmware's step generator in simavr (trajlab-avr-sim's board, in this process):
//   BoardStepRate/<n>  both axes at n steps a 1 ms period (n·1000 steps/s each), held for 2 s of
//                      the board's time after a ramp within its acceleration, streamed by the
//                      small test host of tests/board_sim, the board unpaced: counters late_steps
//                      (0: every step in its period), steps_per_s (both axes), isr_load (the
//                      step timer's share of the CPU while stepping), isr_cycles_per_step
//   BoardPaperIsrLoad  the paper example streamed by trajlab-cli stream --mode ticks to the paced
//                      board: its isr_load and isr_cycles_per_step at the paper's rates
// Klipper's figures for comparison: 102 cycles a step for one stepper on a 16 MHz AVR (about
// 157 000 steps/s), 486 for three (about 99 000 steps/s).

#include <benchmark/benchmark.h>

#include <atomic>
#include <nlohmann/json.hpp>
#include <thread>

#include "board_sim/board_sim.h"
#include "board_sim/test_host.h"
#include "link/message_names.h"
#include "support/built_program.h"
#include "support/cli_run.h"

namespace trajlab {
namespace {

using json = nlohmann::json;

const std::string kFirmware = builtProgram("firmware/trajlab-mega2560.elf");

// The board run in a thread until its host leaves; its report.
class BoardThread {
 public:
  explicit BoardThread(bool paced) : sim_(BoardSimOptions{kFirmware, {}, "", paced}) {
    thread_ = std::thread([this] { ended_ = sim_.run(stop_); });
  }
  ~BoardThread() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }
  std::string address() const { return sim_.address(); }
  std::string device() const {
    const std::string a = address();
    return a.substr(7, a.find('@') - 7);
  }
  json report() {
    thread_.join();
    return json::parse(sim_.reportJson(ended_));
  }

 private:
  BoardSim sim_;
  std::atomic<bool> stop_{false};
  std::string ended_;
  std::thread thread_;
};

// The run at n steps a period: up by 2 a period (the limit's change is 3 at 2·10⁶ pulses/s²),
// 2000 periods at n, down again.
std::vector<std::array<std::int16_t, kAxes>> rateRun(int n) {
  std::vector<std::array<std::int16_t, kAxes>> run;
  for (int p = 2; p < n; p += 2)
    run.push_back({static_cast<std::int16_t>(p), static_cast<std::int16_t>(-p)});
  const std::size_t up = run.size();
  for (int k = 0; k < 2000; ++k)
    run.push_back({static_cast<std::int16_t>(n), static_cast<std::int16_t>(-n)});
  for (std::size_t k = up; k-- > 0;) run.push_back(run[k]);
  return run;
}

// The board runs unpaced, many times its real speed: a link timeout of a minute of its time.
constexpr std::uint32_t kLinkTimeoutMs = 60000;

// Streams `run` to the board as credit allows, START once the buffer is full; "" when the board
// ended it Stopped, else what went wrong.
std::string streamRun(TestHost& host, const std::vector<std::array<std::int16_t, kAxes>>& run) {
  const std::optional<Hello> hello = host.hello();
  if (!hello) return "no HELLO";
  host.send(MessageType::Config, 0,
            encodePayload(TestHost::tickConfig(*hello, static_cast<std::uint32_t>(run.size()),
                                               kLinkTimeoutMs)));
  if (!host.nextAnswer()) return "no answer to CONFIG";
  std::uint16_t sequence = 1;
  std::uint32_t sent = 0, credit = hello->bufferCapacity;
  bool started = false;
  while (true) {
    while (sent < run.size() && credit > 0) {
      const std::uint32_t count =
          std::min<std::uint32_t>({credit, static_cast<std::uint32_t>(kMaxTicksPerFrame),
                                   static_cast<std::uint32_t>(run.size()) - sent});
      host.send(MessageType::Ticks, sequence++,
                encodePayload(Ticks{sent, {run.begin() + sent, run.begin() + sent + count}}));
      const std::optional<Frame> answer = host.nextAnswer();
      if (!answer || answer->type != MessageType::Ack) return "TICKS refused";
      credit = decodeAck(answer->payload).credit;
      sent += count;
    }
    if (!started) {
      host.send(MessageType::Start, sequence++, {});
      started = true;
    }
    const std::optional<Frame> frame = host.next(MessageType::Status);
    if (!frame) return "no STATUS";
    const Status status = decodeStatus(frame->payload);
    if (status.state == ControllerState::Stopped && status.executedTicks == run.size()) return "";
    if (status.state == ControllerState::Stopped || status.state == ControllerState::Faulted)
      return "the board stopped at entry " + std::to_string(status.executedTicks) + " of " +
             std::to_string(run.size()) + ", faults " + faultText(status.faults);
    credit = status.bufferFree;
  }
}

void counters(benchmark::State& state, const json& board) {
  state.counters["late_steps"] = board["late_steps"].get<double>();
  state.counters["isr_load"] = board["isr_load"].get<double>();
  state.counters["isr_cycles_per_step"] = board["isr_cycles_per_step"].get<double>();
  state.counters["fell_behind_s"] = board["fell_behind_s"].get<double>();
}

void BoardStepRate(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  for (auto _ : state) {
    BoardThread board(false);
    std::string failed;
    {
      TestHost host(board.device());
      failed = streamRun(host, rateRun(n));
    }
    const json report = board.report();
    if (!failed.empty()) state.SkipWithError(failed.c_str());
    counters(state, report);
    state.counters["steps_per_s"] = 2.0 * n * 1000;
  }
}
BENCHMARK(BoardStepRate)
    ->Arg(10)
    ->Arg(20)
    ->Arg(30)
    ->Arg(40)
    ->Arg(50)  // the shipped firmware's announced limit: 50 000 steps/s an axis
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

void BoardPaperIsrLoad(benchmark::State& state) {
  for (auto _ : state) {
    BoardThread board(true);
    const CliResult r =
        runCoreCli({"stream", kPaper, "--to", board.address(), "--mode", "ticks", "--json"});
    const json report = board.report();
    if (r.code != 0) state.SkipWithError(("the stream failed: " + r.err).c_str());
    counters(state, report);
  }
}
BENCHMARK(BoardPaperIsrLoad)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
}  // namespace trajlab
