// Writes translations/model_strings.cpp: every display text the computation core defines as
// data — machine types and variants, categories, parameter labels, groups and help, task
// kinds and the help of their parameters, joints and channels — as QT_TRANSLATE_NOOP entries,
// so that lupdate extracts them with the contexts the UI translates them in. The output is
// committed; the test test_model_strings fails when it is out of date (run the target
// update_model_strings).

#include "io/library.h"
#include "machines/machine.h"
#include "machines/tractor.h"
#include "profile/compute.h"

#include <cstdio>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>

using namespace lpg;

namespace {

std::string quoted(std::string_view s) {
    std::string out = "\"";
    for (const char c : s) {
        if (c == '"' || c == '\\')
            out += '\\';
        out += c;
    }
    return out + "\"";
}

//! Words that machines name differently (German: the bucket of an excavator is a Löffel, of a
//! wheel loader a Schaufel; a forklift's mast tilts — Neigen — a loader's bucket tips — Kippen).
//! A label of these machines that starts with one of them also gets an entry disambiguated by
//! the machine type id; the UI asks for that one first (ui/units.h, machineText()).
bool perMachine(std::string_view machine, std::string_view text) {
    const auto startsWith = [&](std::string_view w) { return text.substr(0, w.size()) == w; };
    if (machine == "excavator")
        return startsWith("Bucket");
    if (machine == "wheel_loader")
        return startsWith("Bucket") || startsWith("Tilt");
    if (machine == "forklift")
        return startsWith("Tilt");
    return false;
}

} // namespace

int main(int argc, char** argv) {
    // (context, text, disambiguation), sorted: stable
    std::set<std::tuple<std::string, std::string, std::string>> strings;
    auto add = [&](const char* context, std::string_view text) {
        if (!text.empty())
            strings.emplace(context, std::string(text), std::string());
    };
    // The common entry and, for the words of perMachine(), the machine's own.
    auto addFor = [&](const char* context, std::string_view text, std::string_view machine) {
        add(context, text);
        if (!text.empty() && perMachine(machine, text))
            strings.emplace(context, std::string(text), std::string(machine));
    };
    for (const Category c :
         {Category::Construction, Category::Industry, Category::Forestry, Category::Agriculture})
        add("MachineCategory", categoryName(c));

    Messages messages;
    const PresetCatalog presets = io::loadPresets(messages);
    for (const MachineType* type : machineTypes()) {
        add("MachineType", type->name);
        for (std::string_view v : type->variants)
            add("MachineVariant", v);
    }
    // A machine of every preset: its parameters, tasks and joints.
    for (const MachineType* type : machineTypes()) {
        const std::shared_ptr<const Machine> m = presets.find(type->default_preset);
        if (!m) {
            std::cerr << "extract_model_strings: no preset " << type->default_preset << "\n";
            return 1;
        }
        const std::string_view id = type->id;
        for (const ParamSpec& p : m->parameterSpecs()) {
            addFor("MachineParameter", p.label, id);
            addFor("MachineParameterGroup", p.group, id);
            add("MachineParameterHelp", p.help);
        }
        for (const TaskKind& k : m->taskKinds()) {
            add("TaskKind", k.label);
            add("TaskKindHelp", k.help);
            for (const TaskParamSpec& p : k.params)
                add("TaskParamHelp", p.help);
        }
        for (const DofInfo& d : m->dofs())
            addFor("Channel", d.label, id);
        for (const ChannelSpec& c : m->channels()) {
            addFor("Channel", c.label, id);
            add("Limit", c.limit.name); // "the stroke", "the swing torque limit"
        }
    }
    // The implements of the tractor's tables (named in plan-check messages).
    for (const DraftImplement& d : draftImplements())
        add("Implement", d.label);
    for (const PtoImplement& p : ptoImplements())
        add("Implement", p.label);
    // The channels the profile adds (joint values, rates, totals): those of every example.
    for (const std::string& path : io::examplePlanPaths()) {
        io::LoadedPlan loaded = io::loadPlanFile(path, presets);
        if (!loaded.ok())
            continue;
        ComputeOptions options;
        options.keep_profile = false;
        const Computation c = compute(loaded.plan, options);
        const std::string_view id = loaded.plan.machine.machine->type().id;
        for (const ChannelSpec& s : c.profile.layout.specs)
            addFor("Channel", s.label, id);
        for (const ActuatorSummary& a : c.summary.actuators)
            addFor("Channel", a.label, id);
    }

    std::ostringstream out;
    out << "// Generated by translations/extract_model_strings.cpp (cmake --build … --target\n"
           "// update_model_strings); do not edit. The core's display texts, for lupdate only:\n"
           "// this file is not compiled.\n\n"
           "#include <QtGlobal>\n\n"
           "// clang-format off\n"
           "[[maybe_unused]] static const char* const kModelStrings[] = {\n";
    for (const auto& [context, text, machine] : strings) {
        if (machine.empty())
            out << "    QT_TRANSLATE_NOOP(" << quoted(context) << ", " << quoted(text) << "),\n";
        else
            out << "    QT_TRANSLATE_NOOP3(" << quoted(context) << ", " << quoted(text) << ", "
                << quoted(machine) << "),\n";
    }
    out << "};\n// clang-format on\n";

    if (argc > 1) {
        std::ofstream f(argv[1], std::ios::binary);
        f << out.str();
        return f ? 0 : 1;
    }
    std::cout << out.str();
    return 0;
}
