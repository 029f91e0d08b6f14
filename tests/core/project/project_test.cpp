// Tests of the project file: round trip, stored paths, backup, and every kind of bad file.
#include "core/project/project.h"

#include <gtest/gtest.h>

#include "core/util/diagnostic.h"
#include "tests/core/project/test_folder.h"

namespace sb {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::readText;
using test::TestFolder;
using test::writeText;

Project sampleProject(const fs::path& source) {
    Project p;
    p.datasetSource = source;
    p.importOptions.channels = {"p_x", "p_y", "gripper_position"};
    p.importOptions.demoColumn = "episode";
    p.importOptions.timeColumn = "Time";
    p.importOptions.resample = 200;
    p.models = json::array({{{"name", "fold-0"}, {"loss", -4.4}}});
    p.plans = json::array({"make stew"});
    return p;
}

// Loads a file expected to be rejected and returns the diagnostic.
Diagnostic rejection(const fs::path& file) {
    try {
        loadProject(file);
    } catch (const InputError& e) {
        return e.diagnostic();
    }
    ADD_FAILURE() << "expected " << file << " to be rejected";
    return {};
}

std::string validDocument() {
    return R"({"format": "skillbench-project", "version": 1, "dataset": {"source": "demos"}})";
}

TEST(Project, RoundTripStoresSourceRelative) {
    TestFolder dir;
    Project p = sampleProject(dir / "demos");
    p.groundTruth = dir / "labels.json";
    saveProject(p, dir / "p.sbproj");

    const json stored = json::parse(readText(dir / "p.sbproj"));
    EXPECT_EQ(stored["format"], "skillbench-project");
    EXPECT_EQ(stored["version"], kProjectVersion);
    EXPECT_EQ(stored["dataset"]["source"], "demos");
    EXPECT_EQ(stored["groundTruth"], "labels.json");

    const Project back = loadProject(dir / "p.sbproj");
    EXPECT_EQ(back.datasetSource, dir / "demos");
    EXPECT_TRUE(back.datasetSource.is_absolute());
    EXPECT_EQ(back.groundTruth, dir / "labels.json");
    EXPECT_EQ(back.importOptions.channels, p.importOptions.channels);
    EXPECT_EQ(back.importOptions.demoColumn, "episode");
    EXPECT_EQ(back.importOptions.timeColumn, "Time");
    EXPECT_EQ(back.importOptions.resample, 200);
    EXPECT_TRUE(back.importOptions.timeFile.empty());
    EXPECT_EQ(back.models, p.models);
    EXPECT_EQ(back.plans, p.plans);
    EXPECT_EQ(back.skills, json::array());
}

// the project remembers its discovery folder, relative to the file, and moves with it.
TEST(Project, DiscoveryFolderRoundTripsRelative) {
    TestFolder dir;
    fs::create_directories(dir / "work");
    Project p = sampleProject(dir / "work" / "demos");
    p.discoveryDir = dir / "work" / "p.discovery";
    saveProject(p, dir / "work" / "p.sbproj");
    EXPECT_EQ(json::parse(readText(dir / "work" / "p.sbproj"))["discovery"], "p.discovery");
    EXPECT_EQ(loadProject(dir / "work" / "p.sbproj").discoveryDir, dir / "work" / "p.discovery");

    fs::rename(dir / "work", dir / "moved");
    EXPECT_EQ(loadProject(dir / "moved" / "p.sbproj").discoveryDir, dir / "moved" / "p.discovery");

    // None is stored as null and read back as none; a number is named as the bad field.
    p.discoveryDir.clear();
    saveProject(p, dir / "q.sbproj");
    EXPECT_TRUE(json::parse(readText(dir / "q.sbproj"))["discovery"].is_null());
    EXPECT_TRUE(loadProject(dir / "q.sbproj").discoveryDir.empty());
    json doc = json::parse(validDocument());
    doc["discovery"] = 3;
    writeText(dir / "bad.sbproj", doc.dump());
    EXPECT_EQ(rejection(dir / "bad.sbproj").field, "discovery");
}

TEST(Project, RestoresRelativeSourceAfterTheFolderMoves) {
    TestFolder dir;
    fs::create_directories(dir / "work");
    saveProject(sampleProject(dir / "work" / "demos"), dir / "work" / "p.sbproj");
    fs::rename(dir / "work", dir / "moved");
    EXPECT_EQ(loadProject(dir / "moved" / "p.sbproj").datasetSource, dir / "moved" / "demos");
}

TEST(Project, NearbySourceIsRelativeDistantOneAbsolute) {
    TestFolder dir;
    fs::create_directories(dir / "projects");
    saveProject(sampleProject(dir / "data" / "demos"), dir / "projects" / "near.sbproj");
    EXPECT_EQ(json::parse(readText(dir / "projects" / "near.sbproj"))["dataset"]["source"],
              "../data/demos");

    saveProject(sampleProject("/opt/skillbench-nowhere/demos"), dir / "projects" / "far.sbproj");
    EXPECT_EQ(json::parse(readText(dir / "projects" / "far.sbproj"))["dataset"]["source"],
              "/opt/skillbench-nowhere/demos");
    EXPECT_EQ(loadProject(dir / "projects" / "far.sbproj").datasetSource,
              "/opt/skillbench-nowhere/demos");
}

TEST(Project, SecondSaveKeepsFirstAsBak) {
    TestFolder dir;
    Project p = sampleProject(dir / "demos");
    saveProject(p, dir / "p.sbproj");
    p.importOptions.resample = 50;
    saveProject(p, dir / "p.sbproj");
    EXPECT_EQ(loadProject(dir / "p.sbproj").importOptions.resample, 50);
    EXPECT_EQ(loadProject(dir / "p.sbproj.bak").importOptions.resample, 200);
}

TEST(Project, CorruptJsonGivesLineAndColumn) {
    TestFolder dir;
    const std::string text =
        "{\n  \"format\": \"skillbench-project\",\n  \"version\": 1,,\n  \"dataset\": {}\n}\n";
    writeText(dir / "bad.sbproj", text);
    const Diagnostic d = rejection(dir / "bad.sbproj");
    EXPECT_EQ(d.file, dir / "bad.sbproj");
    EXPECT_EQ(d.line, 3);
    EXPECT_EQ(d.column, 16);
    EXPECT_NE(d.text().find("bad.sbproj:3:16: error: invalid JSON"), std::string::npos) << d.text();
    EXPECT_EQ(readText(dir / "bad.sbproj"), text);
}

TEST(Project, TruncatedAndEmptyFilesAreRejected) {
    TestFolder dir;
    writeText(dir / "cut.sbproj", validDocument().substr(0, 40));
    EXPECT_EQ(rejection(dir / "cut.sbproj").line, 1);
    writeText(dir / "empty.sbproj", "");
    EXPECT_NE(rejection(dir / "empty.sbproj").message.find("invalid JSON"), std::string::npos);
    writeText(dir / "array.sbproj", "[1, 2]");
    EXPECT_NE(rejection(dir / "array.sbproj").message.find("JSON object"), std::string::npos);
}

TEST(Project, WrongFormatIsNamed) {
    TestFolder dir;
    writeText(dir / "other.json", R"({"format": "vscode-workspace", "version": 1})");
    const Diagnostic d = rejection(dir / "other.json");
    EXPECT_EQ(d.field, "format");
    EXPECT_NE(d.message.find("vscode-workspace"), std::string::npos) << d.message;
}

TEST(Project, MissingFieldIsNamed) {
    TestFolder dir;
    writeText(dir / "p.sbproj", R"({"format": "skillbench-project", "version": 1, "dataset": {}})");
    const Diagnostic d = rejection(dir / "p.sbproj");
    EXPECT_EQ(d.field, "dataset.source");
    EXPECT_NE(d.message.find("missing"), std::string::npos);

    writeText(dir / "q.sbproj", R"({"format": "skillbench-project", "dataset": {"source": "x"}})");
    EXPECT_EQ(rejection(dir / "q.sbproj").field, "version");
}

TEST(Project, IllTypedFieldIsNamed) {
    TestFolder dir;
    json doc = json::parse(validDocument());
    doc["dataset"]["options"] = {{"channels", {"p_x", 3}}};
    writeText(dir / "a.sbproj", doc.dump());
    const Diagnostic a = rejection(dir / "a.sbproj");
    EXPECT_EQ(a.field, "dataset.options.channels[1]");
    EXPECT_NE(a.message.find("string"), std::string::npos);

    doc = json::parse(validDocument());
    doc["version"] = "1";
    writeText(dir / "b.sbproj", doc.dump());
    EXPECT_EQ(rejection(dir / "b.sbproj").field, "version");

    doc = json::parse(validDocument());
    doc["skills"] = {{"id", 0}};
    writeText(dir / "c.sbproj", doc.dump());
    EXPECT_EQ(rejection(dir / "c.sbproj").field, "skills");
}

TEST(Project, FutureVersionIsRefusedUntouched) {
    TestFolder dir;
    json doc = json::parse(validDocument());
    doc["version"] = 7;
    writeText(dir / "new.sbproj", doc.dump());
    const Diagnostic d = rejection(dir / "new.sbproj");
    EXPECT_EQ(d.field, "version");
    EXPECT_EQ(d.message, "written by a newer skillbench (version 7); this one reads up to 1");
    EXPECT_EQ(readText(dir / "new.sbproj"), doc.dump());
}

TEST(Project, MissingFileIsAnInputError) {
    TestFolder dir;
    const Diagnostic d = rejection(dir / "nothing.sbproj");
    EXPECT_EQ(d.file, dir / "nothing.sbproj");
    EXPECT_NE(d.message.find("No such file"), std::string::npos) << d.message;
}

TEST(Project, MinimalDocumentLoadsWithDefaults) {
    TestFolder dir;
    writeText(dir / "p.sbproj", validDocument());
    const Project p = loadProject(dir / "p.sbproj");
    EXPECT_EQ(p.datasetSource, dir / "demos");
    EXPECT_TRUE(p.importOptions.channels.empty());
    EXPECT_EQ(p.importOptions.resample, 0);
    EXPECT_TRUE(p.groundTruth.empty());
    EXPECT_TRUE(p.discoveryDir.empty());
    EXPECT_TRUE(p.proposals.empty());  // version-1 files written before proposals existed have none
}

TEST(Project, SaveIntoUnwritableFolderThrowsAndWritesNothing) {
    TestFolder dir;
    const fs::path target = dir / "missing-folder" / "p.sbproj";
    try {
        saveProject(sampleProject(dir / "demos"), target);
        FAIL() << "expected an error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find(target.string()), std::string::npos) << e.what();
    }
    EXPECT_EQ(test::countEntries(dir.path()), 0);
}

}  // namespace
}  // namespace sb
