#include "board_sim/board_sim.h"

#include <avr_uart.h>
#include <sim_avr.h>
#include <sim_interrupts.h>
#include <sim_vcd_file.h>

#include <sstream>

#include "board/board_pins.h"
#include "board_sim/avr_board.h"
#include "board_sim/board_report.h"
#include "board_sim/compare_guard.h"
#include "board_sim/isr_meter.h"
#include "board_sim/link_tap.h"
#include "board_sim/step_audit.h"
#include "board_sim/uart_bridge.h"
#include "board_sim/wall_pacer.h"
#include "common/error.h"

namespace trajlab {

namespace {

constexpr double kSliceS = 0.0005;          // simulated time between looks at the pty [s]
constexpr double kBehindToleranceS = 0.02;  // lag that counts as falling behind [s]
constexpr double kRestS = 0.05;             // no step this long, drivers off: at rest [s]
constexpr double kRampAllowanceS = 10;      // after the link timeout, a ramp's time at most [s]
constexpr std::uint32_t kVcdFlushUs = 100000;

const std::array<board::Pin, kBoardAxes> kStepPins = {board::kAxis0Step, board::kAxis1Step};
const std::array<board::Pin, kBoardAxes> kDirPins = {board::kAxis0Dir, board::kAxis1Dir};
const std::array<board::Pin, kBoardAxes> kEnablePins = {board::kAxis0Enable, board::kAxis1Enable};

}  // namespace

struct BoardSim::Parts {
  BoardSimOptions options;
  AvrBoard board;
  CompareGuard guard;
  StepAudit audit;
  LinkTap tap;
  IsrMeter isr;
  UartBridge bridge;
  std::function<void(const std::string&)> log;
  WallPacer pacer;
  std::array<bool, kBoardAxes> driverOn{};
  std::uint64_t firstStep = 0, lastStep = 0;
  bool stepped = false;
  std::array<std::uint64_t, IsrMeter::kVectors> isrAtFirstStep{};
  std::uint64_t estopCycle = 0, leftCycle = 0;
  bool estopDriven = false;
  avr_vcd_t vcd{};
  bool vcdOn = false;

  explicit Parts(const BoardSimOptions& o)
      : options(o),
        board(o.firmware, board::kCpuHz),
        guard(board),
        audit(board::kCpuHz),
        tap(audit, board::kCpuHz),
        isr(board),
        bridge(
            board, '0', board::kBaud,
            [this](std::uint8_t b, bool fromHost, std::uint64_t c) { tap.byte(b, fromHost, c); }),
        pacer(board::kCpuHz, kBehindToleranceS, [this](double lagS, double atS) {
          std::ostringstream text;
          text << "trajlab-avr-sim: the simulation fell behind wall-clock time by " << lagS * 1e3
               << " ms at simulated t = " << atS
               << " s: the board then runs slower than a real one (the report counts it)";
          if (log) log(text.str());
        }) {}

  std::uint64_t cycles(double s) const { return static_cast<std::uint64_t>(s * board::kCpuHz); }

  void onStep(std::size_t axis, bool level, std::uint64_t cycle) {
    if (level && !stepped) {
      stepped = true;
      firstStep = cycle;
      for (int v = 0; v < IsrMeter::kVectors; ++v) isrAtFirstStep[v] = isr.cycles(v, cycle);
    }
    lastStep = cycle;
    audit.step(axis, level, cycle);
  }

  void watchPins() {
    for (std::size_t a = 0; a < kBoardAxes; ++a) {
      board.watchPin(kStepPins[a].port, kStepPins[a].bit,
                     [this, a](bool level, std::uint64_t c) { onStep(a, level, c); });
      board.watchPin(kDirPins[a].port, kDirPins[a].bit,
                     [this, a](bool level, std::uint64_t c) { audit.dir(a, level, c); });
      board.watchPin(kEnablePins[a].port, kEnablePins[a].bit, [this, a](bool level, std::uint64_t) {
        driverOn[a] = level == (board::kEnableOnLevel != 0);
      });
    }
    board.drivePin(board::kEstop.port, board::kEstop.bit, board::kEstopRunLevel != 0);
  }

  void startVcd() {
    if (options.vcdFile.empty()) return;
    if (avr_vcd_init(board.avr(), options.vcdFile.c_str(), &vcd, kVcdFlushUs) != 0)
      throw Error("cannot write VCD file " + options.vcdFile);
    const char* names[kBoardAxes][3] = {{"step0", "dir0", "enable0"}, {"step1", "dir1", "enable1"}};
    for (std::size_t a = 0; a < kBoardAxes; ++a) {
      avr_vcd_add_signal(&vcd, board.pinSignal(kStepPins[a].port, kStepPins[a].bit), 1,
                         names[a][0]);
      avr_vcd_add_signal(&vcd, board.pinSignal(kDirPins[a].port, kDirPins[a].bit), 1, names[a][1]);
      avr_vcd_add_signal(&vcd, board.pinSignal(kEnablePins[a].port, kEnablePins[a].bit), 1,
                         names[a][2]);
    }
    avr_vcd_add_signal(&vcd, board.pinSignal(board::kEstop.port, board::kEstop.bit), 1, "estop");
    avr_vcd_add_signal(&vcd, avr_get_interrupt_irq(board.avr(), AVR_INT_ANY) + AVR_INT_IRQ_RUNNING,
                       8, "isr_vector");
    avr_vcd_add_signal(&vcd,
                       avr_io_getirq(board.avr(), AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUTPUT), 8,
                       "uart0_tx");
    if (avr_vcd_start(&vcd) != 0) throw Error("cannot write VCD file " + options.vcdFile);
    vcdOn = true;
  }

  // The E-stop pin, --estop-at after the first step (mid-run, whatever the host's start-up took).
  void driveEstop() {
    if (estopDriven || !options.estopAtS || !stepped) return;
    if (board.cycle() < firstStep + cycles(*options.estopAtS)) return;
    estopDriven = true;
    estopCycle = board.cycle();
    board.drivePin(board::kEstop.port, board::kEstop.bit, board::kEstopRunLevel == 0);
    audit.stopAt(estopCycle, "E-stop pin");
  }

  // After the host left: at rest, or given up waiting.
  bool atRest() const {
    const std::uint64_t now = board.cycle();
    const bool quiet = !stepped || now - lastStep >= cycles(kRestS);
    if (quiet && !driverOn[0] && !driverOn[1] && now - leftCycle >= cycles(kRestS)) return true;
    const StepTotals steps = audit.totals();
    return now - leftCycle >=
           cycles(steps.linkTimeoutMs * 1e-3 + kRampAllowanceS) + (quiet ? 0 : cycles(kRestS));
  }
};

BoardSim::BoardSim(const BoardSimOptions& options) : parts_(std::make_unique<Parts>(options)) {
  parts_->watchPins();
  parts_->startVcd();
}

BoardSim::~BoardSim() {
  if (parts_->vcdOn) {
    avr_vcd_stop(&parts_->vcd);
    avr_vcd_close(&parts_->vcd);
  }
}

std::string BoardSim::address() const {
  return "serial:" + parts_->bridge.slavePath() + "@" + std::to_string(board::kBaud);
}

void BoardSim::setLog(std::function<void(const std::string&)> log) {
  parts_->log = std::move(log);
}

std::string BoardSim::run(const std::atomic<bool>& stop) {
  Parts& p = *parts_;
  const std::uint64_t slice = p.cycles(kSliceS);
  p.pacer.start(p.board.cycle());
  for (;;) {
    if (!p.board.runUntil(p.board.cycle() + slice)) return p.board.stopReason();
    p.bridge.service();
    p.driveEstop();
    if (p.bridge.hostLeft()) {
      if (p.leftCycle == 0) {
        p.leftCycle = p.board.cycle();
        p.audit.hostLeft();
      }
      if (p.atRest()) return "the host closed the port";
    }
    if (stop) return "stopped by a signal";
    if (p.options.paced) p.pacer.pace(p.board.cycle());
  }
}

std::string BoardSim::reportJson(const std::string& ended) const {
  const Parts& p = *parts_;
  const std::uint64_t now = p.board.cycle();
  BoardReport r;
  r.firmware = p.options.firmware;
  r.cpuHz = board::kCpuHz;
  r.simulatedS = static_cast<double>(now) / board::kCpuHz;
  r.timerPeriodUs = p.tap.timerPeriodUs();
  r.steps = p.audit.totals();
  // The step timer's vectors from the first to the last step edge.
  std::uint64_t inSpan = 0;
  for (int v = 1; v < IsrMeter::kVectors && p.stepped; ++v) {
    if (IsrMeter::isUsart(v) || p.isr.cycles(v, now) == 0) continue;
    r.isrVectors.push_back(IsrMeter::name(v));
    inSpan += p.isr.cycles(v, p.lastStep) - p.isrAtFirstStep[v];
  }
  const std::uint64_t span = p.lastStep - p.firstStep;
  r.isrLoad = span > 0 ? static_cast<double>(inSpan) / span : 0;
  const std::uint64_t steps =
      static_cast<std::uint64_t>(std::abs(r.steps.pulses[0]) + std::abs(r.steps.pulses[1]));
  r.isrCyclesPerStep = steps > 0 ? static_cast<double>(inSpan) / steps : 0;
  for (int v = 1; v < IsrMeter::kVectors; ++v)
    if (p.isr.cycles(v, now) > 0)
      r.interruptLoad.emplace_back(IsrMeter::name(v),
                                   static_cast<double>(p.isr.cycles(v, now)) / now);
  r.fellBehindS = p.pacer.fellBehindS();
  r.fellBehindCount = p.pacer.fellBehindCount();
  r.paced = p.options.paced;
  r.estopAtS = p.estopDriven ? static_cast<double>(p.estopCycle) / board::kCpuHz : -1;
  r.hostConnectedAtS = p.bridge.connectedAtCycle() > 0
                           ? static_cast<double>(p.bridge.connectedAtCycle()) / board::kCpuHz
                           : -1;
  r.hostLeft = p.bridge.hostLeft();
  r.bytesLost = p.bridge.bytesLost();
  r.badHostFrames = p.tap.badHostFrames();
  r.badBoardFrames = p.tap.badBoardFrames();
  r.comparesRecovered = p.guard.raised();
  r.ended = ended;
  return boardReportJson(r);
}

}  // namespace trajlab
