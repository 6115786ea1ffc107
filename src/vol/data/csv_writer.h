#pragma once
#include <filesystem>
#include <string>

#include "vol/data/table.h"

namespace vol {

/// Writes a table as CSV with a header row, atomically; missing values are empty fields,
/// fields holding a delimiter, quote, newline or outer blank are quoted. readCsv reads it back.
void writeCsv(const std::filesystem::path& path, const Table& table);

/// The CSV text writeCsv writes; parseCsv reads it back to an equal table.
std::string formatCsv(const Table& table, char delimiter = ',');

}  // namespace vol
