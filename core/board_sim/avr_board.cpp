#include "board_sim/avr_board.h"

#include <cstdlib>

#include <avr_extint.h>
#include <avr_ioport.h>
#include <sim_avr.h>
#include <sim_elf.h>
#include <sim_irq.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>

#include "common/error.h"

namespace trajlab {

namespace {

constexpr int kElfMachineAvr = 83;  // EM_AVR

// The elf's header checked before simavr reads it (simavr's own messages name no rule).
void checkElf(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw Error("cannot read firmware " + path + ": " + std::strerror(errno));
  unsigned char header[20] = {};
  file.read(reinterpret_cast<char*>(header), sizeof header);
  if (file.gcount() < static_cast<std::streamsize>(sizeof header) || header[0] != 0x7F ||
      header[1] != 'E' || header[2] != 'L' || header[3] != 'F')
    throw Error("firmware " + path + ": not an ELF file");
  const int machine = header[18] | (header[19] << 8);  // e_machine, little-endian on the AVR
  if (machine != kElfMachineAvr)
    throw Error("firmware " + path + ": an ELF for machine " + std::to_string(machine) +
                ", must be an AVR (" + std::to_string(kElfMachineAvr) + ")");
}

// simavr sleeps in real time while the core sleeps; the pacing here does that instead.
void noSleep(avr_t*, avr_cycle_count_t) {}

// The ATmega2560's external interrupt on a pin: INT0…3 on PD0…3, INT4…7 on PE4…7; −1 for none.
int externalInterrupt(char port, int bit) {
  if (port == 'D' && bit < 4) return bit;
  if (port == 'E' && bit >= 4) return bit;
  return -1;
}

}  // namespace

AvrBoard::AvrBoard(const std::string& elfPath, std::uint32_t cpuHz) : cpuHz_(cpuHz) {
  checkElf(elfPath);
  elf_firmware_t firmware{};
  if (elf_read_firmware(elfPath.c_str(), &firmware) != 0 || firmware.flashsize == 0)
    throw Error("firmware " + elfPath + ": simavr cannot load it (no program in the ELF)");
  avr_ = avr_make_mcu_by_name("atmega2560");
  if (!avr_) throw Error("simavr has no atmega2560 core");
  avr_init(avr_);
  firmware.frequency = cpuHz;
  avr_load_firmware(avr_, &firmware);
  // The core holds copies of the program, EEPROM, fuses and lock bits: ours are given back.
  for (std::uint8_t* copied : {firmware.flash, firmware.eeprom, firmware.fuse, firmware.lockbits})
    std::free(copied);
  avr_->frequency = cpuHz;
  avr_->sleep = noSleep;
}

AvrBoard::~AvrBoard() {
  if (avr_) avr_terminate(avr_);
}

std::uint64_t AvrBoard::cycle() const {
  return avr_->cycle;
}

bool AvrBoard::runUntil(std::uint64_t cycle) {
  while (avr_->cycle < cycle) {
    const int state = avr_run(avr_);
    if (state == cpu_Done || state == cpu_Crashed) {
      stopReason_ = state == cpu_Crashed
                        ? "the firmware crashed (simavr: cpu_Crashed)"
                        : "the firmware stopped (sleep with interrupts off, or it ended)";
      return false;
    }
  }
  return true;
}

void AvrBoard::pinChanged(avr_irq_t*, std::uint32_t value, void* param) {
  auto* watch = static_cast<Watch*>(param);
  const int level = value ? 1 : 0;
  if (level == watch->level) return;
  watch->level = level;
  watch->onChange(level != 0, watch->board->avr_->cycle);
}

avr_irq_t* AvrBoard::pinSignal(char port, int bit) const {
  avr_irq_t* irq = avr_io_getirq(avr_, AVR_IOCTL_IOPORT_GETIRQ(port), bit);
  if (!irq)
    throw Error(std::string("simavr's atmega2560 has no pin P") + port + std::to_string(bit));
  return irq;
}

void AvrBoard::watchPin(char port, int bit, PinChange onChange) {
  watches_.push_back(std::make_unique<Watch>(Watch{std::move(onChange), this, -1}));
  avr_irq_register_notify(pinSignal(port, bit), pinChanged, watches_.back().get());
}

void AvrBoard::drivePin(char port, int bit, bool level) {
  // simavr 1.6 polls an INTn pin held low every cycle while INTn is in its reset mode (low
  // level), enabled or not: that slows the whole simulation down tenfold. A pin driven low is
  // therefore kept from its INTn, which sees it again (and its edge) when it is driven high.
  const int interrupt = externalInterrupt(port, bit);
  if (interrupt >= 0) {
    avr_irq_t* line = avr_io_getirq(avr_, AVR_IOCTL_EXTINT_GETIRQ(), interrupt);
    const auto held = std::find(heldFromInterrupt_.begin(), heldFromInterrupt_.end(), line);
    if (!level && held == heldFromInterrupt_.end() && line) {
      avr_unconnect_irq(pinSignal(port, bit), line);
      heldFromInterrupt_.push_back(line);
    } else if (level && held != heldFromInterrupt_.end()) {
      avr_connect_irq(pinSignal(port, bit), line);
      heldFromInterrupt_.erase(held);
    }
  }
  // The level an input reads when nothing else drives it (simavr: "external" state), then the
  // signal itself.
  avr_ioport_external_t external{};
  external.name = static_cast<unsigned char>(port);
  external.mask = static_cast<unsigned char>(1u << bit);
  external.value = level ? external.mask : 0;
  avr_ioctl(avr_, AVR_IOCTL_IOPORT_SET_EXTERNAL(port), &external);
  avr_raise_irq(pinSignal(port, bit), level ? 1 : 0);
}

}  // namespace trajlab
