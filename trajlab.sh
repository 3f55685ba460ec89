#!/usr/bin/env bash
# TrajLab set-up: installs missing Debian packages, configures and builds, then
#   ./trajlab.sh [FILE]        opens the GUI (on the paper example, or FILE)
#   ./trajlab.sh test          runs the whole test suite but the long runs (exit status is the suite's)
#   ./trajlab.sh test-sanitized the suite again in a tree built with AddressSanitizer and
#                              UndefinedBehaviorSanitizer (build-sanitize; no OpenGL tests, no bench)
#   ./trajlab.sh stress [sanitized]  the suites that wait on threads, processes and links, three
#                              times in a row under stress-ng on every core (in build, or in
#                              build-sanitize)
#   ./trajlab.sh long-runs     the long runs (1 000 window edits, half an hour of streaming under
#                              faults; not in CI)
#   ./trajlab.sh cli ARGS...   runs trajlab-cli ARGS...
#   ./trajlab.sh bench ARGS... runs the benchmarks (trajlab-bench ARGS...)
#   ./trajlab.sh fuzz TARGET [SECONDS [RUNS]]  runs a libFuzzer target for SECONDS (default 1800 s)
#                              or RUNS executions, whichever ends first, in build-fuzz (clang; corpus
#                              build-fuzz/corpus/TARGET, crashes build-fuzz/artifacts/TARGET)
#   ./trajlab.sh fuzz list     lists the targets
#   ./trajlab.sh flash PORT    flashes the board firmware to an Arduino Mega 2560 on PORT (avrdude)
set -euo pipefail
cd "$(dirname "$0")"

BUILD_DIR=${TRAJLAB_BUILD_DIR:-build}
PACKAGES=(
  build-essential cmake ninja-build pkg-config ccache
  qt6-base-dev libqt6opengl6-dev qt6-serialport-dev qt6-svg-dev libqcustomplot-dev
  libeigen3-dev libmujoco-dev libqhull-dev nlohmann-json3-dev libdxflib-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  xvfb xauth libgl1-mesa-dri libgl1-mesa-dev socat stress-ng
  gcc-avr avr-libc simavr libsimavr-dev libelf-dev avrdude
)

# The fuzzing tree needs only the core's packages and clang's libFuzzer.
FUZZ_PACKAGES=(
  build-essential cmake ninja-build pkg-config libeigen3-dev libmujoco-dev libqhull-dev
  nlohmann-json3-dev libdxflib-dev clang libclang-rt-14-dev llvm
)
FUZZ_TARGETS=(scenario tick_file mjcf host_link emulator_link)

say() { printf 'trajlab.sh: %s\n' "$*" >&2; }

# --- 1. Debian packages: install only what is missing ---
install_packages() {
  local wanted=("$@") missing=()
  [ $# -gt 0 ] || wanted=("${PACKAGES[@]}")
  for p in "${wanted[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  say "installing missing packages: ${missing[*]}"
  local sudo=()
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { say "need root or sudo to install: ${missing[*]}"; exit 1; }
    sudo=(sudo)
  fi
  # Another process may hold the apt lock for a while: wait and retry.
  local attempt
  for attempt in 1 2 3 4 5 6; do
    if "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -q &&
       "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"; then
      return 0
    fi
    say "apt-get failed (attempt $attempt), retrying in 20 s"
    sleep 20
  done
  say "could not install: ${missing[*]}"
  exit 1
}

# --- 2. Configure and build (Release with debug info, all cores; extra arguments go to cmake) ---
# Through ccache (its usual cache, ~/.cache/ccache): paths are hashed relative to the checkout
# (CCACHE_BASEDIR, CCACHE_NOHASHDIR), and no compilation but one names the checkout's path
# (core/common/resource_dir.h), so that a fresh clone anywhere builds from the cache what an
# earlier build already compiled.
build() {
  local launcher=()
  if command -v ccache >/dev/null; then
    launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
    export CCACHE_BASEDIR=$PWD CCACHE_NOHASHDIR=true
  fi
  if [ ! -f "$BUILD_DIR/build.ninja" ]; then
    cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "${launcher[@]}" "$@"
  fi
  cmake --build "$BUILD_DIR" -j "$(nproc)"
}

# --- Fuzzing: one libFuzzer target of tests/fuzz in the clang tree build-fuzz (TRAJLAB_FUZZ) ---
fuzz() {
  local target=${1:-list} seconds=${2:-1800} runs=${3:--1}
  if [ "$target" = list ] || [[ ! " ${FUZZ_TARGETS[*]} " =~ " $target " ]]; then
    [ "$target" = list ] || say "unknown fuzz target '$target'"
    printf '%s\n' "${FUZZ_TARGETS[@]}"
    [ "$target" = list ]
    return
  fi
  install_packages "${FUZZ_PACKAGES[@]}" >&2
  BUILD_DIR=${TRAJLAB_FUZZ_BUILD_DIR:-build-fuzz}
  CC=clang CXX=clang++ build -DTRAJLAB_FUZZ=ON
  # The working corpus: the committed seeds (and for the scenario targets the shipped scenarios),
  # kept between runs; what crashes lands in artifacts/.
  local corpus=$BUILD_DIR/corpus/$target artifacts=$BUILD_DIR/artifacts/$target/
  mkdir -p "$corpus" "$artifacts"
  cp -n tests/fuzz/seeds/"$target"/* "$corpus"/ 2>/dev/null || true
  case "$target" in scenario|mjcf) cp -n resources/scenarios/*.json "$corpus"/ 2>/dev/null || true ;; esac
  local log=$BUILD_DIR/fuzz-$target.log status
  say "fuzzing $target for $seconds s$([ "$runs" = -1 ] || echo " or $runs runs") (log $log)"
  # -timeout=30: the largest job an input may ask for (a stream of limits::kMaxStreamedSamples
  # ticks, planned and checked) takes seconds under the fuzzer's instrumentation; a hang does not
  # end. libFuzzer's timeout is wall time: on a machine busy with other work, TRAJLAB_FUZZ_TIMEOUT
  # (seconds) sets a longer one.
  local timeout=${TRAJLAB_FUZZ_TIMEOUT:-30}
  set +e
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    "$BUILD_DIR/bin/fuzz_$target" "$corpus" -max_total_time="$seconds" -runs="$runs" \
    -rss_limit_mb=2048 -timeout="$timeout" -dict="tests/fuzz/$target.dict" -artifact_prefix="$artifacts" \
    -print_final_stats=1 2>&1 | tee "$log"
  status=${PIPESTATUS[0]}
  set -e
  # The executions and the time: libFuzzer's last line ("Done 1234567 runs in 181 second(s)").
  grep -E '^Done [0-9]+ runs|^stat::(number_of_executed_units|average_exec_per_sec)' "$log" |
    sed "s/^/trajlab.sh: fuzz $target: /" >&2 || true
  # libFuzzer ends with 72 when interrupted (Ctrl+C, SIGINT): no finding.
  case "$status" in
    0) ;;
    72) say "fuzz $target: interrupted, no finding" ;;
    *) say "fuzz $target: a finding (exit status $status): see $artifacts" ;;
  esac
  return "$status"
}

# --- The sanitizer tree: built, and the environment that makes every report fatal ---
# The one-minute stream runs in the normal tree (60 000 ticks through the instrumented link would
# take minutes here and test nothing the paper example's streams do not).
SANITIZED_EXCLUDED=OneMinute
sanitized_tree() {
  BUILD_DIR=${TRAJLAB_SANITIZE_BUILD_DIR:-build-sanitize}
  # -O1 -g1: faster to build than -O2 -g, and still line numbers in every report.
  build -DTRAJLAB_SANITIZE=ON "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG"
  # Every report is fatal; leaks are reported (the suppressions name the libraries' own).
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=1
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  export LSAN_OPTIONS=suppressions=$PWD/tests/sanitizers/lsan.supp:print_suppressions=0
}

# The suites whose tests wait on threads, processes, timers and links (ctest labels: the tests'
# folders): the window and its docks (recovery, tour, sweep and controller panels), the emulator,
# the host, streaming, the link and its transports, sweeps. `stress` runs them under load.
STRESS_AREAS=(ui emulator host stream link transport tune board_sim)

# --- 3. Run a GUI program, under xvfb-run when there is no display ---
run_gui() {
  if [ -z "${DISPLAY:-}" ] && [ -z "${WAYLAND_DISPLAY:-}" ] && [ -z "${QT_QPA_PLATFORM:-}" ]; then
    if command -v xvfb-run >/dev/null; then
      say "no display: running under xvfb-run (nothing will be visible)"
      exec xvfb-run -a -s "-screen 0 1440x900x24" "$@"
    fi
    say "no display and no xvfb-run: cannot open a window"
    exit 1
  fi
  exec "$@"
}

# --- 4. Flash the board firmware through the Mega 2560's bootloader (stk500v2, 115 200 baud,
# reset by DTR: avrdude's "wiring" programmer; -D: the bootloader erases as it writes) ---
flash() {
  local port=${1:-}
  if [ -z "$port" ]; then
    say "usage: ./trajlab.sh flash PORT (the Mega's USB serial, e.g. /dev/ttyACM0)"
    exit 2
  fi
  local hex="$BUILD_DIR/bin/firmware/trajlab-mega2560.hex"
  if [ ! -f "$hex" ]; then
    say "no $hex: the build makes it when avr-g++ (gcc-avr, avr-libc) is installed"
    exit 1
  fi
  exec avrdude -p m2560 -c wiring -P "$port" -b 115200 -D -U "flash:w:$hex:i"
}

cmd=${1:-gui}
case "$cmd" in
  test)
    shift
    install_packages
    build
    # Without the long runs (ctest label `long`): long-runs runs them.
    ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$(nproc)" -LE long "$@"
    ;;
  test-sanitized)
    shift
    install_packages
    sanitized_tree
    ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$(nproc)" -E "$SANITIZED_EXCLUDED" "$@"
    ;;
  stress)
    shift
    install_packages
    excluded=()
    if [ "${1:-}" = sanitized ]; then
      shift
      sanitized_tree
      excluded=(-E "$SANITIZED_EXCLUDED")
    else
      build
    fi
    # The load: one stress-ng worker per core for as long as the suites run.
    stress-ng --cpu "$(nproc)" --quiet &
    stressor=$!
    trap 'kill "$stressor" 2>/dev/null || true' EXIT
    say "the suites ${STRESS_AREAS[*]} three times in a row, under stress-ng --cpu $(nproc)"
    status=0
    ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$(nproc)" --repeat until-fail:3 \
      -L "^($(IFS='|'; echo "${STRESS_AREAS[*]}"))\$" -LE long "${excluded[@]}" "$@" || status=$?
    exit "$status"
    ;;
  long-runs)
    shift
    install_packages
    build
    # The window's 1 000 edits (ctest label `long`, its numbers printed), then the half-hour
    # streams (extra arguments go to them); the status is the first failure's.
    status=0
    ctest --test-dir "$BUILD_DIR" --verbose -L long || status=$?
    "$BUILD_DIR/bin/long_run_tests" "$@" || status=$?
    exit "$status"
    ;;
  cli)
    shift
    install_packages
    build >&2
    exec "$BUILD_DIR/bin/trajlab-cli" "$@"
    ;;
  bench)
    shift
    install_packages
    build >&2
    exec "$BUILD_DIR/bin/trajlab-bench" "$@"
    ;;
  fuzz)
    shift
    fuzz "$@"
    ;;
  flash)
    shift
    install_packages
    build
    flash "$@"
    ;;
  -h|--help|help)
    sed -n '2,18p' "$0" | sed 's/^# \{0,1\}//'
    ;;
  *)
    [ "$cmd" = gui ] && shift || true
    install_packages
    build
    run_gui "$BUILD_DIR/bin/trajlab" "$@"
    ;;
esac
