#pragma once
// What the main window keeps between sessions: the recent-files list (QSettings) and the
// autosave files of running sessions (one per window, removed on clean exit; one left behind by
// a crashed session is offered for recovery at the next start).

#include <QDateTime>
#include <QString>
#include <QStringList>
#include <optional>

#include "strutt/scene/scene.h"

class QSettings;

namespace strutt::ui {

/// Most recent first, at most kMax entries, absolute paths; files that no longer exist are
/// pruned when the list is read.
class RecentFiles {
public:
    static constexpr int kMax = 8;
    static constexpr const char* kKey = "recentFiles";

    /// Moves (or adds) path to the front.
    static void add(QSettings& settings, const QString& path);
    /// The list with missing files removed (and the pruned list written back).
    [[nodiscard]] static QStringList list(QSettings& settings);
    static void clear(QSettings& settings);
};

/// One autosave slot: DIR/autosave-PID-SERIAL.json (scene, atomic via saveScene) and
/// DIR/autosave-PID-SERIAL.source (the scene's file path, may be empty).
class AutosaveSlot {
public:
    /// A new slot in dir for this process; registered as live until release() or destruction.
    explicit AutosaveSlot(QString dir);
    ~AutosaveSlot();
    AutosaveSlot(const AutosaveSlot&) = delete;
    AutosaveSlot& operator=(const AutosaveSlot&) = delete;

    [[nodiscard]] QString scenePath() const;
    [[nodiscard]] QString directory() const { return m_dir; }
    /// Writes atomically; false (and *error) on failure, the previous autosave left intact.
    bool write(const strutt::Scene& scene, const QString& sourceFile, QString* error = nullptr);
    /// Deletes the slot's files.
    void remove();
    /// Tests: forget the slot as if the process had died (files stay, no longer live).
    void abandon();

    struct Orphan {
        QString scenePath;
        QString sourceFile;  ///< the file the crashed session was editing; empty if none
        QDateTime modified;
    };
    /// Autosaves in dir whose session is gone (process dead, or abandoned in this process),
    /// newest first.
    [[nodiscard]] static QList<Orphan> orphans(const QString& dir);
    /// Deletes an orphan's files.
    static void discard(const Orphan& orphan);
    /// QStandardPaths::AppDataLocation + "/autosave".
    [[nodiscard]] static QString defaultDirectory();

private:
    QString m_dir;
    QString m_stem;  ///< "autosave-PID-SERIAL"
    int m_serial = 0;
    bool m_abandoned = false;
};

}  // namespace strutt::ui
