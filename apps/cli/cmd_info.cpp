#include <fmt/format.h>
#include <fmt/ranges.h>

#include <memory>

#include "commands.h"

namespace vol::cli {

namespace {

std::string describeRange(const Column& c) {
    auto r = c.range();
    if (!r) return "(all missing)";
    if (c.kind == ColumnKind::Nominal) return fmt::format("{} categories", c.categories.size());
    return fmt::format("[{:.6g}, {:.6g}]", r->first, r->second);
}

std::string describeCategories(const Column& c) {
    if (c.kind != ColumnKind::Nominal) return {};
    constexpr std::size_t kShown = 5;
    std::vector<std::string> first(c.categories.begin(),
                                   c.categories.begin() + static_cast<long>(std::min(kShown, c.categories.size())));
    std::string s = fmt::format("{}", fmt::join(first, ", "));
    if (c.categories.size() > kShown) s += fmt::format(", ... ({} more)", c.categories.size() - kShown);
    return s;
}

void printInfo(const Table& t) {
    fmt::print("source: {}\nrows: {}\ncolumns: {}\n", t.source(), t.rows(), t.columnCount());
    std::size_t w = 4;
    for (const Column& c : t.columns()) w = std::max(w, c.name.size());
    fmt::print("  {:<{}}  {:<12}  {:<26}  {:>8}  {}\n", "name", w, "kind", "range", "missing", "categories");
    for (const Column& c : t.columns())
        fmt::print("  {:<{}}  {:<12}  {:<26}  {:>8}  {}\n", c.name, w, kindName(c.kind), describeRange(c),
                   c.missingCount(), describeCategories(c));
}

}  // namespace

void addInfoCommand(CLI::App& app) {
    auto spec = std::make_shared<SourceSpec>();
    CLI::App* cmd = app.add_subcommand("info", "Print the rows and, per column, kind, range, missing count and categories");
    cmd->add_option("source", spec->data, "CSV or SQLite file, or 2sphere (default)");
    addSourceOptions(*cmd, *spec);
    cmd->callback([spec] { printInfo(openSource(*spec)); });
}

}  // namespace vol::cli
