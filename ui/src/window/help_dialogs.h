#pragma once
// The Help menu's dialogs (issue #13): the user guide (docs/user-guide.md rendered as Markdown,
// from the installed docs or the source tree), the keyboard shortcuts, About. Private to
// strutt_ui.

#include <QString>
#include <QStringList>

class QDialog;
class QWidget;

namespace strutt::ui {

/// Folders searched for a document, in order: STRUTT_DOC_DIR (environment), the installed
/// ../share/doc/strutt beside the executable, /usr/share/doc/strutt, the source tree's docs/.
[[nodiscard]] QStringList docSearchPath();
/// The path of a document ("user-guide.md", "cli.md"), or empty when none is found.
[[nodiscard]] QString findDoc(const QString& name);
/// A non-modal dialog showing a Markdown document (images resolved beside it), or the
/// folders searched when it is not found. objectName "helpDocument".
QDialog* showDocument(QWidget* parent, const QString& name, const QString& title);
/// The keyboard shortcuts ("keyboardShortcuts"), one row per action: text and key sequence.
QDialog* showShortcuts(QWidget* parent, const QStringList& rows);
/// About Strutt with the version ("aboutStrutt").
QDialog* showAbout(QWidget* parent);
/// "0.1.0", the project version.
[[nodiscard]] QString struttVersion();

}  // namespace strutt::ui
