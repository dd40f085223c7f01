#include <stride/core/rows.hpp>

#include <string>

namespace stride::core {

namespace detail {
void throwRowSizeError(const char* what, Eigen::Index rows, Eigen::Index cols, Eigen::Index value_rows,
                       Eigen::Index value_cols) {
  const std::string shape = cols == 1 && std::string(what).find("lb()") != std::string::npos
                                ? std::to_string(rows) + " (this cycle's rows)"
                                : std::to_string(rows) + " x " + std::to_string(cols) + " (this cycle's rows x the block)";
  throw RowSizeError(std::string(what) + " is " + shape + ", the value written is " + std::to_string(value_rows) +
                     " x " + std::to_string(value_cols));
}
}  // namespace detail

void Rows::throwOutOfBlock(const VariableRef& v, int first, int count) {
  throw RowSizeError("rows.A(" + v.name() + ", " + std::to_string(first) + ", " + std::to_string(count) +
                     "): elements [" + std::to_string(first) + ", " + std::to_string(first + count) +
                     ") are not in the block, which has " + std::to_string(v.size()));
}

}  // namespace stride::core
