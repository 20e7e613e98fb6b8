// seamster: the desktop pattern editor. Usage: seamster [FILE.json] [--recovery-dir DIR] [--apply-edits SCRIPT]
#include <QApplication>
#include <QCommandLineParser>
#include <QFile>
#include <QMessageBox>
#include <QSettings>

#include "document_session.h"
#include "edit_script.h"
#include "log_dock.h"
#include "main_window.h"
#include "recovery_store.h"

using namespace seamster;
using namespace seamster::app;

namespace {

// After a crash, offers the newest orphaned recovery copy; returns true when it was restored.
bool offerRecovery(RecoveryStore& store, DocumentSession& session, MainWindow& window) {
  const std::vector<RecoveryFile> orphans = store.orphans();
  if (orphans.empty()) return false;
  const RecoveryFile& newest = orphans.front();
  const QString what = newest.sourcePath.isEmpty() ? QObject::tr("an untitled pattern") : newest.sourcePath;
  const auto answer = QMessageBox::question(
      &window, QObject::tr("Restore unsaved work?"),
      QObject::tr("Seamster was not closed properly. Unsaved changes to %1 from %2 were kept. Restore them?")
          .arg(what, newest.written.toString()));
  bool restored = false;
  if (answer == QMessageBox::Yes) {
    Diagnostics problems;
    if (auto doc = RecoveryStore::read(newest, problems)) {
      session.restore(*doc, newest.sourcePath);
      restored = true;
    } else {
      window.logDock().append(QObject::tr("The recovery copy could not be read: %1")
                                  .arg(QString::fromStdString(problems.items().empty() ? "" : problems.items().front().message)),
                              true);
    }
  }
  for (const RecoveryFile& f : orphans) RecoveryStore::remove(f);
  return restored;
}

}  // namespace

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setOrganizationName("Seamster");
  QApplication::setApplicationName("seamster");
  QApplication::setApplicationVersion(SEAMSTER_VERSION);

  QCommandLineParser parser;
  parser.setApplicationDescription("Seamster garment pattern editor");
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addPositionalArgument("file", "Pattern file (.json) to open");
  const QCommandLineOption recoveryDir("recovery-dir", "Folder for crash-recovery copies", "dir");
  const QCommandLineOption script("apply-edits", "Apply the edits listed in a script file after opening", "script");
  parser.addOption(recoveryDir);
  parser.addOption(script);
  parser.process(app);

  RecoveryStore recovery(parser.value(recoveryDir));
  DocumentSession session(recovery);
  MainWindow window(session);

  QSettings settings;
  const bool restored = offerRecovery(recovery, session, window);
  if (!restored) {
    if (!parser.positionalArguments().isEmpty())
      window.openFile(parser.positionalArguments().front());
    else if (!settings.value("firstStartDone").toBool())
      window.openFile(MainWindow::defaultExamplePath());
  }
  settings.setValue("firstStartDone", true);

  if (parser.isSet(script)) {
    QFile file(parser.value(script));
    if (!file.open(QIODevice::ReadOnly)) {
      window.logDock().append(QObject::tr("Cannot read the edit script %1").arg(file.fileName()), true);
    } else {
      const EditScript edits = parseEditScript(file.readAll().toStdString());
      if (!edits.error.empty()) window.logDock().append(QString::fromStdString(edits.error), true);
      for (const Edit& edit : edits.edits) session.applyEdit(edit);
      session.autosave();  // a scripted batch is a heavy edit
    }
  }

  window.show();
  window.view().zoomToFit();
  return QApplication::exec();
}
