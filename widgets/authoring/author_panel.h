// The Author dock: the kitchen's set-up, the gripper's target moved by keys (or by the handles
// in the 3D view), the key list, Preview, Save as demonstration and variations. Only widgets and
// signals: the AuthoringController does the work.
#pragma once

#include <QString>
#include <QStringList>
#include <QWidget>

class QComboBox;
class QLabel;
class QPushButton;
class QSpinBox;
class QTableView;

namespace sb {

class KeyTableModel;

class AuthorPanel : public QWidget {
    Q_OBJECT

public:
    explicit AuthorPanel(QWidget* parent = nullptr);

    // The scene's objects and regions for the set-up lists, the skills for the label list.
    void setChoices(const QStringList& objects, const QStringList& regions,
                    const QStringList& skills);
    // The target read-out and whether the arm follows it (else why not, in red).
    void showTarget(const QString& pose, bool follows, const QString& why);
    void showResult(const QString& text, bool ok);
    void setLabel(const QString& label);  // empty: no label
    QString label() const;
    // While variations run: Cancel instead of the other actions, with progress.
    void setRunning(bool running, const QString& progress = {});

    KeyTableModel* keys() const { return keys_; }
    QTableView* keyTable() const { return table_; }
    QWidget* pad() const { return pad_; }
    QComboBox* objectChoice() const { return object_; }
    QComboBox* regionChoice() const { return region_; }
    QPushButton* placeButton() const { return place_; }
    QPushButton* previewButton() const { return preview_; }
    QPushButton* saveButton() const { return save_; }
    QPushButton* variationsButton() const { return variations_; }
    QSpinBox* variationCount() const { return count_; }
    QLabel* result() const { return result_; }
    QLabel* status() const { return status_; }

signals:
    void moveRequested(int axis, int sign, bool fine);  // along world x, y, z
    void turnRequested(int axis, int sign, bool fine);  // about the gripper's x, y, z
    void gripperToggled();
    void addKeyRequested();
    void deleteKeyRequested();
    void moveKeyRequested(int by);                // -1 up, +1 down
    void placeRequested(int object, int region);  // region -1: in the gripper
    void labelChanged(const QString& label);
    void newRequested();
    void fromDemoRequested();
    void previewRequested();
    void saveRequested();
    void variationsRequested(int count);
    void cancelRequested();

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    QWidget* createSetup();
    QWidget* createTarget();
    QWidget* createKeys();
    QWidget* createActions();
    bool handleKey(int key, Qt::KeyboardModifiers modifiers);

    QComboBox* object_ = nullptr;
    QComboBox* region_ = nullptr;
    QPushButton* place_ = nullptr;
    QComboBox* label_ = nullptr;
    QWidget* pad_ = nullptr;
    QLabel* pose_ = nullptr;
    QLabel* status_ = nullptr;
    KeyTableModel* keys_ = nullptr;
    QTableView* table_ = nullptr;
    QPushButton* preview_ = nullptr;
    QPushButton* save_ = nullptr;
    QSpinBox* count_ = nullptr;
    QPushButton* variations_ = nullptr;
    QPushButton* cancel_ = nullptr;
    QLabel* result_ = nullptr;
};

}  // namespace sb
