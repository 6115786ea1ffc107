#pragma once
// A SQLite database written by a test: dir/d.sqlite made afresh from `sql` (statements separated by ';').
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <filesystem>
#include <string>

#include "support/process.h"

namespace vol::test {

inline constexpr const char* kTwoRowTable =
    "CREATE TABLE t (X REAL, Y REAL, Z REAL); INSERT INTO t VALUES (0.1, 0.2, 0.3), (0.7, 0.8, 0.9);";

inline std::string makeSqliteDb(const TempDir& dir, const char* sql = kTwoRowTable) {
    const std::string db = dir / "d.sqlite";
    std::filesystem::remove(db);
    sqlite3* h = nullptr;
    EXPECT_EQ(sqlite3_open(db.c_str(), &h), SQLITE_OK);
    EXPECT_EQ(sqlite3_exec(h, sql, nullptr, nullptr, nullptr), SQLITE_OK) << sqlite3_errmsg(h);
    sqlite3_close(h);
    return db;
}

}  // namespace vol::test
