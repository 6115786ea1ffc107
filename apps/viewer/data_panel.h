#pragma once
// The "Data source" panel (DESIGN 11: the viewer opens other data): a path field with the listing of
// its directory, the tables of an SQLite file or a PostgreSQL database, a query field, Open and Reload;
// and the source being read off the GUI thread. Errors stay in the panel; a failed open changes nothing.
#include <chrono>
#include <future>
#include <optional>
#include <string>
#include <vector>

#include "widgets.h"
#include "vol/data/source.h"
#include "vol/data/table.h"

namespace vol::viewer {

class DataPanel {
public:
    /// Draws the panel for the table shown (read from `current`; `records`: the records setting); returns
    /// the source to open when Open or Reload was pressed.
    std::optional<SourceSpec> draw(const Table& shown, const SourceSpec& current, std::size_t records, WidgetMap& widgets);

    /// Whether the source may be read (not a directory, FIFO or device: they would block); else error()
    /// says why.
    bool readable(const SourceSpec& spec);
    /// Reads the source on a thread of its own (the reader touches nothing of the viewer's).
    void beginRead(const SourceSpec& spec);
    bool reading() const { return reading_.valid(); }
    /// The table read, once it is (with what it was read from); a failed read: nothing, its error said.
    std::optional<Table> finishRead();
    const SourceSpec& readSpec() const { return readingSpec_; }

    const std::string& error() const { return error_; }
    const std::string& message() const { return message_; }
    void setError(std::string e) { error_ = std::move(e); }
    void setMessage(std::string m) { message_ = std::move(m); }

private:
    void listDirectory();
    void drawDatabase(WidgetMap& widgets);
    void drawOutcome();

    std::string path_, table_, query_, error_, message_;
    std::string listedFor_;             // the path entries_ lists
    std::vector<std::string> entries_;  // the directory's folders (with a trailing /) and data files
    std::vector<std::string> tables_;   // the tables of the typed database
    std::string probedFor_;             // the path sqlite_ and tables_ were worked out for
    bool listed_ = false;               // entries_ holds the listing for listedFor_
    bool sqlite_ = false;
    // A source read off the GUI thread: the read, what it reads, since when.
    std::future<Table> reading_;
    SourceSpec readingSpec_;
    std::chrono::steady_clock::time_point readingSince_;
};

/// Whether a source's data names the PostgreSQL reader or the 2sphere generator.
bool isPostgres(const std::string& data);
bool isGenerator(const std::string& data);

}  // namespace vol::viewer
