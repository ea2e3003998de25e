// `rapteam keys` as a user runs it: from a roster or from names, into a folder; bad usage and a
// bad roster are said, with the exit statuses every command uses.
#include <gmock/gmock.h>

#include "../../apps/cli.hpp"
#include "tcp_fixture.hpp"

namespace rapteam::net::tcp_test {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using namespace rapteam::cli_test;

TEST(KeysCommand, MakesTheCaAndOneCertificatePerRapOfARoster) {
  TempDir dir("cmd_roster");
  const std::string roster = temp_file("roster.xml", R"(<Roster>
  <Team Name="Response Team"/>
  <Rap Id="chief" Kind="person"><Member Team="Response Team"/></Rap>
  <Rap Id="brigade-1" Kind="agent"><Member Team="Response Team"/></Rap>
</Roster>)");
  const Result r = run_cli("keys --out '" + dir.path().string() + "' --roster '" + roster + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("made the team CA"));
  for (const char* file : {"ca.crt", "ca.key", "proxies/chief.crt", "proxies/chief.key",
                           "proxies/brigade-1.crt", "proxies/brigade-1.key"})
    EXPECT_TRUE(std::filesystem::exists(dir.path() / file)) << file;
  EXPECT_THAT(r.out, Not(HasSubstr("PRIVATE KEY")));
}

TEST(KeysCommand, AddsProxiesByNameWithTheCaAlreadyThere) {
  TempDir dir("cmd_names");
  ASSERT_EQ(run_cli("keys --out '" + dir.path().string() + "' --proxy a").status, 0);
  const Result r = run_cli("keys --out '" + dir.path().string() + "' --proxy b --proxy c");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("signed with the team CA found"));
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "proxies/c.key"));
}

TEST(KeysCommand, NoProxiesIsBadUsageAndAnExistingKeyAFailure) {
  TempDir dir("cmd_bad");
  const Result none = run_cli("keys --out '" + dir.path().string() + "'");
  EXPECT_EQ(none.status, 2);
  EXPECT_THAT(none.err, HasSubstr("no proxies"));
  ASSERT_EQ(run_cli("keys --out '" + dir.path().string() + "' --proxy a").status, 0);
  const Result again = run_cli("keys --out '" + dir.path().string() + "' --proxy a");
  EXPECT_EQ(again.status, 1);
  EXPECT_THAT(again.err, HasSubstr("exists already"));
  EXPECT_EQ(run_cli("keys --out '" + dir.path().string() + "' --proxy a --force").status, 0);
  EXPECT_EQ(run_cli("keys --out x --roster /no/such/roster.xml").status, 2);
}

}  // namespace
}  // namespace rapteam::net::tcp_test
