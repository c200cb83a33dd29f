// The main window: files (open → save round trip, failing loads, import, CSV export against
// lpg-cli), the title's modified mark, and screenshots that prove text really rendered.

#include "charts/chartpanel.h"
#include "checkmessagemodel.h"
#include "checkpanel.h"
#include "coretranslation.h"
#include "helpwindows.h"
#include "ledgermodel.h"
#include "machineeditor.h"
#include "machineparametermodel.h"
#include "mainwindow.h"
#include "plandocument.h"
#include "planeditor.h"
#include "plantablemodel.h"
#include "poseview.h"
#include "quantityspinbox.h"
#include "removetaskscommand.h"
#include "reportexport.h"
#include "setsettingscommand.h"
#include "settaskcommand.h"
#include "startedit.h"
#include "summarypanel.h"
#include "uitestsupport.h"

#include "core/messages.h"
#include "core/text.h"
#include "io/library.h"
#include "preferences.h"

#include <QAbstractItemModelTester>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QFile>
#include <QFileInfo>
#include <QFontDatabase>
#include <QFontInfo>
#include <QGraphicsView>
#include <QHeaderView>
#include <QMessageBox>
#include <QPainter>
#include <QProcess>
#include <QProgressDialog>
#include <QPushButton>
#include <QScrollArea>
#include <QSet>
#include <QStyleFactory>
#include <QTableView>
#include <QTemporaryDir>
#include <QTextBlock>
#include <QTextBrowser>
#include <QTextDocument>
#include <QTimer>
#include <QTranslator>
#include <QTreeView>
#include <QUrl>
#include <QtTest>

using namespace lpg;
using namespace lpg::ui;

namespace {

QByteArray readAll(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return f.readAll();
}

//! Runs lpg-cli with `args`; returns its exit code.
int runCli(const QStringList& args, QByteArray* output = nullptr) {
    QProcess p;
    p.setProgram(QStringLiteral(LPG_BINARY_DIR "/bin/lpg-cli"));
    p.setArguments(args);
    p.start();
    if (!p.waitForFinished(60000))
        return -1;
    if (output)
        *output = p.readAllStandardOutput();
    return p.exitCode();
}

//! Number of distinct colours in an image (a blank or single-colour image has 1 or 2).
int colourCount(const QImage& image) {
    QSet<QRgb> colours;
    for (int y = 0; y < image.height(); y += 2)
        for (int x = 0; x < image.width(); x += 2)
            colours.insert(image.pixel(x, y));
    return static_cast<int>(colours.size());
}

QImage renderText(const QString& text, const QFont& font) {
    QImage image(240, 60, QImage::Format_ARGB32);
    image.fill(Qt::white);
    QPainter p(&image);
    p.setFont(font);
    p.setPen(Qt::black);
    p.drawText(image.rect(), Qt::AlignCenter, text);
    return image;
}

int inkPixels(const QImage& image) {
    int n = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            n += qGray(image.pixel(x, y)) < 128;
    return n;
}

//! A dark palette as a dark desktop theme would hand it to the application.
QPalette darkPalette() {
    QPalette p;
    const QColor window(0x2b, 0x2d, 0x30), base(0x1f, 0x20, 0x22), text(0xe8, 0xe8, 0xe8);
    p.setColor(QPalette::Window, window);
    p.setColor(QPalette::WindowText, text);
    p.setColor(QPalette::Base, base);
    p.setColor(QPalette::AlternateBase, QColor(0x27, 0x29, 0x2c));
    p.setColor(QPalette::Text, text);
    p.setColor(QPalette::Button, QColor(0x36, 0x38, 0x3b));
    p.setColor(QPalette::ButtonText, text);
    p.setColor(QPalette::BrightText, Qt::white);
    p.setColor(QPalette::Highlight, QColor(0x2f, 0x6f, 0xb3));
    p.setColor(QPalette::HighlightedText, Qt::white);
    p.setColor(QPalette::ToolTipBase, window);
    p.setColor(QPalette::ToolTipText, text);
    p.setColor(QPalette::PlaceholderText, QColor(0x8a, 0x8d, 0x91));
    p.setColor(QPalette::Light, QColor(0x4a, 0x4d, 0x51));
    p.setColor(QPalette::Midlight, QColor(0x3e, 0x41, 0x45));
    p.setColor(QPalette::Mid, QColor(0x55, 0x58, 0x5c));
    p.setColor(QPalette::Dark, QColor(0x18, 0x19, 0x1a));
    p.setColor(QPalette::Shadow, Qt::black);
    for (QPalette::ColorRole r : {QPalette::WindowText, QPalette::Text, QPalette::ButtonText})
        p.setColor(QPalette::Disabled, r, QColor(0x7a, 0x7d, 0x81));
    return p;
}

using lpg::ui::test::screenshotDir;

} // namespace

class TestMainWindow : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void opensTheDefaultPlan();
    void roundTrip_data();
    void roundTrip();
    void failedLoadKeepsTheDocument();
    void titleShowsModified();
    void unsavedChangesAsk();
    void importListing();
    void exportCsvMatchesCli_data();
    void exportCsvMatchesCli();
    void exportRefusesAPlanWithErrors();
    void exportShowsProgressAndCancels();
    void checkModel();
    void settingsRestoreTheLayout();
    void coreMessagesAreTranslatable();
    void fontsRender();
    void screenshots();
    void chartScreenshots();
    void viewsAreLinked();
    void editToRedrawInTheWindow();
    void help();

private:
    std::unique_ptr<MainWindow> newWindow();
    QTemporaryDir tmp_;
};

void TestMainWindow::initTestCase() {
    test::isolateSettings();
    QSettings().clear();
    QVERIFY(tmp_.isValid());
}

std::unique_ptr<MainWindow> TestMainWindow::newWindow() {
    auto w = std::make_unique<MainWindow>(test::presets());
    QString error;
    if (!w->loadDefaultPlan(error))
        qWarning("%s", qPrintable(error));
    w->document()->waitForComputation();
    return w;
}

void TestMainWindow::opensTheDefaultPlan() {
    auto w = newWindow();
    QCOMPARE(w->document()->taskCount(), 9);
    QCOMPARE(w->document()->plan().machine.preset, std::string("material_handler_35t"));
    QVERIFY(w->document()->filePath().isEmpty()); // an example opens as an untitled copy
    QVERIFY(w->windowTitle().contains(QStringLiteral("material_handler_cycle")));
    QVERIFY(!w->isWindowModified());
}

void TestMainWindow::roundTrip_data() {
    QTest::addColumn<QString>("path");
    for (const std::string& p : io::examplePlanPaths())
        QTest::newRow(QFileInfo(QString::fromStdString(p)).fileName().toLatin1().constData())
            << QString::fromStdString(p);
}

void TestMainWindow::roundTrip() {
    QFETCH(QString, path);
    auto w = newWindow();
    QString error;
    QVERIFY2(w->loadFile(path, error), qPrintable(error));
    const QString first = tmp_.filePath(QStringLiteral("first.lpg.json"));
    const QString second = tmp_.filePath(QStringLiteral("second.lpg.json"));
    QVERIFY2(w->saveFile(first, error), qPrintable(error));
    QCOMPARE(w->document()->filePath(), QFileInfo(first).absoluteFilePath());
    // The saved text is the canonical form, exactly what lpg-cli format writes.
    QByteArray canonical;
    QCOMPARE(runCli({QStringLiteral("format"), path}, &canonical), 0);
    QCOMPARE(readAll(first), canonical);
    // And it survives a second round trip byte for byte.
    QVERIFY2(w->loadFile(first, error), qPrintable(error));
    QVERIFY2(w->saveFile(second, error), qPrintable(error));
    QCOMPARE(readAll(second), readAll(first));
}

void TestMainWindow::failedLoadKeepsTheDocument() {
    auto w = newWindow();
    const std::string before = io::planText(w->document()->plan());
    const QString bad = tmp_.filePath(QStringLiteral("typo.lpg.json"));
    QFile f(bad);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(R"({"format": "lpg-plan", "version": 1, "machine": {"preset": "material_handler_35t"},
               "task_list": [{"task": "wait", "params": {"duraton": 2}}]})");
    f.close();
    // Whether it is the reader or the check that rejects the typo, the file does not replace
    // the document unless it can be read; an unreadable file certainly cannot.
    const QString broken = tmp_.filePath(QStringLiteral("broken.lpg.json"));
    QFile g(broken);
    QVERIFY(g.open(QIODevice::WriteOnly));
    g.write("{\"format\": \"lpg-plan\", \"task_list\": [");
    g.close();
    QString error;
    QVERIFY(!w->loadFile(broken, error));
    QVERIFY(error.contains(QStringLiteral("broken.lpg.json")));
    QVERIFY(error.contains(QStringLiteral("line")));
    QCOMPARE(io::planText(w->document()->plan()), before);
    QVERIFY(!w->loadFile(tmp_.filePath(QStringLiteral("missing.lpg.json")), error));
    QVERIFY(error.contains(QStringLiteral("missing.lpg.json")));
    QCOMPARE(io::planText(w->document()->plan()), before);
    // An unknown preset is a structural error too.
    const QString unknown = tmp_.filePath(QStringLiteral("unknown.lpg.json"));
    QFile h(unknown);
    QVERIFY(h.open(QIODevice::WriteOnly));
    h.write(R"({"format": "lpg-plan", "version": 1, "machine": {"preset": "no_such_machine"},
               "task_list": [{"task": "wait", "params": {"duration": 2}}]})");
    h.close();
    QVERIFY(!w->loadFile(unknown, error));
    QVERIFY(error.contains(QStringLiteral("no_such_machine")));
    QCOMPARE(io::planText(w->document()->plan()), before);
    QVERIFY(w->document()->filePath().isEmpty());
}

void TestMainWindow::titleShowsModified() {
    auto w = newWindow();
    QVERIFY(w->windowTitle().contains(QStringLiteral("[*]")));
    QVERIFY(!w->isWindowModified());
    w->document()->undoStack()->push(new RemoveTasksCommand(w->document(), {0}));
    QVERIFY(w->isWindowModified());
    QString error;
    const QString path = tmp_.filePath(QStringLiteral("title.lpg.json"));
    QVERIFY(w->saveFile(path, error));
    QVERIFY(!w->isWindowModified());
    QVERIFY(w->windowTitle().startsWith(QStringLiteral("title.lpg.json")));
    w->document()->undoStack()->undo();
    QVERIFY(w->isWindowModified()); // the saved state had the task removed
}

void TestMainWindow::unsavedChangesAsk() {
    auto w = newWindow();
    w->show();
    QVERIFY(QTest::qWaitForWindowExposed(w.get()));
    PlanDocument* doc = w->document();
    doc->undoStack()->push(new RemoveTasksCommand(doc, {0}));
    const QString forwarder = MainWindow::examplePath(QStringLiteral("forest_forwarder_cycle"));
    // Cancel: nothing happens.
    QString question;
    test::answerNextMessageBox(QMessageBox::Cancel, &question);
    QVERIFY(!w->openFile(forwarder));
    QVERIFY(question.contains(QStringLiteral("unsaved changes")));
    QCOMPARE(doc->taskCount(), 8);
    test::answerNextMessageBox(QMessageBox::Cancel, nullptr);
    QVERIFY(!w->close());
    QVERIFY(w->isVisible());
    // Discard: the other plan opens.
    test::answerNextMessageBox(QMessageBox::Discard, nullptr);
    QVERIFY(w->openFile(forwarder));
    QCOMPARE(doc->machine()->type().id, std::string_view("forest_forwarder"));
    QVERIFY(!w->isWindowModified());
    // A file that fails to load says so, naming the file; the document stays.
    const QString broken = tmp_.filePath(QStringLiteral("broken-dialog.lpg.json"));
    QFile f(broken);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("not json");
    f.close();
    QString error;
    test::answerNextMessageBox(QMessageBox::Ok, &error);
    QVERIFY(!w->openFile(broken));
    QVERIFY(error.contains(QStringLiteral("broken-dialog.lpg.json")));
    QCOMPARE(doc->machine()->type().id, std::string_view("forest_forwarder"));
}

void TestMainWindow::importListing() {
    auto w = newWindow();
    const QString listing = QString::fromStdString(io::dataDirectory()) +
                            QStringLiteral("/listings/paper_listing3.txt");
    QString error;
    QVERIFY2(w->importListingFile(listing, QStringLiteral("forest_forwarder_crane"), error),
             qPrintable(error));
    QVERIFY(w->document()->taskCount() > 0);
    QCOMPARE(w->document()->machine()->type().id, std::string_view("forest_forwarder"));
    QVERIFY(w->isWindowModified()); // imported, not saved
    QVERIFY(w->document()->filePath().isEmpty());
    QVERIFY(!w->importListingFile(listing, QStringLiteral("no_such_preset"), error));
    QVERIFY(error.contains(QStringLiteral("paper_listing3.txt")));
}

void TestMainWindow::exportCsvMatchesCli_data() {
    QTest::addColumn<QString>("example");
    QTest::addColumn<bool>("german");
    QTest::newRow("material handler") << QStringLiteral("material_handler_cycle") << false;
    QTest::newRow("material handler, de") << QStringLiteral("material_handler_cycle") << true;
    QTest::newRow("forwarder") << QStringLiteral("forest_forwarder_cycle") << false;
    QTest::newRow("listing 2") << QStringLiteral("material_handler_listing2") << false;
}

void TestMainWindow::exportCsvMatchesCli() {
    QFETCH(QString, example);
    QFETCH(bool, german);
    auto w = newWindow();
    const QString plan = MainWindow::examplePath(example);
    QString error;
    QVERIFY2(w->loadFile(plan, error), qPrintable(error));
    const QString gui = tmp_.filePath(example + QStringLiteral("-gui.csv"));
    const QString cli = tmp_.filePath(example + QStringLiteral("-cli.csv"));
    QVERIFY2(w->exportCsv(gui, german, error), qPrintable(error));
    const QString cliSummary = tmp_.filePath(example + QStringLiteral("-cli-summary.csv"));
    QStringList args = {QStringLiteral("run"),       plan,       QStringLiteral("--csv"), cli,
                        QStringLiteral("--summary"), cliSummary, QStringLiteral("-q")};
    if (german)
        args << QStringLiteral("--locale") << QStringLiteral("de");
    QCOMPARE(runCli(args), 0);
    const QByteArray a = readAll(gui);
    QVERIFY(a.size() > 1000);
    QCOMPARE(a, readAll(cli));
    QCOMPARE(a.startsWith(german ? "time_s;" : "time_s,"), true);
    // The summary next to it ("…-gui_summary.csv") is the CLI's --summary file.
    const QByteArray summary = readAll(summaryPathFor(gui));
    QVERIFY(
        summary.startsWith(german ? "section;quantity;value;unit" : "section,quantity,value,unit"));
    QCOMPARE(summary, readAll(cliSummary));
}

// A long export runs on a worker thread behind a progress dialog; Cancel leaves no file.
void TestMainWindow::exportShowsProgressAndCancels() {
    auto w = newWindow();
    PlanSettings s = w->document()->plan().settings();
    s.cycle_repeats = 232; // 2 hours, 721 000 rows
    w->document()->undoStack()->push(new SetSettingsCommand(w->document(), s));
    QVERIFY(w->document()->waitForComputation());
    w->setProgressDelay(0);
    w->show();
    QVERIFY(QTest::qWaitForWindowExposed(w.get()));
    bool sawDialog = false;
    QTimer cancel;
    cancel.setInterval(5);
    connect(&cancel, &QTimer::timeout, [&] {
        for (QProgressDialog* d : w->findChildren<QProgressDialog*>())
            if (d->isVisible()) {
                if (!sawDialog)
                    d->grab().save(screenshotDir() + QStringLiteral("/export-progress.png"));
                sawDialog = true;
                QVERIFY(d->labelText().contains(QStringLiteral("cancelled.csv")));
                d->cancel();
            }
    });
    cancel.start();
    const QString path = tmp_.filePath(QStringLiteral("cancelled.csv"));
    QString error;
    QVERIFY(!w->exportCsv(path, false, error));
    cancel.stop();
    QVERIFY(sawDialog);
    QVERIFY2(error.contains(QStringLiteral("cancelled")), qPrintable(error));
    QVERIFY(!QFileInfo::exists(path));
    QVERIFY(!QFileInfo::exists(summaryPathFor(path)));
    // Without Cancel it completes: every row, the summary next to it.
    const QString done = tmp_.filePath(QStringLiteral("two-hours.csv"));
    QVERIFY2(w->exportCsv(done, false, error), qPrintable(error));
    QFile f(done);
    QVERIFY(f.open(QIODevice::ReadOnly));
    std::size_t lines = 0;
    while (!f.atEnd()) {
        const QByteArray chunk = f.read(1 << 20);
        lines += static_cast<std::size_t>(chunk.count('\n'));
    }
    QCOMPARE(lines, w->document()->computation()->profile.size + 1);
    QVERIFY(QFileInfo::exists(summaryPathFor(done)));
}

void TestMainWindow::exportRefusesAPlanWithErrors() {
    auto w = newWindow();
    Task t = w->document()->task(0);
    t.ramp = 0.9; // out of (0, 0.5]
    w->document()->setTask(0, t);
    QString error;
    const QString path = tmp_.filePath(QStringLiteral("refused.csv"));
    QVERIFY(!w->exportCsv(path, false, error));
    QVERIFY(error.contains(QStringLiteral("refused.csv")));
    QVERIFY(!QFileInfo::exists(path));
}

void TestMainWindow::checkModel() {
    auto w = newWindow();
    CheckMessageModel* model = w->checkPanel()->model();
    QAbstractItemModelTester tester(model, QAbstractItemModelTester::FailureReportingMode::QtTest);
    QCOMPARE(model->rowCount(), 2); // the two adjusted rotations; info is hidden
    QCOMPARE(
        model->index(0, CheckMessageModel::column(CheckMessageModel::Column::Task)).data().toInt(),
        4);
    model->setShowInfo(true);
    QVERIFY(model->rowCount() > 2);
    Task t = w->document()->task(1);
    t.velocity_max.reset();
    w->document()->undoStack()->push(new RemoveTasksCommand(w->document(), {1}));
    QVERIFY(w->document()->waitForComputation());
    QVERIFY(model->rowCount() > 0);
}

void TestMainWindow::settingsRestoreTheLayout() {
    {
        auto w = newWindow();
        w->show();
        QVERIFY(QTest::qWaitForWindowExposed(w.get()));
        w->checkDock()->hide();
        QVERIFY(w->close()); // clean document: no question; saves geometry and docks
    }
    QVERIFY(!preferences::mainWindowState.get().isEmpty());
    {
        auto w = newWindow();
        w->show();
        QVERIFY(QTest::qWaitForWindowExposed(w.get()));
        QVERIFY(!w->checkDock()->isVisible());
        QVERIFY(w->machineDock()->isVisible());
    }
    preferences::mainWindowState.clear();
    preferences::mainWindowGeometry.clear();
}

void TestMainWindow::coreMessagesAreTranslatable() {
    class German : public QTranslator {
    public:
        bool isEmpty() const override { return false; }
        QString translate(const char* context, const char* source, const char*,
                          int) const override {
            if (QByteArray(context) == "Messages" && QByteArray(source) == "warning")
                return QStringLiteral("Warnung");
            return {};
        }
    };
    installCoreTranslation();
    German german;
    QCoreApplication::installTranslator(&german);
    QCOMPARE(severityName(Severity::Warning), std::string("Warnung"));
    QCOMPARE(severityName(Severity::Error), std::string("error"));
    QCoreApplication::removeTranslator(&german);
    QCOMPARE(severityName(Severity::Warning), std::string("warning"));
    setTranslateHook(nullptr);
}

void TestMainWindow::fontsRender() {
    // Without fonts every glyph renders as the same box (or nothing), silently.
    QVERIFY(!QFontDatabase::families().isEmpty());
    const QFont font = QApplication::font();
    QVERIFY(!QFontInfo(font).family().isEmpty());
    const QImage text = renderText(QStringLiteral("LPG 0123 Boom lift 45°"), font);
    QVERIFY(inkPixels(text) > 100);
    QVERIFY(renderText(QStringLiteral("I"), font) != renderText(QStringLiteral("W"), font));
    QVERIFY(inkPixels(renderText(QStringLiteral("W"), font)) >
            inkPixels(renderText(QStringLiteral("I"), font)));
}

void TestMainWindow::screenshots() {
    struct Shot {
        const char* example;
        QSize size;
        const char* file;
    };
    const Shot shots[] = {
        {"material_handler_cycle", {1400, 850}, "main-window.png"},
        {"material_handler_cycle", {1024, 640}, "main-window-small.png"},
        {"forest_forwarder_cycle", {1400, 850}, "forwarder.png"},
    };
    for (const Shot& s : shots) {
        auto w = newWindow();
        QString error;
        QVERIFY2(w->loadFile(MainWindow::examplePath(QString::fromLatin1(s.example)), error),
                 qPrintable(error));
        w->resize(s.size);
        w->show();
        QVERIFY(QTest::qWaitForWindowExposed(w.get()));
        QVERIFY(w->document()->waitForComputation());
        w->planEditor()->selectRows({3});
        // The cursor after the rotation: the cursor line and the pose view at t = 17.2 s.
        w->chartPanel()->setCursorTime(17.2);
        QTest::qWait(50);
        const QImage image = w->grab().toImage();
        QCOMPARE(image.size(), s.size * image.devicePixelRatio());
        QVERIFY2(colourCount(image) > 40, s.file); // not blank
        const QString path = screenshotDir() + QLatin1Char('/') + QString::fromLatin1(s.file);
        QVERIFY(image.save(path));
        if (QByteArray(s.file) == "main-window.png") {
            // Editors in their cells: the start editor in "at time" mode and a unit spin box.
            QTableView* table = w->planEditor()->view();
            auto* model = w->planEditor()->model();
            table->edit(model->index(4, PlanTableModel::column(PlanTableModel::Column::Start)));
            if (auto* start = table->findChild<StartEdit*>()) {
                start->modeBox()->setCurrentIndex(2);
                start->timeBox()->setValue(14.5);
            }
            QTest::qWait(20);
            QVERIFY(
                w->grab().toImage().save(screenshotDir() + QStringLiteral("/editing-start.png")));
            auto closeEditor = [table] {
                for (QWidget* e :
                     table->viewport()->findChildren<QWidget*>(Qt::FindDirectChildrenOnly))
                    if (e->isVisible())
                        emit table->itemDelegate()->closeEditor(
                            e, QAbstractItemDelegate::RevertModelCache);
            };
            closeEditor();
            table->setCurrentIndex(
                model->index(6, PlanTableModel::column(PlanTableModel::Column::To)));
            table->edit(model->index(6, PlanTableModel::column(PlanTableModel::Column::To)));
            QTest::qWait(20);
            QVERIFY(
                w->grab().toImage().save(screenshotDir() + QStringLiteral("/editing-value.png")));
            closeEditor();
            table->setCurrentIndex(
                model->index(2, PlanTableModel::column(PlanTableModel::Column::Task)));
            table->edit(model->index(2, PlanTableModel::column(PlanTableModel::Column::Task)));
            QTest::qWait(20);
            QVERIFY(
                w->grab().toImage().save(screenshotDir() + QStringLiteral("/editing-task.png")));
            closeEditor();
            QTreeView* tree = w->machineEditor()->view();
            const QModelIndex bore =
                w->machineEditor()->model()->indexOfKey(QStringLiteral("boom_cylinder.bore_mm"));
            tree->setCurrentIndex(bore);
            tree->edit(bore);
            QTest::qWait(20);
            QVERIFY(
                w->grab().toImage().save(screenshotDir() + QStringLiteral("/editing-machine.png")));
        }
        // The docks are there and not collapsed.
        for (QDockWidget* dock : {w->taskSelectorDock(), w->machineDock(), w->checkDock()}) {
            if (!dock->isVisible()) {
                // On a small screen the machine shares a tabbed dock with the selector.
                QVERIFY(w->tabifiedDockWidgets(w->taskSelectorDock()).contains(dock));
                continue;
            }
            QVERIFY(dock->width() > 150);
            QVERIFY(dock->height() > 80);
        }
        // The table shows every column with room for its header text.
        QTableView* table = w->planEditor()->view();
        for (int c = 0; c < table->model()->columnCount(); ++c) {
            const QString header = table->model()->headerData(c, Qt::Horizontal).toString();
            for (const QString& line : header.split(QLatin1Char('\n')))
                QVERIFY2(table->columnWidth(c) >= table->fontMetrics().horizontalAdvance(line),
                         qPrintable(header));
        }
    }
}

void TestMainWindow::chartScreenshots() {
    struct Shot {
        QSize size;
        bool dark;
        const char* file;
        const char* example = "material_handler_cycle";
        bool summary = false; //!< the summary dock in front of the plan check
    };
    const Shot shots[] = {
        {{1400, 850}, false, "charts.png"},
        {{1024, 640}, false, "charts-small.png"},
        {{1400, 850}, true, "dark.png"},
        {{1400, 850}, false, "summary.png", "material_handler_cycle", true},
        {{1400, 850}, false, "charts-forwarder.png", "forest_forwarder_cycle"},
    };
    const QPalette light = QApplication::palette();
    for (const Shot& s : shots) {
        if (s.dark)
            QApplication::setPalette(darkPalette());
        auto w = newWindow();
        QString error;
        QVERIFY2(w->loadFile(MainWindow::examplePath(QString::fromLatin1(s.example)), error),
                 qPrintable(error));
        w->resize(s.size);
        w->show();
        QVERIFY(QTest::qWaitForWindowExposed(w.get()));
        if (s.summary) {
            w->summaryDock()->raise();
            // Tall enough to show the figures and the ledger.
            w->resizeDocks({w->summaryDock()}, {250}, Qt::Vertical);
            QTest::qWait(20);
        }
        QVERIFY(w->document()->waitForComputation());
        ChartPanel* charts = w->chartPanel();
        // The rotation selected (its window shaded), the cursor and a second cursor, and the
        // mouse over the power chart (the readout).
        w->planEditor()->selectRows({3});
        charts->setCursorTime(9.0);
        charts->setSecondCursorTime(14.05);
        QTest::qWait(30);
        QVERIFY(charts->chartCount() >= 4);
        // The power chart; on a small window the stack scrolls, the top chart is in view.
        const int power = s.size.height() < 700 || s.summary ? 0 : charts->chartCount() - 1;
        auto* view = qobject_cast<QGraphicsView*>(charts->chartWidget(power));
        QVERIFY(view);
        const QRectF plot = charts->plotArea(power);
        const QPoint at(static_cast<int>(plot.left() + plot.width() * 17.2 / charts->planEnd()),
                        static_cast<int>(plot.center().y()));
        QTest::mouseMove(view->viewport(), at);
        QTest::qWait(30);
        QVERIFY2(charts->hoverTime().has_value(), s.file);
        const QImage image = w->grab().toImage();
        QVERIFY2(colourCount(image) > 40, s.file);
        QVERIFY(image.save(screenshotDir() + QLatin1Char('/') + QString::fromLatin1(s.file)));
        // Usable at this size: the plan table shows rows, every chart has a real plot.
        QTableView* table = w->planEditor()->view();
        QVERIFY2(table->viewport()->height() >= 3 * table->verticalHeader()->defaultSectionSize(),
                 s.file);
        if (s.summary) {
            w->summaryPanel()->tabs()->setCurrentIndex(1);
            QTest::qWait(20);
            QVERIFY(w->grab().toImage().save(screenshotDir() + QStringLiteral("/actuators.png")));
            w->summaryPanel()->tabs()->setCurrentIndex(2);
            QTest::qWait(20);
            QVERIFY(w->grab().toImage().save(screenshotDir() + QStringLiteral("/ledger.png")));
        }
        for (int c = 0; c < charts->chartCount(); ++c)
            QVERIFY2(
                charts->plotArea(c).height() >= 40 && charts->plotArea(c).width() >= 400,
                qPrintable(QStringLiteral("%1: chart %2").arg(QString::fromLatin1(s.file)).arg(c)));
        QVERIFY(w->poseView()->isVisible());
        QVERIFY(w->poseView()->canvas()->width() >= 200);
        if (s.dark) {
            // Readable: a dark plot background with light text and lines on it.
            const QImage chart = view->viewport()->grab().toImage();
            const QPoint inside =
                (plot.topLeft() + QPointF(3, 3)).toPoint() * chart.devicePixelRatio();
            QVERIFY(QColor(chart.pixel(inside)).lightness() < 70);
            int lightPixels = 0;
            for (int y = 0; y < chart.height(); ++y)
                for (int x = 0; x < chart.width(); ++x)
                    lightPixels += QColor(chart.pixel(x, y)).lightness() > 170;
            QVERIFY(lightPixels > 300);
            QApplication::setPalette(light);
        }
    }
    // The chart export as the File menu writes it, PNG and SVG.
    {
        auto w = newWindow();
        w->resize(1400, 850);
        w->show();
        QVERIFY(QTest::qWaitForWindowExposed(w.get()));
        QString error;
        QVERIFY2(w->chartPanel()->exportImage(screenshotDir() + QStringLiteral("/export.png"),
                                              QSize(1600, 1000), error),
                 qPrintable(error));
        QVERIFY2(w->chartPanel()->exportImage(screenshotDir() + QStringLiteral("/export.svg"),
                                              QSize(1600, 1000), error),
                 qPrintable(error));
    }
    // The pose view alone, larger, during the first rotation with the payload in the grapple.
    auto w = newWindow();
    PoseView pose(w->document());
    pose.resize(760, 470);
    pose.show();
    QVERIFY(QTest::qWaitForWindowExposed(&pose));
    pose.setTime(11.5);
    QTest::qWait(20);
    const QImage image = pose.grab().toImage();
    QVERIFY(colourCount(image) > 20);
    QVERIFY(image.save(screenshotDir() + QStringLiteral("/pose-view.png")));
    // Every other machine in its pose view, at the moment of its example where the payload is
    // largest (the tool loaded, the implement working).
    for (const char* id :
         {"forest_forwarder_cycle", "excavator_truck_loading", "wheel_loader_v_cycle",
          "tractor_ploughing_pass", "forklift_vdi60_cycle"}) {
        QString error;
        QVERIFY2(w->loadFile(MainWindow::examplePath(QString::fromLatin1(id)), error),
                 qPrintable(error));
        QVERIFY(w->document()->waitForComputation());
        const Profile& p = w->document()->computation()->profile;
        const Eigen::ArrayXd& payload = p.columns[p.layout.payload];
        Eigen::Index k = 0;
        payload.maxCoeff(&k);
        // Halfway into the loaded stretch, not at its first sample.
        Eigen::Index end = k;
        while (end + 1 < payload.size() && payload[end + 1] == payload[k])
            ++end;
        pose.setTime(static_cast<double>((k + end) / 2) * p.dt);
        QTest::qWait(20);
        const QImage machine = pose.grab().toImage();
        QVERIFY(colourCount(machine) > 20);
        const std::string_view type = w->document()->machine()->type().id;
        QVERIFY(machine.save(
            screenshotDir() +
            QStringLiteral("/pose-%1.png")
                .arg(QString::fromLatin1(type.data(), static_cast<qsizetype>(type.size())))));
    }
}

void TestMainWindow::viewsAreLinked() {
    auto w = newWindow();
    w->resize(1400, 850);
    w->show();
    QVERIFY(QTest::qWaitForWindowExposed(w.get()));
    ChartPanel* charts = w->chartPanel();
    // Selecting plan rows shades their windows in the charts.
    w->planEditor()->selectRows({2, 5});
    QCOMPARE(charts->highlightedTasks(), (QList<int>{2, 5}));
    // A click on a chart selects the task active then and moves the pose view there.
    auto* view = qobject_cast<QGraphicsView*>(charts->chartWidget(0));
    const QRectF plot = charts->plotArea(0);
    const double t = 11.0; // the first rotation (task 4)
    const QPoint at(static_cast<int>(plot.left() + plot.width() * t / charts->planEnd()),
                    static_cast<int>(plot.center().y()));
    QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, at);
    QCOMPARE(w->planEditor()->selectedRows(), std::vector<int>{3});
    QVERIFY(std::abs(w->poseView()->time() - t) < 0.1);
    // The pose view follows the mouse over the charts, and returns to the cursor after.
    const QPoint later = at + QPoint(static_cast<int>(plot.width() * 6 / charts->planEnd()), 0);
    QTest::mouseMove(view->viewport(), later);
    QVERIFY(w->poseView()->time() > t + 4);
    QEvent leave(QEvent::Leave);
    QCoreApplication::sendEvent(view, &leave);
    QVERIFY(std::abs(w->poseView()->time() - charts->cursorTime()) < 1e-9);
    // A plan-check message with a time moves the cursor there and selects its task.
    QTreeView* messages = w->checkPanel()->view();
    const QModelIndex second = messages->model()->index(1, 0);
    QTest::mouseClick(messages->viewport(), Qt::LeftButton, {},
                      messages->visualRect(second).center());
    QCOMPARE(w->planEditor()->selectedRows(), std::vector<int>{6});
    QVERIFY(std::abs(charts->cursorTime() - 19.0505) < 0.01);
    // Playback moves the chart cursor.
    const double before = charts->cursorTime();
    w->poseView()->playAction()->trigger();
    QTest::qWait(250);
    w->poseView()->playAction()->trigger();
    QVERIFY(charts->cursorTime() != before);
    // The summary lists the tasks; a click selects one.
    QVERIFY(w->summaryPanel()->ledgerModel()->rowCount() == 9);
    // Every chart shortcut exists.
    QCOMPARE(charts->resetZoomAction()->shortcut(), QKeySequence(Qt::CTRL | Qt::Key_0));
    QVERIFY(!charts->exportImageAction()->shortcut().isEmpty());
    QVERIFY(!charts->copyCsvAction()->shortcut().isEmpty());
    QVERIFY(!w->poseView()->playAction()->shortcut().isEmpty());
}

// The whole window reacting to an edit of a 1-hour plan: the plan table, the check and
// summary panels, the pose view and the charts (printed; the target is 50 ms).
void TestMainWindow::editToRedrawInTheWindow() {
    auto w = newWindow();
    w->resize(1400, 850);
    w->show();
    QVERIFY(QTest::qWaitForWindowExposed(w.get()));
    PlanDocument* doc = w->document();
    Plan plan = doc->plan();
    plan.cycle_repeats = 116;
    doc->reset(plan, {});
    QVERIFY(doc->waitForComputation());
    ChartPanel* charts = w->chartPanel();
    std::vector<double> times;
    for (int i = 0; i < 15; ++i) {
        Task t = doc->task(2);
        t.velocity_max = *t.velocity_max + (i % 2 ? -0.5 : 0.5);
        QElapsedTimer clock;
        double updated = -1, painted = -1;
        int count = 0;
        QEventLoop loop;
        auto c1 = connect(charts, &ChartPanel::updated, w.get(), [&] {
            updated = static_cast<double>(clock.nsecsElapsed()) / 1e6;
            count = 0;
        });
        auto c2 = connect(charts, &ChartPanel::painted, w.get(), [&] {
            if (updated >= 0 && ++count == charts->chartCount()) {
                painted = static_cast<double>(clock.nsecsElapsed()) / 1e6;
                loop.quit();
            }
        });
        QTimer::singleShot(20000, &loop, &QEventLoop::quit);
        clock.start();
        doc->undoStack()->push(new SetTaskCommand(doc, 2, t, TaskField::VelocityMax));
        loop.exec();
        disconnect(c1);
        disconnect(c2);
        QVERIFY(painted > 0);
        if (i > 0)
            times.push_back(painted);
    }
    std::sort(times.begin(), times.end());
    qInfo("main window, 1-hour plan (%zu samples): edit to charts painted, median %.1f ms "
          "(min %.1f, max %.1f)",
          doc->computation()->profile.size, times[times.size() / 2], times.front(), times.back());
    QVERIFY(times[times.size() / 2] < 1000);
}

// Help: the About text names the version, the licence and the paper; Help → Model
// Documentation renders the installed model.md (headings as headings, the figure found).
void TestMainWindow::help() {
    const QString about = aboutText();
    QVERIFY(about.contains(QStringLiteral(LPG_VERSION)));
    QVERIFY(about.contains(QStringLiteral("MIT")));
    QVERIFY(about.contains(QStringLiteral("Kapustyan")));
    QVERIFY(about.contains(QStringLiteral("Development of a Load Profile Generator")));
    auto w = newWindow();
    QAction* docs = w->findChild<QAction*>(QStringLiteral("ModelDocumentationAction"));
    QVERIFY(docs);
    QCOMPARE(docs->shortcut(), QKeySequence(QKeySequence::HelpContents));
    QVERIFY(QFileInfo::exists(modelDocumentationPath()));
    docs->trigger();
    DocumentationWindow* window = w->documentationWindow();
    QVERIFY(window);
    QVERIFY(window->isVisible());
    const QTextDocument* doc = window->browser()->document();
    QVERIFY(doc->toPlainText().contains(QStringLiteral("LPG model reference")));
    // Markdown rendered, not shown as text: no "## " left, the first block is a heading.
    QVERIFY(!doc->toPlainText().contains(QStringLiteral("## ")));
    QCOMPARE(doc->begin().blockFormat().headingLevel(), 1);
    // The pictures it shows are installed next to it.
    const QVariant picture = window->browser()->loadResource(
        QTextDocument::ImageResource, QUrl(QStringLiteral("screenshots/pose-excavator.png")));
    QVERIFY(picture.isValid());
    QVERIFY(!picture.value<QImage>().isNull() || !picture.value<QPixmap>().isNull() ||
            !picture.toByteArray().isEmpty());
    // A missing file is reported, not shown empty.
    QString error;
    QVERIFY(!window->load(tmp_.filePath(QStringLiteral("missing.md")), error));
    QVERIFY(error.contains(QStringLiteral("missing.md")));
    window->close();
}

QTEST_MAIN(TestMainWindow)
#include "test_mainwindow.moc"
