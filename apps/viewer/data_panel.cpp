// The viewer's "Data source" panel (DESIGN 11: the viewer opens other data): a path field with the
// listing of its directory, the tables of an SQLite file or a PostgreSQL database, a query field, Open
// and Reload. Errors stay in the panel; a failed open changes nothing.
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
#include "vol/data/filter.h"
#include "vol/data/sqlite_source.h"

namespace vol::viewer {

namespace {

namespace fs = std::filesystem;

bool isPostgres(const std::string& data) { return data.starts_with("postgresql://") || data.starts_with("postgres://"); }
bool isGenerator(const std::string& data) { return data.empty() || data == "2sphere"; }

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

bool App::readable(const SourceSpec& spec) {
    // What is not a regular file (a FIFO, a device) would block its reader, and the viewer's exit with it.
    if (!isGenerator(spec.data) && !isPostgres(spec.data)) {
        std::error_code ec;
        const fs::file_status st = fs::status(spec.data, ec);
        if (!ec && fs::exists(st) && !fs::is_regular_file(st)) {
            dataError_ = fmt::format("{}: {}; the viewer opens regular files (the command line reads pipes)", shownText(spec.data, 256),
                                     fs::is_directory(st) ? "a directory" : "not a regular file");
            return false;
        }
    }
    return true;
}

bool App::openData(const SourceSpec& spec) {
    if (!readable(spec)) return false;
    Table next;
    try {
        next = openSource(spec);
    } catch (const std::exception& e) {
        dataError_ = e.what();
        return false;
    }
    return adoptTable(spec, std::move(next));
}

void App::beginOpen(const SourceSpec& spec) {
    if (readingData()) return;
    if (!asyncData_) {
        openData(spec);
        return;
    }
    if (!readable(spec)) return;
    readingSpec_ = spec;
    readingSince_ = std::chrono::steady_clock::now();
    // The reader touches nothing of the viewer's: the spec is its own copy, the table its result.
    reading_ = std::async(std::launch::async, [spec] { return openSource(spec); });
}

void App::finishOpen() {
    if (!readingData() || reading_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return;
    Table next;
    try {
        next = reading_.get();
    } catch (const std::exception& e) {
        dataError_ = e.what();
        return;
    }
    adoptTable(readingSpec_, std::move(next));
}

bool App::adoptTable(const SourceSpec& spec, Table next) {
    dataError_.clear();
    std::vector<std::string> notes;
    // The mapping on the new table: a feature keeps its dimension where the new table has one of that
    // name, and its constant; the others take the new table's default mapping.
    const GlyphType& type = edit_.mapping.type();
    Mapping mapping = defaultMapping(type, next);
    std::vector<std::string> lost;
    for (const FeatureSpec& f : type.features()) {
        const Binding& b = edit_.mapping.binding(f.feature);
        if (b.kind == Binding::Kind::Constant) mapping.bind(f.feature, b);
        if (b.kind != Binding::Kind::Dimension) continue;
        const std::string& name = table_.column(b.column).name;
        if (const auto column = next.find(name)) mapping.bind(f.feature, {.kind = Binding::Kind::Dimension, .column = *column});
        else lost.push_back(fmt::format("{} ({})", featureName(f.feature), name));
    }
    if (!lost.empty()) notes.push_back(fmt::format("the default mapping for {}, whose dimensions it lacks", fmt::join(lost, ", ")));
    // --where and --highlight, as text, on the new table when they still make sense there.
    auto again = [&](std::string& text, const char* what) -> std::vector<std::uint8_t> {
        if (text.empty()) return {};
        try {
            return RecordFilter::parse(text, next, what).evaluate(next);
        } catch (const InputError&) {
            notes.push_back(fmt::format("{} dropped ({})", what, text));
            text.clear();
            return {};
        }
    };
    whereKeep_ = again(whereText_, "--where");
    options_.highlight = again(options_.highlightText, "the highlight");
    const bool sameNames = next.columnNames() == table_.columnNames();
    if (!sameNames) options_.scales.clear();  // per column of the old table
    options_.source = spec;
    options_.table = std::move(next);
    recordsPref_ = isGenerator(spec.data) ? spec.records : 0;
    options_.limit = 0;
    hovered_.reset();
    loadTable();  // also resets the ranges, and --where and the search as evaluated above
    // The history names the old table's columns: it starts again here.
    undo_.clear(), redo_.clear(), typeMappings_.clear();
    Settings s = edit_;
    s.mapping = mapping;
    s.records = recordsPref_;
    edit_ = committed_ = s;
    try {
        apply(edit_);
    } catch (const std::exception& e) {  // the table is read, but placing its glyphs failed (the memory budget)
        dataError_ = fmt::format("{}: read, but not drawn: {}", table_.source(), e.what());
        return false;
    }
    dataMessage_ = fmt::format("{}: {} records, {} dimensions", table_.source(), table_.rows(), table_.columnCount());
    for (const std::string& n : notes) dataMessage_ += "; " + n;
    return true;
}

// The typed path's directory (or the path itself when it is one): its folders and the files the
// readers take, sorted, at most kMaxListed.
void App::listDirectory() {
    if (listed_ && listedFor_ == dataPath_) return;
    listed_ = true;
    listedFor_ = dataPath_;
    dataEntries_.clear();
    std::error_code ec;
    fs::path dir = dataPath_.empty() ? fs::path(".") : fs::path(dataPath_);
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
    dataEntries_ = std::move(folders);
    dataEntries_.insert(dataEntries_.end(), files.begin(), files.end());
}

void App::drawDataPanel() {
    ImGui::TextWrapped("now: %s (%zu records, %zu dimensions)", table_.source().c_str(), table_.rows(), table_.columnCount());
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x);
    ImGui::InputTextWithHint("##path", "a CSV or SQLite file, postgresql://USER@HOST:PORT/DB, or 2sphere", &dataPath_);
    remember("field:data-path");
    // What the path is, worked out when it changes (never by opening what is not a regular file).
    if (probedFor_ != dataPath_) {
        probedFor_ = dataPath_;
        std::error_code ec;
        sqlitePath_ = !dataPath_.empty() && fs::is_regular_file(dataPath_, ec) && looksLikeSqlite(dataPath_);
        dataTables_ = sqlitePath_ ? tablesOf(dataPath_) : std::vector<std::string>();
    }
    const bool database = isPostgres(dataPath_) || sqlitePath_;
    if (!isPostgres(dataPath_) && !isGenerator(dataPath_)) {
        listDirectory();
        if (ImGui::BeginListBox("##files", ImVec2(-1, 5 * ImGui::GetTextLineHeightWithSpacing()))) {
            for (const std::string& e : dataEntries_) {
                if (ImGui::Selectable(e.c_str(), e == dataPath_)) dataPath_ = e;
                remember("file:" + fs::path(e.ends_with("/") ? e.substr(0, e.size() - 1) : e).filename().string());
            }
            ImGui::EndListBox();
        }
    }
    if (database) {
        if (isPostgres(dataPath_)) {
            if (ImGui::SmallButton("list tables")) dataTables_ = tablesOf(dataPath_);
            remember("button:list-tables");
            ImGui::SameLine();
        }
        ImGui::TextDisabled("a table, or a query");
        ImGui::SetNextItemWidth(160.0f);
        if (ImGui::BeginCombo("##table", dataTable_.empty() ? "(table)" : dataTable_.c_str())) {
            for (const std::string& t : dataTables_) {
                if (ImGui::Selectable(t.c_str(), t == dataTable_)) dataTable_ = t, dataQuery_.clear();
                remember("table:" + t);
            }
            ImGui::EndCombo();
        }
        remember("field:data-table");
        ImGui::SameLine();
        ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x);
        if (ImGui::InputText("##query", &dataQuery_) && !dataQuery_.empty()) dataTable_.clear();
        remember("field:data-query");
    }
    ImGui::BeginDisabled(readingData());  // one read at a time
    if (ImGui::Button("Open")) {
        SourceSpec spec{.data = dataPath_ == "2sphere" ? "" : dataPath_};
        if (spec.data == options_.source.data) spec.kinds = options_.source.kinds;  // --kind names this source's columns
        if (database) spec.table = dataTable_, spec.query = dataQuery_;
        if (isGenerator(spec.data)) spec.records = std::max<std::size_t>(recordsPref_, 1000);
        beginOpen(spec);
    }
    remember("button:open-data");
    ImGui::SameLine();
    if (ImGui::Button("Reload")) beginOpen(options_.source);
    remember("button:reload-data");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("read the current source again (a file that changed)");
    ImGui::EndDisabled();
    if (readingData()) {
        ImGui::PushTextWrapPos(0.0f);
        ImGui::TextColored(ImVec4(1.0f, 0.85f, 0.4f, 1.0f), "reading %s ... %.1f s", isGenerator(readingSpec_.data) ? "2sphere" : shownText(readingSpec_.data, 256).c_str(),
                           std::chrono::duration<double>(std::chrono::steady_clock::now() - readingSince_).count());
        ImGui::PopTextWrapPos();
    } else if (!dataError_.empty()) {
        ImGui::PushTextWrapPos(0.0f);
        ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.35f, 1.0f), "%s", dataError_.c_str());
        ImGui::PopTextWrapPos();
    } else if (!dataMessage_.empty()) {
        ImGui::PushTextWrapPos(0.0f);
        ImGui::TextDisabled("%s", dataMessage_.c_str());
        ImGui::PopTextWrapPos();
    }
}

}  // namespace vol::viewer
