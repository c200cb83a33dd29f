#pragma once

// What the model tests share: the bundled machine presets (loaded once per test program; the
// UI tests build their shared catalog on the same loader), the bundled example plans
// (bundledexamples.h), the default powertrains and the messages as text for failure output.

#include "bundledexamples.h"

#include "core/messages.h"
#include "io/library.h"

#include <QStringList>
#include <QtTest>

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace lpgtest {

//! The presets of the build tree's data directory (LPG_DATA_DIR is set by CTest).
inline const std::shared_ptr<const lpg::PresetCatalog>& sharedPresets() {
    static const std::shared_ptr<const lpg::PresetCatalog> catalog = [] {
        lpg::Messages m;
        auto c = std::make_shared<const lpg::PresetCatalog>(lpg::io::loadPresets(m));
        if (m.hasErrors())
            qFatal("cannot load the machine presets: %s", m.items().front().text.c_str());
        return c;
    }();
    return catalog;
}

inline const lpg::PresetCatalog& presets() {
    return *sharedPresets();
}

//! The machine types' default powertrains of the build tree's data directory (powertrain.md §2.5).
inline const lpg::pt::PowertrainDefaults& powertrainDefaults() {
    static const lpg::pt::PowertrainDefaults d = [] {
        lpg::Messages m;
        lpg::pt::PowertrainDefaults x = lpg::io::loadPowertrainDefaults(m);
        if (m.hasErrors())
            qFatal("cannot load the powertrain defaults: %s", m.items().front().text.c_str());
        return x;
    }();
    return d;
}

//! "severity: text" of every message, one a line (for failure output).
inline QString allTexts(const lpg::Messages& m) {
    QStringList out;
    for (const lpg::Message& msg : m.items())
        out << QString::fromStdString(lpg::severityName(msg.severity) + ": " + msg.text);
    return out.join(QLatin1Char('\n'));
}

//! The messages of one code.
inline std::vector<lpg::Message> withCode(const lpg::Messages& m, std::string_view code) {
    std::vector<lpg::Message> out;
    for (const lpg::Message& msg : m.items())
        if (msg.code == code)
            out.push_back(msg);
    return out;
}

//! The first message of a code, or nullptr.
inline const lpg::Message* findCode(const lpg::Messages& m, std::string_view code) {
    for (const lpg::Message& msg : m.items())
        if (msg.code == code)
            return &msg;
    return nullptr;
}

} // namespace lpgtest
