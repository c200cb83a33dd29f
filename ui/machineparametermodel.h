#pragma once

// Every parameter of the plan's machine as a tree: group (ParamSpec::group) → parameter.
// Built from Machine::parameterSpecs() alone — no machine-specific code. setData() pushes a
// SetMachineCommand with an edited clone of the machine (copy-on-write); repeated edits of one
// parameter merge.

#include <QAbstractItemModel>

#include <vector>

namespace lpg {
class Machine;
struct ParamSpec;
} // namespace lpg

namespace lpg::ui {

class PlanDocument;

class MachineParameterModel : public QAbstractItemModel {
    Q_OBJECT

public:
    enum class Column { Parameter, Value, Count }; //!< the symbol is in the tooltip
    static constexpr int column(Column c) { return static_cast<int>(c); }
    enum Role {
        ParameterIndexRole = Qt::UserRole + 1 //!< index into parameterSpecs(), −1 for a group
    };

    explicit MachineParameterModel(PlanDocument* document, QObject* parent = nullptr);

    PlanDocument* document() const { return document_; }

    QModelIndex index(int row, int column, const QModelIndex& parent = {}) const override;
    QModelIndex parent(const QModelIndex& child) const override;
    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    //! Value column, edit role: a double for numbers, the keyword for choices.
    bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;

    //! Parameter index of a row, −1 for a group row or an invalid index.
    int parameterAt(const QModelIndex& index) const;
    //! The Value-column index of a parameter by its JSON key (invalid if the machine lacks it).
    QModelIndex indexOfKey(const QString& key, Column column = Column::Value) const;
    const ParamSpec* specAt(const QModelIndex& index) const;

    //! Translated label of a parameter of `machine` ("Boom length").
    static QString labelText(const ParamSpec& spec, const Machine* machine);
    //! Tooltip: help, symbol, unit and valid range.
    static QString toolTipText(const ParamSpec& spec, const Machine* machine);
    //! Translated name of a group.
    static QString groupText(const QString& group, const Machine* machine);

private:
    struct Group {
        QString name;
        std::vector<int> params;
    };
    void rebuild();
    void machineChanged();
    QString valueText(const Machine& machine, int param) const;

    PlanDocument* document_;
    std::vector<Group> groups_;       //!< structure of the current machine type's parameters
    const void* layoutKey_ = nullptr; //!< parameterSpecs().data() the structure was built from
};

} // namespace lpg::ui
