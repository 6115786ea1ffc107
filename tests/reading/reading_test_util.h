#pragma once
// Small tables written by the tests themselves, for the reading-the-picture tests.
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include "vol/data/column_builder.h"
#include "vol/data/table.h"

namespace vol::test {

/// A column from texts, as a source would read them ("" and "NA" are missing).
inline Column textColumn(const std::string& name, std::initializer_list<const char*> texts) {
    ColumnBuilder b(name);
    for (const char* t : texts) b.addText(t);
    return std::move(b).finish();
}

/// A column from texts read as `kind`, as `--kind NAME=KIND` reads it.
inline Column textColumnOf(ColumnKind kind, const std::string& name, std::initializer_list<const char*> texts) {
    const KindOverride forced{name, kind, "--kind " + name + "=" + std::string(kindName(kind))};
    ColumnBuilder b(name, {.forced = &forced});
    for (const char* t : texts) b.addText(t);
    return std::move(b).finish();
}

inline Column numberColumn(const std::string& name, const std::vector<double>& values) {
    ColumnBuilder b(name);
    for (double v : values) b.addNumber(v);
    return std::move(b).finish();
}

/// Ten made-up car listings, two with a value missing.
inline Table carTable() {
    return Table("cars.csv", {textColumn("Power (kW)", {"46", "95", "230", "120", "88", "150", "71", "", "64", "180"}),
                              textColumn("Consumption", {"5.6", "7.1", "14.2", "8.8", "6.9", "10.4", "6.1", "7.7", "", "12.9"}),
                              textColumn("Weight", {"919", "1210", "2550", "1500", "1190", "1700", "1010", "1300", "1100", "1900"}),
                              textColumn("Make", {"Alder", "Elkin", "Castell", "Alder", "Dunmore", "Elkin", "Alder", "Castell", "Elkin", "Dunmore"}),
                              textColumn("Price", {"3550", "9000", "90750", "18000", "8000", "30000", "5200", "11000", "6100", "45000"}),
                              // ten rows are too few for three levels to be inferred ordinal (column_builder.h): declared
                              textColumnOf(ColumnKind::Ordinal, "Doors", {"3", "5", "5", "4", "5", "3", "5", "5", "4", "5"})});
}

}  // namespace vol::test
