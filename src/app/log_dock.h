// The log dock: what the application did and what went wrong (saves, refused edits, validator
// messages with their locations), newest last, with the time.
#pragma once

#include <QDockWidget>
#include <QPlainTextEdit>

namespace seamster::app {

class LogDock : public QDockWidget {
  Q_OBJECT

 public:
  explicit LogDock(QWidget* parent = nullptr);

  QString text() const { return log_->toPlainText(); }

 public slots:
  void append(const QString& message, bool isError);

 private:
  QPlainTextEdit* log_;
};

}  // namespace seamster::app
