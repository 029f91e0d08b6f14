<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en_US">
<context>
    <name>sb::DemonstrationsPanel</name>
    <message numerus="yes">
        <source>%n demo(s)</source>
        <translation>
            <numerusform>%n demo</numerusform>
            <numerusform>%n demos</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>sb::MainWindow</name>
    <message numerus="yes">
        <source>Imported %n demonstration(s)</source>
        <translation>
            <numerusform>Imported %n demonstration</numerusform>
            <numerusform>Imported %n demonstrations</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n channel(s)</source>
        <translation>
            <numerusform>%n channel</numerusform>
            <numerusform>%n channels</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n demonstration(s) loaded from %1.</source>
        <translation>
            <numerusform>%n demonstration loaded from %1.</numerusform>
            <numerusform>%n demonstrations loaded from %1.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>sb::ProblemsDialog</name>
    <message numerus="yes">
        <source>%n error(s)</source>
        <translation>
            <numerusform>%n error</numerusform>
            <numerusform>%n errors</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n warning(s)</source>
        <translation>
            <numerusform>%n warning</numerusform>
            <numerusform>%n warnings</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n demonstration(s) loaded</source>
        <translation>
            <numerusform>%n demonstration loaded</numerusform>
            <numerusform>%n demonstrations loaded</numerusform>
        </translation>
    </message>
</context>
</TS>
