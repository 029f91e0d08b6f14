// `foreign-demos`: writes the second generator's demonstrations (tests/support/foreign_demos.h)
// to a folder, for evaluating discovery and labeling on data not in the kitchen's own style.
#include <cstdlib>
#include <iostream>
#include <string>

#include "tests/support/foreign_demos.h"

int main(int argc, char** argv) {
    std::string style = "lab", out;
    int perSkill = 4;
    unsigned long seed = 1;
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string flag = argv[i], value = argv[i + 1];
        if (flag == "--style")
            style = value;
        else if (flag == "--per-skill")
            perSkill = std::atoi(value.c_str());
        else if (flag == "--seed")
            seed = std::strtoul(value.c_str(), nullptr, 10);
        else if (flag == "--out")
            out = value;
        else
            out.clear(), i = argc;
    }
    if (out.empty() || perSkill < 1 || (style != "lab" && style != "baxter")) {
        std::cerr << "usage: foreign-demos --out DIR [--style lab|baxter] [--per-skill N] "
                     "[--seed S]\n"
                     "Baxter-style logs need --frame "
                  << sb::test::baxterFrameArgument() << " on import.\n";
        return 2;
    }
    sb::test::writeForeignDemos(
        out, style == "baxter" ? sb::test::ForeignStyle::Baxter : sb::test::ForeignStyle::Lab,
        perSkill, seed);
    std::cout << "wrote " << 10 * perSkill << " " << style << "-style demonstrations and "
              << "labels.json to " << out << '\n';
    return 0;
}
