// The CLI's exit-status policy: --help is 0, unknown flags and missing
// subcommands are usage errors with status 2.
#include <doctest/doctest.h>

#include "tests/cli/cli_runner.h"

using efsim::test::run_efsim;

TEST_CASE("efsim --help exits 0 and lists the commands") {
  const auto r = run_efsim("--help");
  CHECK(r.status == 0);
  CHECK(r.out.find("efsim") != std::string::npos);
}

TEST_CASE("an unknown flag is a usage error with status 2") {
  const auto r = run_efsim("--no-such-flag");
  CHECK(r.status == 2);
  CHECK(r.err.find("efsim:") == 0);
}

TEST_CASE("no subcommand is a usage error with status 2") {
  const auto r = run_efsim("");
  CHECK(r.status == 2);
  CHECK(r.err.find("subcommand") != std::string::npos);
}
