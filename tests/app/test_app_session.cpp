// The document session without the window: atomic saves that survive a failure at the last step,
// invalid files that change nothing, recovery copies found after a crash, drags merged into one undo
// step, the edit-script format and the snapping rules.
#include <QDir>
#include <QFile>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include "document_session.h"
#include "edit_script.h"
#include "recovery_store.h"
#include "seamster/io/pattern_json.h"
#include "snapping.h"

using namespace seamster;
using namespace seamster::app;

namespace {

QByteArray readBytes(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

QString copyExample(const QTemporaryDir& dir, const QString& name = "skirt_two_panel.json") {
  const QString to = dir.filePath(name);
  QFile::copy(QStringLiteral(SEAMSTER_PATTERNS "/") + name, to);
  QFile::setPermissions(to, QFile::ReadOwner | QFile::WriteOwner);
  return to;
}

}  // namespace

class SessionTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void saveThatFailsAtTheRenameLeavesTheOldFileIntact() {
    QTemporaryDir dir;
    const QString path = copyExample(dir);
    const QByteArray original = readBytes(path);
    RecoveryStore recovery(dir.filePath("recovery"));
    DocumentSession session(recovery);
    QVERIFY(!session.open(path).hasErrors());
    QVERIFY(session.applyEdit(MovePanel{0, Vec2(10, 0)}));

    AtomicWriteOptions failing;
    failing.rename = [](const std::filesystem::path&, const std::filesystem::path&) {
      errno = EIO;
      return -1;
    };
    QVERIFY(!session.save(failing).isEmpty());
    QCOMPARE(readBytes(path), original);
    QVERIFY(session.isModified());
    // No temporary file is left behind.
    QCOMPARE(QDir(dir.path()).entryList({".*.tmp-*"}, QDir::Files | QDir::Hidden).size(), 0);

    // A save that succeeds replaces the file and keeps the previous one as .bak.
    QVERIFY(session.save().isEmpty());
    QVERIFY(!session.isModified());
    QCOMPARE(readBytes(path + ".bak"), original);
    const PatternLoad reread = loadPattern(path.toStdString());
    QVERIFY(reread.document.has_value());
    QVERIFY(*reread.document == session.document());
  }

  void openingAnInvalidOrNewerFileChangesNothing() {
    QTemporaryDir dir;
    const QString good = copyExample(dir);
    RecoveryStore recovery(dir.filePath("recovery"));
    DocumentSession session(recovery);
    QVERIFY(!session.open(good).hasErrors());
    const PatternDocument before = session.document();

    QByteArray newer = readBytes(good);
    newer.replace("\"version\": 1", "\"version\": 99");
    QByteArray broken = readBytes(good);
    broken.replace("\"controls\"", "\"kontrols\"");
    for (const QByteArray& bytes : {newer, broken}) {
      const QString bad = dir.filePath("bad.json");
      QFile f(bad);
      QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
      f.write(bytes);
      f.close();
      const Diagnostics d = session.open(bad);
      QVERIFY(d.hasErrors());
      QVERIFY(!d.items().front().location.empty());  // the validator says where
      QVERIFY(session.document() == before);
      QCOMPARE(session.filePath(), QFileInfo(good).absoluteFilePath());
      QCOMPARE(readBytes(bad), bytes);
    }
  }

  void aDragIsOneUndoStep() {
    QTemporaryDir dir;
    RecoveryStore recovery(dir.filePath("recovery"));
    DocumentSession session(recovery);
    QVERIFY(!session.open(copyExample(dir)).hasErrors());
    const PatternDocument start = session.document();
    const int gesture = session.beginGesture();
    for (int step = 1; step <= 5; ++step) QVERIFY(session.applyEdit(MoveControlPoint{0, 2, 1, Vec2(100, 606 + step)}, gesture));
    QCOMPARE(session.undoStack().count(), 1);
    const PatternDocument end = session.document();
    QCOMPARE(end.panels[0].outline[2].controls[1], Vec2(100, 611));
    session.undoStack().undo();
    QVERIFY(session.document() == start);
    QVERIFY(!session.isModified());
    session.undoStack().redo();
    QVERIFY(session.document() == end);
    // A refused edit adds no step and leaves the document as it was.
    QVERIFY(!session.applyEdit(SetSegmentDegree{0, 2, 9}));
    QCOMPARE(session.undoStack().count(), 1);
    QVERIFY(session.document() == end);
  }

  void recoveryCopiesOfDeadSessionsAreOrphans() {
    QTemporaryDir dir;
    const QString folder = dir.filePath("recovery");
    RecoveryStore mine(folder);
    PatternDocument doc = *loadPattern(std::string(SEAMSTER_PATTERNS) + "/rectangle_pair.json").document;
    QVERIFY(mine.write(doc, "/somewhere/rectangle_pair.json").isEmpty());
    // Our own copy is not an orphan: this session is alive.
    QVERIFY(mine.orphans().empty());
    // A copy left by a session whose process is gone (no lock held) is.
    QVERIFY(QFile::copy(folder + QString("/session-%1.json").arg(QCoreApplication::applicationPid()),
                        folder + "/session-999999.json"));
    QFile source(folder + "/session-999999.source");
    QVERIFY(source.open(QIODevice::WriteOnly));
    source.write("/somewhere/rectangle_pair.json");
    source.close();
    const auto orphans = mine.orphans();
    QCOMPARE(orphans.size(), std::size_t(1));
    QCOMPARE(orphans.front().sourcePath, QString("/somewhere/rectangle_pair.json"));
    Diagnostics problems;
    const auto restored = RecoveryStore::read(orphans.front(), problems);
    QVERIFY(restored.has_value());
    QVERIFY(*restored == doc);
    RecoveryStore::remove(orphans.front());
    QVERIFY(mine.orphans().empty());
    // Discarding removes our copy.
    mine.discard();
    QCOMPARE(QDir(folder).entryList({"*.json"}, QDir::Files).size(), 0);
  }

  void editScriptsParseOrSayWhichLineIsWrong() {
    const EditScript ok = parseEditScript("# comment\nmove-panel 0 10 -5\n\nset-degree 1 2 3  # trailing\n");
    QVERIFY(ok.error.empty());
    QCOMPARE(ok.edits.size(), std::size_t(2));
    QVERIFY(std::holds_alternative<MovePanel>(ok.edits[0]));
    QCOMPARE(std::get<SetSegmentDegree>(ok.edits[1]).degree, 3);
    QCOMPARE(QString::fromStdString(parseEditScript("move-panel 0 1\n").error),
             QString("line 1: 'move-panel' takes 3 numbers, not 2"));
    QCOMPARE(QString::fromStdString(parseEditScript("\nfold 1 2\n").error), QString("line 2: unknown edit 'fold'"));
    QVERIFY(parseEditScript("flip-seam x\n").edits.empty());
  }

  void snappingPrefersPointsToTheGrid() {
    SnapSettings s;
    s.tolerance_mm = 4.0;
    const std::vector<Vec2> targets{Vec2(12.5, 7.5)};
    QCOMPARE(snapPoint(Vec2(14, 9), targets, s).point, Vec2(12.5, 7.5));
    QCOMPARE(snapPoint(Vec2(24, 36), targets, s).point, Vec2(20, 40));
    s.toGrid = false;
    QCOMPARE(snapPoint(Vec2(24, 36), targets, s).kind, SnapKind::None);
  }
};

QTEST_MAIN(SessionTest)
#include "test_app_session.moc"
