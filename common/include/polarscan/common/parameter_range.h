#pragma once
// The message of a configuration parameter out of its range, shared by the libraries' validate().

#include <stdexcept>
#include <string>

namespace polarscan {

/** \brief Throws std::invalid_argument "<stage> <name> = <value> is out of range (<range>)". */
[[noreturn]] inline void throwOutOfRange(const char* stage, const char* name, double value, const char* range) {
  throw std::invalid_argument(std::string(stage) + " " + name + " = " + std::to_string(value) + " is out of range (" +
                              range + ")");
}

}  // namespace polarscan
