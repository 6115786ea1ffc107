#include "script.h"

#include "remote_link.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <map>
#include <set>

#include "vol/base/error.h"
#include "vol/base/validate.h"
#include "vol/io/png.h"

namespace vol::viewer {

namespace {

constexpr int kPathFrames = 3;  // frames per segment of a drag-path

const std::map<std::string, int>& keyNames() {
    static const std::map<std::string, int> k = {
        {"R", key::R},       {"N", key::N},         {"P", key::P},         {"V", key::V},       {"H", key::H},
        {"W", key::W},       {"A", key::A},  {"B", key::B},  {"L", key::L},       {"S", key::S},         {"D", key::D},       {"Q", key::Q},
        {"E", key::E},       {"Left", key::Left},   {"Right", key::Right}, {"Up", key::Up},     {"Down", key::Down},
        {"Home", key::Home}, {"F12", key::F12},     {"Space", key::Space}, {"Escape", key::Escape}, {"Y", key::Y},
        {"Z", key::Z},       {"F1", key::F1}};
    return k;
}

}  // namespace

double changedPercent(const RgbaImage& a, const RgbaImage& b) {
    if (a.width != b.width || a.height != b.height || a.pixels.empty()) return 100.0;
    std::size_t changed = 0;
    for (std::size_t i = 0; i < a.pixels.size(); i += 4)
        for (int c = 0; c < 3; ++c)
            if (std::abs(a.pixels[i + c] - b.pixels[i + c]) > 8) {
                ++changed;
                break;
            }
    return 100.0 * static_cast<double>(changed) / static_cast<double>(a.pixels.size() / 4);
}

ScriptPlayer::ScriptPlayer(const std::string& text, const std::string& name) : name_(name), commands_(parseScript(text, name)) {}

void ScriptPlayer::fail(const std::string& what) {
    ++failures_;
    const Command& c = commands_[current_];
    std::fprintf(stderr, "%s:%d: %s: %s\n", name_.c_str(), c.line, c.words[0].c_str(), what.c_str());
}

void ScriptPlayer::next() {
    ++current_;
    step_ = 0;
}

float ScriptPlayer::number(std::size_t i) const {
    return static_cast<float>(commands_[current_].numbers.at(i));  // checked by parseScript: finite and in range
}

void ScriptPlayer::dragStep(int button) {
    if (step_ == 1) {
        down_[button] = true;
    } else if (step_ <= 11) {
        const float t = static_cast<float>(step_ - 1) / 10.0f;
        mouse_ = ImVec2(from_.x + (to_.x - from_.x) * t, from_.y + (to_.y - from_.y) * t);
    } else {
        down_[button] = false;
    }
}

bool ScriptPlayer::wantsWindow() const {
    if (done()) return false;
    const std::string& w = commands_[current_].words[0];
    return w == "screenshot" || w == "expect-not-blank";
}

std::string ScriptPlayer::windowPath() const {
    if (done() || commands_[current_].words[0] != "screenshot") return "";
    return commands_[current_].words[1];
}

void ScriptPlayer::beforeFrame(App& app, ImGuiIO& io) {
    wheel_ = 0;
    shift_ = false;  // held only by a drag with "shift"
    if (!done()) {
        const Command& c = commands_[current_];
        const std::string& cmd = c.words[0];
        const bool clickLike = cmd == "click" || cmd == "rightclick" || cmd == "click-view" || cmd == "click-glyph";
        auto glyphCentre = [&](std::size_t i) -> std::optional<ImVec2> {
            const auto view = app.widget("view");
            if (!view || i >= app.scene().glyphs.size()) return std::nullopt;
            const GlyphInstance& g = app.scene().glyphs[i];
            const glm::vec3 p = app.camera().project(glm::vec3(g[Feature::X], g[Feature::Y], g[Feature::Z]),
                                                     static_cast<int>(view->x1 - view->x0), static_cast<int>(view->y1 - view->y0));
            return ImVec2(view->x0 + p.x, view->y0 + p.y);
        };
        if (clickLike) {
            const int button = cmd == "rightclick" ? 1 : 0;
            if (step_ == 0) {
                const auto view = app.widget("view");
                std::optional<ImVec2> at;
                if (cmd == "click" || cmd == "rightclick") {
                    if (const auto r = app.widget(c.words[1])) at = ImVec2(r->cx(), r->cy());
                } else if (cmd == "click-view" && view) {
                    at = ImVec2(view->x0 + number(1), view->y0 + number(2));
                } else if (cmd == "click-glyph" && view) {
                    at = glyphCentre(static_cast<std::size_t>(number(1)));
                }
                if (!at) {
                    fail(fmt::format("no widget or glyph \"{}\" in the last frame", c.words[1]));
                    next();
                } else {
                    mouse_ = *at;
                }
            } else if (step_ == 1) {
                down_[button] = true;
            } else if (step_ == 2) {
                down_[button] = false;
            }
        } else if (cmd == "drag-view") {
            const auto view = app.widget("view");
            const int button = c.words.size() > 5 && c.words[5] == "right" ? 1 : 0;
            if (step_ == 0) {
                if (!view) {
                    fail("no 3D view");
                    next();
                } else {
                    from_ = ImVec2(view->x0 + number(1), view->y0 + number(2));
                    to_ = ImVec2(view->x0 + number(3), view->y0 + number(4));
                    mouse_ = from_;
                }
            } else {
                dragStep(button);
            }
        } else if (cmd == "drag-path") {
            // a left drag through the points, kPathFrames frames a segment (a lasso's path)
            const auto view = app.widget("view");
            const int points = static_cast<int>(c.words.size() - 1) / 2;
            auto point = [&](int i) { return ImVec2(view->x0 + number(1 + 2 * i), view->y0 + number(2 + 2 * i)); };
            if (!view) {
                if (step_ == 0) fail("no 3D view");
            } else if (step_ == 0) {
                mouse_ = point(0);
            } else if (step_ == 1) {
                down_[0] = true;
            } else if (const int k = step_ - 2; k < (points - 1) * kPathFrames) {
                const ImVec2 a = point(k / kPathFrames), b = point(k / kPathFrames + 1);
                const float t = static_cast<float>(k % kPathFrames + 1) / kPathFrames;
                mouse_ = ImVec2(a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t);
            } else {
                down_[0] = false;
            }
        } else if (cmd == "drag") {
            // left (the default), right, or shift: the left button with Shift held
            const std::string how = c.words.size() > 4 ? c.words[4] : "left";
            const int button = how == "right" ? 1 : 0;
            shift_ = how == "shift" && step_ >= 1 && step_ <= 12;  // through the release, where a selection takes it
            if (step_ == 0) {
                const auto r = app.widget(c.words[1]);
                if (!r) {
                    fail(fmt::format("no widget \"{}\" in the last frame", c.words[1]));
                    next();
                } else {
                    from_ = ImVec2(r->cx(), r->cy());
                    if (c.words.size() > 6) from_ = ImVec2(from_.x + number(5), from_.y + number(6));  // from an offset of the centre
                    to_ = ImVec2(from_.x + number(2), from_.y + number(3));
                    mouse_ = from_;
                }
            } else {
                dragStep(button);
            }
        } else if (cmd == "hover-glyph") {
            if (step_ == 0) {
                if (const auto at = glyphCentre(static_cast<std::size_t>(number(1)))) {
                    mouse_ = ImVec2(at->x + 1.0f, at->y);  // from beside it, so the pointer moves onto it
                } else {
                    fail(fmt::format("no glyph \"{}\"", c.words[1]));
                    next();
                }
            } else if (step_ == 1) {
                mouse_.x -= 1.0f;
            }
        } else if (cmd == "wheel") {
            if (step_ == 0) {
                // over the view, or over the widget named (e.g. the preview, which it zooms)
                const std::string over = c.words.size() > 2 ? c.words[2] : "view";
                if (const auto r = app.widget(over)) {
                    mouse_ = ImVec2(r->cx(), r->cy());
                } else {
                    fail(fmt::format("no widget \"{}\" in the last frame", over));
                    next();
                }
            } else if (step_ == 1) {
                wheel_ = number(1);
            }
        } else if (cmd == "key") {
            const bool ctrl = c.words[1].starts_with("Ctrl+");
            const int k = keyNames().at(ctrl ? c.words[1].substr(5) : c.words[1]);
            const int frames = c.words.size() > 2 ? static_cast<int>(number(2)) : 1;
            if (step_ == 0) keys_.push_back(k), ctrl_ = ctrl;
            if (step_ == frames) std::erase(keys_, k), ctrl_ = false;
        } else if (cmd == "type" && step_ == 0) {
            for (std::size_t w = 1; w < c.words.size(); ++w) {
                if (w > 1) io.AddInputCharacter(' ');
                for (char ch : c.words[w]) io.AddInputCharacter(static_cast<unsigned>(ch));
            }
        } else if (cmd == "camera" && step_ == 0) {
            app.camera().azimuth = number(1);
            app.camera().elevation = number(2);
            app.camera().zoom = number(3);
        }
    }
    io.MousePos = mouse_;
    for (int b = 0; b < 3; ++b) io.MouseDown[b] = down_[b];
    io.MouseWheel += wheel_;
    for (const auto& [name, k] : keyNames()) io.KeysDown[k] = std::find(keys_.begin(), keys_.end(), k) != keys_.end();
    io.KeyCtrl = ctrl_;
    io.KeyShift = shift_;
}

void ScriptPlayer::timeCommand(App& app, const Command& c) {
    const std::string& cmd = c.words[0];
    if (!app.timePlayer().active()) return fail(cmd + ": no animation (give --animate COLUMN)");
    const auto k = static_cast<std::size_t>(number(1));
    if (cmd == "scrub") return app.showStep(k);  // the Time panel's scrubber set to a step
    if (app.timePlayer().step() != k)
        fail(fmt::format("the animation shows step {} ({} records), expected step {}", app.timePlayer().step(), app.stepRecords(), c.words[1]));
}

// panel NAME float|dock|left|right|hide|show [X Y], panel sidebar left|right, expect-panel NAME PLACE.
void ScriptPlayer::panelCommand(App& app, const Command& c) {
    const std::string& action = c.words[2];
    if (c.words[1] == "sidebar") {
        if (action != "left" && action != "right") return fail("panel sidebar: expected left or right, got " + action);
        return app.setSidebarRight(action == "right");
    }
    const PanelId id = *parsePanel(c.words[1]);  // one of the names: checked by parseScript
    if (c.words[0] == "expect-panel") {
        const std::string_view got = placeName(app.panelLayout()[id].place);
        if (got != action) fail(fmt::format("panel {} is {}, expected {}", c.words[1], got, action));
        return;
    }
    if (c.words.size() == 4 || (c.words.size() > 3 && action != "float")) return fail("panel: only float takes a place, X and Y both");
    if (action == "float") app.setPanelPlace(id, PanelPlace::Floating, c.words.size() > 3 ? std::optional(std::pair{number(3), number(4)}) : std::nullopt);
    else if (action == "dock") app.setPanelPlace(id, app.panelLayout().sidebarPlace());
    else if (action == "left" || action == "right") app.setPanelPlace(id, action == "left" ? PanelPlace::Left : PanelPlace::Right);
    else if (action == "hide") app.setPanelPlace(id, PanelPlace::Hidden);
    else app.setPanelPlace(id, app.panelLayout()[id].place == PanelPlace::Hidden ? app.panelLayout()[id].restore : app.panelLayout()[id].place);
}

void ScriptPlayer::printStats(App& app, std::chrono::steady_clock::time_point now) {
    const double seconds = std::chrono::duration<double>(now - statsSince_).count();
    const RgbaImage view = app.viewImage();
    const TimePlayer& t = app.timePlayer();
    const std::string step =
        t.active() ? fmt::format(" | step {} of {}: {} records", t.step(), t.animation().steps(), app.stepRecords()) : std::string();
    std::printf("stats: %s | %zu glyphs%s | view %dx%d | %llu 3D views in %.2f s (%.1f a second) | build and draw %.1f ms a view | "
                "%llu GUI frames, the longest %.1f ms | %s\n",
                app.viewMode() == RenderMode::HighDetail ? "HD" : "navigation", app.scene().glyphs.size(), step.c_str(), view.width, view.height,
                static_cast<unsigned long long>(statsViews_), seconds, seconds > 0 ? static_cast<double>(statsViews_) / seconds : 0.0,
                statsTimed_ ? statsMs_ / static_cast<double>(statsTimed_) : 0.0, static_cast<unsigned long long>(statsFrames_),
                statsLongestMs_, app.cpuView() ? "CPU renderer" : "OpenGL");
    std::fflush(stdout);
    statsSince_ = now, statsViews_ = 0, statsMs_ = 0, statsTimed_ = 0, statsFrames_ = 0, statsLongestMs_ = 0;
}

// The commands a remote peer shares (remote_link.h), and the remote link's waits; true when done.
bool ScriptPlayer::remoteCommand(App& app, const Command& c, int step, std::chrono::steady_clock::time_point now) {
    const std::string& cmd = c.words[0];
    auto rest = [&] {
        std::string s;
        for (std::size_t i = 1; i < c.words.size(); ++i) s += (i > 1 ? " " : "") + c.words[i];
        return s;
    };
    if (cmd == "map" || cmd == "select") {
        // the remote protocol's commands, parsed and done by the same code (remote_link.h)
        nlohmann::json j{{"command", cmd}};
        if (cmd == "select") {
            j["expression"] = rest();
        } else if (c.words[2] == "none") {
            j = {{"command", "unmap"}, {"feature", c.words[1]}};
        } else {
            j["feature"] = c.words[1];
            if (parseNumber(c.words[2], rules::kUnit)) j["value"] = std::stod(c.words[2]);
            else j["dimension"] = c.words[2];
        }
        try {
            if (const std::string failed = applyViewCommand(app, parseCommandLine(j.dump(), app.table())); !failed.empty()) fail(failed);
        } catch (const InputError& e) {
            fail(e.what());
        }
        return true;
    } else if (cmd == "expect-camera") {
        const Camera& cam = app.camera();
        const bool zoom = c.words.size() > 3;
        if (std::abs(cam.azimuth - number(1)) > 0.01f || std::abs(cam.elevation - number(2)) > 0.01f ||
            (zoom && std::abs(cam.zoom - number(3)) > 0.01f))
            fail(fmt::format("the camera is at azimuth {} elevation {} zoom {}, expected {} {}{}", cam.azimuth, cam.elevation, cam.zoom,
                             c.words[1], c.words[2], zoom ? " " + c.words[3] : std::string()));
        return true;
    } else if (cmd == "wait-remote") {
        if (step == 0) waitSince_ = now;
        const RemoteLink* link = app.remote();
        if (!link) {
            fail("no remote link (--listen or --remote)");
            return true;
        } else if (c.words[1] == "connected" ? link->inStep() : link->peerLeft()) {
            return true;
        } else if (std::chrono::duration<double>(now - waitSince_).count() > 60.0) {
            fail(fmt::format("the remote link was not {} within 60 s", c.words[1]));
            return true;
        }
        return false;  // a frame more
    }
    return true;
}

void ScriptPlayer::afterFrame(App& app, const RgbaImage& window) {
    if (done()) return;
    // The 3D views shown since the last `stats`, and their build and draw times.
    const auto now = std::chrono::steady_clock::now();
    if (!statsStarted_) statsStarted_ = true, statsSince_ = now, lastDraws_ = app.viewDraws(), lastFrame_ = now;
    // And the GUI's own frames: how many, and the longest time from one to the next.
    ++statsFrames_;
    statsLongestMs_ = std::max(statsLongestMs_, std::chrono::duration<double, std::milli>(now - lastFrame_).count());
    lastFrame_ = now;
    if (app.viewDraws() != lastDraws_) {
        statsViews_ += app.viewDraws() - lastDraws_;
        statsMs_ += app.viewMilliseconds();
        ++statsTimed_;
        lastDraws_ = app.viewDraws();
    }
    // A source the data panel is reading: the script goes on once it is read (as with a slow frame, the
    // GUI keeps drawing meanwhile).
    if (app.readingData()) return;
    const Command& c = commands_[current_];
    const std::string& cmd = c.words[0];
    const int step = step_++;
    auto rest = [&] {
        std::string s;
        for (std::size_t i = 1; i < c.words.size(); ++i) s += (i > 1 ? " " : "") + c.words[i];
        return s;
    };
    if (cmd == "click" || cmd == "rightclick" || cmd == "click-view" || cmd == "click-glyph") {
        if (step >= 2) next();
    } else if (cmd == "drag-view" || cmd == "drag") {
        if (step >= 12) next();
    } else if (cmd == "drag-path") {
        if (step >= 2 + (static_cast<int>(c.words.size() - 1) / 2 - 1) * kPathFrames || !app.widget("view")) next();
    } else if (cmd == "hover-glyph") {
        if (step >= 2) next();
    } else if (cmd == "wheel") {
        if (step >= 1) next();
    } else if (cmd == "key") {
        if (step >= (c.words.size() > 2 ? static_cast<int>(number(2)) : 1)) next();
    } else if (cmd == "wait") {
        if (step + 1 >= static_cast<int>(number(1))) next();
    } else if (cmd == "wait-hd") {
        if (app.viewMode() == RenderMode::HighDetail && app.viewSettled() && step >= 1) {
            next();
        } else if (!app.viewError().empty() && !app.viewBusy()) {
            fail("the view did not reach HD: " + app.viewError());
            next();
        } else if (step > 600) {
            fail("the view did not reach HD in 600 frames");
            next();
        }
    } else if (cmd == "screenshot" || cmd == "screenshot-view") {
        // A picture that cannot be written is a failed check; the script goes on.
        if (cmd == "screenshot") lastWindow_ = window;
        const RgbaImage& picture = cmd == "screenshot" ? window : app.viewImage();
        if (picture.pixels.empty()) fail(cmd == "screenshot" ? "no window image" : "no view image");
        else if (const std::string failed = app.saveScreenshot(c.words[1], picture); !failed.empty()) fail(failed);
        next();
    } else if (cmd == "record") {
        // like a screenshot: a film that cannot be started or written is a failed check; the script goes on
        const std::string failed = c.words[1] == "start" ? app.startRecording(c.words[2], "record start") : app.stopRecording();
        if (!failed.empty()) fail(failed);
        next();
    } else if (cmd == "mark") {
        marked_ = app.viewImage();
        next();
    } else if (cmd == "expect-view-changed" || cmd == "expect-view-same") {
        const double changed = changedPercent(app.viewImage(), marked_);
        const bool wantChange = cmd == "expect-view-changed";
        if (wantChange && changed < 0.05) fail(fmt::format("the 3D view did not change ({:.3f}% of pixels)", changed));
        if (!wantChange && changed >= 0.05) fail(fmt::format("the 3D view changed ({:.3f}% of pixels)", changed));
        next();
    } else if (cmd == "expect-pending") {
        const std::string got = app.pending() ? "yes" : "no";
        if (got != c.words[1]) fail(fmt::format("pending is {}, expected {}", got, c.words[1]));
        next();
    } else if (cmd == "expect-mapping" || cmd == "expect-applied") {
        const auto f = parseFeature(c.words[1]);
        if (!f) {
            fail("unknown feature " + c.words[1]);
        } else {
            const Binding& b = (cmd == "expect-mapping" ? app.mapping() : app.appliedMapping()).binding(*f);
            const std::string got = b.kind == Binding::Kind::Dimension ? app.table().column(b.column).name
                                    : b.kind == Binding::Kind::Constant ? fmt::format("{}", b.constant)
                                                                        : "none";
            if (got != c.words[2]) fail(fmt::format("{} is driven by {}, expected {}", c.words[1], got, c.words[2]));
        }
        next();
    } else if (cmd == "expect-selected") {
        const auto g = app.selectedGlyph();
        const std::uint32_t record = g ? app.scene().glyphs[*g].record : 0;
        const std::string got = !g ? "none" : record == kNoRecord ? "cluster" : std::to_string(record);
        if (got != c.words[1]) fail(fmt::format("selected record {}, expected {}", got, c.words[1]));
        next();
    } else if (cmd == "expect-detail") {
        if (app.detailText().find(rest()) == std::string::npos)
            fail(fmt::format("the detail text lacks \"{}\"; it reads:\n{}", rest(), app.detailText()));
        next();
    } else if (cmd == "expect-mode") {
        const std::string got = app.viewMode() == RenderMode::HighDetail ? "hd" : "nav";
        if (got != c.words[1]) fail(fmt::format("the view is in {} mode, expected {}", got, c.words[1]));
        next();
    } else if (cmd == "expect-glyphs") {
        if (app.scene().glyphs.size() != static_cast<std::size_t>(number(1)))
            fail(fmt::format("{} glyphs, expected {}", app.scene().glyphs.size(), c.words[1]));
        next();
    } else if (cmd == "scrub" || cmd == "expect-step") {
        timeCommand(app, c);
        next();
    } else if (cmd == "expect-not-blank") {
        const RgbaImage& img = window.pixels.empty() ? lastWindow_ : window;
        std::size_t lit = 0;
        std::set<std::uint32_t> colours;
        for (std::size_t i = 0; i < img.pixels.size(); i += 4) {
            if (img.pixels[i] + img.pixels[i + 1] + img.pixels[i + 2] > 30) ++lit;
            if (colours.size() < 1000)
                colours.insert(img.pixels[i] | img.pixels[i + 1] << 8 | static_cast<std::uint32_t>(img.pixels[i + 2]) << 16);
        }
        const double litPercent = img.pixels.empty() ? 0.0 : 100.0 * static_cast<double>(lit) / static_cast<double>(img.pixels.size() / 4);
        if (litPercent < 5.0 || colours.size() < 32)
            fail(fmt::format("the window looks blank: {:.1f}% lit pixels, {} colours", litPercent, colours.size()));
        next();
    } else if (cmd == "save-mapping") {
        try {
            app.saveMapping(c.words[1]);  // a file that cannot be written: a failed check, not the end
        } catch (const std::exception& e) {
            fail(e.what());
        }
        next();
    } else if (cmd == "load-mapping") {
        try {
            app.loadMapping(c.words[1]);
        } catch (const std::exception& e) {
            fail(e.what());
        }
        next();
    } else if (cmd == "map" || cmd == "select" || cmd == "expect-camera" || cmd == "wait-remote") {
        if (remoteCommand(app, c, step, now)) next();
    } else if (cmd == "panel" || cmd == "expect-panel") {
        panelCommand(app, c);
        next();
    } else if (cmd == "stats") {
        printStats(app, now);
        next();
    } else if (cmd == "quit") {
        current_ = commands_.size();
    } else {
        next();  // camera, type: one frame
    }
}

}  // namespace vol::viewer
