#pragma once

// Every parameter of one powertrain variant as a tree: group (ParamSpec::group) → parameter, as
// the machine editor shows a machine's. Built from pt::powertrainParams() alone. Values that
// differ from the machine type's default preset are bold; setData() pushes one
// SetPowertrainCommand (repeated edits of one parameter of one variant merge).

#include "powertrain/powertrainconfig.h"

#include <QAbstractItemModel>

#include <memory>
#include <string_view>
#include <vector>

namespace lpg::ui {

class PlanDocument;
class PowertrainVariants;

class PowertrainParameterModel : public QAbstractItemModel {
    Q_OBJECT

public:
    enum class Column { Parameter, Value, Count }; //!< the symbol is in the tooltip
    static constexpr int column(Column c) { return static_cast<int>(c); }
    enum Role {
        ParameterIndexRole = Qt::UserRole + 1 //!< index into powertrainParams(), −1 for a group
    };

    explicit PowertrainParameterModel(PlanDocument* document, QObject* parent = nullptr);
    ~PowertrainParameterModel() override;

    PlanDocument* document() const { return document_; }
    //! The variant shown (index into the plan's variants).
    int variant() const { return variant_; }
    void setVariant(int index);
    //! The plan's variants as resolved now.
    const PowertrainVariants& variants() const { return *variants_; }

    QModelIndex index(int row, int column, const QModelIndex& parent = {}) const override;
    QModelIndex parent(const QModelIndex& child) const override;
    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    //! Value column, edit role: a double for numbers (0 = "auto" where allowed), the keyword
    //! for choices.
    bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;

    //! Parameter index of a row, −1 for a group row or an invalid index.
    int parameterAt(const QModelIndex& index) const;
    const pt::PowertrainParam* paramAt(const QModelIndex& index) const;
    //! The index of a parameter by its key ("ls.dp_bar"); invalid while nothing is shown.
    QModelIndex indexOfKey(const QString& key, Column column = Column::Value) const;

    //! Translated label, group and tooltip (help, symbol, unit, valid range, key).
    static QString labelText(const pt::PowertrainParam& p);
    static QString groupText(std::string_view group);
    static QString toolTipText(const pt::PowertrainParam& p);
    //! Translated name of a keyword of a choice ("load_sensing" → "Load sensing").
    static QString choiceText(std::string_view key, std::string_view keyword);
    static QString supplyText(pt::Supply s);
    static QString driveText(pt::Drive d);
    //! "auto" in the UI's language.
    static QString autoText();

signals:
    //! The variants were resolved anew (a plan edit, undo, a new plan or machine).
    void variantsChanged();

private:
    struct Group {
        std::string_view name;
        std::vector<int> params;
    };
    void refresh();
    void emitAllChanged();
    QString valueText(int param) const;
    //! Plan-check messages about a parameter of the shown variant.
    QStringList messagesFor(int param, bool errorsOnly) const;
    bool shown() const;

    PlanDocument* document_;
    std::unique_ptr<PowertrainVariants> variants_;
    int variant_ = 0;
    bool shown_ = false; //!< rows exist (the plan has a powertrain that resolves)
    std::vector<Group> groups_;
};

} // namespace lpg::ui
