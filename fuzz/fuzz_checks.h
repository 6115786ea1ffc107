#pragma once
// What the fuzz targets do with one input, shared with the unit test that replays the kept
// crashers (tests/robustness/fuzz_regressions_test.cpp). Bad input must end in vol::InputError;
// a broken invariant throws FuzzInvariantError, which the fuzz target lets escape (a crash that
// libFuzzer records) and the unit test reports.
#include <cmath>
#include <stdexcept>
#include <string>
#include <string_view>

#include "vol/base/error.h"
#include "vol/data/csv_reader.h"
#include "vol/data/csv_writer.h"
#include "vol/data/filter.h"
#include "vol/data/normalize.h"
#include "vol/data/two_sphere.h"
#include "vol/mapping/mapping.h"

namespace vol::fuzz {

struct FuzzInvariantError : std::logic_error {
    using std::logic_error::logic_error;
};

inline void require(bool ok, const std::string& what) {
    if (!ok) throw FuzzInvariantError(what);
}

inline void checkColumn(const Column& c) {
    require(c.missing.size() == c.values.size(), c.name + ": missing flags and values differ in length");
    std::size_t present = 0;
    for (std::size_t i = 0; i < c.size(); ++i) {
        require(c.isMissing(i) == std::isnan(c.values[i]), c.name + ": missing flag and NaN disagree");
        if (c.isMissing(i)) continue;
        ++present;
        require(std::isfinite(c.values[i]), c.name + ": a value that is not finite");
        if (c.kind == ColumnKind::Nominal) {
            require(c.values[i] >= 0 && c.values[i] < static_cast<double>(c.categories.size()) &&
                        c.values[i] == std::floor(c.values[i]),
                    c.name + ": a category code out of range");
        } else if (c.kind == ColumnKind::Ordinal) {
            require(c.values[i] == std::floor(c.values[i]), c.name + ": an ordinal value that is not an integer");
        }
    }
    if (c.kind == ColumnKind::Nominal) {
        for (std::size_t k = 1; k < c.categories.size(); ++k)
            require(c.categories[k - 1] < c.categories[k], c.name + ": categories not sorted and unique");
        require(present > 0 || c.categories.empty(), c.name + ": categories without values");
    } else {
        require(c.categories.empty(), c.name + ": a numeric column with categories");
    }
}

/// parseCsv over arbitrary bytes; a table that parses must be well formed, normalize into [0,1],
/// and survive formatCsv -> parseCsv unchanged.
inline void csvOne(std::string_view text) {
    CsvOptions options;
    options.maxFieldBytes = 4096;  // small, so the field-length limit is exercised too
    // The first byte picks the delimiter, so both CSV and TSV paths are explored.
    if (!text.empty() && (static_cast<unsigned char>(text.front()) & 1)) options.delimiter = '\t';
    Table table;
    try {
        table = parseCsv(text, "fuzz.csv", options);
    } catch (const InputError&) {
        return;
    }
    for (const Column& c : table.columns()) {
        checkColumn(c);
        for (std::size_t r = 0; r < c.size(); ++r) (void)c.rawText(r);
    }
    const NormalizedTable norm(table);
    for (std::size_t c = 0; c < norm.columnCount(); ++c)
        for (std::size_t r = 0; r < norm.rows(); ++r) {
            const float v = norm.value(c, r);
            require(std::isnan(v) == table.column(c).isMissing(r) && (std::isnan(v) || (v >= 0.0f && v <= 1.0f)),
                    "a normalized value outside [0,1]");
        }
    Table again;
    const std::string csv = formatCsv(table);
    try {
        again = parseCsv(csv, "roundtrip.csv");
    } catch (const InputError& e) {
        throw FuzzInvariantError(std::string("formatCsv wrote CSV that parseCsv refuses: ") + e.what());
    }
    require(again.rows() == table.rows() && again.columnCount() == table.columnCount(), "round trip changed the shape");
    for (std::size_t c = 0; c < table.columnCount(); ++c) {
        const Column &a = table.column(c), &b = again.column(c);
        require(a.name == b.name, "round trip changed a column name");
        require(a.kind == b.kind, a.name + ": round trip changed the kind");
        require(a.missing == b.missing, a.name + ": round trip changed missing values");
        require(a.categories == b.categories, a.name + ": round trip changed the categories");
        for (std::size_t r = 0; r < a.size(); ++r)
            require(a.isMissing(r) || a.values[r] == b.values[r], a.name + ": round trip changed a value");
    }
}

/// parseMappingJson over arbitrary bytes against a small 2sphere table; a mapping that parses
/// must survive mappingToJson -> parseMappingJson unchanged.
inline void mappingOne(std::string_view text) {
    static const Table table = generateTwoSphere({.records = 16, .seed = 1});
    Mapping m = defaultMapping(*findGlyphType("hourglass"), table);
    try {
        m = parseMappingJson(text, "fuzz.json", table);
    } catch (const InputError&) {
        return;
    }
    const std::string json = mappingToJson(m, table);
    try {
        require(parseMappingJson(json, "roundtrip.json", table) == m, "mappingToJson -> parseMappingJson changed the mapping");
    } catch (const InputError& e) {
        throw FuzzInvariantError(std::string("mappingToJson wrote JSON that parseMappingJson refuses: ") + e.what());
    }
    (void)describeMapping(m, table);
}

/// The table the filter target parses against: a number column with a missing value, an ordinal, a
/// nominal column with a space in its name, a time column.
inline const Table& filterTable() {
    static const Table table = parseCsv(
        "price,doors,Make (brand),day\n"
        "3550,3,Alder,1998-06-12\n"
        "NA,5,Elkin,2001-01-30\n"
        "-1e300,4,,1970-01-01\n"
        "90750,5,Castell,NA\n"
        "0.5,3,Alder,2024-02-29\n",
        "filter.csv");
    return table;
}

/// RecordFilter::parse over arbitrary bytes: only InputError escapes, with a message that names the
/// flag and stays short; an expression that parses evaluates on every record as matches() says, and
/// `not (EXPR)` matches exactly the records where EXPR is false (three-valued logic: never both).
inline void filterOne(std::string_view text) {
    const Table& table = filterTable();
    RecordFilter f;
    try {
        f = RecordFilter::parse(text, table, "--where");
    } catch (const InputError& e) {
        const std::string_view m = e.what();
        require(m.substr(0, 8) == "--where ", "a filter error that does not start with the flag");
        require(m.size() < 1024, "a filter error longer than 1 KiB");
        return;
    }
    require(f.comparisons() >= 1 && f.comparisons() <= kMaxFilterComparisons, "a filter with no comparison or too many");
    const std::vector<std::uint8_t> keep = f.evaluate(table);
    require(keep.size() == table.rows(), "evaluate() returned the wrong number of records");
    for (std::size_t r = 0; r < table.rows(); ++r) require((keep[r] != 0) == f.matches(table, r), "evaluate() and matches() disagree");
    const std::string negated = "not (" + std::string(text) + ")";
    RecordFilter n;
    try {
        n = RecordFilter::parse(negated, table, "--where");
    } catch (const InputError&) {
        return;  // one level deeper or longer than the limits allow
    }
    const std::vector<std::uint8_t> other = n.evaluate(table);
    for (std::size_t r = 0; r < table.rows(); ++r) require(!(keep[r] && other[r]), "a record matches both EXPR and not (EXPR)");
}

}  // namespace vol::fuzz
