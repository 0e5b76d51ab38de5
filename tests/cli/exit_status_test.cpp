// The exit statuses of errors that reach main (cli/exit_status.hpp): bad
// input 2, internal errors 3, a method that ran but failed 1, each with its
// message on stderr.

#include <sstream>
#include <stdexcept>

#include <gtest/gtest.h>

#include "cli/exit_status.hpp"
#include "model/error.hpp"

namespace teamtask::cli {
namespace {

TEST(ExitStatus, InternalErrorIsThreeWithItsMessage) {
  std::ostringstream err;
  const int status = report_error(
      InternalError("exact: the proved bound 9.5 is below the verified objective 10.25"), err);
  EXPECT_EQ(status, 3);
  EXPECT_EQ(err.str(),
            "teamtask: internal error: exact: the proved bound 9.5 is below the verified objective "
            "10.25\n");
}

TEST(ExitStatus, BadInputIsTwo) {
  for (const auto& [e, what] : std::initializer_list<std::pair<std::exception_ptr, const char*>>{
           {std::make_exception_ptr(InputError("in.json: tasks[0].end: expected a number")), "in"},
           {std::make_exception_ptr(UnsupportedError("moving targets")), "moving targets"},
           {std::make_exception_ptr(std::invalid_argument("exact options: bad")), "bad"}}) {
    try {
      std::rethrow_exception(e);
    } catch (const std::exception& x) {
      std::ostringstream err;
      EXPECT_EQ(report_error(x, err), 2) << what;
      EXPECT_EQ(err.str().rfind("teamtask: error: ", 0), 0U) << err.str();
    }
  }
}

TEST(ExitStatus, AMethodThatRanButFailedIsOne) {
  // MethodFailed derives from std::runtime_error, which alone would be 3.
  std::ostringstream err;
  EXPECT_EQ(report_error(MethodFailed("external command 'prog': exited with status 3"), err), 1);
  EXPECT_EQ(err.str(), "teamtask: error: external command 'prog': exited with status 3\n");
}

TEST(ExitStatus, AnythingUnexpectedIsAnInternalError) {
  std::ostringstream err;
  EXPECT_EQ(report_error(std::runtime_error("boom"), err), 3);
  EXPECT_EQ(err.str(), "teamtask: internal error: boom\n");
}

}  // namespace
}  // namespace teamtask::cli
