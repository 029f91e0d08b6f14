<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en_US">
<context>
    <name>sb::AuthoringController</name>
    <message numerus="yes">
        <source>The demonstration being authored (%n key(s)) is not saved. Discard it?</source>
        <translation>
            <numerusform>The demonstration being authored (%n key) is not saved. Discard it?</numerusform>
            <numerusform>The demonstration being authored (%n keys) is not saved. Discard it?</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Making %n variation(s) …</source>
        <translation>
            <numerusform>Making %n variation …</numerusform>
            <numerusform>Making %n variations …</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n key(s) from %1; Preview plays them, Make variations varies them.</source>
        <translation>
            <numerusform>%n key from %1; Preview plays it, Make variations varies it.</numerusform>
            <numerusform>%n keys from %1; Preview plays them, Make variations varies them.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>sb::DataController</name>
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
</context>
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
    <name>sb::LabelingController</name>
    <message numerus="yes">
        <source>Labeling %n skill(s) with %1 …</source>
        <translation>
            <numerusform>Labeling %n skill with %1 …</numerusform>
            <numerusform>Labeling %n skills with %1 …</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Labeling failed after %n proposal(s): %1</source>
        <translation>
            <numerusform>Labeling failed after %n proposal: %1</numerusform>
            <numerusform>Labeling failed after %n proposals: %1</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>accept %n proposal(s) at or above %1</source>
        <translation>
            <numerusform>accept %n proposal at or above %1</numerusform>
            <numerusform>accept %n proposals at or above %1</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n proposal(s) made.</source>
        <translation>
            <numerusform>%n proposal made.</numerusform>
            <numerusform>%n proposals made.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n proposal(s) waiting: accept or reject them.</source>
        <translation>
            <numerusform>%n proposal waiting: accept or reject it.</numerusform>
            <numerusform>%n proposals waiting: accept or reject them.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>sb::PlanPanel</name>
    <message numerus="yes">
        <source>%n step(s) planned; the plan also changes what the goal did not ask for: %1. Press Run to execute them.</source>
        <translation>
            <numerusform>%n step planned; the plan also changes what the goal did not ask for: %1. Press Run to execute it.</numerusform>
            <numerusform>%n steps planned; the plan also changes what the goal did not ask for: %1. Press Run to execute them.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n step(s) planned, with no side effects. Press Run to execute them.</source>
        <translation>
            <numerusform>%n step planned, with no side effects. Press Run to execute it.</numerusform>
            <numerusform>%n steps planned, with no side effects. Press Run to execute them.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n step(s), not run yet. Press Run to execute them.</source>
        <translation>
            <numerusform>%n step, not run yet. Press Run to execute it.</numerusform>
            <numerusform>%n steps, not run yet. Press Run to execute them.</numerusform>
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
<context>
    <name>sb::ProjectSession</name>
    <message numerus="yes">
        <source>%n skill(s)</source>
        <translation>
            <numerusform>%n skill</numerusform>
            <numerusform>%n skills</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n label(s)</source>
        <translation>
            <numerusform>%n label</numerusform>
            <numerusform>%n labels</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n proposal(s)</source>
        <translation>
            <numerusform>%n proposal</numerusform>
            <numerusform>%n proposals</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n plan(s)</source>
        <translation>
            <numerusform>%n plan</numerusform>
            <numerusform>%n plans</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>sb::RobotStatusStrip</name>
    <message numerus="yes">
        <source>%n link(s) with errors</source>
        <translation>
            <numerusform>%n link with errors</numerusform>
            <numerusform>%n links with errors</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n link(s) with warnings</source>
        <translation>
            <numerusform>%n link with warnings</numerusform>
            <numerusform>%n links with warnings</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>all %n link(s) loaded</source>
        <translation>
            <numerusform>the %n link loaded</numerusform>
            <numerusform>all %n links loaded</numerusform>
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
        <source>%n error(s)</source>
        <translation>
            <numerusform>%n error</numerusform>
            <numerusform>%n errors</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>sb::RobotViewController</name>
    <message numerus="yes">
        <source>Robot %1 loaded from %2 in %3 s; %n link error(s).</source>
        <translation>
            <numerusform>Robot %1 loaded from %2 in %3 s; %n link error.</numerusform>
            <numerusform>Robot %1 loaded from %2 in %3 s; %n link errors.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>sb::SkillsController</name>
    <message numerus="yes">
        <source>Dropped %n label(s) that no longer match a discovered skill.</source>
        <translation>
            <numerusform>Dropped %n label that no longer matches a discovered skill.</numerusform>
            <numerusform>Dropped %n labels that no longer match a discovered skill.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Exported %n label(s) to %1.</source>
        <translation>
            <numerusform>Exported %n label to %1.</numerusform>
            <numerusform>Exported %n labels to %1.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>sb::SkillsPanel</name>
    <message numerus="yes">
        <source>%n skill(s) from K = %1, seed %2 (%3 %4)</source>
        <translation>
            <numerusform>%n skill from K = %1, seed %2 (%3 %4)</numerusform>
            <numerusform>%n skills from K = %1, seed %2 (%3 %4)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n skill(s)</source>
        <translation>
            <numerusform>%n skill</numerusform>
            <numerusform>%n skills</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>sb::TrainingController</name>
    <message numerus="yes">
        <source>Dropped %n label proposal(s) of the previous skills.</source>
        <translation>
            <numerusform>Dropped %n label proposal of the previous skills.</numerusform>
            <numerusform>Dropped %n label proposals of the previous skills.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Loaded %n discovered skill(s) from %1.</source>
        <translation>
            <numerusform>Loaded %n discovered skill from %1.</numerusform>
            <numerusform>Loaded %n discovered skills from %1.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>sb::TrainingPanel</name>
    <message numerus="yes">
        <source>Press Start to discover the skills in the %n demonstration(s).</source>
        <translation>
            <numerusform>Press Start to discover the skills in the %n demonstration.</numerusform>
            <numerusform>Press Start to discover the skills in the %n demonstrations.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Discovering skills: %n run(s), results in %1.</source>
        <translation>
            <numerusform>Discovering skills: %n run, results in %1.</numerusform>
            <numerusform>Discovering skills: %n runs, results in %1.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Found %n skill(s); results in %1.</source>
        <translation>
            <numerusform>Found %n skill; results in %1.</numerusform>
            <numerusform>Found %n skills; results in %1.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>K = %1 is more than the %n demonstration(s): at most %n skill(s) can be found, and the other codes stay unused.</source>
        <translation>
            <numerusform>K = %1 is more than the %n demonstration: at most %n skill can be found, and the other codes stay unused.</numerusform>
            <numerusform>K = %1 is more than the %n demonstrations: at most %n skills can be found, and the other codes stay unused.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Saved discovery: %n skill(s) found with K = %1 over %2 runs; results in %3.</source>
        <translation>
            <numerusform>Saved discovery: %n skill found with K = %1 over %2 runs; results in %3.</numerusform>
            <numerusform>Saved discovery: %n skills found with K = %1 over %2 runs; results in %3.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Submitted %n run(s) as Slurm job %1; the tasks&apos; logs go to %2.</source>
        <translation>
            <numerusform>Submitted %n run as Slurm job %1; the task&apos;s log goes to %2.</numerusform>
            <numerusform>Submitted %n runs as Slurm job %1; the tasks&apos; logs go to %2.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Submitting %n run(s) to Slurm; the fold&apos;s files go to %1.</source>
        <translation>
            <numerusform>Submitting %n run to Slurm; the fold&apos;s files go to %1.</numerusform>
            <numerusform>Submitting %n runs to Slurm; the fold&apos;s files go to %1.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>sb::TrainingProgress</name>
    <message numerus="yes">
        <source>, %n resubmitted</source>
        <translation>
            <numerusform>, %n resubmitted</numerusform>
            <numerusform>, %n resubmitted</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>, %n failed</source>
        <translation>
            <numerusform>, %n failed</numerusform>
            <numerusform>, %n failed</numerusform>
        </translation>
    </message>
</context>
</TS>
