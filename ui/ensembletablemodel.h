#pragma once

// The variant table of an ensemble (variability.md §3): one row per variant, the record's
// figures with their units, the error of a variant that failed. Qt::UserRole gives the number
// (for sorting through a QSortFilterProxyModel); NaN (null) sorts first.

#include "variability/ensemble.h"

#include <QAbstractTableModel>
#include <QStringList>

#include <memory>

namespace lpg::ui {

class EnsembleTableModel : public QAbstractTableModel {
    Q_OBJECT

public:
    explicit EnsembleTableModel(QObject* parent = nullptr);

    //! Shows `ensemble` (null: empty). `actuatorLabels` name the actuators of the record keys
    //! "<id>_energy_demand_kWh" (id → label), in the machine's order.
    void setEnsemble(std::shared_ptr<const var::Ensemble> ensemble,
                     const QList<QPair<QString, QString>>& actuatorLabels);
    const var::Ensemble* ensemble() const { return ensemble_.get(); }
    //! The variant number of a row.
    std::uint64_t variantAt(int row) const;

    //! The column header of a record key: "Energy per hour [kWh/h]".
    QString keyHeader(const std::string& key) const;

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;

private:
    std::shared_ptr<const var::Ensemble> ensemble_;
    QList<QPair<QString, QString>> actuators_;
};

} // namespace lpg::ui
