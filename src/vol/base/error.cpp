#include "vol/base/error.h"

#include <fmt/format.h>

namespace vol {

namespace {
std::string formatParseError(const std::string& file, std::size_t line, std::size_t column,
                             const std::string& message) {
    std::string where = file;
    if (line > 0) where += fmt::format(":{}", line);
    if (column > 0) return fmt::format("{}: column {}: {}", where, column, message);
    return fmt::format("{}: {}", where, message);
}
}  // namespace

ParseError::ParseError(std::string file, std::size_t line, std::size_t column, const std::string& message)
    : InputError(formatParseError(file, line, column, message)), file_(std::move(file)), line_(line),
      column_(column) {}

}  // namespace vol
