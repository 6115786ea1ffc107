// Finding records through the built executable (DESIGN 11): --where counted in `render --describe`,
// --highlight visible in the PNG, `pick --record` agreeing with `pick --at`, and a record hidden
// behind another reported with the one in front. On tables the tests write themselves.
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "support/process.h"
#include "vol/base/image.h"
#include "vol/io/png.h"

namespace vol {
namespace {

using test::CliResult;
using test::runCli;
using test::TempDir;

// Ten car listings; record 7 misses its power.
const char* kCars =
    "Power (kW),Consumption,Weight,Make,Price\n"
    "46,5.6,919,Alder,3550\n"
    "95,7.1,1210,Elkin,9000\n"
    "230,14.2,2550,Castell,90750\n"
    "120,8.8,1500,Alder,18000\n"
    "88,6.9,1190,Dunmore,8000\n"
    "150,10.4,1700,Elkin,30000\n"
    "71,6.1,1010,Alder,5200\n"
    ",7.7,1300,Castell,11000\n"
    "64,,1100,Elkin,6100\n"
    "180,12.9,1900,Dunmore,45000\n";

std::vector<std::string> carScene(const std::string& data) {
    return {"--data", data, "--glyph", "diamond", "--map", "x=Power (kW)", "--map", "y=Price", "--map", "z=Weight",
            "--map", "colour1=Weight", "--map", "shape=0.5", "--width", "320", "--height", "240"};  // shape fixed: the default
                                                                                                    // mapping would take Consumption
}

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

nlohmann::json jsonOf(const CliResult& r) {
    try {
        return nlohmann::json::parse(r.out);
    } catch (const std::exception& e) {
        ADD_FAILURE() << "not JSON: " << e.what() << "\n" << r.describe();
        return {};
    }
}

void expectInputError(const CliResult& r, const std::string& expected) { test::expectInputRefused(r, expected); }

TEST(FindRecords, WhereIsCountedInTheDescription) {
    TempDir dir("find-where");
    const std::string data = dir.file("cars.csv", kCars);
    const CliResult r = runCli(with(with({"render"}, carScene(data)),
                                    {"--where", "Make == 'Alder' or \"Power (kW)\" > 140", "-o", dir / "w.png", "--describe", dir / "w.json"}));
    ASSERT_EQ(r.exitCode, 0) << r.describe();
    const nlohmann::json d = nlohmann::json::parse(test::readFile(dir / "w.json"));
    const nlohmann::json& rec = d["records"];
    // matching: Alder (0, 3, 6) and power above 140 (2, 5, 9); record 7 (no power, Castell) is unknown, not matching
    EXPECT_EQ(rec["total"], 10);
    EXPECT_EQ(rec["drawn"], 6);
    EXPECT_EQ(rec["not_drawn"]["filtered"], 4) << d.dump(2);
    EXPECT_EQ(rec["filtered"]["count"], 4);
    EXPECT_EQ(rec["filtered"]["expression"], "Make == 'Alder' or \"Power (kW)\" > 140");
    EXPECT_FALSE(rec["not_drawn"].contains("Power (kW)")) << "record 7 is filtered out before its missing value counts";
    EXPECT_NE(r.err.find("4 of 10 records not drawn: not matching Make == 'Alder'"), std::string::npos) << r.err;
    // and without --where the missing values count instead
    const CliResult all = runCli(with(with({"render"}, carScene(data)), {"-o", dir / "a.png", "--describe", dir / "a.json"}));
    ASSERT_EQ(all.exitCode, 0) << all.describe();
    const nlohmann::json a = nlohmann::json::parse(test::readFile(dir / "a.json"));
    EXPECT_EQ(a["records"]["drawn"], 9);
    EXPECT_EQ(a["records"]["not_drawn"]["Power (kW)"], 1);
    EXPECT_FALSE(a["records"]["not_drawn"].contains("filtered"));
}

TEST(FindRecords, WhereErrorsNameTheFlagAndPosition) {
    TempDir dir("find-where-errors");
    const std::string data = dir.file("cars.csv", kCars);
    const auto render = [&](const std::string& flag, const std::string& expr) {
        return runCli(with(with({"render"}, carScene(data)), {flag, expr, "-o", dir / "e.png"}));
    };
    expectInputError(render("--where", "Price >"), "--where \"Price >\": at position 8: expected a column, a number or a 'string'");
    expectInputError(render("--where", "Prise > 3"), "unknown column \"Prise\"");
    expectInputError(render("--highlight", "(Make == 'Alder'"), "--highlight \"(Make == 'Alder'\": at position 17: expected ')'");
    expectInputError(render("--where", ""), "--where");
    expectInputError(render("--where", std::string(5000, '(')), "longer than 4096 bytes");
    expectInputError(render("--where", std::string(40, '(') + "Price > 1" + std::string(40, ')')), "nested more than 32 levels deep");
    expectInputError(render("--where", "Price > 1e999"), "out of range");
    expectInputError(render("--where", "Make == '\xff' or \xfe > 1"), "unknown column \"\\xFE\"");
    EXPECT_FALSE(std::filesystem::exists(dir / "e.png"));
    // filtering everything out is said, not drawn as an empty picture silently
    const CliResult none = render("--where", "Price < 0");
    EXPECT_EQ(none.exitCode, 0) << none.describe();
    EXPECT_NE(none.err.find("10 of 10 records not drawn: not matching Price < 0 (10)"), std::string::npos) << none.describe();
}

// Sums of the colour channels in a square around a pixel.
double brightness(const RgbaImage& img, int cx, int cy, int half = 3) {
    double s = 0;
    for (int y = cy - half; y <= cy + half; ++y)
        for (int x = cx - half; x <= cx + half; ++x)
            if (x >= 0 && y >= 0 && x < img.width && y < img.height) s += img.at(x, y)[0] + img.at(x, y)[1] + img.at(x, y)[2];
    return s;
}

TEST(FindRecords, HighlightBrightensTheMatchesAndDimsTheRest) {
    TempDir dir("find-highlight");
    // four records apart, all the same colour, and two at the corners to span the axes
    const std::string data = dir.file("p.csv", "id,x,y,z\n0,0.3,0.3,0.5\n1,0.7,0.7,0.5\n2,0.3,0.7,0.5\n3,0.7,0.3,0.5\n4,0,0,0\n5,1,1,1\n");
    const std::vector<std::string> scene = {"--data", data, "--glyph", "diamond", "--map", "x=x", "--map", "y=y", "--map", "z=z",
                                            "--map", "colour1=0.9", "--map", "colour2=0.5", "--map", "size=0.8", 
                                            "--map", "pose=0", "--map", "heading=0", "--map", "spin=0", "--map", "shape=0.5", "--map", "transparency=0",
                                            "--map", "texture=0", "--map", "specular=0.3", "--map", "sound=0", "--azimuth", "0",
                                            "--elevation", "0", "--width", "320", "--height", "240", "--no-grid", "--glyph-size", "0.1", "--no-legend"};
    const CliResult plain = runCli(with(with({"render"}, scene), {"-o", dir / "plain.png"}));
    ASSERT_EQ(plain.exitCode, 0) << plain.describe();
    const CliResult lit =
        runCli(with(with({"render"}, scene), {"--highlight", "id == 0", "-o", dir / "lit.png", "--describe", dir / "lit.json"}));
    ASSERT_EQ(lit.exitCode, 0) << lit.describe();
    const RgbaImage a = readPng(dir / "plain.png"), b = readPng(dir / "lit.png");
    // where the glyphs of records 0 and 1 are
    std::vector<std::pair<int, int>> at;
    for (int rec : {0, 1}) {
        const CliResult p = runCli(with(with({"pick"}, scene), {"--record", std::to_string(rec), "--json"}));
        ASSERT_EQ(p.exitCode, 0) << p.describe();
        const nlohmann::json j = jsonOf(p);
        ASSERT_TRUE(j["visible"].get<bool>()) << j.dump();
        at.emplace_back(j["px"][0].get<int>(), j["px"][1].get<int>());
    }
    const double plain0 = brightness(a, at[0].first, at[0].second), plain1 = brightness(a, at[1].first, at[1].second);
    const double lit0 = brightness(b, at[0].first, at[0].second), lit1 = brightness(b, at[1].first, at[1].second);
    EXPECT_NEAR(plain0, plain1, 0.1 * plain0) << "the same glyph in two places";
    EXPECT_GT(lit0, 1.3 * lit1) << "the highlighted glyph is brighter than a dimmed one";
    EXPECT_LT(lit1, 0.8 * plain1) << "a dimmed glyph is fainter than unhighlighted";
    EXPECT_GT(lit0, 0.8 * plain0) << "the highlighted glyph keeps its colour";
    // the description says what is highlighted
    const nlohmann::json d = nlohmann::json::parse(test::readFile(dir / "lit.json"));
    EXPECT_EQ(d["records"]["highlighted"]["expression"], "id == 0");
    EXPECT_EQ(d["records"]["highlighted"]["count"], 1);
    // and with the legend on, it has an entry
    const std::vector<std::string> withLegend(scene.begin(), scene.end() - 1);
    const CliResult legend = runCli(with(with({"render"}, withLegend), {"--highlight", "id == 0", "-o", dir / "l.png", "--describe", dir / "l.json"}));
    ASSERT_EQ(legend.exitCode, 0) << legend.describe();
    const nlohmann::json l = nlohmann::json::parse(test::readFile(dir / "l.json"));
    bool entry = false;
    for (const auto& e : l["legend"])
        if (e.contains("mark") && e["mark"] == "highlight") entry = e["text"].get<std::string>().find("id == 0") != std::string::npos;
    EXPECT_TRUE(entry) << l["legend"].dump(2);
}

// The highlight's legend entry starts with its count, so that the legend's width cuts a long
// expression, never the count ("highlighted: Make == 'Alder' or ... (3 rec" was cut before it).
TEST(FindRecords, TheHighlightEntryShowsItsCountFirst) {
    TempDir dir("find-legend-count");
    const std::string data = dir.file("cars.csv", kCars);
    const std::string expr = "Make == 'Alder' or Make == 'Elkin' or \"Power (kW)\" in 100..200 or Price > 40000";
    const CliResult r = runCli(with(with({"render"}, carScene(data)), {"--highlight", expr, "-o", dir / "h.png", "--describe", dir / "h.json"}));
    ASSERT_EQ(r.exitCode, 0) << r.describe();
    const nlohmann::json d = nlohmann::json::parse(test::readFile(dir / "h.json"));
    const int count = d["records"]["highlighted"]["count"].get<int>();
    ASSERT_GT(count, 1);
    bool found = false;
    for (const auto& e : d["legend"])
        if (e.contains("mark") && e["mark"] == "highlight") {
            found = true;
            EXPECT_EQ(e["text"].get<std::string>().rfind(std::to_string(count) + " records: Make == 'Alder' or", 0), 0u) << e.dump();
            // drawn in lines beneath one another rather than cut at the legend's width
            EXPECT_EQ(e["drawn"].get<std::string>().rfind(std::to_string(count) + " records: Make == 'Alder' or Make == 'Elkin'", 0), 0u) << e.dump();
            EXPECT_GE(e["box"][3].get<int>(), 2 * 12) << "two lines or more";
        }
    EXPECT_TRUE(found) << d["legend"].dump(2);
}

TEST(FindRecords, PickRecordAgreesWithPickAt) {
    TempDir dir("find-pick");
    const std::string data = dir.file("cars.csv", kCars);
    const std::vector<std::string> scene = carScene(data);
    int visible = 0;
    for (int rec = 0; rec < 10; ++rec) {
        SCOPED_TRACE("record " + std::to_string(rec));
        const CliResult p = runCli(with(with({"pick"}, scene), {"--record", std::to_string(rec), "--json"}));
        ASSERT_EQ(p.exitCode, 0) << p.describe();
        const nlohmann::json j = jsonOf(p);
        EXPECT_EQ(j["record"], rec);
        for (const char* key : {"px", "depth", "visible", "hidden_by"}) EXPECT_TRUE(j.contains(key)) << key << ": " << j.dump();
        if (rec == 7) {  // no power: not drawn
            EXPECT_FALSE(j["visible"].get<bool>());
            EXPECT_TRUE(j["px"].is_null());
            EXPECT_TRUE(j["hidden_by"].is_null());
            EXPECT_EQ(j["reason"], "not drawn: Power (kW) missing");
            continue;
        }
        ASSERT_TRUE(j["px"].is_array()) << j.dump();
        EXPECT_GT(j["depth"].get<double>(), 0.0);
        if (!j["visible"].get<bool>()) {
            EXPECT_TRUE(j["hidden_by"].is_number()) << j.dump();
            continue;
        }
        ++visible;
        EXPECT_TRUE(j["hidden_by"].is_null());
        const std::string px = std::to_string(j["px"][0].get<int>()) + "," + std::to_string(j["px"][1].get<int>());
        const CliResult at = runCli(with(with({"pick"}, scene), {"--at", px, "--json"}));
        ASSERT_EQ(at.exitCode, 0) << at.describe();
        const nlohmann::json h = jsonOf(at);
        EXPECT_TRUE(h["hit"].get<bool>()) << h.dump();
        EXPECT_EQ(h["record"], rec) << "pick --at " << px;
    }
    EXPECT_GE(visible, 7);
    // the text form says the same
    const CliResult t = runCli(with(with({"pick"}, scene), {"--record", "0"}));
    ASSERT_EQ(t.exitCode, 0) << t.describe();
    EXPECT_NE(t.out.find("record 0: visible at pixel "), std::string::npos) << t.out;
    const CliResult m = runCli(with(with({"pick"}, scene), {"--record", "7"}));
    EXPECT_NE(m.out.find("record 7: not drawn: Power (kW) missing"), std::string::npos) << m.out;
}

TEST(FindRecords, PickRecordReportsTheRecordInFront) {
    TempDir dir("find-hidden");
    // looking along -z: record 1 sits right behind record 0; records 2 and 3 span the axes
    const std::string data = dir.file("h.csv", "id,x,y,z\n0,0.5,0.5,0.9\n1,0.5,0.5,0.1\n2,0,0,0\n3,1,1,1\n");
    const std::vector<std::string> scene = {"--data", data, "--glyph", "diamond", "--map", "x=x", "--map", "y=y", "--map", "z=z",
                                            "--map", "colour1=0.9", "--map", "colour2=0.5", "--map", "size=0.5", 
                                            "--map", "pose=0", "--map", "heading=0", "--map", "spin=0", "--map", "shape=0.5", "--map", "transparency=0",
                                            "--map", "texture=0", "--map", "specular=0.3", "--map", "sound=0", "--azimuth", "0",
                                            "--elevation", "0", "--width", "320", "--height", "240"};
    const CliResult back = runCli(with(with({"pick"}, scene), {"--record", "1", "--json"}));
    ASSERT_EQ(back.exitCode, 0) << back.describe();
    const nlohmann::json b = jsonOf(back);
    EXPECT_FALSE(b["visible"].get<bool>()) << b.dump();
    EXPECT_EQ(b["hidden_by"], 0) << b.dump();
    EXPECT_FALSE(b.contains("reason")) << b.dump();
    const CliResult front = runCli(with(with({"pick"}, scene), {"--record", "0", "--json"}));
    const nlohmann::json f = jsonOf(front);
    EXPECT_TRUE(f["visible"].get<bool>()) << f.dump();
    EXPECT_LT(f["depth"].get<double>(), b["depth"].get<double>()) << "the front glyph is nearer";
    // at the hidden record's pixel, pick --at sees the one in front
    const std::string px = std::to_string(b["px"][0].get<int>()) + "," + std::to_string(b["px"][1].get<int>());
    const nlohmann::json h = jsonOf(runCli(with(with({"pick"}, scene), {"--at", px, "--json"})));
    EXPECT_EQ(h["record"], 0);
    const CliResult text = runCli(with(with({"pick"}, scene), {"--record", "1"}));
    EXPECT_NE(text.out.find("record 1: hidden at pixel " + px), std::string::npos) << text.out;
    EXPECT_NE(text.out.find("behind record 0"), std::string::npos) << text.out;
    // turned half way round, record 1 is in front
    std::vector<std::string> round = scene;
    *(std::find(round.begin(), round.end(), "--azimuth") + 1) = "180";
    const nlohmann::json turned = jsonOf(runCli(with(with({"pick"}, round), {"--record", "1", "--json"})));
    EXPECT_TRUE(turned["visible"].get<bool>()) << turned.dump();
}

TEST(FindRecords, PickRecordNotDrawnOffScreenAndErrors) {
    TempDir dir("find-pick-edges");
    const std::string data = dir.file("cars.csv", kCars);
    const std::vector<std::string> scene = carScene(data);
    // filtered out
    const nlohmann::json f = jsonOf(runCli(with(with({"pick"}, scene), {"--record", "2", "--json", "--where", "Price < 50000"})));
    EXPECT_FALSE(f["visible"].get<bool>());
    EXPECT_TRUE(f["px"].is_null());
    EXPECT_EQ(f["reason"], "not drawn: filtered out by --where Price < 50000");
    // beyond --limit
    const nlohmann::json l = jsonOf(runCli(with(with({"pick"}, scene), {"--record", "9", "--json", "--limit", "5"})));
    EXPECT_EQ(l["reason"], "not drawn: beyond --limit 5");
    // outside --range
    const nlohmann::json o = jsonOf(runCli(with(with({"pick"}, scene), {"--record", "2", "--json", "--range", "Price=0,50000"})));
    EXPECT_EQ(o["reason"], "not drawn: Price outside --range");
    // off-screen: zoomed in on a corner far from record 2
    const nlohmann::json off = jsonOf(runCli(with(with({"pick"}, scene), {"--record", "2", "--json", "--zoom", "20", "--target", "0,0,0"})));
    EXPECT_FALSE(off["visible"].get<bool>()) << off.dump();
    EXPECT_EQ(off["reason"], "off-screen: outside the image") << off.dump();
    EXPECT_TRUE(off["px"].is_array());
    // behind a perspective camera placed inside the plot, looking away from record 2 (at z = 1)
    const nlohmann::json behind = jsonOf(runCli(with(with({"pick"}, scene), {"--record", "2", "--json", "--perspective", "--azimuth", "0",
                                                                               "--elevation", "0", "--target", "0.5,0.5,-2.6"})));
    EXPECT_EQ(behind["reason"], "off-screen: behind the camera") << behind.dump();
    EXPECT_TRUE(behind["px"].is_null());
    EXPECT_FALSE(behind["visible"].get<bool>());
    // no such record, not a number, both --at and --record, neither
    expectInputError(runCli(with(with({"pick"}, scene), {"--record", "10"})), "--record 10: no such record; ");
    expectInputError(runCli(with(with({"pick"}, scene), {"--record", "-1"})), "--record");
    expectInputError(runCli(with(with({"pick"}, scene), {"--record", "99999999999999999999999"})), "--record");
    expectInputError(runCli(with(with({"pick"}, scene), {"--record", "1", "--at", "3,4"})), "excludes");
    expectInputError(runCli(with({"pick"}, scene)), "give --at PX,PY (a pixel) or --record N");
}

TEST(FindRecords, TheViewerTakesWhereAndHighlight) {
    if (runCli({"view", "--help"}, 20.0).exitCode != 0) GTEST_SKIP() << "built without the viewer";
    TempDir dir("find-view");
    const std::string data = dir.file("cars.csv", kCars);
    const std::string script = dir.file("s.txt", "expect-glyphs 3\n");
    const CliResult r = runCli({"view", "--headless", "--renderer", "cpu", "--data", data, "--where", "Make == 'Alder'", "--highlight",
                                "Price > 4000", "--script", script, "--width", "640", "--height", "400"},
                               120.0);
    if (r.exitCode == 4) GTEST_SKIP() << "no EGL context here: " << r.err;
    EXPECT_EQ(r.exitCode, 0) << r.describe();
    const std::string wrong = dir.file("w.txt", "expect-glyphs 9\n");
    const CliResult w = runCli({"view", "--headless", "--renderer", "cpu", "--data", data, "--where", "Make == 'Alder'", "--script", wrong,
                                "--width", "640", "--height", "400"},
                               120.0);
    EXPECT_EQ(w.exitCode, 1) << "the check of 9 glyphs fails: only the 3 Alder records are drawn\n" << w.describe();
}

// What --where selects, exported with every column of the source as it gave them: the matching rows in
// source order (record 7, with no power, is unknown, not matching), the same from render and pick.
TEST(FindRecords, ExportRecordsWritesTheRowsWhereSelects) {
    TempDir dir("find-export");
    const std::string data = dir.file("cars.csv", kCars);
    const std::string where = "Make == 'Alder' or \"Power (kW)\" > 140";
    const CliResult r = runCli(with(with({"render"}, carScene(data)), {"--where", where, "-o", dir / "w.png", "--export-records", dir / "sel.csv"}));
    ASSERT_EQ(r.exitCode, 0) << r.describe();
    EXPECT_EQ(test::readFile(dir / "sel.csv"),
              "Power (kW),Consumption,Weight,Make,Price\n"
              "46,5.6,919,Alder,3550\n"
              "230,14.2,2550,Castell,90750\n"
              "120,8.8,1500,Alder,18000\n"
              "150,10.4,1700,Elkin,30000\n"
              "71,6.1,1010,Alder,5200\n"
              "180,12.9,1900,Dunmore,45000\n");
    EXPECT_NE(r.err.find("render: wrote"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("(6 of 10 records where Make == 'Alder'"), std::string::npos) << r.err;
    const CliResult p = runCli(with(with({"pick"}, carScene(data)), {"--where", "Price > 40000", "--record", "9", "--export-records", dir / "p.tsv"}));
    ASSERT_EQ(p.exitCode, 0) << p.describe();
    EXPECT_EQ(test::readFile(dir / "p.tsv"), "Power (kW)\tConsumption\tWeight\tMake\tPrice\n230\t14.2\t2550\tCastell\t90750\n"
                                             "180\t12.9\t1900\tDunmore\t45000\n");
    // without --where: every record within --limit, the missing values empty
    const CliResult all = runCli(with(with({"render"}, carScene(data)), {"--limit", "9", "-o", dir / "a.png", "--export-records", dir / "all.csv"}));
    ASSERT_EQ(all.exitCode, 0) << all.describe();
    const std::string text = test::readFile(dir / "all.csv");
    EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 10) << text;
    EXPECT_NE(text.find("\n,7.7,1300,Castell,11000\n64,,1100,Elkin,6100\n"), std::string::npos) << text;
}

TEST(FindRecords, ExportRecordsRefusesWhatItCannotWrite) {
    TempDir dir("find-export-errors");
    const std::string data = dir.file("cars.csv", kCars);
    auto render = [&](const std::vector<std::string>& extra) { return runCli(with(with({"render"}, carScene(data)), extra)); };
    expectInputError(render({"-o", dir / "x.png", "--export-records", dir / "sel.json"}), "expected a file name ending in .csv or .tsv");
    expectInputError(render({"-o", dir / "x.png", "--export-records", data}), "--export-records");
    EXPECT_EQ(test::readFile(data), kCars) << "the input is never replaced";
    std::filesystem::create_directory(dir / "d.csv");
    expectInputError(render({"-o", dir / "x.png", "--export-records", dir / "d.csv"}), "--export-records");
    expectInputError(render({"-o", dir / "same.csv", "--export-records", dir / "same.csv"}), "-o " + (dir / "same.csv") + ": the name says CSV");
    EXPECT_FALSE(std::filesystem::exists(dir / "x.png"));
}

// Dates in pick's JSON as the text output and the source give them, not as epoch seconds; pick --record
// gives the record's values too.
TEST(FindRecords, PickGivesValuesAndDatesAsText) {
    TempDir dir("find-dates");
    const std::string data = dir.file("d.csv", "X,Y,Z,When,Kind\n0.5,0.5,0.5,1971-01-01,a\n0,0,0,1999-12-31,b\n1,1,1,2000-06-01,b\n");
    const std::vector<std::string> scene = {"--data", data, "--glyph", "diamond", "--map", "x=X", "--map", "y=Y", "--map", "z=Z", "--map", "shape=0",
                                            "--azimuth", "0", "--elevation", "0", "--target", "0.5,0.5,0.5", "--glyph-size", "0.3"};
    const CliResult at = runCli(with(with({"pick"}, scene), {"--at", "320,240", "--json"}));
    ASSERT_EQ(at.exitCode, 0) << at.describe();
    const nlohmann::json j = jsonOf(at);
    ASSERT_TRUE(j["hit"].get<bool>()) << at.out;
    EXPECT_EQ(j["values"]["When"], "1971-01-01") << at.out;
    EXPECT_EQ(j["values"]["Kind"], "a");
    EXPECT_EQ(j["values"]["X"], 0.5);
    const CliResult rec = runCli(with(with({"pick"}, scene), {"--record", "1", "--json"}));
    ASSERT_EQ(rec.exitCode, 0) << rec.describe();
    const nlohmann::json k = jsonOf(rec);
    EXPECT_EQ(k["record"], 1);
    EXPECT_EQ(k["values"]["When"], "1999-12-31") << rec.out;
    EXPECT_EQ(k["values"]["Kind"], "b");
    const CliResult text = runCli(with(with({"pick"}, scene), {"--record", "2"}));
    ASSERT_EQ(text.exitCode, 0) << text.describe();
    EXPECT_NE(text.out.find("  When = 2000-06-01\n"), std::string::npos) << text.out;
}

// --describe gives a time column's ticks as dates too ("date": ISO text, as pick --json and the text
// output write them), the axis's and the legend's; other columns' ticks have none.
TEST(FindRecords, DescribeGivesTimeTicksAsDates) {
    TempDir dir("find-describe-dates");
    const std::string data = dir.file("t.csv", "X,Y,When\n1,2,2001-01-01\n2,3,2003-06-01\n3,1,2005-01-01\n");
    const CliResult r = runCli({"render", "--data", data, "--glyph", "diamond", "--map", "x=X", "--map", "y=Y", "--map", "z=When", "--map",
                                "colour1=When", "-o", dir / "t.png", "--describe", dir / "t.json"});
    ASSERT_EQ(r.exitCode, 0) << r.describe();
    const nlohmann::json d = nlohmann::json::parse(test::readFile(dir / "t.json"));
    int dates = 0;
    for (const auto& a : d["axes"])
        for (const auto& t : a["ticks"]) {
            if (a["dimension"] != "When") {
                EXPECT_FALSE(t.contains("date")) << t.dump();
                continue;
            }
            ASSERT_TRUE(t.contains("date")) << t.dump();
            const std::string date = t["date"];
            EXPECT_EQ(date.substr(0, 4), t["label"].get<std::string>().substr(0, 4)) << t.dump();
            EXPECT_EQ(date.size(), 10u) << date;
            ++dates;
        }
    EXPECT_GE(dates, 2);
    bool legendDates = false;
    for (const auto& e : d["legend"])
        if (e.contains("dimension") && e["dimension"] == "When")
            for (const auto& t : e["entries"]) legendDates = legendDates || t.contains("date");
    EXPECT_TRUE(legendDates) << d["legend"].dump(2);
}

// --label COLUMN writes the column's value beside each highlighted glyph (every glyph without a
// highlight): the labels --describe lists are those records' values, inside the picture, left of the
// legend, none over another; the picture has more text than without them.
TEST(FindRecords, LabelsNameTheHighlightedGlyphs) {
    TempDir dir("labels");
    const std::string data = dir.file("cars.csv", kCars);
    auto labelsOf = [&](const std::vector<std::string>& extra) {
        const CliResult r = runCli(with(with({"render"}, carScene(data)), with(extra, {"-o", dir / "l.png", "--describe", dir / "l.json"})));
        EXPECT_EQ(r.exitCode, 0) << r.describe();
        return nlohmann::json::parse(test::readFile(dir / "l.json"));
    };
    const char* makes[] = {"Alder", "Elkin", "Castell", "Alder", "Dunmore", "Elkin", "Alder", "Castell", "Elkin", "Dunmore"};
    for (const bool highlight : {true, false}) {
        const nlohmann::json d = labelsOf(highlight ? std::vector<std::string>{"--label", "Make", "--highlight", "Make == 'Elkin'"}
                                                    : std::vector<std::string>{"--label", "Make"});
        ASSERT_TRUE(d.contains("labels")) << d.dump(2);
        const nlohmann::json& drawn = d["labels"]["drawn"];
        EXPECT_EQ(d["labels"]["dimension"], "Make");
        // record 7 misses its power (x) and is not drawn: 9 glyphs, 3 of them Elkin
        EXPECT_EQ(drawn.size() + d["labels"]["left_out"].get<std::size_t>(), highlight ? 3u : 9u) << d["labels"].dump(2);
        EXPECT_GE(drawn.size(), highlight ? 2u : 4u) << d["labels"].dump(2);  // most, where the glyphs bunch in a 320x240 picture
        const double legendLeft = d["legend"][0]["box"][0].get<double>();
        for (const nlohmann::json& l : drawn) {
            const std::size_t record = l["record"];
            ASSERT_LT(record, 10u);
            EXPECT_EQ(l["text"], makes[record]);
            if (highlight) {
                EXPECT_EQ(l["text"], "Elkin");
            }
            const double x = l["px"][0], y = l["px"][1];
            EXPECT_TRUE(x > 0 && x < legendLeft && y > 0 && y < 240) << l.dump();
        }
    }
    const nlohmann::json none = labelsOf({});
    EXPECT_FALSE(none.contains("labels"));
    const CliResult bad = runCli(with(with({"render"}, carScene(data)), {"--label", "Colour", "-o", dir / "b.png"}));
    expectInputError(bad, "--label Colour: no column \"Colour\"");
    const CliResult pick = runCli(with(with({"pick"}, carScene(data)), {"--label", "Make", "--at", "10,10"}));
    expectInputError(pick, "--label: labels glyphs in a picture, and pick writes none");
}

// A first picture of many records: glyphs shrink as 0.04 (1000/N)^(1/3) above 1000 (so 8000 glyphs fill
// as much of the plot as 1000), unless --glyph-size says otherwise.
TEST(FindRecords, TheDefaultGlyphSizeFollowsTheNumberOfGlyphs) {
    TempDir dir("glyph-size");
    auto sizeOf = [&](std::vector<std::string> args) {
        args.insert(args.begin(), "render");
        for (const std::string& a : std::vector<std::string>{"--width", "64", "--height", "48", "-o", dir / "s.png", "--describe", dir / "s.json"})
            args.push_back(a);
        const CliResult r = runCli(args);
        EXPECT_EQ(r.exitCode, 0) << r.describe();
        return nlohmann::json::parse(test::readFile(dir / "s.json"))["glyph_size"].get<double>();
    };
    EXPECT_NEAR(sizeOf({"-n", "400"}), 0.04, 1e-6);
    EXPECT_NEAR(sizeOf({"-n", "8000"}), 0.02, 1e-6);
    EXPECT_NEAR(sizeOf({"-n", "8000", "--glyph-size", "0.05"}), 0.05, 1e-6);
    EXPECT_NEAR(sizeOf({"-n", "400", "--glyph-size", "0.04"}), 0.04, 1e-6);
}

}  // namespace
}  // namespace vol
