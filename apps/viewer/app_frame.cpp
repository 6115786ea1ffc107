// The viewer's frame: input, the sidebar of panels, the 3D view's window and the status bar.
#include <fmt/format.h>
#include <imgui.h>
#include <imgui_internal.h>  // BringWindowToDisplayBack: the view under the floating panels

#include <algorithm>
#include <cmath>

#include "app.h"
#include "remote_link.h"
#include "vol/base/text.h"
#include "vol/scene/overlay/plot_overlay.h"

namespace vol::viewer {

namespace {

constexpr float kStatusHeight = 26.0f;

}  // namespace

void App::frame() {
    ImGuiIO& io = ImGui::GetIO();
    const auto now = std::chrono::steady_clock::now();
    frameMs_ = 0.9 * frameMs_ + 0.1 * std::chrono::duration<double, std::milli>(now - lastFrame_).count();
    lastFrame_ = now;
    view_.place(std::nullopt);
    const float dt = std::clamp(io.DeltaTime, 0.0f, 0.25f);
    time_ += dt;
    widgets_.beginFrame();
    finishOpen();  // a source read since the last frame

    std::array<bool, kPanelCount> present{};
    for (std::size_t i = 0; i < kPanelCount; ++i) present[i] = panelPresent(static_cast<PanelId>(i));
    frameLayout_ = layout_.arrange(io.DisplaySize.x, io.DisplaySize.y, kStatusHeight, present);
    const Rect view = frameLayout_.view;  // what the docked panels leave
    const Camera before = previousCamera_;
    if (remote_) remote_->frame(*this);  // a driving viewer's commands, or the driven one's state
    if (!io.WantCaptureKeyboard) handleKeys(dt);
    if (view_.orbiting()) camera_.azimuth += 30.0f * dt;

    if (player_.advance(time_)) rebuildInstances();  // the animation's next step
    else if (moving()) moveGlyphs(), markSceneChanged();
    drawPanels();
    // Edits in the panels apply at once while live remap is on; a finished one (no slider held) goes
    // into the undo history.
    editChanged();
    if (!ImGui::IsAnyItemActive()) history_.commit();

    drawViewWindow(view, before);
    recordFrame();
    sonar(before);
    sound_.update();
    drawStatusBar();
    if (help_) drawHelp(view.x0, help_, widgets_);
    widgets_.endFrame();
    if (layoutDirty_ && !ImGui::IsAnyMouseDown()) saveLayoutFile();  // a drag finished, a menu choice: kept for the next run
    previousCamera_ = camera_;
    if (options_.onFrame && !options_.onFrame(*this)) quit_ = true;  // the walls' ranks failed: the viewer ends
}

// The 3D view: an image of the view framebuffer, with an invisible button taking the mouse.
void App::drawViewWindow(const Rect& view, const Camera& before) {
    ImGui::SetNextWindowPos(ImVec2(view.x0, view.y0));
    ImGui::SetNextWindowSize(ImVec2(view.x1 - view.x0, view.y1 - view.y0));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, 0.0f);
    // No background: the view's picture covers the window (a software rasterizer would blend both).
    ImGui::Begin("3D view", nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoBringToFrontOnFocus |
                     ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoScrollWithMouse | ImGuiWindowFlags_NoBackground);
    ImGui::BringWindowToDisplayBack(ImGui::GetCurrentWindow());  // a floating panel over the view takes the mouse
    handleViewMouse(view);
    const bool moved = camera_.azimuth != before.azimuth || camera_.elevation != before.elevation || camera_.zoom != before.zoom ||
                       camera_.distance != before.distance || camera_.target != before.target ||
                       camera_.projection != before.projection || camera_.fovY != before.fovY;
    if (moved) {
        view_.moved(time_);
        view_.redraw();
    }
    updateView(view);
    preview_.take();
    if (preview_.dirty())  // turned by the mouse
        preview_.draw(RenderMode::HighDetail, scene_, selection_.glyph(), camera_, view_.cpu(), async_, view_.renderer(), applied_.gpuSlicing);
    if (view_.hasTarget()) {
        // The picture itself is copied into the window's framebuffer under the GUI (drawViewBeneath):
        // drawn as an ImGui image it would be a blended, textured quad, dear on a software rasterizer.
        view_.place(Rect{view.x0, view.y0, view.x0 + static_cast<float>(view_.width()), view.y0 + static_cast<float>(view_.height())});
        // Legend of the mode, top right of the view.
        const bool hd = view_.mode() == RenderMode::HighDetail;
        const std::string tag = hd ? "HD" : "NAVIGATION";
        if (boxSelect_ || lassoSelect_)  // top left, clear of the legend: a drag selects
            ImGui::GetWindowDrawList()->AddText(ImVec2(view.x0 + 12, view.y0 + 8), IM_COL32(255, 220, 60, 255),
                                                boxSelect_ ? "BOX SELECT (B): drag to select, Shift adds, Ctrl removes"
                                                           : "LASSO SELECT (L): draw round the glyphs, Shift adds, Ctrl removes");
        ImGui::GetWindowDrawList()->AddText(ImVec2(view.x1 - 12 - ImGui::CalcTextSize(tag.c_str()).x, view.y0 + 8),
                                            hd ? IM_COL32(120, 255, 120, 255) : IM_COL32(255, 200, 80, 255), tag.c_str());
        // A view that could not be made (the memory budget): why, over the last picture.
        if (const std::string& error = view_.error(); !error.empty()) {
            const std::string text = "The 3D view could not be drawn: " + error;
            ImGui::GetWindowDrawList()->AddText(ImGui::GetFont(), ImGui::GetFontSize(), ImVec2(view.x0 + 12, view.y0 + 30),
                                                IM_COL32(255, 110, 90, 255), text.c_str(), nullptr, view.x1 - view.x0 - 24);
        }
    }
    ImGui::End();
    ImGui::PopStyleVar(2);
}

void App::handleKeys(float dt) {
    const ImGuiIO& io = ImGui::GetIO();
    if (io.KeyCtrl) {  // shortcuts: Ctrl+Z undo, Ctrl+Y (or Ctrl+Shift+Z) redo
        if (ImGui::IsKeyPressed(key::Z, false)) io.KeyShift ? redo() : undo();
        if (ImGui::IsKeyPressed(key::Y, false)) redo();
        return;
    }
    const float speed = 0.6f * dt / camera_.zoom;
    auto down = [&](int k) { return ImGui::IsKeyDown(k); };
    if (down(key::W)) camera_.target += camera_.forward() * speed;
    if (down(key::S)) camera_.target -= camera_.forward() * speed;
    if (down(key::D)) camera_.target += camera_.right() * speed;
    if (down(key::A)) camera_.target -= camera_.right() * speed;
    if (down(key::E)) camera_.target += camera_.up() * speed;
    if (down(key::Q)) camera_.target -= camera_.up() * speed;
    if (down(key::Left)) camera_.azimuth -= 60.0f * dt;
    if (down(key::Right)) camera_.azimuth += 60.0f * dt;
    if (down(key::Up)) camera_.elevation = std::min(89.0f, camera_.elevation + 60.0f * dt);
    if (down(key::Down)) camera_.elevation = std::max(-89.0f, camera_.elevation - 60.0f * dt);
    if (ImGui::IsKeyPressed(key::R, false)) view_.reslice();
    if (ImGui::IsKeyPressed(key::N, false)) view_.holdNavigation(!view_.holdingNavigation());
    if (ImGui::IsKeyPressed(key::B, false)) boxSelect_ = !boxSelect_, lassoSelect_ = false;
    if (ImGui::IsKeyPressed(key::L, false)) lassoSelect_ = !lassoSelect_, boxSelect_ = false;
    if (ImGui::IsKeyPressed(key::V, false)) {
        camera_.projection = camera_.projection == Projection::Orthographic ? Projection::Perspective : Projection::Orthographic;
        preferencesPanel_.followCamera(camera_);
    }
    if (ImGui::IsKeyPressed(key::Home, false) || ImGui::IsKeyPressed(key::H, false)) camera_ = homeCamera();
    if (ImGui::IsKeyPressed(key::P, false) || ImGui::IsKeyPressed(key::F12, false)) nextScreenshot();
    if (ImGui::IsKeyPressed(key::F1, false)) help_ = !help_;
    if (ImGui::IsKeyPressed(key::Escape, false)) quit_ = true;
}

void App::handleViewMouse(const Rect& view) {
    ImGuiIO& io = ImGui::GetIO();
    ImGui::SetCursorScreenPos(ImVec2(view.x0, view.y0));
    ImGui::InvisibleButton("view", ImVec2(view.x1 - view.x0, view.y1 - view.y0),
                           ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight | ImGuiButtonFlags_MouseButtonMiddle);
    widgets_.remember("view");
    const bool hovered = ImGui::IsItemHovered(), active = ImGui::IsItemActive();
    view_.setHeld(active);
    // Box selection (B): a left drag draws a box; on release the records whose glyph centres fall in it
    // are selected (Shift adds them, Ctrl removes them), hidden ones included.
    if (boxSelect_ && active && ImGui::IsMouseDragging(ImGuiMouseButton_Left)) {
        const ImVec2 a = io.MouseClickedPos[0], b = io.MousePos;
        ImDrawList* d = ImGui::GetWindowDrawList();
        d->AddRectFilled(ImVec2(std::min(a.x, b.x), std::min(a.y, b.y)), ImVec2(std::max(a.x, b.x), std::max(a.y, b.y)), IM_COL32(255, 220, 60, 40));
        d->AddRect(ImVec2(std::min(a.x, b.x), std::min(a.y, b.y)), ImVec2(std::max(a.x, b.x), std::max(a.y, b.y)), IM_COL32(255, 220, 60, 255));
    }
    if (boxSelect_ && hovered && ImGui::IsMouseReleased(ImGuiMouseButton_Left) && io.MouseDragMaxDistanceSqr[0] >= 16.0f) {
        const ImVec2 a = io.MouseClickedPos[0], b = io.MousePos;
        const SelectMode mode = io.KeyCtrl ? SelectMode::Remove : io.KeyShift ? SelectMode::Add : SelectMode::Replace;
        selectInBox(a.x - view.x0, a.y - view.y0, b.x - view.x0, b.y - view.y0, mode);
    }
    // Lasso selection (L): the drag's path, closed, selects the same way.
    if (lassoSelect_ && active && ImGui::IsMouseDragging(ImGuiMouseButton_Left)) {
        const glm::vec2 at(io.MousePos.x - view.x0, io.MousePos.y - view.y0);
        if (lasso_.empty()) lasso_.emplace_back(io.MouseClickedPos[0].x - view.x0, io.MouseClickedPos[0].y - view.y0);
        if (glm::distance(lasso_.back(), at) >= 2.0f && lasso_.size() < 4096) lasso_.push_back(at);
        std::vector<ImVec2> path;
        for (const glm::vec2& p : lasso_) path.emplace_back(view.x0 + p.x, view.y0 + p.y);
        ImGui::GetWindowDrawList()->AddPolyline(path.data(), static_cast<int>(path.size()), IM_COL32(255, 220, 60, 255), ImDrawFlags_Closed, 1.5f);
    }
    if (lassoSelect_ && hovered && ImGui::IsMouseReleased(ImGuiMouseButton_Left) && lasso_.size() >= 3) {
        const SelectMode mode = io.KeyCtrl ? SelectMode::Remove : io.KeyShift ? SelectMode::Add : SelectMode::Replace;
        selectInPolygon(lasso_, mode);
    }
    if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) lasso_.clear();
    if (!boxSelect_ && !lassoSelect_ && active && ImGui::IsMouseDragging(ImGuiMouseButton_Left)) {  // orbit
        camera_.azimuth -= 0.4f * io.MouseDelta.x;
        camera_.elevation = std::clamp(camera_.elevation + 0.4f * io.MouseDelta.y, -89.0f, 89.0f);
    }
    if (active && (ImGui::IsMouseDragging(ImGuiMouseButton_Right) || ImGui::IsMouseDragging(ImGuiMouseButton_Middle))) {  // pan
        const float worldPerPixel = 2.0f * camera_.halfHeight() / std::max(1.0f, view.y1 - view.y0);
        camera_.target -= camera_.right() * (io.MouseDelta.x * worldPerPixel);
        camera_.target += camera_.up() * (io.MouseDelta.y * worldPerPixel);
    }
    if (hovered && io.MouseWheel != 0.0f) {  // dolly
        camera_.zoom = std::clamp(camera_.zoom * std::pow(1.15f, io.MouseWheel), 0.05f, 200.0f);
    }
    // A click without a drag picks the glyph under the mouse (seed 13.3.1).
    if (hovered && ImGui::IsMouseReleased(ImGuiMouseButton_Left) && io.MouseDragMaxDistanceSqr[0] < 16.0f)
        selectAt(io.MousePos.x - view.x0 + 0.5f, io.MousePos.y - view.y0 + 0.5f);
    // The pointer on a glyph (not dragging): its tone, once per glyph entered, picked as it moves while a
    // tone is mapped; and, once the pointer has rested kHoverRest seconds, its record's values beside it
    // (one pick per rest, not one per frame).
    const bool moving = io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f;
    if (moving || !hovered || active) pointerRestSince_ = time_, restPicked_ = false;
    if (hovered && !active && soundMapped() && moving)
        hoverAt(io.MousePos.x - view.x0 + 0.5f, io.MousePos.y - view.y0 + 0.5f);
    else if (!hovered)
        sound_.hover(std::nullopt);
    if (hovered && !active && !restPicked_ && time_ - pointerRestSince_ >= kHoverRest) {
        restPicked_ = true;
        hoverAt(io.MousePos.x - view.x0 + 0.5f, io.MousePos.y - view.y0 + 0.5f);
    }
    if (hovered && !active && restPicked_ && sound_.hovered()) {
        const std::string text = hoverText();
        if (!text.empty()) ImGui::SetTooltip("%s", text.c_str());
    }
}

std::string App::hoverText() const {
    const std::optional<std::size_t> g = sound_.hovered();
    if (!g || *g >= scene_.glyphs.size()) return "";
    const std::size_t record = scene_.glyphs[*g].record;
    if (record >= table_.rows()) return "";  // a cluster glyph stands for many: its account is a click away
    std::string text = fmt::format("record {}", record);
    constexpr std::size_t kShown = 16;  // a tooltip, not a table: the rest is a click away
    for (std::size_t c = 0; c < table_.columnCount() && c < kShown; ++c) {
        const Column& col = table_.column(c);
        text += fmt::format("\n{} = {}", shownText(col.name, 60), col.isMissing(record) ? std::string("(missing)") : shownText(col.rawText(record), 60));
    }
    if (table_.columnCount() > kShown) text += fmt::format("\n... {} more columns (click for all)", table_.columnCount() - kShown);
    return text;
}

Camera App::homeCamera() const {
    Camera c = options_.camera;
    const StereoMode stereo = applied_.stereo.mode;
    if (stereo != StereoMode::Off) c.projection = Projection::Perspective;  // a pair is seen in perspective
    if (!options_.frameCamera || !view_.hasTarget()) return c;
    int w = 0, h = 0;  // framed for one eye's picture (side by side, top and bottom: the legend beside the pair)
    stereoViewEyes(stereo, scene_, view_.width(), view_.height(), w, h);
    const bool split = stereo == StereoMode::SideBySide || stereo == StereoMode::TopBottom;
    return frameCamera(c, scene_, w, h, split ? OverlayPart::Plot : OverlayPart::All);
}

void App::updateView(const Rect& view) {
    const int w = std::max(16, static_cast<int>(view.x1 - view.x0)), h = std::max(16, static_cast<int>(view.y1 - view.y0));
    if (view_.resize(w, h)) camera_ = homeCamera();
    const RenderMode want = view_.wanted(time_, applied_);
    if (view_.needsFrame(want)) {
        ViewRequest r = view_.request(want, scene_, camera_, applied_);
        r.selection = selection_.box(scene_);
        if (view_.cpu() && !scene_.glyphs.empty()) preview_.request(r, scene_, selection_.glyph(), camera_);
        view_.submit(std::move(r));
    }
    if (!view_.present()) return;  // no frame the worker finished since
    // The preview, navigating while the view is, in detail when it is: drawn with the view by the CPU
    // renderer's worker, here by OpenGL.
    if (!view_.cpu()) preview_.draw(view_.mode(), scene_, selection_.glyph(), camera_, false, async_, view_.renderer(), applied_.gpuSlicing);
    else preview_.show(view_.shown());
}

// The run bar (seed 12.6.1: the Run button, strong and larger than the others), always in sight.
void App::drawRunBar() {
    const bool pendingNow = pending();
    ImGui::PushStyleColor(ImGuiCol_Button, pendingNow ? ImVec4(0.85f, 0.25f, 0.10f, 1.0f) : ImVec4(0.55f, 0.20f, 0.10f, 1.0f));
    ImGui::PushStyleColor(ImGuiCol_ButtonHovered, ImVec4(0.95f, 0.35f, 0.15f, 1.0f));
    if (ImGui::Button("Run", ImVec2(90, 2 * ImGui::GetFrameHeight()))) run();
    ImGui::PopStyleColor(2);
    widgets_.remember("button:run");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("map the features and preferences set in the panels onto the glyphs");
    ImGui::SameLine();
    ImGui::BeginGroup();
    bool live = history_.live();
    if (ImGui::Checkbox("live remap", &live)) setLiveRemap(live);
    widgets_.remember("button:live-remap");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("on: every change shows at once; off: changes wait for Run (slow machines, large data)");
    ImGui::SameLine();
    ImGui::BeginDisabled(!history_.canUndo());
    if (ImGui::Button("Undo")) undo();
    ImGui::EndDisabled();
    widgets_.remember("button:undo");
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("Ctrl+Z: undo the last mapping or preference change");
    ImGui::SameLine();
    ImGui::BeginDisabled(history_.redoDepth() == 0);
    if (ImGui::Button("Redo")) redo();
    ImGui::EndDisabled();
    widgets_.remember("button:redo");
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("Ctrl+Y: redo");
    ImGui::SameLine();
    if (ImGui::Button("Help (F1)")) help_ = !help_;
    widgets_.remember("button:help");
    ImGui::SameLine();
    drawPanelsMenu();
    if (pendingNow) ImGui::TextColored(ImVec4(1.0f, 0.6f, 0.3f, 1.0f), "changes wait for Run");
    else ImGui::TextDisabled(history_.live() ? "changes show at once" : "nothing to run");
    ImGui::SameLine();
    filter_.drawQuickFind(*this, widgets_);  // find without unfolding the panels, on the bar's second line
    ImGui::EndGroup();
}

void App::drawStatusBar() {
    ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(ImVec2(0, io.DisplaySize.y - kStatusHeight));
    ImGui::SetNextWindowSize(ImVec2(io.DisplaySize.x, kStatusHeight));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(8, 4));
    ImGui::Begin("status", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings);
    const double viewMs = view_.milliseconds(), viewFps = viewMs > 0 ? 1000.0 / viewMs : 0.0;
    const std::string tone = sound_.toneText(time_);
    const auto [done, total] = view_.progress();
    std::string working = view_.building() ? total > 0 ? fmt::format(" | slicing {}/{}", done, total) : std::string(" | building")
                                           : std::string();
    if (readingData()) working += " | reading data";
    const ViewResult& shown = view_.shown();
    const FrameCounts& c = shown.counts;
    const double mib = 1.0 / (1024.0 * 1024.0);
    if (messageIsError_ && !message_.empty()) {
        ImGui::TextColored(ImVec4(1.0f, 0.55f, 0.4f, 1.0f), "%s", message_.c_str());
        ImGui::SameLine();
    }
    ImGui::Text("%s | %zu %s glyphs (%zu impostors, %zu stacks, %zu near) | 3D frame %.1f ms (%.1f fps, slicing %.0f ms)%s | UI %.0f fps | "
                "templates %.1f MiB (unreduced %.1f) | %s | %s%s",
                view_.mode() == RenderMode::HighDetail ? "HD" : "navigation", scene_.glyphs.size(), std::string(scene_.type->name()).c_str(),
                c.impostors, c.stacks, c.volumes, viewMs, viewFps, view_.sliceMilliseconds(), working.c_str(),
                frameMs_ > 0 ? 1000.0 / frameMs_ : 0.0, static_cast<double>(shown.templateBytes) * mib,
                static_cast<double>(shown.unsharedTemplateBytes) * mib, view_.cpu() ? "CPU renderer" : "OpenGL", glRenderer_.c_str(),
                tone.c_str());
    if (remote_) {
        ImGui::SameLine();
        ImGui::Text("| %s", remote_->status().c_str());
    }
    ImGui::End();
    ImGui::PopStyleVar();
}

}  // namespace vol::viewer
