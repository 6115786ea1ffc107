// `volumetrics pick`: prints what pick.h finds.
#include <fmt/format.h>

#include <memory>

#include "distributed.h"
#include "pick.h"

namespace vol::cli {

void addPickCommand(CLI::App& app) {
    auto o = std::make_shared<PickOptions>();
    CLI::App* cmd = app.add_subcommand("pick", "Print the record drawn at an image pixel (same scene flags as render)");
    addPickOptions(*cmd, *o);
    cmd->callback([o, cmd] {
        checkPickFlags(*cmd, *o);
        requireOneProcess("pick");
        fmt::print("{}", runPick(*cmd, *o));
    });
}

}  // namespace vol::cli
