// How a function value prints (value.cc: operator<< of FunctionType):
// "function(a, b = 2) (a + b)".
#pragma once

#include <string>

namespace csgeval::scad {

struct FunctionObject;
std::string function_text(const FunctionObject& f);

}  // namespace csgeval::scad
