// The topic table (skate/transport/topics.h) is the one list of topics: the endpoints exist for
// exactly its types, the security grants are made from it, and docs/dds.md lists exactly its
// topics with their QoS profiles and who may publish and subscribe.

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>

#include "skate/transport/topics.h"

namespace skate::transport {
namespace {

std::string Identities(unsigned bits) {
  std::string out;
  for (unsigned id : identity::kAll) {
    if (bits & id) out += std::string(out.empty() ? "" : ", ") + identity::Name(id);
  }
  return out.empty() ? "-" : out;
}

TEST(TopicTable, NamesAreUniqueAndEveryTopicHasAPublisherAndASubscriber) {
  std::set<std::string> names;
  for (const TopicInfo& t : kTopics) {
    EXPECT_TRUE(names.insert(std::string(t.name)).second) << t.name;
    EXPECT_NE(t.publishers, 0u) << t.name;
    EXPECT_NE(t.subscribers, 0u) << t.name;
    EXPECT_FALSE(t.profile.empty()) << t.name;
  }
  EXPECT_EQ(names.size(), 14u);
}

TEST(TopicTable, TheDefaultTopicOfEachTypeIsItsTableRow) {
  EXPECT_EQ(DefaultTopic<SensorFrame>(), "skate/robot_sensors");
  EXPECT_EQ(DefaultTopic<Twist>(), "rt/cmd_vel");
  EXPECT_EQ(TopicOf<JointCommand>::kInfo.profile, "lockstep");
}

// docs/dds.md's topic table: | `name` | `type` | publishers | subscribers | profile | meaning |
TEST(TopicTable, DocsListExactlyTheTableTopics) {
  std::ifstream in(std::string(SKATE_SOURCE_DIR) + "/docs/dds.md");
  ASSERT_TRUE(in) << "docs/dds.md";
  const std::regex row(R"(^\| `([^`]+)` \| `([^`]+)` \| ([^|]+) \| ([^|]+) \| ([a-z0-9_]+) \|)");
  std::map<std::string, std::smatch> rows;
  std::map<std::string, std::string> lines;
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (std::regex_search(line, m, row)) lines[m[1].str()] = line;
  }
  std::set<std::string> documented;
  for (const auto& [name, line] : lines) documented.insert(name);
  std::set<std::string> table;
  for (const TopicInfo& t : kTopics) {
    table.insert(std::string(t.name));
    const auto it = lines.find(std::string(t.name));
    if (it == lines.end()) {
      ADD_FAILURE() << "docs/dds.md does not list " << t.name << "; expected the row\n| `" << t.name
                    << "` | `" << t.dds_type << "` | " << Identities(t.publishers) << " | "
                    << Identities(t.subscribers) << " | " << t.profile << " | " << t.meaning
                    << " |";
      continue;
    }
    std::smatch m;
    ASSERT_TRUE(std::regex_search(it->second, m, row));
    EXPECT_EQ(m[2].str(), t.dds_type) << t.name;
    EXPECT_EQ(m[3].str(), Identities(t.publishers)) << t.name;
    EXPECT_EQ(m[4].str(), Identities(t.subscribers)) << t.name;
    EXPECT_EQ(m[5].str(), t.profile) << t.name;
  }
  EXPECT_EQ(documented, table) << "docs/dds.md lists a topic the table does not have";
}

}  // namespace
}  // namespace skate::transport
