#include <fmt/format.h>
#include <fmt/ranges.h>

#include <memory>

#include "commands.h"
#include "vol/base/text.h"

namespace vol::cli {

namespace {

// Long names and categories (a 10 MB field is valid CSV) are shown cut to a few dozen bytes, at a
// UTF-8 character boundary and with control characters escaped, so that info prints a table and not megabytes.
constexpr std::size_t kShownBytes = 40;
std::string shorten(std::string_view s) { return shownText(s, kShownBytes); }

std::string describeRange(const Column& c) {
    auto r = c.range();
    if (!r) return "(all missing)";
    if (c.kind == ColumnKind::Nominal) return fmt::format("{} categories", c.categories.size());
    return fmt::format("[{:.6g}, {:.6g}]", r->first, r->second);
}

std::string describeCategories(const Column& c) {
    if (c.kind != ColumnKind::Nominal) return {};
    constexpr std::size_t kShown = 5;
    std::vector<std::string> first;
    for (std::size_t i = 0; i < std::min(kShown, c.categories.size()); ++i) first.push_back(shorten(c.categories[i]));
    std::string s = fmt::format("{}", fmt::join(first, ", "));
    if (c.categories.size() > kShown) s += fmt::format(", ... ({} more)", c.categories.size() - kShown);
    return s;
}

void printInfo(const Table& t) {
    fmt::print("source: {}\nrows: {}\ncolumns: {}\n", t.source(), t.rows(), t.columnCount());
    std::size_t w = 4;
    for (const Column& c : t.columns()) w = std::max(w, std::min(c.name.size(), kShownBytes));
    fmt::print("  {:<{}}  {:<12}  {:<26}  {:>8}  {}\n", "name", w, "kind", "range", "missing", "categories");
    for (const Column& c : t.columns())
        fmt::print("  {:<{}}  {:<12}  {:<26}  {:>8}  {}\n", shorten(c.name), w, kindName(c.kind), describeRange(c),
                   c.missingCount(), describeCategories(c));
}

}  // namespace

void addInfoCommand(CLI::App& app) {
    auto spec = std::make_shared<SourceSpec>();
    CLI::App* cmd = app.add_subcommand("info", "Print the rows and, per column, kind, range, missing count and categories");
    cmd->add_option("source", spec->data, "CSV or SQLite file, or 2sphere (default)")
        ->check(nonEmpty("a CSV or SQLite file, a postgresql:// URI or 2sphere"));
    addSourceOptions(*cmd, *spec);
    cmd->callback([spec] { printInfo(loadSource(*spec)); });
}

}  // namespace vol::cli
