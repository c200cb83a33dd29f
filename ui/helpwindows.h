#pragma once

// Help: the About text (version, licence, the paper's citation) and the model documentation
// (docs/model.md, rendered from the installed copy in share/doc/lpg).

#include <QDialog>
#include <QString>

class QTextBrowser;

namespace lpg::ui {

//! Rich text of Help → About LPG.
QString aboutText();

//! The installed model.md: <data directory>/../doc/lpg/model.md.
QString modelDocumentationPath();

//! A non-modal window showing a Markdown document.
class DocumentationWindow : public QDialog {
    Q_OBJECT

public:
    explicit DocumentationWindow(QWidget* parent = nullptr);

    //! Shows `path` (Markdown); false and `error` if it cannot be read.
    bool load(const QString& path, QString& error);
    QTextBrowser* browser() const { return browser_; }

private:
    QTextBrowser* browser_;
};

} // namespace lpg::ui
