// skillbench GUI entry point: creates the application, loads translations, shows the window.
#include <QApplication>

#include "widgets/shell/app_settings.h"
#include "widgets/shell/main_window.h"

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    sb::configureApplication();
    sb::installTranslations(app);
    sb::MainWindow window;
    window.show();
    return QApplication::exec();
}
