// The working-task selector: built from lpg::machineTypes() (no machine names), categories
// without machine types hidden, choosing a machine (and a variant) undoable, adding functions.

#include "machinevariant.h"
#include "mainwindow.h"
#include "plandocument.h"
#include "planeditor.h"
#include "taskclipboard.h"
#include "taskselector.h"
#include "taskselectormodel.h"
#include "uitestsupport.h"

#include "io/library.h"

#include <QAbstractItemModelTester>
#include <QMimeData>
#include <QSignalSpy>
#include <QTreeView>
#include <QtTest>

#include <set>

using namespace lpg;
using namespace lpg::ui;

using Node = TaskSelectorModel::Node;

class TestTaskSelector : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void modelTester();
    void treeFollowsTheMachineTypes();
    void variantsMapGenerically();
    void choosingAMachine();
    void choosingAVariant();
    void addingFunctions();
    void dragging();

private:
    std::unique_ptr<MainWindow> window();
};

void TestTaskSelector::initTestCase() {
    test::isolateSettings();
}

std::unique_ptr<MainWindow> TestTaskSelector::window() {
    auto w = std::make_unique<MainWindow>(test::presets());
    QString error;
    if (!w->loadDefaultPlan(error))
        qWarning("%s", qPrintable(error));
    w->document()->waitForComputation();
    return w;
}

void TestTaskSelector::modelTester() {
    auto w = window();
    TaskSelectorModel* model = w->taskSelector()->model();
    QAbstractItemModelTester tester(model, QAbstractItemModelTester::FailureReportingMode::QtTest);
    // Machine changes restyle the tree while the tester watches.
    w->taskSelector()->activate(model->findMachine(QStringLiteral("forest_forwarder")));
    w->taskSelector()->activate(
        model->findMachine(QStringLiteral("material_handler"), QStringLiteral("crawler")));
    w->document()->undoStack()->undo();
    w->document()->undoStack()->undo();
}

void TestTaskSelector::treeFollowsTheMachineTypes() {
    auto w = window();
    TaskSelectorModel* model = w->taskSelector()->model();
    // Exactly the categories that have a machine type, in the paper's order.
    std::vector<QString> expected;
    for (Category c :
         {Category::Construction, Category::Industry, Category::Forestry, Category::Agriculture}) {
        for (const MachineType* t : machineTypes())
            if (t->category == c) {
                expected.push_back(QString::fromUtf8(
                    categoryName(c).data(), static_cast<qsizetype>(categoryName(c).size())));
                break;
            }
    }
    QCOMPARE(model->rowCount(), static_cast<int>(expected.size()));
    for (int i = 0; i < model->rowCount(); ++i) {
        QCOMPARE(model->index(i, 0).data().toString(), expected[static_cast<std::size_t>(i)]);
        QCOMPARE(TaskSelectorModel::nodeOf(model->index(i, 0)), Node::Category);
    }
    // Every machine type, one node per variant, each with the type's functions and labels.
    for (const MachineType* t : machineTypes()) {
        const auto prototype = t->create();
        std::vector<std::string_view> variants;
        for (const MachineVariant& mv : t->variants)
            variants.push_back(mv.name);
        if (variants.empty())
            variants.push_back({});
        for (std::string_view v : variants) {
            const QModelIndex m = model->findMachine(
                QString::fromUtf8(t->id.data(), static_cast<qsizetype>(t->id.size())),
                QString::fromUtf8(v.data(), static_cast<qsizetype>(v.size())));
            QVERIFY(m.isValid());
            QCOMPARE(TaskSelectorModel::nodeOf(m), Node::Machine);
            QCOMPARE(model->rowCount(m), static_cast<int>(prototype->taskKinds().size()));
            for (int i = 0; i < model->rowCount(m); ++i) {
                const TaskKind& k = prototype->taskKinds()[static_cast<std::size_t>(i)];
                const QModelIndex f = model->index(i, 0, m);
                QCOMPARE(f.data(TaskSelectorModel::TaskNameRole).toString().toStdString(),
                         std::string(k.name));
                QCOMPARE(f.data().toString().toLower(),
                         QString::fromUtf8(k.label.data(), static_cast<qsizetype>(k.label.size()))
                             .toLower());
            }
        }
    }
    // The plan's machine is marked.
    const QModelIndex wheeled =
        model->findMachine(QStringLiteral("material_handler"), QStringLiteral("wheeled"));
    QVERIFY(wheeled.data(TaskSelectorModel::CurrentRole).toBool());
    QVERIFY(!model->findMachine(QStringLiteral("forest_forwarder"))
                 .data(TaskSelectorModel::CurrentRole)
                 .toBool());
}

void TestTaskSelector::variantsMapGenerically() {
    const auto mh = test::presets()->find("material_handler_35t");
    QVERIFY(mh);
    const VariantChoice crawler = variantChoice(*mh, "crawler");
    QVERIFY(crawler.param >= 0);
    QCOMPARE(std::string(mh->parameterSpecs()[static_cast<std::size_t>(crawler.param)].key),
             std::string("undercarriage"));
    QCOMPARE(crawler.value, std::string("tracks"));
    QCOMPARE(variantChoice(*mh, "wheeled").value, std::string("wheels"));
    QCOMPARE(variantChoice(*mh, "hovercraft").param, -1);
    QCOMPARE(variantChoice(*mh, "").param, -1);
}

void TestTaskSelector::choosingAMachine() {
    auto w = window();
    PlanDocument* doc = w->document();
    TaskSelector* selector = w->taskSelector();
    const std::string before = io::planText(doc->plan());
    const QModelIndex forwarder =
        selector->model()->findMachine(QStringLiteral("forest_forwarder"));
    QVERIFY(forwarder.isValid());
    selector->activate(forwarder);
    QCOMPARE(doc->machine()->type().id, std::string_view("forest_forwarder"));
    QCOMPARE(doc->machineRef().preset,
             std::string(findMachineType("forest_forwarder")->default_preset));
    QCOMPARE(doc->taskCount(), 9); // the tasks stay
    QVERIFY(forwarder.data(TaskSelectorModel::CurrentRole).toBool());
    QVERIFY(doc->waitForComputation());
    QVERIFY(doc->computation()->ok()); // the same task names exist on the forwarder
    doc->undoStack()->undo();
    QCOMPARE(io::planText(doc->plan()), before);
    QVERIFY(!forwarder.data(TaskSelectorModel::CurrentRole).toBool());
    // Enter on a machine node does the same.
    selector->view()->setCurrentIndex(forwarder);
    selector->show();
    QTest::keyClick(selector->view(), Qt::Key_Return);
    QCOMPARE(doc->machine()->type().id, std::string_view("forest_forwarder"));
}

void TestTaskSelector::choosingAVariant() {
    auto w = window();
    PlanDocument* doc = w->document();
    const int p = doc->machine()->findParameter("undercarriage");
    QCOMPARE(doc->machine()->choice(static_cast<std::size_t>(p)), std::string("wheels"));
    const QModelIndex crawler = w->taskSelector()->model()->findMachine(
        QStringLiteral("material_handler"), QStringLiteral("crawler"));
    w->taskSelector()->activate(crawler);
    QCOMPARE(doc->machine()->choice(static_cast<std::size_t>(p)), std::string("tracks"));
    QCOMPARE(doc->machineRef().preset,
             std::string("material_handler_35t")); // same preset, one override
    QVERIFY(io::planText(doc->plan()).find("\"overrides\": {\"undercarriage\": \"tracks\"}") !=
            std::string::npos);
    QVERIFY(crawler.data(TaskSelectorModel::CurrentRole).toBool());
    doc->undoStack()->undo();
    QCOMPARE(doc->machine()->choice(static_cast<std::size_t>(p)), std::string("wheels"));
    QVERIFY(!crawler.data(TaskSelectorModel::CurrentRole).toBool());
}

void TestTaskSelector::addingFunctions() {
    auto w = window();
    PlanDocument* doc = w->document();
    TaskSelectorModel* model = w->taskSelector()->model();
    const QModelIndex mh =
        model->findMachine(QStringLiteral("material_handler"), QStringLiteral("wheeled"));
    w->planEditor()->selectRows({3});
    w->taskSelector()->activate(model->findFunction(mh, QStringLiteral("boom_lower")));
    QCOMPARE(doc->taskCount(), 10);
    QCOMPARE(doc->task(4).name, std::string("boom_lower"));
    QCOMPARE(*doc->task(4).value_ini, 60.0); // the boom after task 3 (boom lift 45 → 60)
    QVERIFY(*doc->task(4).value_fin < 60.0);
    // Enter on a function adds it too.
    w->show();
    QVERIFY(QTest::qWaitForWindowExposed(w.get()));
    QTreeView* tree = w->taskSelector()->view();
    tree->setCurrentIndex(model->findFunction(mh, QStringLiteral("wait")));
    tree->setFocus();
    QTest::keyClick(tree, Qt::Key_Return);
    QCOMPARE(doc->taskCount(), 11);
    QCOMPARE(doc->task(5).name, std::string("wait"));
    // A function of another machine type is not added; the user is told why.
    QSignalSpy status(w->taskSelector(), &TaskSelector::statusMessage);
    const QModelIndex ff = model->findMachine(QStringLiteral("forest_forwarder"));
    w->taskSelector()->activate(model->findFunction(ff, QStringLiteral("rotate")));
    QCOMPARE(doc->taskCount(), 11);
    QCOMPARE(status.count(), 1);
}

void TestTaskSelector::dragging() {
    auto w = window();
    TaskSelectorModel* model = w->taskSelector()->model();
    const QModelIndex mh =
        model->findMachine(QStringLiteral("material_handler"), QStringLiteral("wheeled"));
    const QModelIndex rotate = model->findFunction(mh, QStringLiteral("rotate"));
    QVERIFY(model->flags(rotate) & Qt::ItemIsDragEnabled);
    std::unique_ptr<QMimeData> data(model->mimeData({rotate}));
    QVERIFY(data);
    QCOMPARE(data->data(QString::fromLatin1(kTaskKindMimeType)), QByteArrayLiteral("rotate"));
    const QModelIndex ff = model->findMachine(QStringLiteral("forest_forwarder"));
    QVERIFY(
        !(model->flags(model->findFunction(ff, QStringLiteral("rotate"))) & Qt::ItemIsDragEnabled));
    QVERIFY(!model->mimeData({model->findFunction(ff, QStringLiteral("rotate"))}));
    QVERIFY(!(model->flags(mh) & Qt::ItemIsDragEnabled));
}

QTEST_MAIN(TestTaskSelector)
#include "test_taskselector.moc"
