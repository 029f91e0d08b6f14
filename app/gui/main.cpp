// skillbench GUI entry point: creates the application, loads translations, shows the window.
#include <QApplication>
#include <csignal>

#include "widgets/shell/app_settings.h"
#include "widgets/shell/main_window.h"

int main(int argc, char** argv) {
    // Past a file size limit a save fails with a message (EFBIG) and the window keeps the work;
    // by default the signal would end the program with the changes unsaved.
    std::signal(SIGXFSZ, SIG_IGN);
    QApplication app(argc, argv);
    sb::configureApplication();
    sb::installTranslations(app);
    sb::MainWindow window;
    window.show();
    return QApplication::exec();
}
