#pragma once

#include <QStyledItemDelegate>

namespace lpg {
struct ParamSpec;
class Machine;
} // namespace lpg

namespace lpg::ui {

class QuantitySpinBox;

//! Editors of the machine editor: a spin box with the parameter's unit and valid range for
//! numbers, a combo box for choices; spin boxes with units for the upper-carriage blocks.
class MachineParameterDelegate : public QStyledItemDelegate {
    Q_OBJECT

public:
    explicit MachineParameterDelegate(QObject* parent = nullptr);

    QWidget* createEditor(QWidget* parent, const QStyleOptionViewItem& option,
                          const QModelIndex& index) const override;
    void setEditorData(QWidget* editor, const QModelIndex& index) const override;
    void setModelData(QWidget* editor, QAbstractItemModel* model,
                      const QModelIndex& index) const override;
    //! Rows tall enough for a spin box editor.
    QSize sizeHint(const QStyleOptionViewItem& option, const QModelIndex& index) const override;
    void updateEditorGeometry(QWidget* editor, const QStyleOptionViewItem& option,
                              const QModelIndex& index) const override;

    //! Configures a spin box for a Number parameter (unit, range, decimals, tooltip).
    static void configure(QuantitySpinBox* box, const ParamSpec& spec, const Machine* machine);
};

} // namespace lpg::ui
