// The Log dock's contents: time-stamped messages from imports and project operations.
#pragma once

#include <QPlainTextEdit>

namespace sb {

class LogView : public QPlainTextEdit {
    Q_OBJECT

public:
    enum class Level { Info, Warning, Error };

    explicit LogView(QWidget* parent = nullptr);

    void addMessage(Level level, const QString& text);
    int messageCount() const { return count_; }

private:
    int count_ = 0;
};

}  // namespace sb
