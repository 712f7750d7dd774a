// MainWindow sessions: recent files, unsaved-changes prompts, failed saves, autosave and
// recovery after a crash. Prompts go through the injectable decision functions (no modal box).
#include <gtest/gtest.h>

#include <sys/resource.h>
#include <unistd.h>

#include <QDir>
#include <QFile>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>
#include <csignal>
#include <memory>

#include "strutt/scene/scene_io.h"
#include "strutt/ui/window/main_window.h"
#include "strutt/ui/editor/scene_editor.h"
#include "strutt/ui/window/session.h"
#include "strutt/ui/stability/stability_tab.h"

namespace strutt::ui::test {
namespace {

QByteArray readAll(const QString& path) {
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

void writeFile(const QString& path, const QByteArray& bytes) {
    QFile file(path);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
    file.write(bytes);
}

struct SessionFixture : ::testing::Test {
    void SetUp() override {
        ASSERT_TRUE(dir.isValid());
        configure(window);
        ASSERT_TRUE(window.loadPreset(QStringLiteral("liu-parker-sec5")));
        original = window.scene();
    }
    void configure(MainWindow& w) {
        w.setChartResolution({8, 4});
        w.setSettingsFile(dir.filePath(QStringLiteral("settings.ini")));
        w.setAutosaveDirectory(autosaveDir());
    }
    [[nodiscard]] QString autosaveDir() const { return dir.filePath(QStringLiteral("autosave")); }
    [[nodiscard]] QString saveCopy(const QString& name) {
        const QString path = dir.filePath(name);
        saveScene(original, path.toStdString());
        return path;
    }

    QTemporaryDir dir;
    MainWindow window;
    Scene original;
};

TEST_F(SessionFixture, RecentFilesAreMostRecentFirstAtMostEightAndPruned) {
    QStringList files;
    for (int i = 0; i < 10; ++i) files.push_back(saveCopy(QStringLiteral("s%1.json").arg(i)));
    ASSERT_TRUE(window.openFile(files[0]));
    ASSERT_TRUE(window.openFile(files[1]));
    ASSERT_TRUE(window.openFile(files[0]));  // moves to the front, no duplicate
    EXPECT_EQ(window.recentFiles(), (QStringList{files[0], files[1]}));

    for (const QString& f : files) ASSERT_TRUE(window.openFile(f));
    const QStringList recent = window.recentFiles();
    ASSERT_EQ(recent.size(), RecentFiles::kMax);
    EXPECT_EQ(recent.front(), files[9]);
    EXPECT_EQ(recent.back(), files[2]);

    ASSERT_TRUE(QFile::remove(files[5]));  // missing files are pruned, also in the settings
    const QStringList pruned = window.recentFiles();
    EXPECT_EQ(pruned.size(), RecentFiles::kMax - 1);
    EXPECT_FALSE(pruned.contains(files[5]));
    QSettings stored(dir.filePath(QStringLiteral("settings.ini")), QSettings::IniFormat);
    EXPECT_EQ(stored.value(RecentFiles::kKey).toStringList(), pruned);

    // A file that fails to open is not added.
    const QString bad = dir.filePath(QStringLiteral("bad.json"));
    writeFile(bad, "{ not json");
    EXPECT_FALSE(window.openFile(bad));
    EXPECT_FALSE(window.recentFiles().contains(bad));
    // Saving adds the file.
    const QString saved = dir.filePath(QStringLiteral("saved.json"));
    ASSERT_TRUE(window.saveFile(saved));
    EXPECT_EQ(window.recentFiles().front(), saved);
}

TEST_F(SessionFixture, UnsavedChangesPromptCancelKeepsDiscardProceedsSaveSaves) {
    window.show();
    QStringList asked;
    UnsavedChoice answer = UnsavedChoice::Cancel;
    window.setUnsavedChangesDecider([&](const QString& action) {
        asked.push_back(action);
        return answer;
    });

    // Clean: no question.
    EXPECT_TRUE(window.requestPreset(QStringLiteral("meissner")));
    EXPECT_TRUE(asked.isEmpty());
    ASSERT_TRUE(window.loadPreset(QStringLiteral("liu-parker-sec5")));

    ASSERT_TRUE(window.sceneEditor()->editField(QStringLiteral("friction.mu"), 0.2));
    ASSERT_TRUE(window.isModified());
    EXPECT_TRUE(window.windowTitle().contains(QStringLiteral("*")));

    // Cancel: the window stays open, the preset is not loaded, the edit stays.
    EXPECT_FALSE(window.close());
    EXPECT_TRUE(window.isVisible());
    EXPECT_FALSE(window.requestPreset(QStringLiteral("mathieu")));
    EXPECT_EQ(window.scene().friction.mu, 0.2);
    const QString other = saveCopy(QStringLiteral("other.json"));
    EXPECT_FALSE(window.requestOpenFile(other));
    EXPECT_EQ(window.scene().friction.mu, 0.2);
    ASSERT_EQ(asked.size(), 3);
    EXPECT_TRUE(asked[0].contains(QStringLiteral("clos")));

    // Save: with a file, the scene is saved and the action goes on.
    const QString file = dir.filePath(QStringLiteral("edited.json"));
    ASSERT_TRUE(window.saveFile(file));
    ASSERT_TRUE(window.sceneEditor()->editField(QStringLiteral("friction.mu"), 0.3));
    answer = UnsavedChoice::Save;
    EXPECT_TRUE(window.requestOpenFile(other));
    EXPECT_EQ(loadScene(file.toStdString()).friction.mu, 0.3);
    EXPECT_EQ(window.scene(), original);

    // Discard: closes.
    ASSERT_TRUE(window.sceneEditor()->editField(QStringLiteral("friction.mu"), 0.4));
    answer = UnsavedChoice::Discard;
    EXPECT_TRUE(window.close());
    EXPECT_FALSE(window.isVisible());
    EXPECT_EQ(loadScene(file.toStdString()).friction.mu, 0.3);  // not saved
}

TEST_F(SessionFixture, FailedSaveLeavesTheOldFileByteIdentical) {
    const QString folder = dir.filePath(QStringLiteral("folder"));
    ASSERT_TRUE(QDir().mkpath(folder));
    const QString file = folder + QStringLiteral("/scene.json");
    ASSERT_TRUE(window.saveFile(file));
    const QByteArray before = readAll(file);
    ASSERT_FALSE(before.isEmpty());
    ASSERT_TRUE(window.sceneEditor()->editField(QStringLiteral("damping.zeta"), 0.05));

    if (::geteuid() != 0) {
        // A read-only folder: no temporary file can be created next to the target.
        ASSERT_TRUE(QFile::setPermissions(folder, QFile::ReadOwner | QFile::ExeOwner |
                                                      QFile::ReadGroup | QFile::ExeGroup |
                                                      QFile::ReadOther | QFile::ExeOther));
        EXPECT_FALSE(window.saveFile(file));
        QFile::setPermissions(folder, QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
    } else {
        // Root ignores 0555. The write itself fails instead: a file size limit below the
        // scene's size makes write(2) fail with EFBIG (SIGXFSZ ignored), a genuine I/O failure
        // in the middle of the save.
        std::signal(SIGXFSZ, SIG_IGN);
        rlimit old{};
        ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old), 0);
        rlimit small = old;
        small.rlim_cur = 64;
        ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
        const bool saved = window.saveFile(file);
        ::setrlimit(RLIMIT_FSIZE, &old);
        std::signal(SIGXFSZ, SIG_DFL);
        EXPECT_FALSE(saved);
    }
    EXPECT_EQ(readAll(file), before);
    EXPECT_TRUE(window.lastError().contains(file)) << window.lastError().toStdString();
    EXPECT_TRUE(window.isModified());  // the edit is still unsaved
    EXPECT_EQ(QDir(folder).entryList(QDir::Files), QStringList{QStringLiteral("scene.json")});  // no temporary left

    // Also as root: a path whose parent is a regular file cannot be saved, with a clear message.
    const QString underFile = file + QStringLiteral("/child.json");
    EXPECT_FALSE(window.saveFile(underFile));
    EXPECT_TRUE(window.lastError().contains(underFile)) << window.lastError().toStdString();
    EXPECT_EQ(readAll(file), before);
}

TEST_F(SessionFixture, AutosaveIsWrittenAfterAnEditAndRemovedWhenSavedOrClosed) {
    window.setAutosaveInterval(10);
    const QString autosave = window.autosaveFile();
    EXPECT_TRUE(autosave.startsWith(autosaveDir()));
    EXPECT_FALSE(QFile::exists(autosave));  // nothing modified
    ASSERT_TRUE(window.sceneEditor()->editField(QStringLiteral("friction.beta"), 0.2));
    ASSERT_TRUE(QTest::qWaitFor([&] { return QFile::exists(autosave); }, 5000));
    EXPECT_EQ(loadScene(autosave.toStdString()), window.scene());

    // A later edit updates it.
    ASSERT_TRUE(window.sceneEditor()->editField(QStringLiteral("friction.beta"), 0.25));
    EXPECT_TRUE(QTest::qWaitFor(
        [&] {
            try {
                return loadScene(autosave.toStdString()).friction.beta == 0.25;
            } catch (const std::exception&) {
                return false;
            }
        },
        5000));

    ASSERT_TRUE(window.saveFile(dir.filePath(QStringLiteral("saved.json"))));
    EXPECT_FALSE(QFile::exists(autosave));

    ASSERT_TRUE(window.sceneEditor()->editField(QStringLiteral("friction.beta"), 0.3));
    ASSERT_TRUE(window.autosaveNow());
    EXPECT_TRUE(QFile::exists(autosave));
    window.setUnsavedChangesDecider([](const QString&) { return UnsavedChoice::Discard; });
    EXPECT_TRUE(window.close());  // clean exit
    EXPECT_FALSE(QFile::exists(autosave));
}

TEST_F(SessionFixture, CrashedSessionIsOfferedForRecoveryAndRestored) {
    const QString source = dir.filePath(QStringLiteral("pair.json"));
    ASSERT_TRUE(window.saveFile(source));
    Scene edited;
    QString autosave;
    {
        auto crashed = std::make_unique<MainWindow>();
        configure(*crashed);
        ASSERT_TRUE(crashed->openFile(source));
        ASSERT_TRUE(crashed->sceneEditor()->editField(QStringLiteral("mesh.epsilon"), 0.123));
        ASSERT_TRUE(crashed->sceneEditor()->editField(QStringLiteral("pinion.teeth"), 40));
        edited = crashed->scene();
        ASSERT_TRUE(crashed->autosaveNow());
        autosave = crashed->autosaveFile();
        crashed->simulateCrashForTesting();
    }  // gone without a clean exit
    ASSERT_TRUE(QFile::exists(autosave));

    // The live window's own autosave is never offered; the crashed one is.
    ASSERT_TRUE(window.sceneEditor()->editField(QStringLiteral("friction.mu"), 0.01));
    ASSERT_TRUE(window.autosaveNow());
    const auto orphans = AutosaveSlot::orphans(autosaveDir());
    ASSERT_EQ(orphans.size(), 1);
    EXPECT_EQ(orphans.front().scenePath, autosave);
    window.setUnsavedChangesDecider([](const QString&) { return UnsavedChoice::Discard; });
    window.close();

    MainWindow next;
    configure(next);
    ASSERT_TRUE(next.loadPreset(QStringLiteral("liu-parker-sec5")));
    QStringList offered;
    next.setRecoveryDecider([&](const QString& file, const QString& from) {
        offered.push_back(file);
        EXPECT_EQ(from, source);
        return true;
    });
    EXPECT_TRUE(next.offerRecovery());
    EXPECT_EQ(offered, QStringList{autosave});
    EXPECT_EQ(next.scene(), edited);
    EXPECT_EQ(next.currentFile(), source);
    EXPECT_TRUE(next.isModified());  // recovered changes are not saved yet
    EXPECT_FALSE(QFile::exists(autosave));
    EXPECT_TRUE(QFile::exists(next.autosaveFile()));  // now this session's autosave
    EXPECT_FALSE(next.offerRecovery());               // offered once

    // Declined: the autosave is discarded, the scene stays.
    {
        auto crashed = std::make_unique<MainWindow>();
        configure(*crashed);
        ASSERT_TRUE(crashed->sceneEditor()->editField(QStringLiteral("mesh.epsilon"), 0.2));
        ASSERT_TRUE(crashed->autosaveNow());
        autosave = crashed->autosaveFile();
        crashed->simulateCrashForTesting();
    }
    const Scene before = next.scene();
    next.setRecoveryDecider([](const QString&, const QString&) { return false; });
    EXPECT_FALSE(next.offerRecovery());
    EXPECT_EQ(next.scene(), before);
    EXPECT_FALSE(QFile::exists(autosave));
    next.setUnsavedChangesDecider([](const QString&) { return UnsavedChoice::Discard; });
}

TEST_F(SessionFixture, EveryPresetLoadsFromTheMenuAndGetsItsChart) {
    QSignalSpy finished(&window, &MainWindow::chartFinished);
    for (const auto& name : presetNames()) {
        SCOPED_TRACE(name);
        ASSERT_TRUE(window.requestPreset(QString::fromStdString(name)));
        EXPECT_EQ(window.scene(), presetScene(name));
        EXPECT_FALSE(window.isModified());
        EXPECT_TRUE(window.currentFile().isEmpty());
        EXPECT_TRUE(window.windowTitle().startsWith(QString::fromStdString(name)));
        ASSERT_TRUE(QTest::qWaitFor([&] { return window.isChartCurrent(); }, 20000));
        EXPECT_EQ(window.stabilityTab()->chart().computedCells, 8 * 4);
    }
}

}  // namespace
}  // namespace strutt::ui::test
