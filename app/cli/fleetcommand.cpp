// lpg-cli fleet (fleet.md §3): a region's annual energy per carrier and its hourly load curve.

#include "common.h"

#include "fleet/fleet.h"
#include "io/fleetio.h"
#include "io/library.h"
#include "json/jsonwriter.h"

#include <cmath>
#include <filesystem>
#include <iostream>

namespace lpg::cli {

int cmdFleet(const Args& a) {
    if (a.positional.size() != 1)
        return usageError("fleet needs exactly one SCENARIO (*.lpg-fleet.json)");
    fleet::GroupBy by = fleet::GroupBy::Carrier;
    if (const std::string* v = option(a, "--by")) {
        if (*v == "class")
            by = fleet::GroupBy::Class;
        else if (*v == "category")
            by = fleet::GroupBy::Category;
        else if (*v != "carrier")
            return usageError("--by must be 'class', 'category' or 'carrier', got '" + *v + "'");
    }
    unsigned threads = 0;
    if (const std::string* v = option(a, "--threads")) {
        double t = 0;
        if (!parseNumber(*v, t) || t != std::floor(t) || t < 1 || t > 1024)
            return usageError("--threads needs a whole number in [1, 1024], got '" + *v + "'");
        threads = static_cast<unsigned>(t);
    }
    if (!checkOutputs(a, {"--summary", "--hourly"}))
        return kIoError;
    // A file, or the id of a bundled scenario ("example_region").
    std::string path = a.positional[0];
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) {
        const std::string bundled = io::dataDirectory() + "/fleets/" + path + ".lpg-fleet.json";
        if (std::filesystem::exists(bundled, ec))
            path = bundled;
    }
    const io::FleetRun run = io::runFleetFile(path, threads);
    printMessages(run.messages, a.quiet);
    if (!run.ok()) {
        std::cerr << countsLine(run.messages) << "; no file was written\n";
        const bool ioError =
            !run.messages.items().empty() && run.messages.items().front().code == "io.read";
        return ioError ? kIoError : kPlanError;
    }
    if (const std::string* path = option(a, "--summary")) {
        const bool csv = path->size() > 4 && path->compare(path->size() - 4, 4, ".csv") == 0;
        const std::string text =
            csv ? fleet::annualCsv(run.scenario, run.result, run.calendar)
                : json::write(fleet::resultJson(run.scenario, run.result, run.calendar)) + "\n";
        if (!writeText(*path, text))
            return kIoError;
    }
    if (const std::string* path = option(a, "--hourly"))
        if (!writeText(*path, fleet::hourlyCsv(run.scenario, run.result, run.calendar, by)))
            return kIoError;
    if (!a.quiet)
        std::cout << fleet::annualTable(run.scenario, run.result, run.calendar);
    return kOk;
}

} // namespace lpg::cli
