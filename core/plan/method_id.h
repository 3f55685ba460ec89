#pragma once
// A planning method's identity, declared without its list: enough to store, compare and pass a
// method. Name one (Method::Cubic) with plan/method.h, the list; read what TrajLab knows about a
// method in its descriptor (plan/method_info.h). Headers include this one, so that adding a method
// recompiles only the files that name methods.

#include <cstdint>

namespace trajlab {

enum class Method : std::uint8_t;

}  // namespace trajlab
