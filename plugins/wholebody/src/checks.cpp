#include "checks.hpp"

#include <stdexcept>
#include <string>

namespace stride::wholebody::detail {

void requireSize(const char* function, const char* argument, Eigen::Index r, Eigen::Index c, Eigen::Index rows,
                 Eigen::Index cols) {
  throw std::invalid_argument(std::string("stride::wholebody::") + function + ": " + argument + " is " +
                              std::to_string(r) + "x" + std::to_string(c) + ", expected " + std::to_string(rows) +
                              "x" + std::to_string(cols));
}

void requireParameter(bool ok, const char* function, const char* parameter, double value, const char* expectation) {
  if (ok) return;
  throw std::invalid_argument(std::string("stride::wholebody::") + function + ": " + parameter + " = " +
                              std::to_string(value) + ", expected " + expectation);
}

}  // namespace stride::wholebody::detail
