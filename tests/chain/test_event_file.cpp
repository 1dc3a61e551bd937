// topo-filter's input format: fields, cell lists and masks, and the errors for bad lines.
#include <gtest/gtest.h>

#include <sstream>

#include "topo/event_file.hpp"

namespace {

using namespace topo::chain;

TEST(EventFile, ListsAndMasksGiveTheSameCells) {
  EXPECT_EQ(parse_cells("0,1,2"), 0x7u);
  EXPECT_EQ(parse_cells("0x00007"), 0x7u);
  EXPECT_EQ(parse_cells("18"), 1u << 18);
  EXPECT_EQ(parse_cells("0x40000"), 1u << 18);
  EXPECT_EQ(parse_cells("-"), 0u);
  EXPECT_EQ(parse_cells("2,2"), 0x4u);
}

TEST(EventFile, BadCellsAreNamed) {
  auto message = [](const char* field) {
    try {
      parse_cells(field);
    } catch (const LineError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("19").find("cell 19 is not in 0-18"), std::string::npos);
  EXPECT_NE(message("0x80000").find("bits above the 19"), std::string::npos);
  EXPECT_NE(message("0xzz").find("not a hex number"), std::string::npos);
  EXPECT_NE(message("1,,2").find("expected a cell number"), std::string::npos);
  EXPECT_NE(message("1,").find("expected ','"), std::string::npos);
  EXPECT_NE(message("1;2").find("expected ','"), std::string::npos);
  EXPECT_NE(message("-1").find("cell -1 is not in 0-18"), std::string::npos);
}

TEST(EventFile, Lines) {
  const auto e = parse_event_line("ev7\t-91.5  0,1 0x00004  # a comment");
  ASSERT_TRUE(e);
  EXPECT_EQ(e->id, "ev7");
  EXPECT_DOUBLE_EQ(e->az_deg, -91.5);
  EXPECT_EQ(e->m1, 0x3u);
  EXPECT_EQ(e->m2, 0x4u);
  EXPECT_FALSE(parse_event_line(""));
  EXPECT_FALSE(parse_event_line("   "));
  EXPECT_FALSE(parse_event_line("# header"));
  const auto no_az = parse_event_line("x - 1 2");
  ASSERT_TRUE(no_az);
  EXPECT_TRUE(std::isnan(no_az->az_deg));
  EXPECT_THROW(parse_event_line("x 10 1"), LineError);
  EXPECT_THROW(parse_event_line("x 10 1 2 3"), LineError);
  EXPECT_THROW(parse_event_line("x ten 1 2"), LineError);
  EXPECT_THROW(parse_event_line("x inf 1 2"), LineError);
  EXPECT_THROW(parse_event_line("x 10abc 1 2"), LineError);
}

TEST(EventFile, BadLineNamesFileAndLine) {
  std::istringstream in("a 1 0 0\n\n# c\nb 1 0 zz\n");
  try {
    read_events(in, "rec.txt", false);
    FAIL() << "no error";
  } catch (const EventFileError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("rec.txt:4: ", 0), 0u) << e.what();
  }
}

TEST(EventFile, SkipBadCountsEveryLine) {
  std::istringstream in("a 1 0 0\nb 1 0 zz\nc 2 1 1\nd\n");
  const EventFile f = read_events(in, "rec.txt", true);
  ASSERT_EQ(f.events.size(), 2u);
  EXPECT_EQ(f.events[1].line, 3);
  ASSERT_EQ(f.skipped.size(), 2u);
  EXPECT_EQ(f.skipped[0].line, 2);
  EXPECT_EQ(f.skipped[1].line, 4);
}

}  // namespace
