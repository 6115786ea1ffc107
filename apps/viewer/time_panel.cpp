#include "time_panel.h"

#include <fmt/format.h>
#include <imgui.h>

#include <algorithm>

#include "vol/base/error.h"
#include "vol/base/text.h"

namespace vol::viewer {

void TimePlayer::reset(const Table& table, const AnimationSpec& spec) {
    animation_.reset();
    error_.clear();
    step_ = startStep_ = 0;
    playing_ = false;
    if (spec.column.empty()) return;
    try {
        animation_ = Animation::make(table, spec);
    } catch (const InputError& e) {
        error_ = fmt::format("no animation: {}", e.what());
    }
}

bool TimePlayer::show(std::size_t k, double now) {
    if (!animation_) return false;
    k = std::min(k, animation_->steps() - 1);
    const bool changed = k != step_;
    step_ = startStep_ = k;
    startTime_ = now;
    return changed;
}

void TimePlayer::play(bool on, double now) {
    if (!animation_) return;
    playing_ = on;
    startStep_ = step_;
    startTime_ = now;
}

bool TimePlayer::advance(double now) {
    if (!animation_ || !playing_) return false;
    const std::size_t k = playedStep(startStep_, now - startTime_ + 1e-9, stepsPerSecond_, animation_->steps());
    if (k == step_) return false;
    step_ = k;
    return true;
}

bool TimePlayer::draw(double now, WidgetMap& widgets) {
    if (!animation_) {
        if (!error_.empty()) ImGui::TextWrapped("%s", error_.c_str());
        return false;
    }
    const Animation& a = *animation_;
    bool changed = false;
    if (ImGui::Button(playing_ ? "Pause" : "Play", ImVec2(70, 0))) play(!playing_, now);
    widgets.remember("button:play");
    ImGui::SameLine();
    if (ImGui::Button("<")) changed |= show(step_ == 0 ? 0 : step_ - 1, now);
    widgets.remember("button:step-back");
    ImGui::SameLine();
    if (ImGui::Button(">")) changed |= show(step_ + 1, now);
    widgets.remember("button:step-next");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(160);
    float speed = static_cast<float>(stepsPerSecond_);
    if (ImGui::SliderFloat("steps/s", &speed, 0.25f, 30.0f, "%.2f", ImGuiSliderFlags_Logarithmic)) {
        startStep_ = step_, startTime_ = now;
        stepsPerSecond_ = speed;
    }
    widgets.remember("slider:speed");
    int k = static_cast<int>(step_);
    ImGui::SetNextItemWidth(-1);
    const std::string label = fmt::format("{} <= {}", shownText(a.columnName(), 40), a.valueText(step_));
    if (ImGui::SliderInt("##step", &k, 0, static_cast<int>(a.steps()) - 1, label.c_str())) changed |= show(static_cast<std::size_t>(k), now);
    widgets.remember("slider:step");
    ImGui::TextDisabled("step %zu of %zu%s%s", step_ + 1, a.steps(), a.binned() ? " (equal bins)" : "",
                        a.tracked() ? " | each identity at its latest record" : " | records appear");
    return changed;
}

}  // namespace vol::viewer
