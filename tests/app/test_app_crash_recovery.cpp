// Crash recovery with the real executable: `seamster` opens a copy of the skirt, applies scripted edits
// (--apply-edits), writes its recovery copy, and is killed with SIGKILL. The next session finds the
// orphaned copy, restores it, and the document equals the edited one; undo goes back to the file on disk.
#include <QDir>
#include <QFile>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include "document_session.h"
#include "edit_script.h"
#include "recovery_store.h"
#include "seamster/io/pattern_json.h"

using namespace seamster;
using namespace seamster::app;

namespace {

const char* const kScript =
    "# a designer's few minutes on the skirt\n"
    "move-point 0 2 1 100 640\n"   // raise the front waist curve
    "add-dart 0 2 0.5 20 90\n"     // a waist dart in the front
    "insert-point 1 0 0.5\n"       // a point in the middle of the back hem
    "move-point 1 1 0 0 -30\n"     // and pull it down
    "flip-seam 0\n";

}  // namespace

class CrashRecoveryTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void killedSessionIsRestoredAtTheNextStart() {
    QTemporaryDir dir;
    const QString pattern = dir.filePath("skirt.json");
    QVERIFY(QFile::copy(SEAMSTER_PATTERNS "/skirt_two_panel.json", pattern));
    QFile::setPermissions(pattern, QFile::ReadOwner | QFile::WriteOwner);
    const QByteArray onDisk = [&] {
      QFile f(pattern);
      f.open(QIODevice::ReadOnly);
      return f.readAll();
    }();
    const QString script = dir.filePath("edits.txt");
    {
      QFile f(script);
      QVERIFY(f.open(QIODevice::WriteOnly));
      f.write(kScript);
    }
    // What the document should be after the edits, computed here without the app.
    PatternDocument expected = *loadPattern(pattern.toStdString()).document;
    const PatternDocument original = expected;
    for (const Edit& e : parseEditScript(kScript).edits) expected = seamster::apply(expected, e);

    const QString recoveryDir = dir.filePath("recovery");
    QProcess app;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("XDG_CONFIG_HOME", dir.filePath("config"));
    env.insert("XDG_DATA_HOME", dir.filePath("data"));
    app.setProcessEnvironment(env);
    app.setProcessChannelMode(QProcess::ForwardedChannels);
    app.start(SEAMSTER_APP_EXE, {pattern, "--recovery-dir", recoveryDir, "--apply-edits", script});
    QVERIFY2(app.waitForStarted(10000), qPrintable(app.errorString()));

    // Wait for the recovery copy to hold the edited document, then kill the process without warning.
    const QString copy = recoveryDir + QString("/session-%1.json").arg(app.processId());
    bool written = false;
    for (int waited = 0; waited < 60000 && !written; waited += 100) {
      QTest::qWait(100);
      const PatternLoad load = loadPattern(copy.toStdString());
      written = load.document && *load.document == expected;
    }
    QVERIFY2(written, "the recovery copy never held the edited document");
    app.kill();  // SIGKILL
    QVERIFY(app.waitForFinished(10000));
    QCOMPARE(app.exitStatus(), QProcess::CrashExit);

    // The file on disk is untouched; the next session finds the orphan and restores it.
    QFile f(pattern);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QCOMPARE(f.readAll(), onDisk);
    RecoveryStore next(recoveryDir);
    const auto orphans = next.orphans();
    QCOMPARE(orphans.size(), std::size_t(1));
    QCOMPARE(orphans.front().sourcePath, QFileInfo(pattern).absoluteFilePath());
    Diagnostics problems;
    const auto recovered = RecoveryStore::read(orphans.front(), problems);
    QVERIFY(recovered.has_value());
    DocumentSession session(next);
    session.restore(*recovered, orphans.front().sourcePath);
    RecoveryStore::remove(orphans.front());
    QVERIFY(session.document() == expected);
    QVERIFY(session.isModified());
    QCOMPARE(session.filePath(), QFileInfo(pattern).absoluteFilePath());
    session.undoStack().undo();
    QVERIFY(session.document() == original);
    QVERIFY(!session.isModified());
    session.undoStack().redo();
    QVERIFY(session.save().isEmpty());
    QVERIFY(*loadPattern(pattern.toStdString()).document == expected);
  }
};

QTEST_MAIN(CrashRecoveryTest)
#include "test_app_crash_recovery.moc"
