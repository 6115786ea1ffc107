#pragma once
#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>

#include "vol/data/table.h"

namespace vol {

/// Writes a table as CSV with a header row, atomically; missing values are empty fields,
/// fields holding a delimiter, quote, newline or outer blank are quoted. readCsv reads it back.
void writeCsv(const std::filesystem::path& path, const Table& table);

/// The CSV text writeCsv writes; parseCsv reads it back to an equal table.
std::string formatCsv(const Table& table, char delimiter = ',');

/// The same for some of the rows (indices into the table, written in the order given): the header and
/// those rows, each value as the source gave it (dates as dates, categories as their text).
std::string formatCsvRows(const Table& table, std::span<const std::size_t> rows, char delimiter = ',');
/// @throws InputError "FLAG PATH: ..." when `path` may not take a table: a name not ending in .csv or
/// .tsv (any case), or one checkOutputPath refuses (an input, a directory, a non-file...).
void checkCsvOutputPath(const std::filesystem::path& path, std::string_view flag);
/// Writes formatCsvRows atomically (.tsv: tab-separated).
void writeCsvRows(const std::filesystem::path& path, const Table& table, std::span<const std::size_t> rows);

}  // namespace vol
