#include "sweep/journal.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "config/input_error.h"
#include "io/result_folder.h"
#include "test_support.h"

namespace xquad {
namespace {

namespace fs = std::filesystem;

SweepIdentity Identity() {
  return {"0.1.0", "/s/constant.yaml", "controller.type=pd_afc", "controller.afc.csens=[0, 0.1]", "0/1", "abcd"};
}

TEST(SweepJournal, FinishedCasesComeBackOnResume) {
  const test::TempDir tmp;
  {
    SweepJournal j(tmp.path().string(), Identity(), false, "out");
    j.Record(3, {"ok", "3,a,ok,1"});
    j.Record(0, {"diverged", "0,b,diverged,2"});
  }
  SweepJournal j(tmp.path().string(), Identity(), true, "out");
  EXPECT_EQ(j.resumed(), 2);
  EXPECT_TRUE(j.Has(0) && j.Has(3) && !j.Has(1));
  EXPECT_EQ(j.Entry(0).status, "diverged");
  EXPECT_EQ(j.Entry(3).row, "3,a,ok,1");
}

// A row with a quoted CSV field, a backslash, a tab and UTF-8 comes back as it was written; each line is the JSON
// object nlohmann writes for it.
TEST(SweepJournal, RowsWithQuotesBackslashesAndUtf8ComeBackWhole) {
  const test::TempDir tmp;
  const std::vector<std::string> rows = {"0,\"a,b\",ok,1", "1,c:\\dir\\x,ok,2", "2,tab\there,ok,3",
                                         "3,\u00b0C \"\"q\"\",ok,4"};
  {
    SweepJournal j(tmp.path().string(), Identity(), false, "out");
    for (size_t i = 0; i < rows.size(); ++i) j.Record(static_cast<long long>(i), {"ok", rows[i]});
  }
  std::ifstream in(tmp / kSweepJournal);
  std::string line;
  std::getline(in, line);  // the header
  for (size_t i = 0; i < rows.size(); ++i) {
    ASSERT_TRUE(std::getline(in, line));
    nlohmann::ordered_json want;
    want["case"] = i;
    want["status"] = "ok";
    want["row"] = rows[i];
    EXPECT_EQ(line, want.dump());
  }
  SweepJournal j(tmp.path().string(), Identity(), true, "out");
  for (size_t i = 0; i < rows.size(); ++i) EXPECT_EQ(j.Entry(static_cast<long long>(i)).row, rows[i]);
}

TEST(SweepJournal, ATornLastLineIsDroppedAndWrittenOver) {
  // A kill inside the write of a line leaves part of it: that case counts as not finished.
  const test::TempDir tmp;
  {
    SweepJournal j(tmp.path().string(), Identity(), false, "out");
    j.Record(0, {"ok", "0,ok"});
  }
  std::ofstream(tmp / kSweepJournal, std::ios::app) << "{\"case\":1,\"status\":\"o";
  {
    SweepJournal j(tmp.path().string(), Identity(), true, "out");
    EXPECT_EQ(j.resumed(), 1);
    EXPECT_FALSE(j.Has(1));
    j.Record(1, {"ok", "1,ok"});
  }
  SweepJournal j(tmp.path().string(), Identity(), true, "out");
  EXPECT_EQ(j.resumed(), 2);
  EXPECT_EQ(j.Entry(1).row, "1,ok");
}

TEST(SweepJournal, AMalformedLineEndsTheJournalLikeATornOne) {
  const test::TempDir tmp;
  {
    SweepJournal j(tmp.path().string(), Identity(), false, "out");
    j.Record(0, {"ok", "0,ok"});
  }
  std::ofstream(tmp / kSweepJournal, std::ios::app)
      << "{\"case\":\"1\"}\n[2]\n{\"case\":2,\"status\":\"ok\",\"row\":\"2\"}\n";
  {
    SweepJournal j(tmp.path().string(), Identity(), true, "out");
    EXPECT_EQ(j.resumed(), 1);
    EXPECT_FALSE(j.Has(2));  // after the bad line: run again
    j.Record(1, {"ok", "1,ok"});
  }
  SweepJournal j(tmp.path().string(), Identity(), true, "out");
  EXPECT_EQ(j.resumed(), 2);
  EXPECT_EQ(j.Entry(1).row, "1,ok");
}

TEST(SweepJournal, AnUnreadableJournalIsAnEnvironmentErrorNamingIt) {
  const test::TempDir tmp;
  fs::create_directories(tmp / kSweepJournal);  // a folder where the journal should be: read() fails
  try {
    SweepJournal j(tmp.path().string(), Identity(), true, "out");
    ADD_FAILURE() << "no error";
  } catch (const EnvironmentError& e) {
    EXPECT_EQ(std::string(e.what()),
              (tmp / kSweepJournal).string() + ": cannot read the sweep journal: Is a directory");
  }
}

TEST(SweepJournal, AChangedSweepIsRefusedNamingWhatChanged) {
  const test::TempDir tmp;
  {
    SweepJournal j(tmp.path().string(), Identity(), false, "out");
    j.Record(0, {"ok", "0,ok"});
  }
  SweepIdentity changed = Identity();
  changed.shard = "1/2";
  changed.scenarios = "ef01";  // follows from the shard here: not named on its own
  try {
    SweepJournal j(tmp.path().string(), changed, true, "out");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "error: --resume: out: the sweep changed since its interrupted run (shard was '0/1', is '1/2'); run "
              "it without --resume to start over (its 1 finished cases are then discarded), or restore the sweep "
              "as it was");
  }
  // Only the resolved scenarios differ (an edited base or model file): that is what it says.
  SweepIdentity edited = Identity();
  edited.scenarios = "ef01";
  try {
    SweepJournal j(tmp.path().string(), edited, true, "out");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(
        std::string(e.what()).find("(the cases' resolved scenarios: the base scenario, a model file or a default)"),
        std::string::npos)
        << e.what();
  }
  SweepJournal j(tmp.path().string(), Identity(), true, "out");  // the journal is still there
  EXPECT_EQ(j.resumed(), 1);
}

TEST(SweepJournal, WithoutResumeTheStagingFolderStartsEmpty) {
  const test::TempDir tmp;
  {
    SweepJournal j(tmp.path().string(), Identity(), false, "out");
    j.Record(0, {"ok", "0,ok"});
  }
  tmp.Write("results.csv", "half");
  SweepJournal j(tmp.path().string(), Identity(), false, "out");
  EXPECT_EQ(j.resumed(), 0);
  EXPECT_FALSE(j.Has(0));
  EXPECT_FALSE(fs::exists(tmp / "results.csv"));
}

TEST(SweepJournal, EveryPartOfTheIdentityChangesTheFingerprint) {
  const std::string base = Identity().Fingerprint();
  for (std::string SweepIdentity::*part : {&SweepIdentity::version, &SweepIdentity::base, &SweepIdentity::set,
                                           &SweepIdentity::grid, &SweepIdentity::shard, &SweepIdentity::scenarios}) {
    SweepIdentity id = Identity();
    id.*part += "x";
    EXPECT_NE(id.Fingerprint(), base);
  }
}

}  // namespace
}  // namespace xquad
