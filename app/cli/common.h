#pragma once

// What the lpg-cli commands share: the parsed command line, exit codes, plan loading, message
// printing and the powertrain variants of a run (main.cpp); the ensemble commands live in
// ensemblecommands.cpp.

#include "core/messages.h"
#include "io/library.h"
#include "machines/machinejson.h"
#include "plan/plan.h"
#include "powertrain/powertrainconfig.h"

#include <initializer_list>
#include <map>
#include <string>
#include <vector>

namespace lpg::cli {

// Exit codes (documented in --help and the README).
enum Exit : int {
    kOk = 0,        // success (warnings may have been printed)
    kPlanError = 1, // the plan or machine has errors; nothing was written
    kUsage = 2,     // bad command line
    kIoError = 3    // a file could not be read or written
};

struct Args {
    std::string command;
    std::vector<std::string> positional;
    std::map<std::string, std::string> options;
    std::vector<std::string> powertrains; //!< every --powertrain, in order
    bool quiet = false;
};

struct Loaded {
    io::LoadedPlan plan;
    PresetCatalog presets;
    int exitCode = kOk;
};

//! Prints "lpg-cli: why" and the --help hint; returns kUsage.
int usageError(const std::string& why);
//! Prints the messages (errors to stderr); with `quiet` only the errors.
void printMessages(const Messages& m, bool quiet);
//! "n adjustment(s), n warning(s), n error(s)".
std::string countsLine(const Messages& m);
//! Loads presets and the plan (a file or a bundled example id); prints errors.
Loaded loadPlan(const std::string& arg);
//! A whole string as a number.
bool parseNumber(const std::string& s, double& out);
//! The powertrain variants of a run: --powertrain replaces the plan's "powertrain"/"compare".
std::vector<pt::PowertrainConfig> runVariants(const Args& a, const Plan& plan, Messages& msgs);
//! Writes `text` to `path` atomically; prints the error and returns false on failure.
bool writeText(const std::string& path, const std::string& text);

//! The value of an option, or nullptr.
const std::string* option(const Args& a, const char* name);
//! The output files of the command that are given: checked before anything is computed.
bool checkOutputs(const Args& a, std::initializer_list<const char*> names);

int cmdEnsemble(const Args& a);
int cmdFleet(const Args& a);
int cmdCompare(const Args& a);
int cmdDerive(const Args& a);
int cmdMerge(const Args& a);

} // namespace lpg::cli
