#include <fmt/format.h>

#include <memory>

#include "commands.h"
#include "distributed.h"
#include "vol/base/error.h"
#include "vol/base/output_path.h"
#include "vol/base/progress.h"
#include "vol/base/text.h"
#include "vol/data/csv_writer.h"
#include "vol/data/two_sphere.h"
#include "vol/base/standard_streams.h"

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
    cmd->add_option("-n,--records", o->settings.records, "Number of records")->capture_default_str()->check(wholeNumber());
    cmd->add_option("--seed", o->settings.seed, "Random seed")->capture_default_str()->check(wholeNumber());
    cmd->add_option("-o,--out", o->out, "Output CSV file (.tsv: tab-separated)")->required()->check(nonEmpty("an output file name"));
    cmd->callback([o] {
        requireOneProcess("generate");
        if (o->dataset != "2sphere") throw InputError(fmt::format("unknown data set {}; data sets: 2sphere", quotedText(o->dataset)));
        checkOutputPath(o->out, "-o");
        Table table = [&] {
            PhaseProgress progress(fmt::format("generating {} records", o->settings.records));
            return generateTwoSphere(o->settings);
        }();
        {
            PhaseProgress progress(fmt::format("writing {}", o->out));
            writeCsv(o->out, table);
        }
        note("wrote {} records to {}\n", o->settings.records, shownText(o->out, 256));
    });
}

}  // namespace vol::cli
