#pragma once
// Errors for bad input. Programmer mistakes use VOL_ASSERT (assert.h) instead.
#include <cstddef>
#include <stdexcept>
#include <string>

namespace vol {

/// Bad input from the user: a file, a flag, a mapping, a database. Carries where and what was expected.
/// Every executable catches it once, prints what() and exits non-zero.
class InputError : public std::runtime_error {
public:
    explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

/// A write that failed after its target was accepted: the disk full, a file past the size limit
/// (ulimit -f), an I/O error, standard output closed or full. Not bad input: exit status 4.
class WriteError : public std::runtime_error {
public:
    explicit WriteError(const std::string& message) : std::runtime_error(message) {}
};

/// A data file that cannot be parsed; the message reads FILE:LINE: column N: ("NAME") what was expected.
class ParseError : public InputError {
public:
    ParseError(std::string file, std::size_t line, std::size_t column, const std::string& message);
    const std::string& file() const { return file_; }
    std::size_t line() const { return line_; }      // 1-based physical line, 0 when not known
    std::size_t column() const { return column_; }  // 1-based field number, 0 when not known

private:
    std::string file_;
    std::size_t line_;
    std::size_t column_;
};

}  // namespace vol
