// The subcommand table: to add one, write cmd_<name>.cpp with its run function, declare it
// here, and add one line to the table.
#include "app/cli/commands.h"

namespace sb::cli {

int runImport(const std::vector<std::string>& args);
int runInfo(const std::vector<std::string>& args);
int runTrain(const std::vector<std::string>& args);
int runEncode(const std::vector<std::string>& args);
int runDecode(const std::vector<std::string>& args);
int runGenerate(const std::vector<std::string>& args);
int runSimulate(const std::vector<std::string>& args);
int runAuthor(const std::vector<std::string>& args);
int runDiscover(const std::vector<std::string>& args);
int runRobot(const std::vector<std::string>& args);
int runReplay(const std::vector<std::string>& args);
int runRenderGrid(const std::vector<std::string>& args);
int runLabel(const std::vector<std::string>& args);
int runPlan(const std::vector<std::string>& args);
int runRun(const std::vector<std::string>& args);
int runEval(const std::vector<std::string>& args);

const std::vector<Command>& commands() {
    static const std::vector<Command> table = {
        {"import", "read demonstrations and save them as a project", runImport},
        {"info", "print one line per demonstration of a dataset or project", runInfo},
        {"train", "train a VQ-CNMP model on a dataset and save it", runTrain},
        {"encode", "print the skill code a model gives each demonstration", runEncode},
        {"decode", "print the trajectory of one skill code as CSV", runDecode},
        {"generate", "write scripted kitchen demonstrations and their labels", runGenerate},
        {"simulate", "execute trajectories in the kitchen and print the trace", runSimulate},
        {"author", "turn keyframes into a demonstration and its variations", runAuthor},
        {"discover", "find the skills in unlabeled demonstrations, retrain on them", runDiscover},
        {"robot", "print a URDF robot's links, joints, mesh errors, FK and IK", runRobot},
        {"replay", "solve IK for a skill's decoded mean and print the joints", runReplay},
        {"render-grid", "write the snapshot grid and environment frame of a skill", runRenderGrid},
        {"label", "propose a label for every skill, offline or with a VLM", runLabel},
        {"plan", "print the plan of steps that reaches a goal in the kitchen", runPlan},
        {"run", "plan a goal and execute it with the labeled skills in the kitchen", runRun},
        {"eval", "evaluate planning: `eval tasks` (task suite), `eval low-level`", runEval},
    };
    return table;
}

const Command* findCommand(const std::string& name) {
    for (const Command& c : commands()) {
        if (name == c.name) return &c;
    }
    return nullptr;
}

}  // namespace sb::cli
