// results.csv / scaling.csv parsing: one test per rule, each checking that the
// message names the file, the line and the column.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "model/error.hpp"
#include "report/results.hpp"

namespace teamtask::report {
namespace {

using ::testing::HasSubstr;

const std::string kHeader =
    "instance,family,agents,tasks,max_bundle,seed,fuel_model,network,diameter,method,options,"
    "status,objective,bound,reference,reference_kind,gap,runtime_s,rounds,messages,bytes,"
    "verified\n";
const std::string kGoodRow =
    "u-5-1,uniform,2,5,3,1,linear,line,1,cbba,bid_warping=1;x=2,converged,90,,100,optimum,0.1,"
    "1.5e-3,4,40,1200,yes\n";

std::string error_of(const std::string& text) {
  try {
    parse_results(text, "runs/results.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ResultsCsv, ParsesAGoodRow) {
  const auto rows = parse_results(kHeader + kGoodRow, "results.csv");
  ASSERT_EQ(rows.size(), 1u);
  const ResultRow& r = rows[0];
  EXPECT_EQ(r.key.label(), "cbba[bid_warping=1;x=2]");
  EXPECT_EQ(r.agents, 2);
  EXPECT_EQ(r.tasks, 5);
  EXPECT_EQ(r.max_bundle, 3);
  EXPECT_DOUBLE_EQ(*r.diameter, 1.0);
  EXPECT_FALSE(r.bound.has_value());
  EXPECT_EQ(r.reference_kind, ReferenceKind::optimum);
  EXPECT_DOUBLE_EQ(*r.gap, 0.1);
  EXPECT_DOUBLE_EQ(*r.runtime_s, 1.5e-3);
  EXPECT_TRUE(r.verified);
  EXPECT_EQ(r.line, 2u);
}

TEST(ResultsCsv, AcceptsCrlfBlankLinesAndHeaderOnly) {
  std::string crlf = kHeader + "\n" + kGoodRow;
  for (std::size_t pos = 0; (pos = crlf.find('\n', pos)) != std::string::npos; pos += 2) {
    crlf.replace(pos, 1, "\r\n");
  }
  EXPECT_EQ(parse_results(crlf, "results.csv").size(), 1u);
  EXPECT_TRUE(parse_results(kHeader, "results.csv").empty());
}

TEST(ResultsCsv, EmptyFileNamesTheFile) {
  EXPECT_THAT(error_of(""), HasSubstr("runs/results.csv: empty file"));
}

TEST(ResultsCsv, MissingColumnNamesTheColumn) {
  std::string header = kHeader;
  header.replace(header.find(",gap,"), 5, ",");
  EXPECT_THAT(error_of(header), HasSubstr("runs/results.csv:1: expected a column 'gap'"));
}

TEST(ResultsCsv, WrongFieldCountNamesTheLine) {
  EXPECT_THAT(error_of(kHeader + kGoodRow + "a,b,c\n"),
              HasSubstr("runs/results.csv:3: expected 22 comma-separated fields, got 3"));
}

TEST(ResultsCsv, MalformedNumberNamesLineAndColumn) {
  std::string row = kGoodRow;
  row.replace(row.find("1.5e-3"), 6, "fast");
  EXPECT_THAT(error_of(kHeader + row),
              HasSubstr("runs/results.csv:2: column 'runtime_s': expected a finite number, "
                        "got 'fast'"));
}

TEST(ResultsCsv, NegativeCountIsRejected) {
  std::string row = kGoodRow;
  row.replace(row.find(",2,5,"), 5, ",-2,5,");
  EXPECT_THAT(error_of(kHeader + row), HasSubstr(":2: column 'agents': expected a non-negative"));
}

TEST(ResultsCsv, UnknownStatusListsTheAllowedOnes) {
  std::string row = kGoodRow;
  row.replace(row.find("converged"), 9, "done");
  EXPECT_THAT(error_of(kHeader + row),
              HasSubstr(":2: column 'status': expected 'converged', 'not_converged'"));
}

TEST(ResultsCsv, UnknownReferenceKindIsRejected) {
  std::string row = kGoodRow;
  row.replace(row.find("optimum"), 7, "best");
  EXPECT_THAT(error_of(kHeader + row), HasSubstr(":2: column 'reference_kind': expected"));
}

TEST(ResultsCsv, VerifiedMustBeYesOrNo) {
  std::string row = kGoodRow;
  row.replace(row.rfind("yes"), 3, "true");
  EXPECT_THAT(error_of(kHeader + row),
              HasSubstr(":2: column 'verified': expected 'yes' or 'no', got 'true'"));
}

TEST(ResultsCsv, GapWithoutReferenceIsRejected) {
  std::string row = kGoodRow;
  row.replace(row.find("optimum"), 7, "none");
  EXPECT_THAT(error_of(kHeader + row), HasSubstr(":2: column 'gap': a gap needs a reference"));
}

TEST(ResultsCsv, ReferenceKindWithoutReferenceIsRejected) {
  std::string row = kGoodRow;
  row.replace(row.find(",100,"), 5, ",,");
  EXPECT_THAT(error_of(kHeader + row), HasSubstr(":2: column 'reference': expected a number"));
}

TEST(ResultsCsv, EmptyMethodIsRejected) {
  std::string row = kGoodRow;
  row.replace(row.find(",cbba,"), 6, ",,");
  EXPECT_THAT(error_of(kHeader + row), HasSubstr(":2: column 'method': expected a value"));
}

TEST(ResultsCsv, UnreadableFileIsAnInputError) {
  EXPECT_THROW(read_results("/nonexistent/results.csv"), InputError);
}

TEST(ScalingCsv, ParsesAndRejectsZeroThreads) {
  const std::string header =
      "method,options,agents,tasks,max_bundle,threads,seed,runtime_s,peak_rss_kb,objective,"
      "status,rounds\n";
  const auto rows = parse_scaling(header + "cbba,,4,20,3,2,7,0.01,5120,88,converged,9\n", "s.csv");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].threads, 2);
  EXPECT_DOUBLE_EQ(*rows[0].peak_rss_kb, 5120.0);
  try {
    parse_scaling(header + "cbba,,4,20,3,0,7,0.01,5120,88,converged,9\n", "s.csv");
    FAIL() << "zero threads accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("s.csv:2: column 'threads'"));
  }
}

}  // namespace
}  // namespace teamtask::report
