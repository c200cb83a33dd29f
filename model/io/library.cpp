#include "library.h"

#include "core/text.h"
#include "io/files.h"
#include "plan/listingimport.h"
#include "plan/planjson.h"
#include "plan/planvalidator.h"
#include "json/jsonparser.h"
#include "json/jsonwriter.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#if defined(__unix__)
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#endif

#ifndef LPG_INSTALL_DATA_DIR
#define LPG_INSTALL_DATA_DIR ""
#endif

namespace fs = std::filesystem;

namespace lpg::io {

namespace {

bool isDataDir(const fs::path& p) {
    std::error_code ec;
    return fs::is_directory(p / "machines", ec);
}

std::vector<std::string> listFiles(const fs::path& dir, const std::string& suffix) {
    std::vector<std::string> out;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
        const std::string name = e.path().filename().string();
        if (e.is_regular_file(ec) && name.size() > suffix.size() &&
            name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
            out.push_back(e.path().string());
    }
    std::sort(out.begin(), out.end());
    return out;
}

//! io::readFile for the data files and plans read on every run: a regular file that opens and
//! reads without trouble is read with POSIX calls; anything else (missing, a directory, too
//! large, unreadable, not a regular file) is left to io::readFile, so every message is its.
//! Why: io::readFile goes through QFile, whose first use in a process costs ~1 ms (QtCore's
//! file engine warming up) — as much as reading and parsing all the presets.
std::optional<std::string> readDataFile(const std::string& path, std::string& error,
                                        std::size_t maxBytes = 512u << 20) {
#if defined(__unix__)
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd >= 0) {
        std::optional<std::string> data;
        struct stat st {};
        if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) &&
            static_cast<std::size_t>(st.st_size) <= maxBytes) {
            std::string text(static_cast<std::size_t>(st.st_size), '\0');
            std::size_t got = 0;
            while (got < text.size()) {
                const ssize_t n = ::read(fd, text.data() + got, text.size() - got);
                if (n <= 0)
                    break;
                got += static_cast<std::size_t>(n);
            }
            if (got == text.size())
                data = std::move(text);
        }
        ::close(fd);
        if (data)
            return data;
    }
#endif
    return readFile(path, error, maxBytes);
}

//! Reads and parses every *.json of `dir` in name order and hands each to `use(path, value)`; a
//! file that does not read or parse is an error message ("io.read", "io.syntax") and skipped.
template <class Use>
void forEachJsonFile(const fs::path& dir, Messages& messages, Use use) {
    for (const std::string& path : listFiles(dir, ".json")) {
        std::string error;
        auto text = readDataFile(path, error);
        if (!text) {
            messages.add({Severity::Error, error, -1, "", std::nullopt, "io.read"});
            continue;
        }
        json::ParseResult r = json::parse(*text);
        if (!r) {
            messages.add({Severity::Error, path + ": " + r.error->toString(), -1, "", std::nullopt,
                          "io.syntax"});
            continue;
        }
        use(path, r.value);
    }
}

} // namespace

std::string dataDirectory() {
    if (const char* env = std::getenv("LPG_DATA_DIR"); env && *env && isDataDir(env))
        return env;
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        const fs::path candidate = exe.parent_path().parent_path() / "share" / "lpg";
        if (isDataDir(candidate))
            return candidate.string();
    }
    if (isDataDir(LPG_INSTALL_DATA_DIR))
        return LPG_INSTALL_DATA_DIR;
    return {};
}

std::vector<std::string> examplePlanPaths() {
    const std::string dir = dataDirectory();
    if (dir.empty())
        return {};
    return listFiles(fs::path(dir) / "examples", ".lpg.json");
}

std::string examplePlanPath(const std::string& id) {
    for (const std::string& p : examplePlanPaths())
        if (fs::path(p).filename().string() == id + ".lpg.json")
            return p;
    return {};
}

std::string defaultExampleId() {
    return "material_handler_cycle";
}

PresetCatalog loadPresets(Messages& messages) {
    PresetCatalog catalog;
    const std::string dir = dataDirectory();
    if (dir.empty()) {
        messages.add(
            {Severity::Error,
             translate("Files",
                       "LPG's data directory (share/lpg with machines/ and examples/) was not "
                       "found; set LPG_DATA_DIR"),
             -1, "", std::nullopt, "io.data_dir"});
        return catalog;
    }
    forEachJsonFile(fs::path(dir) / "machines", messages,
                    [&](const std::string& path, const json::Value& value) {
                        catalog.add(value, messages, path);
                    });
    return catalog;
}

pt::PowertrainDefaults loadPowertrainDefaults(Messages& messages) {
    pt::PowertrainDefaults defaults;
    const std::string dir = dataDirectory();
    if (dir.empty())
        return defaults;
    forEachJsonFile(
        fs::path(dir) / "powertrains", messages,
        [&](const std::string& path, const json::Value& value) {
            const json::Value* id = value.find("id");
            pt::PowertrainConfig check;
            if (!id || !id->isString() || !pt::readPowertrain(value, check, messages, path)) {
                if (!id || !id->isString())
                    messages.add({Severity::Error, path + ": " + translate("Files", "no \"id\""),
                                  -1, "", std::nullopt, "io.syntax"});
                return;
            }
            defaults.emplace(id->toString(), value);
        });
    return defaults;
}

LoadedPlan parsePlanText(const std::string& text, const std::string& sourceName,
                         const PresetCatalog& presets, const json::Value* machineOverlay) {
    LoadedPlan out;
    // A hostile or broken file must not exhaust memory while it is read: no list may be longer
    // than the largest supported task list, and the document has a bounded number of values.
    json::ParseLimits limits;
    limits.max_values = 4'000'000;
    limits.max_array = kMaxTasks;
    json::ParseResult r = json::parse(text, json::Syntax::Json, limits);
    if (!r && (r.error->message.rfind("the document has more than", 0) == 0 ||
               r.error->message.rfind("a list has more than", 0) == 0)) {
        out.messages.add(
            {Severity::Error,
             sourceName + ": " +
                 substitute(translate("Files", "the plan is too large: %1 (LPG plans hold at most "
                                               "%2 tasks)"),
                            {r.error->message, std::to_string(kMaxTasks)}),
             -1, "task_list", std::nullopt, "io.too_large"});
        return out;
    }
    if (!r) {
        std::string hint;
        // A paper listing handed to the JSON reader: say what to do instead.
        if (text.find("task_list") != std::string::npos && text.find('\'') != std::string::npos)
            hint = translate("Files", " — this looks like a paper listing; import it with "
                                      "'lpg-cli import' or File → Import paper listing");
        out.messages.add({Severity::Error, sourceName + ": " + r.error->toString() + hint, -1, "",
                          std::nullopt, "io.syntax"});
        return out;
    }
    if (machineOverlay && !machineOverlay->isNull() && r.value.isObject()) {
        json::Value* machine = r.value.find("machine");
        if (machine && machine->isObject())
            json::deepMerge(*machine, *machineOverlay);
        else
            r.value.set("machine", *machineOverlay);
    }
    out.plan = planFromJson(r.value, presets, out.messages);
    return out;
}

LoadedPlan loadPlanFile(const std::string& path, const PresetCatalog& presets,
                        const json::Value* machineOverlay) {
    std::string error;
    auto text = readDataFile(path, error);
    if (!text) {
        LoadedPlan out;
        out.messages.add({Severity::Error, error, -1, "", std::nullopt, "io.read"});
        return out;
    }
    return parsePlanText(*text, path, presets, machineOverlay);
}

LoadedPlan importListingFile(const std::string& path, const std::string& presetId,
                             const PresetCatalog& presets) {
    LoadedPlan out;
    std::string error;
    auto text = readFile(path, error, 16u << 20);
    if (!text) {
        out.messages.add({Severity::Error, error, -1, "", std::nullopt, "io.read"});
        return out;
    }
    json::Value ref{json::Object{}};
    ref.set("preset", json::Value(presetId));
    MachineRef machine = resolveMachine(ref, presets, out.messages);
    if (!machine.machine)
        return out;
    const std::string name = fs::path(path).stem().string();
    Messages m;
    out.plan = importListing(*text, machine, name, m);
    for (const Message& msg : m.items()) {
        Message copy = msg;
        if (copy.code == "listing.syntax")
            copy.text = path + ": " + copy.text;
        out.messages.add(std::move(copy));
    }
    return out;
}

std::string planText(const Plan& plan) {
    return json::write(planToJson(plan));
}

bool savePlanFile(const std::string& path, const Plan& plan, std::string& error) {
    return writeFileAtomically(path, planText(plan), error);
}

std::shared_ptr<const Machine> loadMachineFile(const std::string& path, Messages& messages) {
    std::string error;
    auto text = readFile(path, error, 16u << 20);
    if (!text) {
        messages.add({Severity::Error, error, -1, "", std::nullopt, "io.read"});
        return nullptr;
    }
    json::ParseResult r = json::parse(*text);
    if (!r) {
        messages.add({Severity::Error, path + ": " + r.error->toString(), -1, "", std::nullopt,
                      "io.syntax"});
        return nullptr;
    }
    return machineFromJson(r.value, messages, path);
}

} // namespace lpg::io
