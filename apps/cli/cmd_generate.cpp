#include <fmt/format.h>

#include <memory>

#include "commands.h"
#include "vol/base/error.h"
#include "vol/data/csv_writer.h"
#include "vol/data/two_sphere.h"

namespace vol::cli {

void addGenerateCommand(CLI::App& app) {
    struct Options {
        std::string dataset;
        TwoSphereSettings settings;
        std::string out;
    };
    auto o = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand("generate", "Write a generated data set as CSV");
    cmd->add_option("dataset", o->dataset, "Data set: 2sphere")->required();
    cmd->add_option("-n,--records", o->settings.records, "Number of records")->capture_default_str();
    cmd->add_option("--seed", o->settings.seed, "Random seed")->capture_default_str();
    cmd->add_option("-o,--out", o->out, "Output CSV file")->required();
    cmd->callback([o] {
        if (o->dataset != "2sphere") throw InputError(fmt::format("unknown data set \"{}\"; data sets: 2sphere", o->dataset));
        writeCsv(o->out, generateTwoSphere(o->settings));
        fmt::print(stderr, "wrote {} records to {}\n", o->settings.records, o->out);
    });
}

}  // namespace vol::cli
