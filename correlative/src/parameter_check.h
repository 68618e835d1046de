#pragma once
// Private to correlative/src: a configuration parameter out of its range.

#include <stdexcept>
#include <string>

namespace polarscan {

/** \brief Throws std::invalid_argument "<stage> <name> = <value> is out of range (<range>)" unless `ok`. */
inline void requireInRange(bool ok, const char* stage, const char* name, double value, const char* range) {
  if (!ok) throw std::invalid_argument(std::string(stage) + " " + name + " = " + std::to_string(value) +
                                       " is out of range (" + range + ")");
}

}  // namespace polarscan
