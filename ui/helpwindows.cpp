#include "helpwindows.h"

#include "io/library.h"

#include <QDialogButtonBox>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTextBrowser>
#include <QVBoxLayout>

namespace lpg::ui {

QString aboutText() {
    return DocumentationWindow::tr(
               "<h3>LPG %1</h3>"
               "<p>Load Profile Generator for non-road mobile machinery: from a plan of working "
               "tasks to the joint motions and the force, pressure and power at every actuator "
               "over time.</p>"
               "<p>The method follows:<br>S. Kapustyan, P. Tetey, T. Grube, J. Linssen: "
               "<i>Development of a Load Profile Generator for Non-road Mobile Machinery</i>. "
               "Forschungszentrum Jülich GmbH, Institute of Climate and Energy Systems (ICE-2), "
               "and Technische Hochschule Mittelhessen, CCCE.</p>"
               "<p>Every equation as implemented, with the paper's equation numbers and the "
               "corrections of the paper: Help → Model Documentation.</p>"
               "<p>Licence: MIT. Built with Qt %2 and Eigen.</p>")
        .arg(QStringLiteral(LPG_VERSION), QString::fromLatin1(qVersion()));
}

QString modelDocumentationPath() {
    const QDir data(QString::fromStdString(io::dataDirectory()));
    return QDir::cleanPath(data.filePath(QStringLiteral("../doc/lpg/model.md")));
}

DocumentationWindow::DocumentationWindow(QWidget* parent)
    : QDialog(parent)
    , browser_(new QTextBrowser(this)) {
    setObjectName(QStringLiteral("DocumentationWindow"));
    setWindowTitle(tr("LPG Model Documentation"));
    browser_->setOpenExternalLinks(true);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::close);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(browser_);
    layout->addWidget(buttons);
    resize(900, 750);
}

bool DocumentationWindow::load(const QString& path, QString& error) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        error = tr("The model documentation %1 could not be read: %2")
                    .arg(QDir::toNativeSeparators(path), f.errorString());
        return false;
    }
    // Figures (geometry.svg) are next to the document.
    browser_->setSearchPaths({QFileInfo(path).absolutePath()});
    browser_->setMarkdown(QString::fromUtf8(f.readAll()));
    return true;
}

} // namespace lpg::ui
