#pragma once
// Runs the furgather executable the way a user does, for the CLI tests.
#include <string>

namespace fg::test {

struct RunResult {
    int exit_code;
    std::string output; // stdout and stderr together
};

// Runs furgather with `args` (shell words), optionally behind a prefix such as "env X=Y".
RunResult run_furgather(const std::string& args, const std::string& prefix = "");

} // namespace fg::test
