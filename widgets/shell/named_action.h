// A menu action with an object name (tests and saved shortcuts find it by it) and a shortcut,
// created by the feature it belongs to.
#pragma once

#include <QAction>
#include <QKeySequence>
#include <QObject>
#include <QString>

namespace sb {

template <typename Fn>
QAction* namedAction(QObject* owner, const QString& text, const char* name, Fn triggered,
                     const QKeySequence& keys = {}) {
    auto* action = new QAction(text, owner);
    action->setObjectName(QString::fromLatin1(name));
    action->setShortcut(keys);
    QObject::connect(action, &QAction::triggered, owner, triggered);
    return action;
}

}  // namespace sb
