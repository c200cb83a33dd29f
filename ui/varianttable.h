#pragma once

// The variant table (VariantTableModel) in a sortable view: Ctrl+C copies the selected rows
// (all rows when none is selected) as tab-separated text with a header row, to paste into a
// spreadsheet.

#include <QWidget>

class QAction;
class QLabel;
class QSortFilterProxyModel;
class QTableView;

namespace lpg::ui {

class PlanDocument;
class VariantTableModel;

class VariantTable : public QWidget {
    Q_OBJECT

public:
    explicit VariantTable(PlanDocument* document, QWidget* parent = nullptr);

    VariantTableModel* model() const { return model_; }
    QSortFilterProxyModel* proxy() const { return proxy_; }
    QTableView* view() const { return view_; }
    QAction* copyAction() const { return copy_; }
    //! The caption above the table (or the note that there are no variants).
    QString caption() const;
    //! The height that shows the caption, the header and every row (at least three).
    int comfortableHeight() const;

    //! The selected rows (all when none is selected) in the order shown, as tab-separated text:
    //! a header row with the units, then one row per variant; empty cells where a figure does
    //! not apply; numbers as shown (the UI's locale).
    QString selectedRowsText() const;
    //! Copies selectedRowsText() to the clipboard.
    void copySelectedRows();

signals:
    void statusMessage(const QString& text);

private:
    void refresh();

    PlanDocument* document_;
    VariantTableModel* model_;
    QSortFilterProxyModel* proxy_;
    QLabel* caption_;
    QTableView* view_;
    QAction* copy_;
};

} // namespace lpg::ui
