#include "log_dock.h"

#include <QTime>

namespace seamster::app {

LogDock::LogDock(QWidget* parent) : QDockWidget(tr("Log"), parent), log_(new QPlainTextEdit(this)) {
  setObjectName("log");
  log_->setReadOnly(true);
  log_->setMaximumBlockCount(2000);
  setWidget(log_);
}

void LogDock::append(const QString& message, bool isError) {
  const QString stamp = QTime::currentTime().toString("HH:mm:ss");
  log_->appendPlainText(stamp + (isError ? "  error: " : "  ") + message);
}

}  // namespace seamster::app
