#pragma once

// The mix of one fleet class (fleet.md §2.2): its plans and its powertrain variants with their
// shares [%], editable. Changing one share scales the others of the same list so that they
// still sum to 100 % (an undoable edit of the document).

#include <QAbstractTableModel>

namespace lpg::ui {

class FleetDocument;

class FleetMixModel : public QAbstractTableModel {
    Q_OBJECT

public:
    enum Column { Part, Entry, Share, Charging, ColumnCount };
    explicit FleetMixModel(FleetDocument* doc, QObject* parent = nullptr);

    void setClassIndex(int index);
    int classIndex() const { return class_; }

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;

signals:
    void editRefused(const QString& why);

private:
    FleetDocument* doc_;
    int class_ = -1;
};

//! `shares` with entry `i` set to `value` (0 … 1) and the others scaled to sum to 1 (equal
//! parts if they were all 0). A single entry stays 1.
std::vector<double> rescaledShares(std::vector<double> shares, std::size_t i, double value);

} // namespace lpg::ui
