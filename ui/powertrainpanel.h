#pragma once

// The powertrain dock (powertrain.md §6.1): the hydraulic supply and the prime mover of the
// plan's machine with every parameter (PowertrainParameterModel), the variants to compare (add,
// duplicate, rename, remove) and "Remove Powertrain". Without a powertrain it offers the
// machine type's default. Every change is one undoable SetPowertrainCommand that recomputes.

#include "powertrain/powertrainconfig.h"
#include "json/jsonvalue.h"

#include <QWidget>

#include <string>

class QLabel;
class QListWidget;
class QPushButton;
class QStackedWidget;
class QTreeView;

namespace lpg::ui {

class PlanDocument;
class PowertrainParameterModel;

class PowertrainPanel : public QWidget {
    Q_OBJECT

public:
    explicit PowertrainPanel(PlanDocument* document, QWidget* parent = nullptr);

    PowertrainParameterModel* model() const { return model_; }
    QTreeView* view() const { return view_; }
    QListWidget* variantList() const { return list_; }
    QPushButton* addDefaultButton() const { return addDefault_; }
    QPushButton* addButton() const { return add_; }
    QPushButton* duplicateButton() const { return duplicate_; }
    QPushButton* renameButton() const { return rename_; }
    QPushButton* removeButton() const { return remove_; }
    QPushButton* removePowertrainButton() const { return removePowertrain_; }
    //! True while the plan has no powertrain (the page with "Add Default Powertrain").
    bool showsEmptyState() const;
    //! The header text (the variant's supply and drive, what it starts from, changes).
    QString title() const;
    //! The problems shown above the parameters (empty when there are none).
    QString problems() const;

    //! The variant whose parameters are shown (index into the plan's variants).
    int currentVariant() const;
    void setCurrentVariant(int index);

    // --- every edit without a dialog (one undoable command each; false + why) ---------------
    void addDefaultPowertrain();
    void removePowertrain();
    bool addVariant(pt::Supply supply, pt::Drive drive, const QString& id, QString& error);
    bool duplicateVariant(int index, QString& error);
    bool renameVariant(int index, const QString& id, QString& error);
    bool removeVariant(int index, QString& error);

    //! The buttons: a dialog for the new variant's supply, drive and name; the name to rename.
    void addVariantInteractively();
    void renameInteractively();

signals:
    void statusMessage(const QString& text);

private:
    void variantsChanged();
    void updateHeader();
    void updateProblems();
    //! Pushes one SetPowertrainCommand (nothing when the keys stay as they are).
    void pushKeys(json::Value powertrain, json::Value compare, const QString& text);

    PlanDocument* document_;
    PowertrainParameterModel* model_;
    QStackedWidget* stack_;
    QLabel* emptyText_;
    QPushButton* addDefault_;
    QLabel* title_;
    QLabel* problems_;
    QListWidget* list_;
    QPushButton* add_;
    QPushButton* duplicate_;
    QPushButton* rename_;
    QPushButton* remove_;
    QTreeView* view_;
    QPushButton* removePowertrain_;
    std::string pendingSelection_; //!< the variant to select after the next edit
};

} // namespace lpg::ui
