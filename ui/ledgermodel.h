#pragma once

// The per-task energy ledger of the latest computation (Summary::tasks): one row per task, one
// column per actuator, energy demand in kJ over every copy and cycle of the task. Sort through
// a QSortFilterProxyModel on SortRole (the numbers, not their text).

#include "profile/compute.h"

#include <QAbstractTableModel>

#include <memory>

namespace lpg::ui {

class PlanDocument;

class LedgerModel : public QAbstractTableModel {
    Q_OBJECT

public:
    enum Role {
        SortRole = Qt::UserRole + 1, //!< the value as a number (task index, energy in kJ)
        TaskRole                     //!< 0-based task index
    };
    //! Columns: "#", task, one per actuator, total.
    static constexpr int kFixedColumns = 2;

    explicit LedgerModel(PlanDocument* document, QObject* parent = nullptr);

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;

    //! Energy [kJ] of a task (0-based) and actuator column; for tests.
    double energy_kJ(int row, int actuator) const;

private:
    void refresh();
    int actuatorCount() const;

    PlanDocument* document_;
    std::shared_ptr<const Computation> computation_;
};

} // namespace lpg::ui
