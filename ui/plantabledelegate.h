#pragma once

#include <QStyledItemDelegate>

namespace lpg::ui {

//! Editors of the plan table: a combo box of the machine's functions for the task, StartEdit for
//! the start, spin boxes with units and ranges for the numbers ("auto"/"keep" = no value).
class PlanTableDelegate : public QStyledItemDelegate {
    Q_OBJECT

public:
    explicit PlanTableDelegate(QObject* parent = nullptr);

    QWidget* createEditor(QWidget* parent, const QStyleOptionViewItem& option,
                          const QModelIndex& index) const override;
    void setEditorData(QWidget* editor, const QModelIndex& index) const override;
    void setModelData(QWidget* editor, QAbstractItemModel* model,
                      const QModelIndex& index) const override;
    void updateEditorGeometry(QWidget* editor, const QStyleOptionViewItem& option,
                              const QModelIndex& index) const override;
};

} // namespace lpg::ui
