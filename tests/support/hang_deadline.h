#pragma once
// How long a test waits for a condition before it calls it a hang [ms]: generous, because the
// machines that run the suite are shared and loaded (a sanitizer tree under `stress-ng --cpu 2`
// runs some waits 20 times slower than an idle machine). A test never asserts that something
// happens sooner than this; it waits for the condition itself.

namespace trajlab {

constexpr int kHangMs = 60 * 1000;  // half of ctest's per-test timeout

}  // namespace trajlab
