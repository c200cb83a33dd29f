#pragma once

// The plan's powertrain as the GUI edits it (powertrain.md §6.1): the variants resolved over the
// machine type's defaults, and every edit as the new pair of plan keys ("powertrain",
// "compare") for one SetPowertrainCommand.
//
// With one variant the edits go into "powertrain" (keys that differ from the machine type's
// default only, so the file stays short). With several, "compare" lists {"id": …, overrides}
// over "powertrain": adding a variant to a single one creates "compare" from it and the new
// one; removing all but one folds the last into "powertrain" again.

#include "core/messages.h"
#include "powertrain/powertrainjson.h"

#include <QCoreApplication>
#include <QString>

#include <string>
#include <string_view>
#include <vector>

namespace lpg::ui {

class PlanDocument;

class PowertrainVariants {
    Q_DECLARE_TR_FUNCTIONS(PowertrainVariants)

public:
    //! The two plan keys (null when absent).
    struct Keys {
        json::Value powertrain;
        json::Value compare;
    };

    PowertrainVariants(Keys keys, std::string machineType, const pt::PowertrainDefaults& defaults);
    //! Those of the document's plan (an empty machine type without a machine).
    static PowertrainVariants of(const PlanDocument& document);

    const Keys& keys() const { return keys_; }
    //! The plan has a powertrain (either key set).
    bool hasPowertrain() const { return !keys_.powertrain.isNull() || !keys_.compare.isNull(); }
    //! The keys resolved without errors (else the variants are empty and messages() says why).
    bool ok() const { return ok_; }
    const Messages& messages() const { return messages_; }
    //! "compare" is set: every variant is an entry of it.
    bool isComparison() const { return !keys_.compare.isNull(); }

    int count() const { return static_cast<int>(variants_.size()); }
    const pt::PowertrainConfig& variant(int i) const {
        return variants_.at(static_cast<std::size_t>(i));
    }
    int indexOf(std::string_view id) const;
    //! The preset the variants start from (the machine type's defaults or "preset"): "bold where
    //! changed" compares with it.
    const pt::PowertrainConfig& reference() const { return reference_; }
    const std::string& referenceId() const { return referenceId_; }
    //! Parameters (powertrainParams()) of variant `i` that differ from reference().
    int changedCount(int i) const;
    bool isChanged(int i, int param) const;

    // --- the new keys of an edit -----------------------------------------------------------
    //! Keys with the machine type's default powertrain: {"powertrain": {}}.
    static Keys defaultPowertrain();
    //! Parameter `param` (index into powertrainParams()) of variant `i` set to `value` (a
    //! number, "auto" or a keyword). A value equal to the layer below removes the key.
    Keys withParameter(int i, int param, const json::Value& value) const;
    //! A new variant over "powertrain" with its own supply and drive, appended.
    Keys withVariantAdded(const std::string& id, pt::Supply supply, pt::Drive drive) const;
    //! A copy of variant `i` named `id`, inserted after it.
    Keys withVariantDuplicated(int i, const std::string& id) const;
    //! Variant `i` renamed.
    Keys withVariantRenamed(int i, const std::string& id) const;
    //! Variant `i` removed (of several); the last one left folds into "powertrain".
    Keys withVariantRemoved(int i) const;

    //! Why `id` cannot name variant `i` (empty, or another variant has it); empty if it can.
    QString idProblem(int i, const QString& id) const;
    //! `base`, or `base_2`, `base_3` … : an id no variant has.
    std::string uniqueId(const std::string& base) const;

    //! The value of a parameter as in the plan file (a number, "auto" or a keyword).
    static json::Value paramValue(const pt::PowertrainParam& p, const pt::PowertrainConfig& c);
    //! Sets a parameter from a value as in the plan file; false if it does not fit.
    static bool setParamValue(const pt::PowertrainParam& p, pt::PowertrainConfig& c,
                              const json::Value& value);
    //! True for the keys where 0 means "auto" (battery.E_nom_kWh, fuel_cell.P_r_kW).
    static bool isAutoKey(std::string_view key);

private:
    //! The configuration below variant `i`'s own keys: the reference for a single variant,
    //! the reference with "powertrain" for an entry of "compare".
    pt::PowertrainConfig layerBelow() const;
    //! Removes the parameter keys of `overrides` whose value equals `below`'s.
    static void prune(json::Value& overrides, const pt::PowertrainConfig& below);

    Keys keys_;
    std::string machineType_;
    const pt::PowertrainDefaults* defaults_;
    bool ok_ = false;
    Messages messages_;
    std::vector<pt::PowertrainConfig> variants_;
    pt::PowertrainConfig reference_;
    std::string referenceId_;
};

} // namespace lpg::ui
