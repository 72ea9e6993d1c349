// What the builtin functions share: OpenSCAD's two argument warnings, and csgeval's guard
// against results too large to hold (OpenSCAD would exhaust the memory).
#pragma once

#include <cstddef>
#include <string>

#include "scad/builtin_modules.hpp"
#include "scad/interpreter.hpp"
#include "scad/number_format.hpp"

namespace csgeval::scad {

// More elements than this in one vector is an error (16 bytes each: 1 GiB).
inline constexpr std::size_t kMaxVectorSize = std::size_t(1) << 26;

// "name() number of parameters does not match", at the call.
inline void warn_argument_count(Interpreter& in, Context* call, const char* name) {
  in.warn(call->location, in.builtin_root.get(), std::string(name) + "() number of parameters does not match");
}
// "name() parameter could not be converted".
inline void warn_argument_conversion(Interpreter& in, Context* call, const char* name) {
  in.warn(call->location, in.builtin_root.get(), std::string(name) + "() parameter could not be converted");
}

[[noreturn]] inline void throw_too_large(Interpreter& in, Context* call, const std::string& what) {
  in.message(MessageGroup::kError, call->location, in.builtin_root.get(),
             what + ": the result would have more than " + std::to_string(kMaxVectorSize) + " elements");
  throw EvaluationError{};
}

}  // namespace csgeval::scad
