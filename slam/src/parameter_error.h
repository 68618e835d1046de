#pragma once
// Private to slam/src: the message of a configuration parameter out of its range.

#include <stdexcept>
#include <string>

namespace polarscan {
namespace slam {

/** \brief Throws std::invalid_argument "<stage> <name> = <value> is out of range (<range>)". */
[[noreturn]] inline void throwOutOfRange(const char* stage, const char* name, double value, const char* range) {
  throw std::invalid_argument(std::string(stage) + " " + name + " = " + std::to_string(value) + " is out of range (" +
                              range + ")");
}

}  // namespace slam
}  // namespace polarscan
