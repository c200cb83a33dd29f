// Writes translations/model_strings.cpp: every display text the computation core defines as
// data — machine types and variants, categories, parameter labels, groups and help (of the
// machines and of the powertrain), task kinds and the help of their parameters, joints and
// channels — as QT_TRANSLATE_NOOP entries, so that lupdate extracts them with the contexts the
// UI translates them in. The output is committed; the test test_model_strings fails when it is
// out of date (run the target update_model_strings).

#include "io/library.h"
#include "machines/machine.h"
#include "powertrain/powertrainconfig.h"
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

//! True when a label of machine type `type` starts with one of the words the type names
//! differently from other machines (MachineType::own_words: the bucket of an excavator is a
//! Löffel, of a wheel loader a Schaufel). Such labels also get an entry disambiguated by the
//! type id; the UI asks for that one first (ui/units.h, machineText()).
bool perMachine(const MachineType& type, std::string_view text) {
    for (std::string_view w : type.own_words)
        if (text.substr(0, w.size()) == w)
            return true;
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
    auto addFor = [&](const char* context, std::string_view text, const MachineType& type) {
        add(context, text);
        if (!text.empty() && perMachine(type, text))
            strings.emplace(context, std::string(text), std::string(type.id));
    };
    for (const Category c :
         {Category::Construction, Category::Industry, Category::Forestry, Category::Agriculture})
        add("MachineCategory", categoryName(c));

    Messages messages;
    const PresetCatalog presets = io::loadPresets(messages);
    for (const MachineType* type : machineTypes()) {
        add("MachineType", type->name);
        for (const MachineVariant& v : type->variants)
            add("MachineVariant", v.name);
    }
    // A machine of every preset: its parameters, tasks and joints.
    for (const MachineType* type : machineTypes()) {
        const std::shared_ptr<const Machine> m = presets.find(type->default_preset);
        if (!m) {
            std::cerr << "extract_model_strings: no preset " << type->default_preset << "\n";
            return 1;
        }
        const MachineType& id = *type;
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
        for (const auto& [context, text] : m->messageTerms()) // implements named in messages
            add(context, text);
        for (const DofInfo& d : m->dofs())
            addFor("Channel", d.label, id);
        for (const ChannelSpec& c : m->channels()) {
            addFor("Channel", c.label, id);
            add("Limit", c.limit.name); // "the stroke", "the swing torque limit"
        }
    }
    // The powertrain's parameter table (powertrain.md §6.1; the GUI's powertrain panel).
    for (const pt::PowertrainParam& p : pt::powertrainParams()) {
        add("PowertrainParameter", p.spec.label);
        add("PowertrainParameterGroup", p.spec.group);
        add("PowertrainParameterHelp", p.spec.help);
    }
    // The channels the profile adds (joint values, rates, totals): those of every example.
    for (const std::string& path : io::examplePlanPaths()) {
        io::LoadedPlan loaded = io::loadPlanFile(path, presets);
        if (!loaded.ok())
            continue;
        ComputeOptions options;
        options.keep_profile = false;
        const Computation c = compute(loaded.plan, options);
        const MachineType& id = loaded.plan.machine.machine->type();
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
