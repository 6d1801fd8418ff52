// SPDX-License-Identifier: BSD-3-Clause
// Outputs that never half-exist (fl::writeAtomically): a failed or
// interrupted write leaves the previous file or none, and no temporary file;
// the CLI never overwrites its input.
#include "flAtomicFile.h"
#include "flTestMeshes.h"
#include "vtkFeatureLinesIO.h"

#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

using namespace fl;
namespace fs = std::filesystem;

namespace
{
/// A fresh empty folder for one test.
fs::path emptyFolder(const std::string& name)
{
  const fs::path folder = test::tempFile("atomic-" + name);
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

std::vector<std::string> folderEntries(const fs::path& folder)
{
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder))
  {
    names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::string contents(const fs::path& path)
{
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}
} // namespace

TEST(AtomicFile, ReplacesTheFileOnlyWhenTheWriteIsComplete)
{
  const fs::path folder = emptyFolder("replace");
  const std::string path = (folder / "result.txt").string();
  std::ofstream(path) << "previous";

  std::string error;
  const bool failed = writeAtomically(
    path,
    [&](const std::string& temporary, std::string& message)
    {
      EXPECT_EQ(fs::path(temporary).parent_path(), folder) << "same folder, same file system";
      std::ofstream(temporary) << "half";
      message = "cannot write '" + temporary + "': disk full";
      return false;
    },
    error);
  EXPECT_FALSE(failed);
  EXPECT_EQ(error, "cannot write '" + path + "': disk full") << "the message names the target";
  EXPECT_EQ(contents(path), "previous");
  EXPECT_EQ(folderEntries(folder), std::vector<std::string>{ "result.txt" });

  EXPECT_TRUE(writeStreamAtomically(
    path, [](std::ostream& out) { out << "new"; }, error))
    << error;
  EXPECT_EQ(contents(path), "new");
  EXPECT_EQ(folderEntries(folder), std::vector<std::string>{ "result.txt" });

  // A folder that does not exist: an error, nothing created.
  const std::string nowhere = (folder / "missing" / "x.txt").string();
  EXPECT_FALSE(writeStreamAtomically(
    nowhere, [](std::ostream& out) { out << "x"; }, error));
  EXPECT_NE(error.find(nowhere), std::string::npos) << error;
  EXPECT_EQ(folderEntries(folder), std::vector<std::string>{ "result.txt" });
}

TEST(AtomicFile, EveryOutputFormatIsWrittenWhole)
{
  const fs::path folder = emptyFolder("formats");
  vtkSmartPointer<vtkPolyData> box = test::toPolyData(test::box(2));
  for (const char* extension : { "vtp", "vtk", "off", "ply", "stl" })
  {
    const std::string path = (folder / (std::string("box.") + extension)).string();
    std::string error;
    ASSERT_TRUE(vtkFeatureLinesIO::WritePolyData(box, path, error)) << error;
    vtkSmartPointer<vtkPolyData> back = vtkFeatureLinesIO::ReadMesh(path, error);
    ASSERT_NE(back, nullptr) << extension << ": " << error;
    EXPECT_EQ(back->GetNumberOfPolys(), box->GetNumberOfPolys()) << extension;
    fs::remove(path);
    EXPECT_TRUE(folderEntries(folder).empty()) << extension;
  }
}

TEST(AtomicFile, ASignalDuringTheWriteRemovesTheTemporaryFile)
{
  const fs::path folder = emptyFolder("signal");
  const std::string path = (folder / "result.vtp").string();
  for (int signal : { SIGINT, SIGTERM })
  {
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0)
    {
      removeTemporaryFilesOnSignals();
      std::string error;
      writeAtomically(
        path,
        [&](const std::string& temporary, std::string&)
        {
          std::ofstream(temporary) << "half";
          std::raise(signal);
          return true;
        },
        error);
      _exit(0); // not reached: the handler ends the process by the signal
    }
    int status = 0;
    ASSERT_EQ(waitpid(child, &status, 0), child);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == signal) << "status " << status;
    EXPECT_TRUE(folderEntries(folder).empty()) << "signal " << signal;
  }
}

TEST(AtomicFile, InterruptedDetectLeavesACompleteFileOrNone)
{
  const fs::path folder = emptyFolder("interrupted");
  const std::string out = (folder / "fandisk.vtp").string();
  for (int delayMs : { 150, 400, 800 })
  {
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0)
    {
      const std::string mesh = test::dataFile("fandisk.off");
      execl(FEATURELINES_CLI, FEATURELINES_CLI, "detect", mesh.c_str(), "-o", out.c_str(),
        "--all-edges", static_cast<char*>(nullptr));
      _exit(127);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(delayMs));
    kill(child, SIGINT);
    int status = 0;
    ASSERT_EQ(waitpid(child, &status, 0), child);
    // Killed before, during or after the write (the rename done), or
    // finished first: never a temporary file, never a partial result.
    const std::vector<std::string> entries = folderEntries(folder);
    const bool finished = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    EXPECT_TRUE(finished || WIFSIGNALED(status)) << "status " << status;
    if (entries.empty())
    {
      EXPECT_FALSE(finished) << "a finished run wrote its file";
    }
    else
    {
      EXPECT_EQ(entries, std::vector<std::string>{ "fandisk.vtp" }) << delayMs << " ms";
      EXPECT_NE(contents(out).find("</VTKFile>"), std::string::npos) << "a complete file";
      fs::remove(out);
    }
  }
}

TEST(AtomicFile, CommandsRefuseToOverwriteTheirInput)
{
  const fs::path folder = emptyFolder("input");
  const std::string mesh = (folder / "box.off").string();
  fs::copy_file(test::dataFile("chamfer_box.off"), mesh);
  const std::string before = contents(mesh);
  std::string output;
  for (const std::string& command :
    { "detect " + mesh + " -o " + mesh, "detect " + mesh + " -o " + folder.string() + "/./box.off",
      "features " + mesh + " -o " + mesh, "noise " + mesh + " -o " + mesh + " --sigma 0.1",
      "train --out " + mesh + " " + mesh })
  {
    EXPECT_NE(test::runCli(command, output), 0) << command;
    EXPECT_NE(output.find("is the input"), std::string::npos) << command << ": " << output;
    EXPECT_EQ(contents(mesh), before) << command;
  }
  EXPECT_EQ(folderEntries(folder), std::vector<std::string>{ "box.off" });
}
