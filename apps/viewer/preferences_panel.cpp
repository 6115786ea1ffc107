// The viewer's "Preferences" panel: every control edits the panels' settings; they reach the 3D view
// at once while live remap is on, else on Run (App::apply decides what has to be rebuilt).
#include <imgui.h>

#include <algorithm>
#include <string>

#include "panels.h"
#include "vol/base/validate.h"
#include "sound.h"
#include "view_state.h"

namespace vol::viewer {

void PreferencesPanel::draw(Settings& edit, Camera& camera, bool generated, const Sound& sound, bool soundUnmapped, WidgetMap& widgets) {
    ScenePreferences& p = edit.prefs;
    int records = static_cast<int>(edit.records);
    // Applied on Enter or the +/- buttons, not on every keystroke (a 2sphere table is generated anew).
    if (ImGui::InputInt(generated ? "records (2sphere)" : "records (first N, 0 = all)", &records, 50, 1000,
                        ImGuiInputTextFlags_EnterReturnsTrue))
        edit.records = static_cast<std::size_t>(std::clamp(records, generated ? 1 : 0, 1'000'000));
    widgets.remember("pref:records");
    ImGui::SliderFloat("glyph size", &p.glyphSize, 0.005f, 0.2f, "%.3f");
    ImGui::SliderInt("volume resolution", &p.resolution, 16, 128);
    ImGui::SliderInt("HD planes", &p.slicing.planes, 4, 128);
    ImGui::SliderInt("HD texture", &p.slicing.textureSize, 16, 256);
    ImGui::SliderInt("slab samples", &p.slicing.slabSamples, 1, 8);
    ImGui::SliderInt("nav planes", &p.navigation.planes, 4, 64);
    ImGui::SliderInt("nav texture", &p.navigation.textureSize, 16, 128);
    ImGui::SliderInt("template levels", &p.templateLevels, 2, 128);
    ImGui::SliderInt("pose levels", &p.poseLevels, 2, 64);
    widgets.remember("pref:pose-levels");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("steps of each pose angle (tilt, heading, spin): glyphs on one step share slices");
    int shading = p.slicing.shading == Shading::Lambert ? 0 : p.slicing.shading == Shading::DepthGrading ? 1 : 2;
    if (ImGui::Combo("shading", &shading, "Lambert\0depth grading\0none\0"))
        p.slicing.shading = shading == 0 ? Shading::Lambert : shading == 1 ? Shading::DepthGrading : Shading::None;
    int pattern = static_cast<int>(p.texturePattern);
    if (ImGui::Combo("texture pattern", &pattern, "noise\0stripes\0dots\0")) p.texturePattern = static_cast<TexturePattern>(pattern);
    widgets.remember("pref:texture-pattern");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("what the texture feature draws: its value sets the pattern's granularity, texture_orientation its turn");
    int stereo = static_cast<int>(edit.stereo.mode);
    if (ImGui::Combo("stereo", &stereo, "off\0anaglyph (red-cyan)\0side by side\0top and bottom\0")) edit.stereo.mode = static_cast<StereoMode>(stereo);
    widgets.remember("pref:stereo");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("the 3D view as a stereo pair, in perspective, with off-axis frusta (picking uses the middle eye)");
    if (edit.stereo.mode != StereoMode::Off) {
        ImGui::SliderFloat("eye separation", &edit.stereo.separation, 0.0f, 0.5f, edit.stereo.separation > 0.0f ? "%.3f" : "default");
        ImGui::SliderFloat("focal distance", &edit.stereo.focalDistance, 0.0f, 10.0f, edit.stereo.focalDistance > 0.0f ? "%.2f" : "default");
    }
    ImGui::SliderFloat("ambient", &p.ambient, 0.0f, 1.0f);
    ImGui::SliderFloat("specular exponent", &p.specularExponent, 1.0f, 128.0f);
    int colourMode = p.colours.mode == ColourMode::Viridis ? 1 : 0;
    if (ImGui::Combo("colours", &colourMode, "two hues per part\0viridis\0"))
        p.colours.mode = colourMode == 1 ? ColourMode::Viridis : ColourMode::Hues;
    ImGui::SliderInt("quantize colours", &p.colours.quantizeSteps, 0, 6);
    ImGui::SliderFloat("glass opacity", &p.colours.glassOpacity, 0.0f, 1.0f);
    widgets.remember("pref:glass-opacity");
    ImGui::Checkbox("grid and axes", &p.grid);
    widgets.remember("pref:grid");
    if (ImGui::Combo("projection", &projection_, "orthographic\0perspective\0"))
        camera.projection = projection_ == 0 ? Projection::Orthographic : Projection::Perspective;
    ImGui::Checkbox("HD by GPU slicing (template volumes in the shader)", &edit.gpuSlicing);
    widgets.remember("pref:gpu-slicing");
    ImGui::Checkbox("navigation mode while moving", &edit.navWhileMoving);
    widgets.remember("pref:nav-while-moving");
    ImGui::Checkbox("HD when motion stops", &edit.hdWhenStopped);
    ImGui::Checkbox("navigate at half resolution", &edit.halfNavigation);
    widgets.remember("pref:half-navigation");
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("the CPU renderer draws the moving view at half its size, shown enlarged (HD at rest is full size)");
    ImGui::SliderFloat("rest before HD (s)", &edit.stillSeconds, 0.05f, 2.0f);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("While a mouse button is held on the view; once it is released, HD follows %.1f s after the camera stops",
                          ViewState::kRestAfterRelease);
    ImGui::Checkbox("HD while moving where it keeps up", &edit.hdWhileMovingFits);
    widgets.remember("pref:hd-while-moving");
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("while the camera moves, HD instead of navigation as long as an HD frame of a new view takes at most "
                          "%.0f ms to build and draw", edit.hdMovingBudgetMs);
    // Levels of detail (DESIGN 10): impostors far, more planes near.
    ImGui::SliderFloat("impostors below (px)", &p.lod.impostorPixels, 0.0f, 64.0f, "%.0f");
    widgets.remember("pref:impostor-pixels");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("a glyph whose cube is narrower than this on screen is drawn as an impostor (0: never)");
    ImGui::SliderFloat("add planes beyond (px apart)", &p.lod.nearSpacing, 0.0f, 16.0f, "%.1f");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("HD: a glyph whose planes would lie farther apart on screen is sliced with more (0: never)");
    ImGui::SliderFloat("near plane spacing (px)", &p.lod.planePixels, 0.5f, 8.0f, "%.1f");
    ImGui::SliderInt("near max planes", &p.lod.maxPlanes, 16, 1024);
    ImGui::Checkbox("near glyphs from the formula", &p.lod.nearFormula);
    widgets.remember("pref:near-formula");
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("HD: a near glyph's samples from its type's formula, smooth at any size (off: the template's voxels, whose steps show close "
                          "up)");
    // Navigation level of detail (DESIGN 5): fewer planes for glyphs small on screen.
    ImGui::Checkbox("navigation LOD", &p.navigationLod.enabled);
    ImGui::SliderFloat("LOD pixels per plane", &p.navigationLod.pixelsPerPlane, 1.0f, 8.0f, "%.1f");
    ImGui::SliderInt("LOD min planes", &p.navigationLod.minPlanes, 1, 64);
    drawSound(edit, sound, soundUnmapped, widgets);
    drawPicture(p, widgets);
}

void PreferencesPanel::drawSound(Settings& edit, const Sound& sound, bool soundUnmapped, WidgetMap& widgets) {
    ImGui::Separator();
    ImGui::TextUnformatted("Sound");
    ImGui::Checkbox("tones on hover and pick", &edit.sound);
    widgets.remember("pref:sound");
    ImGui::SameLine();
    ImGui::Checkbox("sonar while flying", &edit.sonar);
    widgets.remember("pref:sonar");
    ImGui::Checkbox("density sonar", &edit.densitySonar);
    widgets.remember("pref:density-sonar");
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("as the camera moves: a tone whose pitch rises with the records within 15 degrees ahead (lowest: none, highest: all)");
    ImGui::SameLine();
    int mode = static_cast<int>(edit.densitySonarMode);
    ImGui::RadioButton("pitch", &mode, static_cast<int>(audio::SonarMode::Pitch));
    widgets.remember("pref:density-pitch");
    ImGui::SameLine();
    ImGui::RadioButton("rate", &mode, static_cast<int>(audio::SonarMode::Rate));
    widgets.remember("pref:density-rate");
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("as the camera moves: clicks, 1 to 20 a second, faster with more records within 15 degrees ahead (none ahead: silence)");
    edit.densitySonarMode = static_cast<audio::SonarMode>(mode);
    int timbre = static_cast<int>(edit.tone.timbre);
    std::string items;
    for (audio::Timbre t : audio::kTimbres) items += std::string(audio::timbreName(t)) + '\0';
    if (ImGui::Combo("timbre", &timbre, items.c_str())) edit.tone.timbre = static_cast<audio::Timbre>(timbre);
    widgets.remember("pref:timbre");
    float low = edit.tone.lowHz;
    if (ImGui::SliderFloat("lowest note (Hz)", &low, 55.0f, 880.0f, "%.0f", ImGuiSliderFlags_Logarithmic)) edit.tone.lowHz = low;
    ImGui::SliderFloat("octaves", &edit.tone.octaves, 0.5f, 4.0f, "%.1f");
    ImGui::Checkbox("semitones", &edit.tone.semitones);
    ImGui::TextDisabled("the sound feature sets the pitch; tones come from where the glyph is");
    ImGui::TextWrapped("%s", sound.status().c_str());
    if (soundUnmapped) ImGui::TextDisabled("map the sound feature to hear tones");
}

// Last in the panel, so that the widgets above stay where scripts and tests find them.
void PreferencesPanel::drawPicture(ScenePreferences& p, WidgetMap& widgets) {
    ImGui::Separator();
    ImGui::TextUnformatted("Picture");
    int background = static_cast<int>(p.background);
    if (ImGui::Combo("background", &background, "black\0white\0grey\0")) p.background = static_cast<Background>(background);
    widgets.remember("pref:background");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("the 3D view's background; the legend, axes and text follow it");
    int rim = static_cast<int>(p.rim);
    if (ImGui::Combo("glyph rim", &rim, "auto (not on black)\0on\0off\0")) p.rim = static_cast<Rim>(rim);
    widgets.remember("pref:rim");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("a thin outline around the glyphs in the background's opposite colour (seed 2.2.1)");
    ImGui::Checkbox("texture and specular at the top right", &p.topRight);
    widgets.remember("pref:top-right");
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("seed 2.2.1: a small glyph (an impostor) shows its texture and specular only in its top-right quarter on screen");
    // Automatic clustering of far regions (scene/cluster/clusters.h): off by default; the threshold kept while off.
    bool autoCluster = p.autoCluster > 0.0f;
    if (autoCluster) autoClusterGlyphsPerPixel_ = p.autoCluster;
    if (ImGui::Checkbox("cluster far regions", &autoCluster)) p.autoCluster = autoCluster ? autoClusterGlyphsPerPixel_ : 0.0f;
    widgets.remember("pref:auto-cluster");
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("regions of a grid over the data drawn as one cluster glyph each while their records would be denser on screen than "
                          "the glyphs per pixel below (the far part of the view); nearer, they open (not with the Find panel's clusters)");
    ImGui::BeginDisabled(!autoCluster);
    if (ImGui::SliderFloat("glyphs per pixel", &autoClusterGlyphsPerPixel_, static_cast<float>(rules::kGlyphsPerPixel.lo), 10.0f, "%.3g",
                           ImGuiSliderFlags_Logarithmic) && autoCluster)
        p.autoCluster = autoClusterGlyphsPerPixel_;
    widgets.remember("pref:auto-cluster-density");
    ImGui::EndDisabled();
}

}  // namespace vol::viewer
