// writeCsv then readCsv gives back the same raw texts, kinds and missing values.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "data/table_expect.h"
#include "support/temp_dir.h"
#include "vol/base/error.h"
#include "vol/data/column_builder.h"
#include "vol/data/csv_reader.h"
#include "vol/data/csv_writer.h"
#include "vol/data/two_sphere.h"

using vol::Table;

namespace {

std::string slurp(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

void expectSameRawTexts(const Table& a, const Table& b) {
    ASSERT_EQ(a.rows(), b.rows());
    ASSERT_EQ(a.columnNames(), b.columnNames());
    for (std::size_t c = 0; c < a.columnCount(); ++c) {
        EXPECT_EQ(a.column(c).kind, b.column(c).kind) << a.column(c).name;
        EXPECT_EQ(a.column(c).missing, b.column(c).missing) << a.column(c).name;
        for (std::size_t r = 0; r < a.rows(); ++r)
            EXPECT_EQ(a.column(c).rawText(r), b.column(c).rawText(r)) << a.column(c).name << " row " << r;
    }
}

}  // namespace

TEST(CsvWriter, RoundTripKeepsRawTexts) {
    const std::string text =
        "id,\"name, full\",\"q\"\"uote\",value,small,mixed\n"
        "1,\"a,b\",\"say \"\"hi\"\"\",0.1,1e-7,7\n"
        "2,\"two\nlines\",plain,,-3.25,x\n"
        "3,\"cr\r\nlf\",NA,123456789.125,2.5e-300,\n"
        "4,,\"\"\"\",-0,0.30000000000000004,8\n";
    const Table original = vol::parseCsv(text, "in.csv");
    vol::test::TempDir dir;
    const auto path = dir.file("out.csv");
    vol::writeCsv(path, original);
    const Table back = vol::readCsv(path);
    expectSameRawTexts(original, back);
    // numbers are written in shortest round-trip form, so the values come back bit for bit
    vol::test::expectSameTable(original, back);
}

TEST(CsvWriter, RoundTripTwoSphere) {
    const Table original = vol::generateTwoSphere({.records = 500, .seed = 3});
    vol::test::TempDir dir;
    const auto path = dir.file("2sphere.csv");
    vol::writeCsv(path, original);
    vol::test::expectSameTable(original, vol::readCsv(path));
}

TEST(CsvWriter, TsvFileIsWrittenTabSeparatedAndReadsBack) {
    const Table original = vol::parseCsv("a,b\n1,\"x\ty\"\n2,z\n", "in.csv");
    vol::test::TempDir dir;
    const auto path = dir.file("out.tsv");
    vol::writeCsv(path, original);
    std::ifstream in(path, std::ios::binary);
    std::string header;
    std::getline(in, header);
    EXPECT_EQ(header, "a\tb");
    vol::test::expectSameTable(original, vol::readCsv(path));
}

TEST(CsvWriter, MissingIsAnEmptyFieldAndQuotesOnlyWhenNeeded) {
    const Table t = vol::parseCsv("a,b\n1,x y\nNA,\"p,q\"\n", "in.csv");
    vol::test::TempDir dir;
    const auto path = dir.file("o.csv");
    vol::writeCsv(path, t);
    EXPECT_EQ(slurp(path), "a,b\n1,x y\n,\"p,q\"\n");
}

// Every character that ends a field or a record outside quotes is quoted: a comma, a quote, a tab,
// a line feed and a carriage return (alone, as an old Mac line end), and the text reads back the same.
TEST(CsvWriter, EachSeparatorInAFieldIsQuotedAndReadsBack) {
    for (const std::string& field : {std::string("a,b"), std::string("a\"b"), std::string("a\nb"), std::string("a\rb"), std::string("a\tb"),
                                     std::string("a\r\nb")}) {
        SCOPED_TRACE(field);
        vol::ColumnBuilder name("name");
        name.addText(field, true);
        name.addText("plain", true);
        const Table t("in.csv", {std::move(name).finish()});
        const std::string csv = vol::formatCsv(t);
        EXPECT_EQ(csv.substr(0, 6), "name\n\"") << csv;  // the field opens with a quote
        const Table back = vol::parseCsv(csv, "back.csv");
        ASSERT_EQ(back.rows(), 2u) << csv;
        EXPECT_EQ(back.column(0).rawText(0), field);
    }
}

TEST(CsvWriter, WriteIntoMissingDirectoryFails) {
    vol::test::TempDir dir;
    const auto path = dir.path() / "no" / "such" / "dir" / "o.csv";
    const Table t = vol::parseCsv("a\n1\n", "in.csv");
    EXPECT_THROW(vol::writeCsv(path, t), vol::InputError);
    EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(CsvWriter, OverwriteLeavesNoTemporary) {
    vol::test::TempDir dir;
    const auto path = dir.file("o.csv");
    vol::writeCsv(path, vol::parseCsv("a\n1\n", "in.csv"));
    vol::writeCsv(path, vol::parseCsv("a\n2\n", "in.csv"));
    EXPECT_EQ(slurp(path), "a\n2\n");
    std::size_t files = 0;
    for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir.path())) ++files;
    EXPECT_EQ(files, 1u);
}
