#pragma once
// `volumetrics render`'s flags and the steps of a picture, shared by the command (cmd_render.cpp,
// which writes the files) and the Python module's render and describe (python/), which parse the
// same flags: one table of names, defaults and checks.
#include <CLI/CLI.hpp>
#include <memory>
#include <optional>
#include <string>

#include "scene_options.h"
#include "vol/backend/backend.h"
#include "vol/base/image.h"
#include "vol/export/vector_overlay.h"
#include "vol/scene/frame/frame_list.h"
#include "vol/scene/frame/glyph_resources.h"

namespace vol::cli {

struct RenderOptions {
    SceneOptions scene;
    std::string out = "volumetrics.png";
    int orbit = 1;
    std::string backend{kReferenceBackend};
    bool gpuSlicing = false;
    std::string describe;
    StereoFlags stereo;
    std::string exportPath;
    int fps = 30;  // an .mp4 film's frames a second
};

/// Every flag of render but --composite (the MPI launcher's, distributed.h): the scene flags, -o,
/// --orbit, --fps, --backend, --gpu-slicing, --describe, the stereo flags and --export-records.
void addRenderOptions(CLI::App& cmd, RenderOptions& o);

/// The checks of render's flags among themselves, before any input is opened (the ignored scene
/// flags, --fps without a film, --gpu-slicing with the CPU, --stereo with a vector picture, --describe
/// with --stereo or not .json, a stereo pair over 64 megapixels). Sets the perspective a stereo pair needs. @returns the stereo settings.
/// @throws InputError naming the flag.
StereoSettings checkRenderFlags(const CLI::App& cmd, RenderOptions& o);

/// Refuses (InputError, --memory-budget) the pictures of one view, and a pair's, that would pass the
/// memory budget with what the process holds already.
void requireRenderMemory(const RenderOptions& o, const StereoSettings& pair);

/// The backend --backend names (auto: OpenGL where it runs on a GPU, else the CPU renderer, said on
/// stderr). @throws InputError for gl in a build without OpenGL, std::runtime_error (the
/// environment) when it cannot start.
std::unique_ptr<FrameBackend> makeRenderBackend(const RenderOptions& o);

/// Frame `f` of --orbit: the camera turned about the data, the cluster glyphs opened for it, each view
/// (both eyes of a stereo pair, composed) built into `frame` and drawn. `frame` holds the last view's list.
/// With `overlay` (a vector picture: SVG, PDF) the frame's overlay is moved there and the picture is the
/// glyph layer alone, transparent where no glyph is (export/vector_overlay.h).
RgbaImage renderFrame(BuiltScene& b, const RenderOptions& o, const StereoSettings& pair, FrameBackend& drawer, GlyphResources& resources,
                      int f, FrameList& frame, std::optional<VectorOverlay>* overlay = nullptr);

}  // namespace vol::cli
