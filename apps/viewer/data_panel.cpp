// The viewer's "Data source" panel (DESIGN 11: the viewer opens other data), and how the viewer takes
// the table it opens.
#include "data_panel.h"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <filesystem>
#include <system_error>

#include "app.h"
#include "vol/base/error.h"
#include "vol/base/text.h"
#include "vol/data/sqlite_source.h"

namespace vol::viewer {

namespace {

namespace fs = std::filesystem;

// The names of a database's tables and views, read with the source's own reader; empty when there are none
// or the database cannot be read (the error shows when it is opened).
std::vector<std::string> tablesOf(const std::string& data) {
    SourceSpec spec{.data = data};
    spec.query = isPostgres(data) ? "SELECT table_schema || '.' || table_name AS name FROM information_schema.tables "
                                    "WHERE table_schema NOT IN ('pg_catalog', 'information_schema') ORDER BY 1"
                                  : "SELECT name FROM sqlite_master WHERE type IN ('table', 'view') AND name NOT LIKE 'sqlite_%' ORDER BY name";
    try {
        const Table t = openSource(spec);
        std::vector<std::string> out;
        const Column& c = t.column(0);
        for (std::size_t r = 0; r < t.rows() && out.size() < 500; ++r) out.push_back(c.rawText(r));
        return out;
    } catch (const std::exception&) {
        return {};
    }
}

constexpr std::size_t kMaxListed = 400;

}  // namespace

bool isPostgres(const std::string& data) { return data.starts_with("postgresql://") || data.starts_with("postgres://"); }
bool isGenerator(const std::string& data) { return data.empty() || data == "2sphere"; }

// ---- the panel ----

bool DataPanel::readable(const SourceSpec& spec) {
    // What is not a regular file (a FIFO, a device) would block its reader, and the viewer's exit with it.
    if (!isGenerator(spec.data) && !isPostgres(spec.data)) {
        std::error_code ec;
        const fs::file_status st = fs::status(spec.data, ec);
        if (!ec && fs::exists(st) && !fs::is_regular_file(st)) {
            error_ = fmt::format("{}: {}; the viewer opens regular files (the command line reads pipes)", shownText(spec.data, 256),
                                 fs::is_directory(st) ? "a directory" : "not a regular file");
            return false;
        }
    }
    return true;
}

void DataPanel::beginRead(const SourceSpec& spec) {
    readingSpec_ = spec;
    readingSince_ = std::chrono::steady_clock::now();
    // The reader touches nothing of the viewer's: the spec is its own copy, the table its result.
    reading_ = std::async(std::launch::async, [spec] { return openSource(spec); });
}

std::optional<Table> DataPanel::finishRead() {
    if (!reading() || reading_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return std::nullopt;
    try {
        return reading_.get();
    } catch (const std::exception& e) {
        error_ = e.what();
        return std::nullopt;
    }
}

// The typed path's directory (or the path itself when it is one): its folders and the files the
// readers take, sorted, at most kMaxListed.
void DataPanel::listDirectory() {
    if (listed_ && listedFor_ == path_) return;
    listed_ = true;
    listedFor_ = path_;
    entries_.clear();
    std::error_code ec;
    fs::path dir = path_.empty() ? fs::path(".") : fs::path(path_);
    if (!fs::is_directory(dir, ec)) dir = dir.parent_path().empty() ? fs::path(".") : dir.parent_path();
    std::vector<std::string> folders, files;
    std::size_t seen = 0;
    for (fs::directory_iterator it(dir, fs::directory_options::skip_permission_denied, ec), end; !ec && it != end; it.increment(ec)) {
        if (folders.size() + files.size() >= kMaxListed || ++seen > 20 * kMaxListed) break;  // a huge directory: its first entries
        const std::string name = it->path().filename().string();
        if (name.starts_with(".")) continue;
        std::error_code e2;
        if (it->is_directory(e2)) {
            folders.push_back((dir / name).string() + "/");
            continue;
        }
        std::string ext = it->path().extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        if (ext == ".csv" || ext == ".tsv" || ext == ".txt" || ext == ".sqlite" || ext == ".sqlite3" || ext == ".db") files.push_back((dir / name).string());
    }
    std::sort(folders.begin(), folders.end());
    std::sort(files.begin(), files.end());
    entries_ = std::move(folders);
    entries_.insert(entries_.end(), files.begin(), files.end());
}

std::optional<SourceSpec> DataPanel::draw(const Table& shown, const SourceSpec& current, std::size_t records, WidgetMap& widgets) {
    ImGui::TextWrapped("now: %s (%zu records, %zu dimensions)", shown.source().c_str(), shown.rows(), shown.columnCount());
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x);
    ImGui::InputTextWithHint("##path", "a CSV or SQLite file, postgresql://USER@HOST:PORT/DB, or 2sphere", &path_);
    widgets.remember("field:data-path");
    // What the path is, worked out when it changes (never by opening what is not a regular file).
    if (probedFor_ != path_) {
        probedFor_ = path_;
        std::error_code ec;
        sqlite_ = !path_.empty() && fs::is_regular_file(path_, ec) && looksLikeSqlite(path_);
        tables_ = sqlite_ ? tablesOf(path_) : std::vector<std::string>();
    }
    const bool database = isPostgres(path_) || sqlite_;
    if (!isPostgres(path_) && !isGenerator(path_)) {
        listDirectory();
        if (ImGui::BeginListBox("##files", ImVec2(-1, 5 * ImGui::GetTextLineHeightWithSpacing()))) {
            for (const std::string& e : entries_) {
                if (ImGui::Selectable(e.c_str(), e == path_)) path_ = e;
                widgets.remember("file:" + fs::path(e.ends_with("/") ? e.substr(0, e.size() - 1) : e).filename().string());
            }
            ImGui::EndListBox();
        }
    }
    if (database) drawDatabase(widgets);
    std::optional<SourceSpec> open;
    ImGui::BeginDisabled(reading());  // one read at a time
    if (ImGui::Button("Open")) {
        SourceSpec spec{.data = path_ == "2sphere" ? "" : path_};
        if (spec.data == current.data) spec.kinds = current.kinds;  // --kind names this source's columns
        if (database) spec.table = table_, spec.query = query_;
        if (isGenerator(spec.data)) spec.records = std::max<std::size_t>(records, 1000);
        open = spec;
    }
    widgets.remember("button:open-data");
    ImGui::SameLine();
    if (ImGui::Button("Reload")) open = current;
    widgets.remember("button:reload-data");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("read the current source again (a file that changed)");
    ImGui::EndDisabled();
    drawOutcome();
    return open;
}

void DataPanel::drawDatabase(WidgetMap& widgets) {
    if (isPostgres(path_)) {
        if (ImGui::SmallButton("list tables")) tables_ = tablesOf(path_);
        widgets.remember("button:list-tables");
        ImGui::SameLine();
    }
    ImGui::TextDisabled("a table, or a query");
    ImGui::SetNextItemWidth(160.0f);
    if (ImGui::BeginCombo("##table", table_.empty() ? "(table)" : table_.c_str())) {
        for (const std::string& t : tables_) {
            if (ImGui::Selectable(t.c_str(), t == table_)) table_ = t, query_.clear();
            widgets.remember("table:" + t);
        }
        ImGui::EndCombo();
    }
    widgets.remember("field:data-table");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x);
    if (ImGui::InputText("##query", &query_) && !query_.empty()) table_.clear();
    widgets.remember("field:data-query");
}

void DataPanel::drawOutcome() {
    if (!reading() && error_.empty() && message_.empty()) return;
    ImGui::PushTextWrapPos(0.0f);
    if (reading())
        ImGui::TextColored(ImVec4(1.0f, 0.85f, 0.4f, 1.0f), "reading %s ... %.1f s",
                           isGenerator(readingSpec_.data) ? "2sphere" : shownText(readingSpec_.data, 256).c_str(),
                           std::chrono::duration<double>(std::chrono::steady_clock::now() - readingSince_).count());
    else if (!error_.empty()) ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.35f, 1.0f), "%s", error_.c_str());
    else ImGui::TextDisabled("%s", message_.c_str());
    ImGui::PopTextWrapPos();
}

// ---- the viewer opens another source ----

bool App::openData(const SourceSpec& spec) {
    if (!data_.readable(spec)) return false;
    Table next;
    try {
        next = openSource(spec);
    } catch (const std::exception& e) {
        data_.setError(e.what());
        return false;
    }
    return adoptTable(spec, std::move(next));
}

void App::beginOpen(const SourceSpec& spec) {
    if (readingData()) return;
    if (!async_) {
        openData(spec);
        return;
    }
    if (data_.readable(spec)) data_.beginRead(spec);
}

void App::finishOpen() {
    if (std::optional<Table> next = data_.finishRead()) adoptTable(data_.readSpec(), std::move(*next));
}

bool App::adoptTable(const SourceSpec& spec, Table next) {
    data_.setError("");
    std::vector<std::string> notes;
    // The mapping on the new table: a feature keeps its dimension where the new table has one of that
    // name, and its constant; the others take the new table's default mapping.
    const Mapping& edited = history_.edited().mapping;
    const GlyphType& type = edited.type();
    Mapping mapping = defaultMapping(type, next);
    std::vector<std::string> lost;
    for (const FeatureSpec& f : type.features()) {
        const Binding& b = edited.binding(f.feature);
        if (b.kind == Binding::Kind::Constant) mapping.bind(f.feature, b);
        if (b.kind != Binding::Kind::Dimension) continue;
        const std::string& name = table_.column(b.column).name;
        if (const auto column = next.find(name)) mapping.bind(f.feature, {.kind = Binding::Kind::Dimension, .column = *column});
        else lost.push_back(fmt::format("{} ({})", featureName(f.feature), name));
    }
    if (!lost.empty()) notes.push_back(fmt::format("the default mapping for {}, whose dimensions it lacks", fmt::join(lost, ", ")));
    // --where and --highlight, as text, on the new table when they still make sense there.
    filter_.reevaluateWhere(next, notes);
    options_.highlight = evaluateAgain(options_.highlightText, next, "the highlight", notes);
    const bool sameNames = next.columnNames() == table_.columnNames();
    if (!sameNames) options_.scales.clear();  // per column of the old table
    options_.source = spec;
    options_.table = std::move(next);
    applied_.records = isGenerator(spec.data) ? spec.records : 0;
    options_.limit = 0;
    sound_.hover(std::nullopt);
    loadTable();  // also resets the ranges, and --where and the search as evaluated above
    // The history names the old table's columns: it starts again here.
    typeMappings_.clear();
    Settings s = history_.edited();
    s.mapping = mapping;
    s.records = applied_.records;
    history_.restart(s);
    try {
        apply(history_.edited());
    } catch (const std::exception& e) {  // the table is read, but placing its glyphs failed (the memory budget)
        data_.setError(fmt::format("{}: read, but not drawn: {}", table_.source(), e.what()));
        return false;
    }
    std::string said = fmt::format("{}: {} records, {} dimensions", table_.source(), table_.rows(), table_.columnCount());
    for (const std::string& n : notes) said += "; " + n;
    data_.setMessage(said);
    return true;
}

}  // namespace vol::viewer
