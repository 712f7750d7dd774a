#include "strutt/ui/window/session.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QMutex>
#include <QRegularExpression>
#include <QSaveFile>
#include <QSet>
#include <QSettings>
#include <QStandardPaths>
#include <algorithm>
#include <cerrno>
#include <csignal>
#include <exception>

#include "strutt/scene/scene_io.h"

namespace strutt::ui {
namespace {

QMutex& liveMutex() {
    static QMutex mutex;
    return mutex;
}
QSet<int>& liveSerials() {
    static QSet<int> serials;
    return serials;
}
int nextSerial() {
    static int serial = 0;
    return ++serial;
}

bool processAlive(qint64 pid) {
    if (pid <= 0) return false;
    if (::kill(static_cast<pid_t>(pid), 0) == 0) return true;
    return errno == EPERM;  // exists, owned by somebody else
}

}  // namespace

void RecentFiles::add(QSettings& settings, const QString& path) {
    const QString absolute = QFileInfo(path).absoluteFilePath();
    QStringList files = settings.value(QLatin1String(kKey)).toStringList();
    files.removeAll(absolute);
    files.prepend(absolute);
    while (files.size() > kMax) files.removeLast();
    settings.setValue(QLatin1String(kKey), files);
}

QStringList RecentFiles::list(QSettings& settings) {
    const QStringList stored = settings.value(QLatin1String(kKey)).toStringList();
    QStringList files;
    for (const QString& file : stored)
        if (QFileInfo(file).isFile() && !files.contains(file)) files.push_back(file);
    while (files.size() > kMax) files.removeLast();
    if (files != stored) settings.setValue(QLatin1String(kKey), files);
    return files;
}

void RecentFiles::clear(QSettings& settings) { settings.remove(QLatin1String(kKey)); }

AutosaveSlot::AutosaveSlot(QString dir) : m_dir(std::move(dir)) {
    const QMutexLocker lock(&liveMutex());
    m_serial = nextSerial();
    liveSerials().insert(m_serial);
    m_stem = QStringLiteral("autosave-%1-%2").arg(QCoreApplication::applicationPid()).arg(m_serial);
}

AutosaveSlot::~AutosaveSlot() {
    if (m_abandoned) return;
    const QMutexLocker lock(&liveMutex());
    liveSerials().remove(m_serial);
}

QString AutosaveSlot::scenePath() const { return m_dir + QLatin1Char('/') + m_stem + QStringLiteral(".json"); }

bool AutosaveSlot::write(const strutt::Scene& scene, const QString& sourceFile, QString* error) {
    if (!QDir().mkpath(m_dir)) {
        if (error != nullptr) *error = QStringLiteral("cannot create %1").arg(m_dir);
        return false;
    }
    try {
        saveScene(scene, scenePath().toStdString());
    } catch (const std::exception& e) {
        if (error != nullptr) *error = QString::fromStdString(e.what());
        return false;
    }
    QSaveFile source(m_dir + QLatin1Char('/') + m_stem + QStringLiteral(".source"));
    if (source.open(QIODevice::WriteOnly)) {
        source.write(sourceFile.toUtf8());
        source.commit();
    }
    return true;
}

void AutosaveSlot::remove() {
    QFile::remove(scenePath());
    QFile::remove(m_dir + QLatin1Char('/') + m_stem + QStringLiteral(".source"));
}

void AutosaveSlot::abandon() {
    if (m_abandoned) return;
    m_abandoned = true;
    const QMutexLocker lock(&liveMutex());
    liveSerials().remove(m_serial);
}

QList<AutosaveSlot::Orphan> AutosaveSlot::orphans(const QString& dir) {
    static const QRegularExpression name(QStringLiteral("^autosave-(\\d+)-(\\d+)\\.json$"));
    QList<Orphan> out;
    const qint64 self = QCoreApplication::applicationPid();
    const QFileInfoList entries =
        QDir(dir).entryInfoList({QStringLiteral("autosave-*.json")}, QDir::Files, QDir::Time);
    for (const QFileInfo& info : entries) {
        const auto match = name.match(info.fileName());
        if (!match.hasMatch()) continue;
        const qint64 pid = match.captured(1).toLongLong();
        const int serial = match.captured(2).toInt();
        bool live = false;
        if (pid == self) {
            const QMutexLocker lock(&liveMutex());
            live = liveSerials().contains(serial);
        } else {
            live = processAlive(pid);
        }
        if (live) continue;
        Orphan orphan;
        orphan.scenePath = info.absoluteFilePath();
        orphan.modified = info.lastModified();
        QFile source(info.absolutePath() + QLatin1Char('/') + info.completeBaseName() +
                     QStringLiteral(".source"));
        if (source.open(QIODevice::ReadOnly)) orphan.sourceFile = QString::fromUtf8(source.readAll());
        out.push_back(orphan);
    }
    std::stable_sort(out.begin(), out.end(),
                     [](const Orphan& a, const Orphan& b) { return a.modified > b.modified; });
    return out;
}

void AutosaveSlot::discard(const Orphan& orphan) {
    QFile::remove(orphan.scenePath);
    const QFileInfo info(orphan.scenePath);
    QFile::remove(info.absolutePath() + QLatin1Char('/') + info.completeBaseName() +
                  QStringLiteral(".source"));
}

QString AutosaveSlot::defaultDirectory() {
    return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) +
           QStringLiteral("/autosave");
}

}  // namespace strutt::ui
