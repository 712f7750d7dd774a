#include "window/help_dialogs.h"

#include <QCoreApplication>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QLabel>
#include <QTextBrowser>
#include <QVBoxLayout>

namespace strutt::ui {
namespace {

QDialog* makeDialog(QWidget* parent, const QString& objectName, const QString& title, QWidget** body,
                    QWidget* content) {
    auto* dialog = new QDialog(parent);
    dialog->setObjectName(objectName);
    dialog->setWindowTitle(title);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    auto* layout = new QVBoxLayout(dialog);
    content->setParent(dialog);
    layout->addWidget(content, 1);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, dialog);
    QObject::connect(buttons, &QDialogButtonBox::rejected, dialog, &QDialog::reject);
    layout->addWidget(buttons);
    if (body != nullptr) *body = content;
    return dialog;
}

}  // namespace

QString struttVersion() { return QStringLiteral(STRUTT_VERSION); }

QStringList docSearchPath() {
    QStringList dirs;
    const QString env = qEnvironmentVariable("STRUTT_DOC_DIR");
    if (!env.isEmpty()) dirs << env;
    const QString exe = QCoreApplication::applicationDirPath();
    dirs << QDir::cleanPath(exe + QStringLiteral("/../share/doc/strutt"));
    dirs << QStringLiteral("/usr/share/doc/strutt");
    dirs << QStringLiteral(STRUTT_SOURCE_DOC_DIR);
    return dirs;
}

QString findDoc(const QString& name) {
    for (const QString& dir : docSearchPath()) {
        const QString path = QDir(dir).filePath(name);
        if (QFileInfo::exists(path)) return path;
    }
    return {};
}

QDialog* showDocument(QWidget* parent, const QString& name, const QString& title) {
    auto* browser = new QTextBrowser;
    browser->setObjectName(QStringLiteral("helpBrowser"));
    browser->setOpenExternalLinks(true);
    const QString path = findDoc(name);
    QFile file(path);
    if (!path.isEmpty() && file.open(QIODevice::ReadOnly)) {
        browser->setSearchPaths({QFileInfo(path).absolutePath()});
        browser->setMarkdown(QString::fromUtf8(file.readAll()));
    } else {
        browser->setPlainText(QCoreApplication::translate("Help", "%1 was not found in:\n%2")
                                  .arg(name, docSearchPath().join(QLatin1Char('\n'))));
    }
    QDialog* dialog = makeDialog(parent, QStringLiteral("helpDocument"), title, nullptr, browser);
    dialog->setProperty("documentPath", path);
    dialog->resize(820, 640);
    dialog->show();
    return dialog;
}

QDialog* showShortcuts(QWidget* parent, const QStringList& rows) {
    QString html = QStringLiteral("<table cellspacing=6>");
    for (const QString& row : rows) {
        const QString action = row.section(QLatin1Char('\t'), 0, 0);
        const QString keys = row.section(QLatin1Char('\t'), 1);
        html += QStringLiteral("<tr><td><b>%1</b></td><td>%2</td></tr>").arg(keys.toHtmlEscaped(), action.toHtmlEscaped());
    }
    html += QStringLiteral("</table>");
    auto* label = new QLabel(html);
    label->setObjectName(QStringLiteral("shortcutList"));
    label->setTextFormat(Qt::RichText);
    QDialog* dialog =
        makeDialog(parent, QStringLiteral("keyboardShortcuts"), QCoreApplication::translate("Help", "Keyboard shortcuts"),
                   nullptr, label);
    dialog->show();
    return dialog;
}

QDialog* showAbout(QWidget* parent) {
    auto* label = new QLabel(
        QCoreApplication::translate(
            "Help",
            "<h3>Strutt %1</h3><p>Parametric stability and dynamics of spur gear pairs with tooth "
            "friction: the model of Liu &amp; Parker, <i>Impact of tooth friction and its bending "
            "effect on gear dynamics</i>.</p><p>Built with Qt %2. The user guide, the strutt-cli "
            "reference and the model notes are in Help and in %3.</p>")
            .arg(struttVersion(), QString::fromLatin1(qVersion()),
                 QStringLiteral("/usr/share/doc/strutt")));
    label->setObjectName(QStringLiteral("aboutText"));
    label->setWordWrap(true);
    label->setTextFormat(Qt::RichText);
    QDialog* dialog = makeDialog(parent, QStringLiteral("aboutStrutt"), QCoreApplication::translate("Help", "About Strutt"),
                                 nullptr, label);
    dialog->resize(460, 220);
    dialog->show();
    return dialog;
}

}  // namespace strutt::ui
