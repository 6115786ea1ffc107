// `volumetrics pick`: the record drawn at a pixel, or where a record is seen.
#include "pick.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>

#include "vol/audio/openal_output.h"
#include "vol/audio/wav.h"
#include "vol/base/error.h"
#include "vol/base/output_path.h"
#include "vol/base/standard_streams.h"
#include "vol/base/text.h"
#include "vol/scene/cluster/clusters.h"
#include "vol/scene/frame/glyph_resources.h"
#include "vol/scene/picking.h"

namespace vol::cli {

namespace {

// `pick --at` on a cluster glyph: the group it stands for.
// --sound FILE.wav: the voice rendered through OpenAL Soft's loopback device, as the viewer would play it.
void writeTone(const std::string& path, const audio::Voice& voice, const audio::SoundSettings& settings) {
    std::vector<std::int16_t> samples;
    try {
        samples = audio::renderVoices(std::span(&voice, 1), settings, 44100);
    } catch (const std::runtime_error& e) {
        throw InputError(fmt::format("--sound {}: {}", shownText(path, 256), e.what()));
    }
    audio::writeWav(path, {.channels = 2, .sampleRate = 44100, .samples = std::move(samples)});
}

void printCluster(std::string& out, const ClusterGroup& group, const BuiltScene& b, std::string_view material, bool json,
                  const std::optional<audio::Voice>& voice, const std::string& soundFile, const std::string& timbre) {
    const GroupSummary s = summarizeGroup(group, b.scene, b.table);
    if (!json) {
        out += fmt::format("{} ({} of the {} glyph; {})\n", describeGroup(s).front(), material, b.scene.type->name(), b.scene.clusters->method);
        const std::vector<std::string> lines = describeGroup(s);
        for (std::size_t i = 1; i < lines.size(); ++i) out += fmt::format("{}\n", lines[i]);
        if (voice) out += fmt::format("  tone: {:.1f} Hz (its records' mean sound value), gain {:.2f} ({} records)\n", voice->hz, voice->gain, s.count);
        return;
    }
    nlohmann::ordered_json j;
    j["hit"] = true;
    j["cluster"] = s.label;
    j["method"] = b.scene.clusters->method;
    j["count"] = s.count;
    j["material"] = std::string(material);
    nlohmann::ordered_json columns = nlohmann::ordered_json::object();
    for (const ColumnSummary& c : s.columns) {
        nlohmann::ordered_json e;
        if (c.values == 0) e["values"] = 0;
        else if (c.kind == ColumnKind::Nominal) e = {{"mode", c.mode}, {"mode_count", c.modeCount}, {"categories", c.categories}};
        else e = {{"mean", c.mean}, {"min", c.min}, {"max", c.max}};
        e["missing"] = c.missing;
        columns[c.name] = e;
    }
    j["columns"] = columns;
    if (voice)
        j["sound"] = {{"file", soundFile}, {"hz", voice->hz}, {"gain", voice->gain}, {"timbre", timbre},
                      {"direction", {voice->direction.x, voice->direction.y, voice->direction.z}}};
    out += fmt::format("{}\n", j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace));
}

// A record's values as JSON, as the text output shows them: numbers as numbers, categories and dates
// as their text ("1971-01-01"), missing values null.
nlohmann::ordered_json recordValues(const Table& table, std::size_t record) {
    nlohmann::ordered_json values = nlohmann::ordered_json::object();
    for (const Column& c : table.columns()) {
        if (c.isMissing(record)) values[c.name] = nullptr;
        else if (c.kind == ColumnKind::Nominal || c.kind == ColumnKind::Time) values[c.name] = c.rawText(record);
        else values[c.name] = c.values[record];
    }
    return values;
}

// `pick --record N`: where record N is seen.
void pickRecord(std::string& out, const SceneOptions& options, std::size_t record, bool json, const std::string& sound, const std::string& exportPath) {
    if (!sound.empty()) throw InputError("--sound: goes with --at (the tone of the glyph at a pixel), not with --record");
    BuiltScene b = buildScene(options);
    refuseUnmappedScales(b, options);
    if (!exportPath.empty()) checkExportRecordsPath(exportPath);
    if (record >= b.table.rows())
        throw InputError(fmt::format("--record {}: no such record; {} has {} (0 to {})", record, b.table.source(), b.table.rows(),
                                     b.table.rows() - 1));
    exportRecords(b, exportPath, "pick");
    const auto glyph = b.glyphOf(record);
    std::optional<GlyphLocation> loc;
    openClusters(b.scene, b.camera, options.width, options.height);
    if (glyph) {
        GlyphResources resources(b.scene.prefs.resolution, b.scene.prefs.templateLevels);
        loc = locateGlyph(b.scene, b.camera, resources, *glyph, options.width, options.height);
    }
    // The cluster a record belongs to, when its glyph is one of a cluster's members.
    const ClusterGroup* cluster = nullptr;
    if (glyph && b.scene.clusters)
        for (const ClusterGroup& g : b.scene.clusters->groups)
            if (std::binary_search(g.members.begin(), g.members.end(), static_cast<std::uint32_t>(*glyph))) cluster = &g;
    // Why it cannot be seen, "" when it can (or is hidden behind another glyph).
    std::string reason;
    if (!glyph) reason = "not drawn: " + b.whyNotDrawn(record);
    else if (loc->behind) reason = "off-screen: behind the camera";
    else if (!loc->onScreen) reason = "off-screen: outside the image";
    else if (cluster && !(b.scene.glyphs[*glyph].opacity > 0.0f))
        reason = fmt::format("inside the glyph of {}, closed from this view (zoom into it)", cluster->label);
    else if (!loc->visible && !loc->covers) reason = "too small: its voxels cover no pixel centre";
    const bool hidden = loc && !loc->visible && loc->covers;
    const ClusterGroup* hiddenByCluster = hidden && loc->front && b.scene.clusters ? b.scene.clusters->groupOfShell(loc->front->glyph) : nullptr;
    const long hiddenBy = hidden && loc->front && !hiddenByCluster ? static_cast<long>(loc->front->record) : -1;  // -1: none
    if (json) {
        // one line, in the order and spacing the README shows
        const std::string px =
            loc && !loc->behind ? fmt::format("[{}, {}]", static_cast<long>(loc->px.x), static_cast<long>(loc->px.y)) : "null";
        const std::string depth = loc ? nlohmann::json(std::round(static_cast<double>(loc->depth) * 1e4) / 1e4).dump() : "null";
        const std::string why =
            reason.empty() ? "" : ", \"reason\": " + nlohmann::json(reason).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
        const std::string byCluster = hiddenByCluster ? ", \"hidden_by_cluster\": " + nlohmann::json(hiddenByCluster->label).dump() : "";
        const std::string values = recordValues(b.table, record).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
        out += fmt::format("{{\"record\": {}, \"px\": {}, \"depth\": {}, \"visible\": {}, \"hidden_by\": {}{}{}, \"values\": {}}}\n", record, px, depth,
                   loc && loc->visible, hiddenBy >= 0 ? std::to_string(hiddenBy) : "null", byCluster, why, values);
        return;
    }
    auto printValues = [&] {
        for (const Column& c : b.table.columns())
            out += fmt::format("  {} = {}\n", shownText(c.name, 200), c.isMissing(record) ? std::string("(missing)") : shownText(c.rawText(record), 200));
    };
    if (!glyph || loc->behind) {
        out += fmt::format("record {}: {}\n", record, reason);
        printValues();
        return;
    }
    const std::string where = fmt::format("pixel {},{} (depth {:.4f})", static_cast<long>(loc->px.x), static_cast<long>(loc->px.y), loc->depth);
    if (loc->visible) out += fmt::format("record {}: visible at {}\n", record, where);
    else if (hiddenBy >= 0) out += fmt::format("record {}: hidden at {} behind record {}\n", record, where, hiddenBy);
    else if (hiddenByCluster) out += fmt::format("record {}: hidden at {} behind the glyph of {}\n", record, where, shownText(hiddenByCluster->label, 200));
    else out += fmt::format("record {}: not visible at {}: {}\n", record, where, reason);
    printValues();
}

}  // namespace

void addPickOptions(CLI::App& cmd, PickOptions& o) {
    addSceneOptions(cmd, o.scene);
    CLI::Option* at =
        cmd.add_option("--at", o.at, "Pixel PX,PY (origin top left)")->delimiter(',')->expected(2)->check(numberIn(rules::kPixel));
    CLI::Option* record = cmd.add_option("--record", o.record,
                                         "Find record N (0-based row of the source) in the picture: its pixel, depth, and whether it "
                                         "is visible or hidden (then by which record); a record not drawn is said so, with why")
                              ->check(wholeNumber())
                              ->excludes(at);
    at->excludes(record);
    cmd.add_flag("--json", o.json, "Print JSON");
    CLI::Option* sound = cmd.add_option("--sound", o.sound,
                                        "Write the picked glyph's tone (its sound feature's pitch, heard from where it is drawn) to FILE.wav: "
                                        "stereo, 16-bit, 44100 Hz, mixed by OpenAL Soft's loopback device");
    cmd.add_option("--timbre", o.timbre, "Timbre of the tone written by --sound: " + audio::timbreNames())->capture_default_str()->needs(sound);
    addExportRecordsOption(cmd, o.exportPath);
}

void checkPickFlags(const CLI::App& cmd, const PickOptions& o) {
    refuseIgnoredSceneFlags(cmd, o.scene, SceneUse::Picture);
    if (!o.scene.label.empty()) throw InputError("--label: labels glyphs in a picture, and pick writes none; leave it out");
}

std::string runPick(const CLI::App& cmd, const PickOptions& o) {
    std::string out;
    if (flagGiven(cmd, "--record")) {
        pickRecord(out, o.scene, o.record, o.json, o.sound, o.exportPath);
        return out;
    }
    if (o.at.empty()) throw InputError("pick: give --at PX,PY (a pixel) or --record N (a record)");
    if (o.at[0] >= o.scene.width || o.at[1] >= o.scene.height)
        throw InputError(fmt::format("--at {},{}: outside the {}x{} image (--width, --height)", o.at[0], o.at[1], o.scene.width,
                                     o.scene.height));
    const auto timbre = audio::parseTimbre(o.timbre);
    if (!timbre) throw InputError(fmt::format("--timbre {}: unknown timbre; timbres: {}", o.timbre, audio::timbreNames()));
    if (!o.sound.empty()) {
        std::string ext = std::filesystem::path(o.sound).extension().string();
        for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        if (ext != ".wav") throw InputError(fmt::format("--sound {}: expected a file name ending in .wav", o.sound));
        checkOutputPath(o.sound, "--sound");
    }
    BuiltScene b = buildScene(o.scene);
    refuseUnmappedScales(b, o.scene);
    if (!o.exportPath.empty()) checkExportRecordsPath(o.exportPath);  // .csv: never the same file as --sound (.wav)
    exportRecords(b, o.exportPath, "pick");
    GlyphResources resources(b.scene.prefs.resolution, b.scene.prefs.templateLevels);
    openClusters(b.scene, b.camera, o.scene.width, o.scene.height);
    const float px = o.at[0] + 0.5f, py = o.at[1] + 0.5f;
    const auto hit = pick(b.scene, b.camera, resources, px, py, o.scene.width, o.scene.height);
    if (!hit) {
        if (o.json) out += fmt::format("{{\"hit\": false}}\n");
        else out += fmt::format("nothing at pixel {},{}\n", o.at[0], o.at[1]);
        if (!o.sound.empty()) note("pick: nothing at pixel {},{}; no sound written to {}\n", o.at[0], o.at[1], shownText(o.sound, 256));
        return out;
    }
    if (const ClusterGroup* group = b.scene.clusters ? b.scene.clusters->groupOfShell(hit->glyph) : nullptr) {
        // A cluster's tone: its records' mean pitch, as loud as it is large (audio/spatial.h, clusterVoice).
        std::optional<audio::Voice> voice;
        if (!o.sound.empty()) {
            const audio::SoundSettings settings{.timbre = *timbre};
            voice = audio::clusterVoice(b.scene, *group, b.camera, o.scene.width, o.scene.height, settings);
            writeTone(o.sound, *voice, settings);
            note("wrote {} ({}: {} records, {:.1f} Hz, gain {:.2f}, {})\n", shownText(o.sound, 256), shownText(group->label, 200),
                 group->members.size(), voice->hz, voice->gain, o.timbre);
        }
        printCluster(out, *group, b, b.scene.type->materials()[hit->material - 1], o.json, voice, o.sound, o.timbre);
        return out;
    }
    std::optional<audio::Voice> voice;
    if (!o.sound.empty()) {
        const audio::SoundSettings settings{.timbre = *timbre};
        voice = audio::glyphVoice(b.scene, hit->glyph, b.camera, o.scene.width, o.scene.height, settings);
        writeTone(o.sound, *voice, settings);
        note("wrote {} (record {}: {:.1f} Hz, {}, heard from ({:.2f}, {:.2f}, {:.2f}))\n", shownText(o.sound, 256), hit->record,
                   voice->hz, o.timbre, voice->direction.x, voice->direction.y, voice->direction.z);
    }
    const std::vector<std::string> mapping = describeMapping(b.mapping, b.table);
    if (o.json) {
        nlohmann::ordered_json j;
        j["hit"] = true;
        j["record"] = hit->record;
        j["material"] = std::string(b.scene.type->materials()[hit->material - 1]);
        if (voice)
            j["sound"] = {{"file", o.sound}, {"hz", voice->hz}, {"timbre", o.timbre},
                          {"direction", {voice->direction.x, voice->direction.y, voice->direction.z}}};
        j["values"] = recordValues(b.table, hit->record);
        j["mapping"] = mapping;
        // Text that is not UTF-8 cannot reach here (the sources refuse it); should it ever, it is replaced, not fatal.
        out += fmt::format("{}\n", j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace));
        return out;
    }
    out += fmt::format("record {} ({} of the {} glyph)\n", hit->record, b.scene.type->materials()[hit->material - 1], b.scene.type->name());
    for (const Column& c : b.table.columns())
        out += fmt::format("  {} = {}\n", shownText(c.name, 200),
                   c.isMissing(hit->record) ? std::string("(missing)") : shownText(c.rawText(hit->record), 200));
    out += fmt::format("mapping:\n");
    for (const std::string& line : mapping) out += fmt::format("  {}\n", line);
    return out;
}

}  // namespace vol::cli
