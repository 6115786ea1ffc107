#pragma once
// Flags shared by the commands that build a scene: render, pick, bench.
#include <CLI/CLI.hpp>
#include <memory>
#include <string>

#include "commands.h"
#include "vol/data/normalize.h"
#include "vol/scene/camera.h"
#include "vol/scene/scene.h"

namespace vol::cli {

struct SceneOptions {
    SourceSpec source{.records = 50};
    std::size_t limit = 0;  // first N records of a file; 0 = all
    MappingOptions mapping;
    ScenePreferences prefs;
    std::string shading = "lambert";
    std::string colourMode = "hues";
    Camera camera;
    bool perspective = false;
    std::vector<float> target;
    int width = 640, height = 480;
    std::string mode = "hd";
    bool noLod = false;
};

void addSceneOptions(CLI::App& cmd, SceneOptions& o);

/// A built scene and what it was built from.
struct BuiltScene {
    Table table;
    std::unique_ptr<NormalizedTable> normalized;
    Mapping mapping;
    Scene scene;
    Camera camera;
    RenderMode mode;
};

/// Loads the source, resolves the mapping, makes the instances. @throws InputError.
BuiltScene buildScene(const SceneOptions& o);

}  // namespace vol::cli
